"""`robotstadium/NaoSoccerJoints-v0`: the paper's scenario with the policy driving the 21 motors.

For learning motion itself: no walk, no kicks, no get-up. The action is Box(-1, 1, (21,)), one
target per motor in `nao.JOINT_NAMES` order, -1 the joint's lower limit and +1 its upper one
(RHipYawPitch follows LHipYawPitch: one motor, as on the Nao); the servos move their set-points no
faster than the motors' speed limits. Default decision period 0.02 s (50 Hz). The observation is
NaoSoccer-v0's without `odometry` and `motion` (there is no motion layer); `camera="CameraTop"`
(default), `"CameraBottom"` or None (no image: faster). The camera delivers at its own 30 frames
per second, so not every step brings a new image. Same reward, termination and truncation.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from robotstadium import nao
from robotstadium.envs.config import SoccerEnvConfig
from robotstadium.envs.nao_soccer import StadiumEnv
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand

JOINTS_DEFAULTS = SoccerEnvConfig(decision_period_s=0.02)
_LOW, _HIGH = nao.JOINT_LOWER_RAD, nao.JOINT_UPPER_RAD
_FULL_STIFFNESS = np.ones(nao.JOINT_COUNT)


def joint_targets_rad(action: np.ndarray) -> np.ndarray:
    """Action fractions -> joint targets (rad)."""
    return _LOW + (np.asarray(action, float) + 1.0) * 0.5 * (_HIGH - _LOW)


def joints_action(targets_rad: np.ndarray) -> np.ndarray:
    """Joint targets (rad) -> the action that asks for them (e.g. the stand pose)."""
    return np.clip(2.0 * (np.asarray(targets_rad, float) - _LOW) / (_HIGH - _LOW) - 1.0, -1.0, 1.0).astype(np.float32)


STAND_ACTION = joints_action(STAND_POSE_RAD)


class NaoSoccerJointsEnv(StadiumEnv):
    skills = False

    def __init__(self, render_mode: str | None = None, **kwargs: Any) -> None:
        super().__init__(render_mode, config_defaults=JOINTS_DEFAULTS, **kwargs)
        self.action_space = spaces.Box(-1.0, 1.0, (nao.JOINT_COUNT,), np.float32)

    @property
    def _camera_on(self) -> bool:
        return self.config.camera is not None

    def _start_robot(self) -> None:
        if self._camera_on:
            self._first_image(self.config.camera)

    def _decode(self, action) -> np.ndarray:
        value = np.asarray(action, dtype=float)
        if value.shape != (nao.JOINT_COUNT,):
            raise ValueError(f"action must have shape ({nao.JOINT_COUNT},), got {value.shape}")
        bad = np.flatnonzero(~np.isfinite(value))
        if bad.size:
            raise ValueError(f"action[{int(bad[0])}] ({nao.JOINT_NAMES[int(bad[0])]}) = {value[bad[0]]} is not finite")
        if not self.config.clip_actions:
            out = np.flatnonzero(np.abs(value) > 1.0 + 1e-6)
            if out.size:
                i = int(out[0])
                raise ValueError(f"action[{i}] ({nao.JOINT_NAMES[i]}) = {value[i]:.6g} is outside [-1, 1] "
                                 "(make the environment with clip_actions=True to clip)")
        return joint_targets_rad(np.clip(value, -1.0, 1.0))

    def _run(self, targets_rad: np.ndarray) -> float:
        cameras = (self.config.camera,) if self._camera_on else ()
        command = ActuatorCommand(np.clip(targets_rad, _LOW, _HIGH), _FULL_STIFFNESS, cameras)
        reward = 0.0
        for _ in range(self.config.ticks_per_step):
            reward += self._tick(command)
            if self.scenario.done:
                break
        return reward

    def _observation(self) -> dict:
        return self._builder.build(self.frame, self.config.camera or "CameraTop")


__all__ = ["NaoSoccerJointsEnv", "STAND_ACTION", "joint_targets_rad", "joints_action"]
