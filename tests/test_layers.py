"""Layers point one way: the player's stages never reach the stadium, nothing below the command
line imports it, and commands that render nothing start no OpenGL probe."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import robotstadium

PACKAGE = Path(robotstadium.__file__).parent
#: what runs on the robot: every player stage, the chain that wires them, the team player
PLAYER_STAGES = ("perception", "localization", "behavior", "motion", "gamecontroller")
PLAYER_MODULES = ("player.py", "team_player.py", "team_roles.py", "team_setup.py", "player_settings.py",
                  "player_interface.py", "builtin_players.py", "representations.py", "field.py", "nao.py",
                  "kinematics.py")
FORBIDDEN_FOR_PLAYERS = ("robotstadium.stadium", "robotstadium.experiments", "robotstadium.tools", "robotstadium.cli",
                         "mujoco")


def _player_files() -> list[Path]:
    files = [p for stage in PLAYER_STAGES for p in sorted((PACKAGE / stage).glob("*.py"))]
    return files + [PACKAGE / name for name in PLAYER_MODULES]


def test_the_player_stages_never_import_the_stadium_the_experiments_or_the_command_line(module_imports):
    files = _player_files()
    assert len(files) > 60 and all(p.exists() for p in files)
    for path in files:
        for name in module_imports(path):
            assert not name.startswith(FORBIDDEN_FOR_PLAYERS), f"{path.relative_to(PACKAGE)} imports {name}"


def test_only_the_command_modules_use_typer_and_nothing_imports_the_cli(module_imports):
    for path in sorted(PACKAGE.rglob("*.py")):
        names = module_imports(path)
        rel = path.relative_to(PACKAGE)
        if path.name != "cli.py":
            assert "robotstadium.cli" not in names, f"{rel} imports the command line"
        if "typer" in names:
            assert path.name in ("cli.py", "commands.py", "options.py") or path.name.endswith("_commands.py"), \
                f"{rel} uses typer below the command line"


PROBE = """
import sys
{body}
from robotstadium.stadium import rendering
print(rendering._CHOSEN, 'mujoco' in sys.modules)
"""


def _probe(body: str) -> str:
    result = subprocess.run([sys.executable, "-c", PROBE.format(body=body)], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return result.stdout.strip().splitlines()[-1]


def test_importing_the_stadium_package_starts_no_opengl_probe():
    assert _probe("import robotstadium.stadium") == "None False"


@pytest.mark.parametrize("command", [["fsm"], ["config", "show"], ["gc", "sample"]])
def test_commands_that_render_nothing_start_no_opengl_probe(command, tmp_path):
    args = command + ([str(tmp_path / "p.bin")] if command == ["gc", "sample"] else [])
    body = (f"sys.argv = ['robotstadium', *{args!r}]\nfrom robotstadium.cli import main\n"
            "try:\n    main()\nexcept SystemExit as e:\n    assert not e.code, e.code\n")
    assert _probe(body) == "None False"
