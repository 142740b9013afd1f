"""A set piece's steps as the real GameController takes them (SPEC 7a), sans-IO.

Calling the piece gives sub-mode 0 (stand still), READY gives 1 (position), PREPARE gives 2
(stand still), EXECUTE returns to NORMAL. The GameController refuses PREPARE until 15 s after
READY; the team that takes the piece may say earlier that it is ready (return message 4), which
lets PREPARE come as soon as the GameController accepts it. The built-in referee follows these
steps itself; the automatic referee of an external GameController sends them as commands.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from robotstadium.gamecontroller.constants import SecondaryState, SetPieceMode

Step = Literal["READY", "PREPARE", "EXECUTE"]

#: the automatic-referee command word of each set piece (SPEC 7a)
COMMAND_WORDS = {
    SecondaryState.THROW_IN: "THROWIN",
    SecondaryState.GOAL_KICK: "GOALKICK",
    SecondaryState.CORNER_KICK: "CORNERKICK",
    SecondaryState.DIRECT_FREEKICK: "DIRECT_FREEKICK",
    SecondaryState.INDIRECT_FREEKICK: "INDIRECT_FREEKICK",
    SecondaryState.PENALTYKICK: "PENALTYKICK",
}


@dataclass(frozen=True)
class SetPieceTimings:
    #: sub-mode 0 while the referee places the ball and signals (choice)
    signal_s: float = 2.0
    #: the GameController refuses PREPARE earlier than this after READY
    min_position_s: float = 15.0
    #: PREPARE then even if the taking team never said it is ready (choice)
    max_position_s: float = 30.0
    #: sub-mode 2 before EXECUTE (choice)
    prepare_s: float = 1.0


class SetPieceSequence:
    """One set piece from its call to its execution: `due(t)` names the step to take now."""

    def __init__(self, kind: int, team_index: int, called_at_s: float, timings: SetPieceTimings = SetPieceTimings()):
        if kind not in COMMAND_WORDS:
            raise ValueError(f"not a set piece: secondary state {kind}")
        self.kind = kind
        self.team_index = team_index
        self.timings = timings
        self.mode: int = SetPieceMode.STAND_STILL
        self.mode_since_s = called_at_s
        self.team_ready = False
        self.executed = False

    def team_says_ready(self) -> None:
        """Return message 4 from the taking team: counts while the robots position."""
        if self.mode == SetPieceMode.POSITION:
            self.team_ready = True

    def due(self, time_s: float) -> Step | None:
        if self.executed:
            return None
        waited = time_s - self.mode_since_s + 1e-9
        tm = self.timings
        if self.mode == SetPieceMode.STAND_STILL and waited >= tm.signal_s:
            return "READY"
        if self.mode == SetPieceMode.POSITION and waited >= tm.min_position_s and (self.team_ready or waited >= tm.max_position_s):
            return "PREPARE"
        if self.mode == SetPieceMode.PREPARE and waited >= tm.prepare_s:
            return "EXECUTE"
        return None

    def take(self, step: Step, time_s: float) -> None:
        if step == "EXECUTE":
            self.executed = True
        else:
            self.mode = SetPieceMode.POSITION if step == "READY" else SetPieceMode.PREPARE
        self.mode_since_s = time_s

    def command(self, team_number: int, step: Step | None = None) -> str:
        """The automatic-referee command, without its message number: `THROWIN:3:READY`."""
        word = f"{COMMAND_WORDS[self.kind]}:{team_number}"  # type: ignore[index]
        return word if step is None else f"{word}:{step}"
