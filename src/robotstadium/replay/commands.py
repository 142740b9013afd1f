"""`robotstadium replay FILE [--web]`: open a replay in Rerun's viewer.

Natively where there is a screen; otherwise, or with --web, the web viewer is served on loopback
(127.0.0.1) and its address printed; it runs until interrupted. The viewer is Rerun's own
program, installed with rerun-sdk, of the same version that wrote the file.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
from pathlib import Path
from typing import Optional
from urllib.parse import quote

import typer

from robotstadium.errors import fail as _fail


def rerun_program() -> list[str]:
    """Rerun's own binary, started directly: its Python wrapper would leave it running when the
    wrapper is stopped."""
    import rerun_cli

    binary = Path(rerun_cli.__file__).with_name("rerun")
    if binary.exists():
        return [str(binary)]
    found = shutil.which("rerun")
    return [found] if found else [sys.executable, "-m", "rerun_cli"]


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def web_address(web_port: int, grpc_port: int) -> str:
    return f"http://127.0.0.1:{web_port}/?url={quote(f'rerun+http://127.0.0.1:{grpc_port}/proxy', safe='')}"


def serve_web(path: Path, web_port: int, grpc_port: int) -> subprocess.Popen:
    """The web viewer and the recording served on loopback, in a process of their own."""
    command = rerun_program() + [str(path), "--serve-web", "--bind", "127.0.0.1", "--web-viewer-port",
                                 str(web_port), "--port", str(grpc_port), "--hide-welcome-screen"]
    return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def _interrupt(signum, frame) -> None:
    raise KeyboardInterrupt


def has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def replay(
    file: Path = typer.Argument(..., help="a replay.rrd written by run or match"),
    web: bool = typer.Option(False, "--web", help="serve the web viewer on 127.0.0.1 instead of opening a window"),
    port: Optional[int] = typer.Option(None, "--port", help="the web viewer's port (default: a free one)"),
) -> None:
    """Open a replay: the 3D stadium, every robot's camera and mind, the referee, on one timeline."""
    from robotstadium.replay.files import NotARecording, check_recording

    if port is not None and not 1024 <= port <= 65535:
        _fail(f"--port must be 1024..65535, got {port}")
    try:
        info = check_recording(file)
    except NotARecording as exc:
        _fail(f"FILE {exc}")
    if not web and has_display():
        typer.echo(f"opening {file} ({info['chunks']} chunks) in Rerun's viewer")
        code = subprocess.call(rerun_program() + [str(file)])
        if code != 0:
            # e.g. a software OpenGL without the render targets Rerun's viewer needs (seen on Xvfb)
            typer.echo(f"error: Rerun's viewer could not run here (exit code {code}, its reason above); "
                       f"`robotstadium replay {file} --web` serves it to a browser instead", err=True)
        raise typer.Exit(code)
    if not web:
        typer.echo("no screen here (DISPLAY is not set): serving the web viewer instead", err=True)
    web_port, grpc_port = port or free_port(), free_port()
    process = serve_web(file, web_port, grpc_port)
    signal.signal(signal.SIGTERM, _interrupt)  # a stopped command stops its server too
    typer.echo(f"replay of {file} served at {web_address(web_port, grpc_port)}  (Ctrl+C stops it)")
    try:
        code = process.wait()
    except KeyboardInterrupt:
        process.terminate()
        process.wait(timeout=10)
        raise typer.Exit(0)
    if code != 0:
        why = (process.stderr.read() if process.stderr else "").strip().splitlines()
        typer.echo(f"error: Rerun's web viewer stopped (exit code {code}): {why[-1] if why else ''}", err=True)
        raise typer.Exit(1)


def register(app: typer.Typer) -> None:
    app.command()(replay)
