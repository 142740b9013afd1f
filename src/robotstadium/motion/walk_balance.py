"""Sensor feedback for the walk: the gyro damps the torso's rocking through the stance leg.

The pattern generator is open-loop on a nominal model; the real (perturbed) robot rocks about its
ankles. The gyro measures that rocking directly, so a rate term on the stance ankle (and the
hip roll for the sideways motion) damps it, in the way most Nao walks do. The inertial unit's
roll and pitch, low-passed, correct a slow lean of the torso. Gains are in rad of joint angle per
rad/s of gyro (or per rad of tilt).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robotstadium import nao
from robotstadium.representations import SensorFrame


@dataclass(frozen=True)
class BalanceConfig:
    # 0.05-0.1 took the rocking of a perturbed robot at 0.2 m/s from 15-45 deg to about 1 deg
    ankle_pitch_gyro_gain: float = 0.1
    ankle_roll_gyro_gain: float = 0.1
    hip_roll_gyro_gain: float = 0.1
    # A shove while walking is met by the tilt as well as its rate, through a fast filter: pushed
    # 0.1 s at 15-25 N in random directions, 30 of 96 walking robots toppled, 37 of 96 without
    # (gain 0, filter 0.3 s, limit 0.15 rad); straight walks and their speed unchanged
    ankle_pitch_tilt_gain: float = 0.3
    # side steps rolled a perturbed robot onto a foot's outer edge (12 deg, then a fall); the
    # roll itself, not only its rate, brings it back
    ankle_roll_tilt_gain: float = 0.3
    gyro_filter_s: float = 0.02  # low-pass of the gyro: the servo noise is not worth chasing
    tilt_filter_s: float = 0.05
    max_correction_rad: float = 0.25
    pitch_reference_rad: float = 0.0  # the torso lean the walk asks for


@dataclass(frozen=True)
class BalanceAdjust:
    ankle_pitch_rad: float = 0.0
    ankle_roll_rad: float = 0.0
    hip_roll_rad: float = 0.0


_IDX = {n: nao.JOINT_INDEX[n] for n in nao.JOINT_NAMES}


def _clip(value: float, lim: float) -> float:
    """float(np.clip(value, -lim, lim)) without NumPy's call on a scalar (NaN stays NaN, a value
    equal to a limit stays itself, -0.0 too, as in np.clip)."""
    value = float(value)
    if value < -lim:
        value = -lim
    if value > lim:
        value = lim
    return float(value)


class BalanceFeedback:
    def __init__(self, config: BalanceConfig = BalanceConfig(), dt_s: float = nao.CONTROL_PERIOD_S) -> None:
        self.config = config
        self.dt_s = dt_s
        self.reset()

    def reset(self) -> None:
        self.gyro = np.zeros(2)  # filtered roll and pitch rates
        self.tilt = np.zeros(2)  # filtered roll and pitch

    def update(self, frame: SensorFrame, swinging: str | None) -> BalanceAdjust:
        cfg = self.config
        a_g = self.dt_s / (cfg.gyro_filter_s + self.dt_s)
        a_t = self.dt_s / (cfg.tilt_filter_s + self.dt_s)
        self.gyro += a_g * (np.asarray(frame.gyro_radps[:2]) - self.gyro)
        tilt = np.array([frame.inertial_roll_rad, frame.inertial_pitch_rad - cfg.pitch_reference_rad])
        self.tilt += a_t * (tilt - self.tilt)
        lim = cfg.max_correction_rad
        pitch = cfg.ankle_pitch_gyro_gain * self.gyro[1] + cfg.ankle_pitch_tilt_gain * self.tilt[1]
        roll = cfg.ankle_roll_gyro_gain * self.gyro[0] + cfg.ankle_roll_tilt_gain * self.tilt[0]
        hip = cfg.hip_roll_gyro_gain * self.gyro[0]
        return BalanceAdjust(_clip(pitch, lim), _clip(roll, lim), _clip(hip, lim))

    def apply(self, q: np.ndarray, adjust: BalanceAdjust, swinging: str | None) -> np.ndarray:
        """Add the corrections to the stance leg(s): both in double support, one in single."""
        out = np.array(q, dtype=float)
        sides = [s for s in ("left", "right") if s != swinging]
        for side in sides:
            p = "L" if side == "left" else "R"
            # Leaning forward (pitch rate > 0) is caught by pushing the toes down (ankle pitch +).
            out[_IDX[p + "AnklePitch"]] += adjust.ankle_pitch_rad / len(sides)
            out[_IDX[p + "AnkleRoll"]] += adjust.ankle_roll_rad / len(sides)
            out[_IDX[p + "HipRoll"]] += adjust.hip_roll_rad / len(sides)
        return nao.clamp_to_limits(out)
