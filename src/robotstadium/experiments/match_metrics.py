"""What a match measures beyond the score: how well the robots know where they are in play."""

from __future__ import annotations

import math

import numpy as np

from robotstadium.gamecontroller.constants import GameState
from robotstadium.gamecontroller.team_message import decode_team_message


class LocalizationErrors:
    """Each robot's own pose, as it tells its teammates (twice a second), against the truth, while
    the game is PLAYING and the robot is in it: how well robots know where they are in play."""

    def __init__(self) -> None:
        self.errors_m: list[float] = []
        self.invalid = 0
        self._truth_at: tuple[float, object] | None = None

    def message(self, sim, referee, robot: int, data: bytes) -> None:
        if referee.state != GameState.PLAYING or robot in referee.penalties:
            return
        try:
            told = decode_team_message(data)
        except ValueError:
            return
        if not told.pose_valid:
            self.invalid += 1
            return
        if self._truth_at is None or self._truth_at[0] != sim.time_s:
            self._truth_at = (sim.time_s, sim.truth())
        me = self._truth_at[1].robots[robot]
        self.errors_m.append(math.hypot(told.pose_x_m - me.x_m, told.pose_y_m - me.y_m))

    def summary(self) -> dict:
        e = np.array(self.errors_m)
        told = len(self.errors_m) + self.invalid
        return {"localization_error_m_median": round(float(np.median(e)), 3) if e.size else None,
                "localization_error_m_p95": round(float(np.percentile(e, 95)), 3) if e.size else None,
                "localization_valid_share": round(len(self.errors_m) / told, 3) if told else None,
                "localization_samples": told}
