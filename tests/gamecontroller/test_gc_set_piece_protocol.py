"""Return messages 3 and 4, dropInTime 0xFFFF, the set piece's steps with the GameController's timings."""

from __future__ import annotations

import json
import os
import signal
import socket
import struct
import subprocess
import sys
import time

import pytest
from typer.testing import CliRunner

from robotstadium.commands import gc_commands as commands
from robotstadium.gamecontroller.codec import decode_game_control_data, decode_return_data, encode_game_control_data
from robotstadium.gamecontroller.constants import GameState, ReturnMessage, SecondaryState, SetPieceMode
from robotstadium.gamecontroller.json_view import game_control_data_json
from robotstadium.gamecontroller.sender import MatchSetup, PacketBuilder
from robotstadium.gamecontroller.set_piece import SetPieceSequence, SetPieceTimings

from .layout import hl_packet


@pytest.mark.parametrize("message, name", [(3, "GOALKEEPER"), (4, "READY_TO_EXECUTE"), (5, "UNKNOWN(5)")])
def test_return_messages_3_and_4_decode_by_name(message, name):
    packet = decode_return_data(b"RGrt" + bytes([2, 7, 2, message]))
    assert packet.message_name == name
    assert ("message" in packet.unknown_fields) == (message == 5)


def test_drop_in_time_ffff_is_none_everywhere(tmp_path):
    raw = hl_packet(drop_in_time=0xFFFF)
    packet = decode_game_control_data(raw)
    assert packet.drop_in_time is None
    assert encode_game_control_data(packet) == raw  # and written back as 0xFFFF
    assert game_control_data_json(packet)["drop_in_time"] is None
    assert decode_game_control_data(hl_packet(drop_in_time=12)).drop_in_time == 12
    # our own GameController sends what the real one sends before any drop-in
    assert struct.unpack_from("<H", PacketBuilder().build(GameState.PLAYING), 18)[0] == 0xFFFF
    path = tmp_path / "p.bin"
    path.write_bytes(raw)
    app = __import__("typer").Typer()
    commands.register(app)
    app.command("noop", hidden=True)(lambda: None)
    text = CliRunner().invoke(app, ["gc", "decode", str(path)]).stdout
    assert "drop_in_time: none" in text.splitlines()
    out = CliRunner().invoke(app, ["gc", "decode", str(path), "--json"]).stdout.strip().splitlines()[-1]
    assert json.loads(out)["drop_in_time"] is None


def test_prepare_is_not_due_before_15_s_after_ready_even_when_the_team_is_ready():
    piece = SetPieceSequence(SecondaryState.THROW_IN, 1, called_at_s=100.0)
    assert piece.mode == SetPieceMode.STAND_STILL and piece.due(101.0) is None
    assert piece.due(102.0) == "READY"
    piece.take("READY", 102.0)
    piece.team_says_ready()
    assert piece.due(116.9) is None and piece.due(117.0) == "PREPARE"
    piece.take("PREPARE", 117.0)
    assert piece.mode == SetPieceMode.PREPARE and piece.due(117.5) is None and piece.due(118.0) == "EXECUTE"
    piece.take("EXECUTE", 118.0)
    assert piece.executed and piece.due(200.0) is None
    assert piece.command(3, "PREPARE") == "THROWIN:3:PREPARE" and piece.command(3) == "THROWIN:3"


def test_without_a_ready_team_prepare_waits_for_the_longest_positioning():
    timings = SetPieceTimings()
    piece = SetPieceSequence(SecondaryState.CORNER_KICK, 0, called_at_s=0.0)
    piece.take("READY", 0.0)
    assert piece.due(timings.min_position_s + 1.0) is None
    assert piece.due(timings.max_position_s) == "PREPARE"
    with pytest.raises(ValueError):
        SetPieceSequence(SecondaryState.NORMAL, 0, 0.0)


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def _bound(port: int) -> bool:
    """Whether someone listens on the port: a bind without SO_REUSEADDR fails then."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        try:
            probe.bind(("127.0.0.1", port))
        except OSError:
            return True
    return False


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_listen_json_prints_what_it_heard_when_stopped_by_a_signal(sig):
    port = _free_port()
    cmd = [os.path.join(os.path.dirname(sys.executable), "robotstadium"), "gc", "listen", "--port", str(port), "--count", "1000",
           "--timeout", "60", "--json"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    try:
        deadline = time.monotonic() + 60.0
        while not _bound(port) and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.1)
        builder = PacketBuilder(MatchSetup(team_numbers=(5, 9)))
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as out:
            for _ in range(5):
                out.sendto(builder.build(GameState.SET), ("127.0.0.1", port))
                time.sleep(0.1)
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, stderr
    summary = json.loads(stdout.strip().splitlines()[-1])
    assert summary["stopped_by"] == sig.name and summary["timed_out"] is False
    assert summary["accepted"] == 5 and summary["packets"][0]["state_name"] == "SET"
