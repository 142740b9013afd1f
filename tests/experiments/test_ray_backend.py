"""Eval and sweep on Ray: a real local Ray runtime, and a real cluster started on loopback (no mock).

Ray starts slowly, so these tests are few and their episodes short (2 simulated seconds)."""

from __future__ import annotations

import csv
import json
import os
import secrets
import socket
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

from .test_backends import DYING_PLAYER

CLI = "from robotstadium.cli import main; main()"
#: Ray on loopback only: without this it swaps 127.0.0.1 for the machine's outward address
LOOPBACK_ENV = {"RAY_USAGE_STATS_ENABLED": "0", "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0"}
SHORT = ["--seed", "5", "--time-limit", "2", "--jobs", "2"]


def _free_ports(count: int) -> list[int]:
    sockets = [socket.socket() for _ in range(count)]
    for s in sockets:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in sockets]
    for s in sockets:
        s.close()
    return ports


def cli(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    env = dict(os.environ, **LOOPBACK_ENV, **(env or {}))
    return subprocess.run([sys.executable, "-c", CLI, *args], capture_output=True, text=True, timeout=600, env=env)


def rows(out: Path) -> dict[str, dict]:
    """The episodes' CSV rows by episode, without the wall time (the one figure that may differ)."""
    with open(out / "episodes.csv") as fh:
        return {r["episode"]: {k: v for k, v in r.items() if k != "wall_time_s"} for r in csv.DictReader(fh)}


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """`ray start --head` on 127.0.0.1 in a temporary folder, two CPUs, no dashboard; every process
    it started is ended afterwards, by its id."""
    temp = tmp_path_factory.mktemp("ray")
    (temp / "token").write_text(secrets.token_hex(32))
    # Ray's token authentication, with a token of the test's own (not the user's ~/.ray/auth_token)
    env = dict(os.environ, **LOOPBACK_ENV, RAY_AUTH_MODE="token", RAY_AUTH_TOKEN_PATH=str(temp / "token"))
    gcs, agent, agent_grpc, metrics, dashboard, runtime_env = _free_ports(6)
    command = [str(Path(sys.executable).parent / "ray"), "start", "--head", "--block", "--node-ip-address", "127.0.0.1",
               "--port", str(gcs), "--dashboard-agent-listen-port", str(agent),
               "--dashboard-agent-grpc-port", str(agent_grpc), "--metrics-export-port", str(metrics),
               "--dashboard-port", str(dashboard), "--runtime-env-agent-port", str(runtime_env), "--num-cpus", "2",
               "--object-store-memory", str(200 * 2**20), "--include-dashboard", "false", "--disable-usage-stats",
               "--temp-dir", str(temp)]
    log = open(temp / "ray_start.log", "w")
    head = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True, env=env)
    try:
        deadline = time.monotonic() + 300
        while subprocess.run([str(Path(sys.executable).parent / "ray"), "status", "--address", f"127.0.0.1:{gcs}"],
                             capture_output=True, env=env).returncode != 0:
            assert head.poll() is None and time.monotonic() < deadline, (temp / "ray_start.log").read_text()
            time.sleep(1)
        yield f"127.0.0.1:{gcs}", {k: env[k] for k in ("RAY_AUTH_MODE", "RAY_AUTH_TOKEN_PATH")}
    finally:
        _end_tree(head)
        log.close()


def _end_tree(head: subprocess.Popen) -> None:
    try:
        processes = [psutil.Process(head.pid), *psutil.Process(head.pid).children(recursive=True)]
    except psutil.NoSuchProcess:
        return
    for p in processes:
        try:
            p.terminate()
        except psutil.NoSuchProcess:
            pass
    _, alive = psutil.wait_procs(processes, timeout=10)
    for p in alive:
        p.kill()
    psutil.wait_procs(alive, timeout=10)


def test_ray_plays_the_same_episodes_as_the_local_pool(tmp_path):
    local = cli("eval", "--episodes", "2", *SHORT, "--out", str(tmp_path / "local"))
    assert local.returncode == 0, local.stderr
    on_ray = cli("eval", "--episodes", "2", *SHORT, "--backend", "ray", "--out", str(tmp_path / "ray"))
    assert on_ray.returncode == 0, on_ray.stderr
    assert rows(tmp_path / "ray") == rows(tmp_path / "local") and len(rows(tmp_path / "local")) == 2
    assert "eval" in on_ray.stderr  # the progress bar


def test_a_cluster_resumes_a_local_eval_and_a_dead_worker_loses_only_its_episode(tmp_path, cluster):
    address, auth = cluster
    first = cli("eval", "--episodes", "2", *SHORT, "--out", str(tmp_path / "eval"))
    assert first.returncode == 0, first.stderr
    local_row = rows(tmp_path / "eval")["0"]
    with sqlite3.connect(tmp_path / "eval" / "episodes.sqlite") as db:  # as an interrupted eval leaves it
        db.execute("DELETE FROM episodes WHERE episode = 1")
    rest = cli("eval", "--episodes", "2", *SHORT, "--resume", "--backend", "ray", "--address", address,
               "--out", str(tmp_path / "eval"), env=auth)
    assert rest.returncode == 0, rest.stderr
    done = rows(tmp_path / "eval")
    assert sorted(done) == ["0", "1"] and done["0"] == local_row  # episode 0 was not played again
    sweep = cli("sweep", "--grid", "experiment.attack=yellow,blue", "--episodes", "1", *SHORT, "--player",
                DYING_PLAYER, "--backend", "ray", "--address", address, "--out", str(tmp_path / "sweep"), "--json",
                env=auth)
    assert sweep.returncode == 0, sweep.stderr
    with open(tmp_path / "sweep" / "episodes.csv") as fh:
        by_point = {r["point"]: r for r in csv.DictReader(fh)}
    assert by_point["0"]["outcome"] == "timeout" and by_point["0"]["parameters"] == '{"experiment.attack": "yellow"}'
    assert by_point["1"]["outcome"] == "error"
    assert json.loads(sweep.stdout.strip().splitlines()[-1])["points"][1]["outcomes"]["error"] == 1
    with sqlite3.connect(tmp_path / "sweep" / "episodes.sqlite") as db:
        (summary,) = db.execute("SELECT summary FROM episodes WHERE point = 1").fetchone()
    assert "worker died" in json.loads(summary)["error"]


@pytest.mark.parametrize("listening", [False, True], ids=["nothing there", "a server that is no Ray"])
def test_an_address_that_does_not_answer_exits_2_naming_it(tmp_path, listening):
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    port = server.getsockname()[1]
    if listening:
        server.listen(4)  # accepts connections and never says a word
    else:
        server.close()
    try:
        res = cli("eval", "--episodes", "1", "--backend", "ray", "--address", f"127.0.0.1:{port}", "--out", str(tmp_path))
    finally:
        server.close()
    assert res.returncode == 2 and f"--address 127.0.0.1:{port}" in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "episodes.sqlite").exists()
