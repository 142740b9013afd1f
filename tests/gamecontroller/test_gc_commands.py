"""`robotstadium gc decode | listen | sample`: JSON keys, exit code 2 on bad input, loopback listen."""

from __future__ import annotations

import json
import socket
import threading
import time

import pytest
import typer
from typer.testing import CliRunner

from robotstadium.commands import gc_commands as commands
from robotstadium.gamecontroller.codec import encode_return_data
from robotstadium.gamecontroller.constants import GameState
from robotstadium.gamecontroller.packets import ReturnData
from robotstadium.gamecontroller.sender import GameControllerSender, MatchSetup, PacketBuilder

from .layout import hl_packet

TOP_KEYS = {
    "header",
    "version",
    "packet_number",
    "players_per_team",
    "game_type",
    "state",
    "first_half",
    "kick_off_team",
    "secondary_state",
    "secondary_state_info",
    "drop_in_team",
    "drop_in_time",
    "secs_remaining",
    "secondary_time",
    "teams",
}
TEAM_KEYS = {"team_number", "team_colour", "score", "penalty_shot", "single_shots", "players"}
PLAYER_KEYS = {"penalty", "secs_till_unpenalised", "number_of_warnings", "yellow_card_count", "red_card_count", "goalkeeper"}


@pytest.fixture(scope="module")
def app() -> typer.Typer:
    # the stage's own commands on a bare app: independent of the other stages' commands
    app = typer.Typer()
    commands.register(app)

    @app.command("noop", hidden=True)
    def _noop() -> None:  # a second command keeps `gc` a subcommand, as in the real app
        pass

    return app


def _last_json(output: str) -> dict:
    return json.loads(output.strip().splitlines()[-1])


def _extra_are_names(keys: set[str], listed: set[str]) -> bool:
    return listed <= keys and all(k.endswith("_name") for k in keys - listed)


def test_decode_json_has_exactly_the_listed_keys(app, tmp_path):
    path = tmp_path / "p.bin"
    path.write_bytes(hl_packet(state=3, kick_off_team=128, secondary_state=9, secs_remaining=-4))
    result = CliRunner().invoke(app, ["gc", "decode", str(path), "--json"])
    assert result.exit_code == 0, result.output
    out = _last_json(result.stdout)
    assert _extra_are_names(set(out), TOP_KEYS)
    assert {k for k in out if k.endswith("_name")} == {"game_type_name", "state_name", "kick_off_team_name", "secondary_state_name"}
    assert (out["header"], out["version"], out["state"], out["state_name"]) == ("RGme", 12, 3, "PLAYING")
    assert (out["kick_off_team"], out["kick_off_team_name"]) == (128, "DROPPED_BALL")
    assert out["secondary_state_name"] == "THROW_IN" and out["secs_remaining"] == -4
    assert len(out["secondary_state_info"]) == 4 and len(out["teams"]) == 2
    for team in out["teams"]:
        assert _extra_are_names(set(team), TEAM_KEYS) and len(team["players"]) == 11
        for player in team["players"]:
            assert _extra_are_names(set(player), PLAYER_KEYS)


def test_decode_keeps_unknown_values_raw_and_warns(app, tmp_path):
    path = tmp_path / "p.bin"
    path.write_bytes(hl_packet(state=44))
    result = CliRunner().invoke(app, ["gc", "decode", str(path), "--json"])
    assert result.exit_code == 0
    out = _last_json(result.stdout)
    assert (out["state"], out["state_name"]) == (44, "UNKNOWN(44)")
    assert "warning" in result.stderr and "state" in result.stderr


def test_decode_return_packet(app, tmp_path):
    path = tmp_path / "r.bin"
    path.write_bytes(encode_return_data(ReturnData(3, 1, 0)))
    out = _last_json(CliRunner().invoke(app, ["gc", "decode", str(path), "--json"]).stdout)
    assert out == {"header": "RGrt", "version": 2, "team": 3, "player": 1, "message": 0, "message_name": "MAN_PENALISE"}


@pytest.mark.parametrize("content, reason", [(b"", "too_short"), (hl_packet()[:-2], "bad_length"), (b"GIF89a" + bytes(682), "bad_header")])
def test_decode_invalid_file_exits_2_with_the_reason(app, tmp_path, content, reason):
    path = tmp_path / "bad.bin"
    path.write_bytes(content)
    result = CliRunner().invoke(app, ["gc", "decode", str(path), "--json"])
    assert result.exit_code == 2
    assert result.stderr.startswith("error:") and reason in result.stderr and "Traceback" not in result.stderr


def test_decode_missing_file_exits_2(app, tmp_path):
    result = CliRunner().invoke(app, ["gc", "decode", str(tmp_path / "none.bin")])
    assert result.exit_code == 2 and "none.bin: cannot read it: no such file" in result.stderr


def test_sample_then_decode(app, tmp_path):
    path = tmp_path / "s.bin"
    assert CliRunner().invoke(app, ["gc", "sample", str(path), "--state", "set", "--teams", "4,8"]).exit_code == 0
    out = _last_json(CliRunner().invoke(app, ["gc", "decode", str(path), "--json"]).stdout)
    assert out["state_name"] == "SET" and [t["team_number"] for t in out["teams"]] == [4, 8]
    bad = CliRunner().invoke(app, ["gc", "sample", str(path), "--state", "nap"])
    assert bad.exit_code == 2 and "unknown state" in bad.stderr


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def test_listen_receives_from_a_loopback_sender_and_answers(app):
    port = _free_port()
    stop = threading.Event()
    with GameControllerSender("127.0.0.1", port=port, return_port=0) as sender:
        builder, foreign = PacketBuilder(MatchSetup(team_numbers=(5, 9))), PacketBuilder(MatchSetup(team_numbers=(1, 2)))

        def send_until_stopped() -> None:
            while not stop.wait(0.05):
                sender.send(foreign.build(GameState.READY))
                sender.send(builder.build(GameState.PLAYING))

        thread = threading.Thread(target=send_until_stopped, daemon=True)
        thread.start()
        try:
            # the answers go to 3939 of the sender by default: here to the port the sender reads
            args = ["gc", "listen", "--port", str(port), "--count", "2", "--timeout", "5", "--json"]
            args += ["--team", "5", "--player", "3", "--return-port", str(sender.return_port)]
            result = CliRunner().invoke(app, args)
        finally:
            stop.set()
            thread.join()
        answers = sender.poll_returns()
        deadline = time.monotonic() + 1.0
        while len(answers) < 2 and time.monotonic() < deadline:  # loopback: normally at once
            time.sleep(0.01)
            answers += sender.poll_returns()
    assert result.exit_code == 0, result.output
    out = _last_json(result.stdout)
    assert out["accepted"] == 2 and not out["timed_out"] and out["port"] == port
    assert [p["state_name"] for p in out["packets"]] == ["PLAYING", "PLAYING"]
    assert out["foreign"] >= 1 and out["returns_sent"] == 2
    assert [(a.team, a.player, a.message_name) for a, _ in answers] == [(5, 3, "ALIVE")] * 2


def test_listen_times_out_cleanly_and_rejects_bad_options(app):
    result = CliRunner().invoke(app, ["gc", "listen", "--port", str(_free_port()), "--timeout", "0.2", "--json"])
    assert result.exit_code == 0
    assert _last_json(result.stdout)["timed_out"] is True and _last_json(result.stdout)["accepted"] == 0
    for args in (["--count", "0"], ["--timeout", "-1"], ["--player", "2"], ["--port", "70000"]):
        bad = CliRunner().invoke(app, ["gc", "listen", *args])
        assert bad.exit_code == 2 and bad.stderr.startswith("error:"), args


def test_the_real_command_line_has_the_gc_commands(tmp_path):
    from robotstadium import cli

    cli._register()
    path = tmp_path / "p.bin"
    path.write_bytes(hl_packet(state=1))
    result = CliRunner().invoke(cli.app, ["gc", "decode", str(path), "--json"])
    assert result.exit_code == 0, result.output
    assert _last_json(result.stdout)["state_name"] == "READY"
