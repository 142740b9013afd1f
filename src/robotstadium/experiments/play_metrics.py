"""What an episode measures of the player's own estimates against the truth, beyond the filter's
error: each of E2's triangulated fixes, scored when it is made, and the replans it reports.

The player tells these through its `debug` (player.PlayerDebug: `triangulation`, `replans`); a
player without them is measured for nothing, and its summary says None.
"""

from __future__ import annotations

import math

import numpy as np

from robotstadium.geometry import wrap_rad


class PlayMetrics:
    """`tick(player, truth, recorder)` after every step; `summary()` once at the end."""

    def __init__(self) -> None:
        self._last_fix = None
        self.fix_errors_m: list[float] = []
        self.replans: int | None = None

    def tick(self, player, truth, recorder) -> None:
        debug = getattr(player, "debug", None)
        if debug is None:
            return
        self.replans = getattr(debug, "replans", None)
        fix = getattr(debug, "triangulation", None)
        if fix is None or fix is self._last_fix:
            return
        self._last_fix = fix
        r = truth.robots[0]
        error = math.hypot(fix.x_m - r.x_m, fix.y_m - r.y_m)
        self.fix_errors_m.append(error)
        # the trace holds every fix beside the truth of the same tick (the robot stands in E2)
        recorder.event("e2_fix", truth.time_s, {
            "x_m": round(fix.x_m, 3), "y_m": round(fix.y_m, 3), "theta_deg": round(math.degrees(fix.theta_rad), 1),
            "true_x_m": round(r.x_m, 3), "true_y_m": round(r.y_m, 3),
            "true_theta_deg": round(math.degrees(r.theta_rad), 1), "error_m": round(error, 3),
            "heading_error_deg": round(math.degrees(wrap_rad(fix.theta_rad - r.theta_rad)), 1)})

    def summary(self) -> dict:
        errors = self.fix_errors_m
        return {
            "replans": self.replans,
            "triangulation_fixes": len(errors),
            "triangulation_error_m_median": round(float(np.median(errors)), 3) if errors else None,
            "triangulation_errors_m": [round(e, 3) for e in errors],
        }


__all__ = ["PlayMetrics"]
