"""Fall detection from the inertial sensors, and the protective posture while falling.

The paper's robot tells a fall, and which side faces up, from its accelerometer. Here the
inertial unit's roll and pitch give the torso's tilt (the direction of "up" in the torso frame)
and which side lies on the ground; the gyro tells how fast the tilt grows; the accelerometer,
low-pass filtered because it rings after an impact, decides the side only for a robot lying on
its flank:

* upright -> falling: the tilt passes `falling_tilt_rad`, or passes `early_tilt_rad` while the
  torso rotates faster than `falling_rate_radps` (a shove is caught before the tilt is large);
* falling -> fallen_front / fallen_back: the torso lies (tilt beyond `fallen_tilt_rad`) and has
  almost stopped rotating, or has lain for `settle_s` whatever the gyro says;
* back to upright only after `upright_hold_s` below `upright_tilt_rad` (hysteresis, so that a
  get-up passing through large tilts is not reported as a new fall every tick).

Sign conventions (Aldebaran): pitch > 0 leans forward, roll > 0 tilts to the right (left side
up); the accelerometer measures specific force, +9.81 on z when upright, so lying on the back it
reads +g on x and lying face down -g on x.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium import nao
from robotstadium.motion.poses import pose_from_degrees
from robotstadium.representations import ActuatorCommand, FallState, SensorFrame


@dataclass(frozen=True)
class FallDetectorConfig:
    falling_tilt_rad: float = math.radians(40.0)
    early_tilt_rad: float = math.radians(25.0)
    falling_rate_radps: float = 1.5
    fallen_tilt_rad: float = math.radians(60.0)
    fallen_rate_radps: float = 1.0  # "has almost stopped rotating"
    settle_s: float = 0.15
    upright_tilt_rad: float = math.radians(25.0)
    upright_hold_s: float = 0.3
    accel_filter_s: float = 0.05  # time constant of the accelerometer low-pass
    side_ambiguous: float = 0.3  # |up_x| below this (lying on a side): ask the accelerometer


def up_vector(roll_rad: float, pitch_rad: float) -> np.ndarray:
    """World 'up' in the torso frame from the inertial roll and pitch (no yaw needed)."""
    return np.array([-math.sin(pitch_rad), math.sin(roll_rad) * math.cos(pitch_rad), math.cos(roll_rad) * math.cos(pitch_rad)])


def tilt_rad(frame: SensorFrame) -> float:
    """Angle between the torso's z axis and the vertical."""
    up_z = math.cos(frame.inertial_roll_rad) * math.cos(frame.inertial_pitch_rad)  # up_vector(...)[2]
    return math.acos(max(-1.0, min(1.0, up_z)))


class FallDetector:
    """`update(frame) -> FallState`, once per control tick."""

    def __init__(self, config: FallDetectorConfig = FallDetectorConfig()) -> None:
        self.config = config
        self.state: FallState = "upright"
        self._accel = np.array([0.0, 0.0, 9.81])
        self._last_time_s: float | None = None
        self._lying_since_s: float | None = None
        self._upright_since_s: float | None = None
        #: time of the last state change, for latency measurements
        self.changed_at_s: float = 0.0

    def reset(self, state: FallState = "upright") -> None:
        self.state = state
        self._lying_since_s = None
        self._upright_since_s = None

    def _filter_accel(self, frame: SensorFrame) -> None:
        dt = 0.01 if self._last_time_s is None else max(frame.time_s - self._last_time_s, 0.0)
        self._last_time_s = frame.time_s
        alpha = dt / (self.config.accel_filter_s + dt)
        self._accel = self._accel + alpha * (np.asarray(frame.accelerometer_mps2, dtype=float) - self._accel)

    def _lying_side(self, frame: SensorFrame) -> FallState:
        # "Up" seen from the torso: its x component says whether the chest (x < 0: chest down) or
        # the back faces the ground. The inertial unit's estimate comes first -- the raw
        # accelerometer rings for a tenth of a second after the impact and once said "front" for a
        # robot landing on its back. The filtered accelerometer decides only when the robot lies
        # on its side and the inertial x component is too small to trust.
        ux = float(up_vector(frame.inertial_roll_rad, frame.inertial_pitch_rad)[0])
        if abs(ux) < self.config.side_ambiguous:
            ux = float(self._accel[0]) / 9.81
        return "fallen_front" if ux < 0.0 else "fallen_back"

    def update(self, frame: SensorFrame) -> FallState:
        c = self.config
        self._filter_accel(frame)
        tilt = tilt_rad(frame)
        rates = np.asarray(frame.gyro_radps)[:2]
        # np.linalg.norm's own sum and root for float64, without the cost of its call
        rate = math.sqrt(rates.dot(rates)) if rates.dtype == np.float64 else float(np.linalg.norm(rates))
        t = frame.time_s
        new = self.state

        if tilt > c.fallen_tilt_rad:
            self._lying_since_s = t if self._lying_since_s is None else self._lying_since_s
        else:
            self._lying_since_s = None
        lying = self._lying_since_s is not None and (rate < c.fallen_rate_radps or t - self._lying_since_s >= c.settle_s)

        if tilt < c.upright_tilt_rad:
            self._upright_since_s = t if self._upright_since_s is None else self._upright_since_s
        else:
            self._upright_since_s = None

        if self.state == "upright":
            if lying:
                new = self._lying_side(frame)
            elif tilt > c.falling_tilt_rad or (tilt > c.early_tilt_rad and rate > c.falling_rate_radps):
                new = "falling"
        elif self.state == "falling":
            if lying:
                new = self._lying_side(frame)
            elif self._upright_since_s is not None and t - self._upright_since_s >= c.upright_hold_s:
                new = "upright"  # caught itself
        else:  # fallen: stays fallen (the side may change, e.g. after rolling over) until upright
            if self._upright_since_s is not None and t - self._upright_since_s >= c.upright_hold_s:
                new = "upright"
            elif lying:
                new = self._lying_side(frame)
        if new != self.state:
            self.state = new
            self.changed_at_s = t
        return self.state


@dataclass(frozen=True)
class FallProtectionConfig:
    stiffness: float = 0.25  # soft enough to absorb the impact, stiff enough to keep the posture
    head_stiffness: float = 0.6  # the head is held, so that it does not hit the ground first


# Arms forward (shoulders at 0 = arms pointing ahead) so that a forward fall lands on the hands;
# knees bent to lower the fall height; the head is tucked against the direction of the fall.
_PROTECT_POSE_RAD = pose_from_degrees(
    LShoulderPitch=0.0, RShoulderPitch=0.0, LShoulderRoll=15.0, RShoulderRoll=-15.0,
    LElbowYaw=-90.0, RElbowYaw=90.0, LElbowRoll=-30.0, RElbowRoll=30.0,
    LHipPitch=-40.0, RHipPitch=-40.0, LKneePitch=80.0, RKneePitch=80.0,
    LAnklePitch=-40.0, RAnklePitch=-40.0,
)


def protective_command(frame: SensorFrame, config: FallProtectionConfig = FallProtectionConfig()) -> ActuatorCommand:
    """What the motors do while the robot is falling (the current motion has been stopped)."""
    q = _PROTECT_POSE_RAD.copy()
    forward = frame.inertial_pitch_rad > 0.0
    # Falling forward: head back (pitch < 0, up); falling backward: chin on the chest.
    q[nao.JOINT_INDEX["HeadPitch"]] = math.radians(-30.0 if forward else 25.0)
    stiffness = np.full(nao.JOINT_COUNT, config.stiffness)
    stiffness[nao.JOINT_INDEX["HeadYaw"]] = config.head_stiffness
    stiffness[nao.JOINT_INDEX["HeadPitch"]] = config.head_stiffness
    return ActuatorCommand(nao.clamp_to_limits(q), stiffness)
