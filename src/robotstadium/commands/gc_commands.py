"""`robotstadium gc ...`: decode a packet file, listen to a GameController, write a sample packet."""

from __future__ import annotations

import json
import math
import signal
import time
from pathlib import Path

import typer

from robotstadium.errors import fail as _fail, report_bad_input_in
from robotstadium.outputs import check_file, read_capped, write_bytes

from robotstadium.gamecontroller.client import ClientConfig, GameControllerClient
from robotstadium.gamecontroller.codec import PacketError
from robotstadium.gamecontroller.constants import (
    GAMECONTROLLER_DATA_PORT,
    GAMECONTROLLER_RETURN_PORT,
    MAX_PACKET_SIZE_BYTES,
    GameState,
    HL_MAX_PLAYERS,
    ReturnMessage,
)
from robotstadium.gamecontroller.json_view import decode_any_packet, game_control_data_json, packet_json
from robotstadium.gamecontroller.sender import MatchSetup, PacketBuilder

gc_app = typer.Typer(no_args_is_help=True, help="GameController packets: decode, listen, sample.")


@gc_app.command("decode")
def decode(
    file: Path = typer.Argument(..., help="a file holding exactly one packet (RGme v12 / v18, or RGrt v2)"),
    as_json: bool = typer.Option(False, "--json", help="print the packet as one JSON object"),
) -> None:
    """Decode one GameController packet from FILE."""
    data = read_capped(file, MAX_PACKET_SIZE_BYTES, "FILE")
    try:
        packet = decode_any_packet(data)
    except PacketError as exc:
        _fail(f"{file} is not a valid packet: {exc}")
    view = packet_json(packet)
    unknown = packet.unknown_fields
    if unknown:
        typer.echo(f"warning: values outside the known set in {', '.join(unknown)}", err=True)
    if as_json:
        typer.echo(json.dumps(view))
        return
    for key, value in view.items():
        if key != "teams":
            typer.echo(f"{key}: {'none' if value is None else value}")
    for team in view.get("teams", []):
        typer.echo(f"team {team['team_number']}: score {team['score']}")


@gc_app.command("listen")
def listen(
    bind: str = typer.Option("127.0.0.1", "--bind", help="address to bind (0.0.0.0 hears a real GameController)"),
    port: int = typer.Option(GAMECONTROLLER_DATA_PORT, "--port", help="UDP port to listen on"),
    count: int = typer.Option(1, "--count", help="stop after this many valid packets"),
    timeout_s: float = typer.Option(5.0, "--timeout", help="stop after this many seconds"),
    team: int = typer.Option(-1, "--team", help="only packets for this team number (-1: any)"),
    player: int = typer.Option(0, "--player", help="answer ALIVE as this player (needs --team)"),
    return_port: int = typer.Option(GAMECONTROLLER_RETURN_PORT, "--return-port", help="port the answers go to"),
    as_json: bool = typer.Option(False, "--json", help="print a JSON summary as the last line"),
) -> None:
    """Receive GameController packets and print them."""
    if count < 1:
        _fail(f"--count must be at least 1, got {count}")
    if not (math.isfinite(timeout_s) and 0 < timeout_s <= 86_400):
        _fail(f"--timeout must be in (0, 86400] seconds, got {timeout_s}")
    if not (team == -1 or 0 <= team <= 255):
        _fail(f"--team must be a team number 0..255 (or -1: any), got {team}")
    if not 0 <= player <= HL_MAX_PLAYERS:
        _fail(f"--player must be 0..{HL_MAX_PLAYERS} (0: no answers), got {player}")
    for name, value in (("--port", port), ("--return-port", return_port)):
        if not 0 <= value <= 65535:
            _fail(f"{name} must be 0..65535, got {value}")
    if player and team < 0:
        _fail(f"--player {player} needs --team")
    config = ClientConfig(team_number=None if team < 0 else team, bind_address=bind, port=port, return_port=return_port)
    try:
        client = GameControllerClient(config)
    except (OSError, OverflowError) as exc:
        _fail(f"cannot listen on {bind}:{port}: {exc}")
    packets = []
    bound_port = client.port
    deadline = time.monotonic() + timeout_s
    stopped_by: list[str] = []

    def stop(signum: int, _frame: object) -> None:
        stopped_by.append(signal.Signals(signum).name)

    # stopped by Ctrl-C or a kill, it still prints what it heard (a live capture is worth keeping)
    previous = {sig: signal.signal(sig, stop) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        _receive(client, packets, count, deadline, stopped_by, team, player, as_json)
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    summary = {
        "bind": bind,
        "port": bound_port,
        "received": client.received,
        "accepted": len(packets),
        "foreign": client.foreign,
        "rejected": dict(client.decoder.rejections),
        "returns_sent": client.returns_sent,
        "timed_out": len(packets) < count and not stopped_by,
        "stopped_by": stopped_by[0] if stopped_by else None,
        "packets": [game_control_data_json(p) for p in packets[:count]],
    }
    if as_json:
        typer.echo(json.dumps(summary))
    else:
        typer.echo(f"{len(packets)} packets, {client.received} datagrams, rejected {summary['rejected']}")


def _receive(client: GameControllerClient, packets: list, count: int, deadline: float, stopped_by: list[str],
             team: int, player: int, as_json: bool) -> None:
    with client:
        while len(packets) < count and time.monotonic() < deadline and not stopped_by:
            for packet in client.poll():
                packets.append(packet)
                if player:
                    client.send_return(team, player, ReturnMessage.ALIVE)
                if not as_json:
                    typer.echo(f"packet {packet.packet_number}: {packet.state_name} {packet.secs_remaining} s")
            time.sleep(0.01)  # non-blocking socket: poll at 100 Hz, like the player


@gc_app.command("sample")
def sample(
    out: Path = typer.Argument(..., help="file to write one 688-byte packet to"),
    overwrite: bool = typer.Option(False, "--overwrite", help="OUT may exist: replace it"),
    state: str = typer.Option("playing", "--state", help="initial | ready | set | playing | finished"),
    teams: str = typer.Option("1,2", "--teams", help="the two team numbers, comma separated"),
) -> None:
    """Write a sample Humanoid League packet (to try `gc decode` on)."""
    check_file(out, "OUT")
    try:
        state_value = GameState[state.upper()]
    except KeyError:
        _fail(f"unknown state {state!r} (known: {', '.join(s.name.lower() for s in GameState)})")
    try:
        numbers = tuple(int(n) for n in teams.split(","))
        if len(numbers) != 2:
            raise ValueError
        data = PacketBuilder(MatchSetup(team_numbers=numbers)).build(state_value)  # type: ignore[arg-type]
    except ValueError:
        _fail(f"--teams needs two different numbers 0..255, got {teams!r}")
    if out.exists() and not overwrite:
        _fail(f"OUT {out} exists; give --overwrite to replace it, or another file name")
    write_bytes(out, data)
    typer.echo(f"wrote {len(data)} bytes to {out}")


def register(app: typer.Typer) -> None:
    app.add_typer(gc_app, name="gc")
    report_bad_input_in(app)
