"""`match --gamecontroller external` against a small fake GameController on 127.0.0.1."""

from __future__ import annotations

import json
import socket
import time

import pytest
import typer
from typer.testing import CliRunner

from robotstadium.experiments.external_gc import ExternalGameController, ExternalGcConfig, GameControllerUnavailable
from robotstadium.experiments.match import MatchConfig, run_match
from robotstadium.experiments.referee import RefereeConfig
from robotstadium.gamecontroller.constants import ReturnMessage

from .fake_gamecontroller import FakeGameController, free_port

SHORT = RefereeConfig(initial_s=0.5, ready_s=1.5, set_s=0.5)


def _config(fake: FakeGameController, tmp_path, half_s=2.0) -> MatchConfig:
    external = ExternalGcConfig(host="127.0.0.1", data_port=fake.data_port, return_port=fake.return_port,
                                referee_port=fake.referee_port, bind_address="127.0.0.1")
    return MatchConfig(half_s=half_s, players_per_team=2, video=False, out_dir=tmp_path, referee=SHORT,
                       camera_fps=5.0, gamecontroller="external", external=external)


def test_the_referee_drives_the_gamecontroller_and_the_robots_obey_its_packets(tmp_path):
    with FakeGameController(team_numbers=(7, 9), goalkeepers=(2, 2)) as fake:
        summary = run_match(_config(fake, tmp_path))
        # the last queued commands and returns arrive (within 1 s on a quiet machine; a loaded one
        # is given longer, or the match's last CLOCK is read before it came)
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and not any(
                ":CLOCK:" in line and int(line.rsplit(":", 1)[1]) > 8000 for _, line in list(fake.lines)):
            time.sleep(0.1)
        time.sleep(1.0)
    assert summary["completed"] and summary["interrupted"] is None
    gc = summary["gamecontroller"]
    assert gc["mode"] == "external" and gc["team_numbers"] == [7, 9] and gc["packets_delivered"] >= 5
    states = [c for c in fake.commands if c.startswith("STATE:")]
    for wanted in (["STATE:READY", "STATE:SET", "STATE:PLAY"], ["STATE:FINISH", "STATE:SECOND-HALF"]):
        assert all(w in states for w in wanted), states
    assert states.index("STATE:READY") < states.index("STATE:SET") < states.index("STATE:PLAY")
    assert fake.commands[0] == "KICKOFF:7"
    # one command per 500 ms tick, CLOCK every tick, numbered from 1 up
    numbers = [int(line.split(":", 1)[0]) for _, line in fake.lines]
    assert numbers == list(range(1, len(numbers) + 1))
    command_times = [t for t, line in fake.lines if not line.split(":", 1)[1].startswith("CLOCK:")]
    assert all(b - a > 0.4 for a, b in zip(command_times, command_times[1:]))
    clocks = [int(line.rsplit(":", 1)[1]) for _, line in fake.lines if ":CLOCK:" in line]
    assert clocks == sorted(clocks) and clocks[-1] > 8000  # the simulated time, in ms
    # the robots heard the fake's packets (its team numbers) and answered on its return port:
    # our keepers (player 1) saw the fake list player 2, said "I keep goal" (3), then only ALIVE
    assert {(team, player) for team, player, _ in fake.returns} == {(7, 1), (7, 2), (9, 1), (9, 2)}
    keeper_messages = [m for team, player, m in fake.returns if (team, player) == (7, 1)]
    assert keeper_messages[0] == ReturnMessage.GOALKEEPER and keeper_messages[-1] == ReturnMessage.ALIVE
    assert fake.setup.goalkeepers == (1, 1)


def test_a_gamecontroller_that_disappears_leaves_an_interrupted_match_with_readable_files(tmp_path):
    fake = FakeGameController(team_numbers=(7, 9))
    with fake:
        cfg = _config(fake, tmp_path, half_s=60.0)
        import threading

        threading.Timer(4.0, fake.stop).start()
        summary = run_match(cfg)
    assert summary["completed"] is False and "GameController" in summary["interrupted"]
    assert summary["sim_time_s"] < 60.0
    on_disk = json.loads((tmp_path / "summary.json").read_text())
    assert on_disk["interrupted"] == summary["interrupted"]
    events = [json.loads(line) for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert events[-1]["event"] == "interrupted"
    assert "score" in json.loads((tmp_path / "score.json").read_text())


def test_no_gamecontroller_or_a_silent_one_is_named_within_10_s():
    start = time.monotonic()
    with pytest.raises(GameControllerUnavailable, match="127.0.0.1"):
        ExternalGameController(ExternalGcConfig(referee_port=free_port(socket.SOCK_STREAM),
                                                bind_address="127.0.0.1", data_port=free_port())).start()
    with FakeGameController(answer=False) as silent:
        with pytest.raises(GameControllerUnavailable, match="127.0.0.1.*no answer on TCP"):
            ExternalGameController(ExternalGcConfig(referee_port=silent.referee_port, data_port=silent.data_port,
                                                    bind_address="127.0.0.1", handshake_s=2.0)).start()
    assert time.monotonic() - start < 10.0


def test_the_match_command_exits_2_naming_the_host_it_cannot_reach(tmp_path):
    from robotstadium.experiments import commands, match_commands

    app = typer.Typer()
    commands.register(app)
    match_commands.register(app)
    start = time.monotonic()
    result = CliRunner().invoke(app, ["match", "--gamecontroller", "external", "--gc-host", "127.0.0.1",
                                      "--no-video", "--half-s", "5", "--out", str(tmp_path / "match")])
    assert result.exit_code == 2 and "127.0.0.1" in result.stderr and "Traceback" not in result.stderr
    assert time.monotonic() - start < 10.0
    bad = CliRunner().invoke(app, ["match", "--gamecontroller", "webots"])
    assert bad.exit_code == 2 and "--gamecontroller" in bad.stderr
