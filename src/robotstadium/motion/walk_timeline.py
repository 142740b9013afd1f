"""The walk's timeline: from a list of footsteps to the ZMP reference and the swing-foot path.

Each step begins with a double support during which the ZMP travels from the old support foot to
the new one (SPEC 4a: 30 % of the step walked, 15 % fell), then the other foot swings. Before the
first step the ZMP waits between the feet; after a terminal step it returns there and stays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium.geometry import min_jerk
from robotstadium.motion.footsteps import Footstep, Pose2D, interpolate_pose


@dataclass(frozen=True)
class TimelineConfig:
    zmp_offset_x_m: float = 0.015  # ZMP ahead of the ankle: the sole centre is 20 mm ahead
    # Towards the other foot: less sway. At 5 mm perturbed robots rolled onto the outer edge of
    # the stance foot and side steps fell (2 of 4 seeds); 15 mm: 0 of 10, and straighter walks.
    zmp_inward_m: float = 0.015
    # The swing foot's lift grows with the step's length: 2.2 cm scuffed the carpet at 9 cm steps
    # (0.08-0.12 m/s over 2 m against 0.24 at 4 cm), while short steps keep the knees within the
    # motors' speeds with 2.2 cm.
    step_height_m: float = 0.022
    long_step_height_m: float = 0.04
    short_step_m: float = 0.05  # up to this long a step lifts step_height_m
    long_step_m: float = 0.09  # from this long on, long_step_height_m
    final_shift_s: float = 0.20  # terminal double support back to the middle of the feet
    # "cosine" peaks at 1.57 d/T against min-jerk's 1.88 d/T (the swing hip nearer its 6.4
    # rad/s), but its acceleration jumps at lift-off and touch-down: over 6 perturbed 2 m walks
    # it drifted 0.2-0.3 m sideways and up to 6 deg, min-jerk 0.05 m and 2 deg.
    swing_profile: str = "min_jerk"

    def lift_m(self, step_length_m: float) -> float:
        share = min(1.0, max(0.0, (abs(step_length_m) - self.short_step_m) / (self.long_step_m - self.short_step_m)))
        return self.step_height_m + (self.long_step_height_m - self.step_height_m) * share


def cosine_ease(fraction: float) -> float:
    s = min(1.0, max(0.0, fraction))
    return 0.5 * (1.0 - math.cos(math.pi * s))


def zmp_point(foot: Pose2D, side: str, config: TimelineConfig) -> np.ndarray:
    inward = -config.zmp_inward_m if side == "left" else config.zmp_inward_m
    return foot.offset(config.zmp_offset_x_m, inward)


@dataclass(frozen=True)
class TimedStep:
    step: Footstep
    double_support_s: float
    single_support_s: float

    @property
    def swing_start_s(self) -> float:
        return self.step.start_s + self.double_support_s

    @property
    def end_s(self) -> float:
        return self.step.start_s + self.double_support_s + self.single_support_s


@dataclass(frozen=True)
class Timeline:
    """Steps in time order; `initial_zmp` is where the ZMP sits before the first of them."""

    start_s: float
    steps: tuple[TimedStep, ...]
    initial_zmp_m: np.ndarray
    terminal: bool  # the stance is closed after the last step and the walk ends
    final_zmp_m: np.ndarray  # between the feet of the closed stance (used when terminal)
    config: TimelineConfig

    @property
    def steps_end_s(self) -> float:
        return self.steps[-1].end_s if self.steps else self.start_s

    @property
    def end_s(self) -> float:
        """When the ZMP is back between the feet (terminal) or the last planned step ends."""
        return self.steps_end_s + (self.config.final_shift_s if self.terminal else 0.0)

    def zmp_reference(self, start_s: float, dt_s: float, count: int) -> np.ndarray:
        """(count, 2) ZMP reference at start_s, start_s + dt_s, ..."""
        out = np.empty((count, 2))
        times = start_s + dt_s * np.arange(count)
        prev = np.array(self.initial_zmp_m, dtype=float)
        filled = np.zeros(count, dtype=bool)
        cfg = self.config
        for ts in self.steps:
            sup = zmp_point(ts.step.support, ts.step.support_side, cfg)
            t0, t1, t2 = ts.step.start_s, ts.swing_start_s, ts.end_s
            before = (~filled) & (times < t0)
            out[before] = prev
            filled |= before
            ds = (~filled) & (times < t1)
            frac = ((times[ds] - t0) / max(ts.double_support_s, 1e-9))[:, None]
            out[ds] = prev + (sup - prev) * frac
            filled |= ds
            ss = (~filled) & (times < t2)
            out[ss] = sup
            filled |= ss
            prev = sup
        rest = ~filled
        if self.terminal:
            frac = np.clip((times[rest] - self.steps_end_s) / cfg.final_shift_s, 0.0, 1.0)[:, None]
            out[rest] = prev + (self.final_zmp_m - prev) * frac
        else:
            out[rest] = prev
        return out

    def step_at(self, t_s: float) -> TimedStep | None:
        for ts in self.steps:
            if ts.step.start_s <= t_s < ts.end_s:
                return ts
        return None

    def weight_side(self, t_s: float) -> str | None:
        """The foot carrying the robot: the new support from the middle of the double support.

        Odometry chains through this foot; the old one rolls onto its toes late in the double
        support, so keeping it as the fixed point until lift-off under-counted the step.
        """
        ts = self.step_at(t_s)
        if ts is None:
            return None
        if t_s < ts.step.start_s + 0.5 * ts.double_support_s:
            return ts.step.swing_side
        return ts.step.support_side

    def feet_at(self, t_s: float, left: Pose2D, right: Pose2D) -> tuple[Pose2D, Pose2D, float, float, str | None]:
        """(left, right, left lift, right lift, swinging side) at t_s; `left`/`right` are the
        feet when no step is running."""
        ts = self.step_at(t_s)
        if ts is None:
            return left, right, 0.0, 0.0, None
        st = ts.step
        if t_s < ts.swing_start_s:
            swing, lift = st.swing_from, 0.0
            swinging = None
        else:
            phase = (t_s - ts.swing_start_s) / ts.single_support_s
            ease = cosine_ease(phase) if self.config.swing_profile == "cosine" else min_jerk(phase)
            swing = interpolate_pose(st.swing_from, st.swing_to, ease)
            lift = self.config.lift_m(st.size.sx_m) * 0.5 * (1.0 - math.cos(2.0 * math.pi * min(1.0, phase)))
            swinging = st.swing_side
        if st.swing_side == "left":
            return swing, st.support, lift, 0.0, swinging
        return st.support, swing, 0.0, lift, swinging
