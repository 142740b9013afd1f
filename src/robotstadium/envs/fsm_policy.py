"""The paper's automaton as a policy for NaoSoccer-v0, through the environment's own spaces.

    obs -> SensorFrame (the observation's image, joints, IMU, foot pressures)
        -> the player's perception (colour table, posts, beacons, ball) on that image
        -> its localization (particle filter, ball filter) and the automaton of Table I
        -> MotionRequest -> SkillsMotion -> the skills action

It is `player.Player` with its motion layer swapped for `SkillsMotion`: the same stages the
`robotstadium run` player uses, nothing from the simulator, so a learned policy and the paper's
behavior are compared on the same episodes and the same reward.

    policy = FsmPolicy.for_env(env)
    obs, info = env.reset(seed=1); policy.reset()
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from robotstadium.envs.observations import CAMERA_IDS
from robotstadium.envs.skills_motion import SkillsMotion
from robotstadium.player import Player, PlayerConfig
from robotstadium.player_settings import DEFAULT_PLAYER_SETTINGS, PlayerSettings
from robotstadium.representations import CameraImage, SensorFrame


def _skills_settings() -> PlayerSettings:
    """The player's defaults but E6's first step from a standstill: SkillsMotion steers a walk_to
    by velocities of its own, and switched to one mid-walk the robot fell (3 falls in 70 s)."""
    s = DEFAULT_PLAYER_SETTINGS
    field_player = replace(s.behavior.field_player, step_while_walking=False)
    return replace(s, behavior=replace(s.behavior, field_player=field_player))


class FsmPolicy:
    """`policy(obs) -> action`, one call per environment step; `reset()` at every episode start."""

    def __init__(self, decision_period_s: float = 0.1, attack: str = "yellow") -> None:
        if attack not in ("yellow", "blue"):
            raise ValueError(f"attack must be yellow or blue, got {attack!r}")
        self.decision_period_s = float(decision_period_s)
        self.attack = attack
        self.reset()

    @classmethod
    def for_env(cls, env) -> "FsmPolicy":
        """The policy for an environment's decision period and the goal it attacks (set-up
        knowledge, as a team is told its colour)."""
        base = env.unwrapped
        return cls(base.decision_period_s, base.config.attack)

    def reset(self) -> None:
        self.player = Player(PlayerConfig(attack=self.attack, settings=_skills_settings()))
        self.motion = SkillsMotion()
        self.player.motion = self.motion  # the automaton's requests become skills actions
        self.steps = 0
        self._last_image: tuple[int, np.ndarray] | None = None

    def frame(self, obs: dict) -> SensorFrame:
        """The observation as the sensor frame the player reads (a repeated image is no new image)."""
        t = self.steps * self.decision_period_s
        q = np.asarray(obs["joints"], float)
        imu = np.asarray(obs["imu"], float)
        images = {}
        camera_id, pixels = int(obs["camera_id"]), obs["camera"]
        last = self._last_image
        if last is None or last[0] != camera_id or not np.array_equal(last[1], pixels):
            name = CAMERA_IDS[camera_id]
            images[name] = CameraImage(name, np.array(pixels, np.uint8), t, q)
            self._last_image = (camera_id, images[name].pixels_rgb)
        return SensorFrame(t, q, imu[0:3], imu[3:6], float(imu[6]), float(imu[7]), np.asarray(obs["fsr"], float),
                           images, ())

    def __call__(self, obs: dict) -> dict:
        frame = self.frame(obs)
        # the status of the request under way, as the observation shows it, before the tick
        self.player.status = self.motion.observe(obs, frame.time_s)
        self.player.step(frame)
        self.steps += 1
        return self.motion.action

    @property
    def state(self) -> str:
        """The automaton's state (E1 .. E8)."""
        return self.player.behavior.state


def play_episode(env, policy, seed: int) -> dict:
    """One episode of `policy` on `env` from `seed`: the last info, the return and the steps."""
    obs, info = env.reset(seed=seed)
    if hasattr(policy, "reset"):
        policy.reset()
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        total += reward
        steps += 1
        if terminated or truncated:
            return {**info, "return": total, "steps": steps, "seed": seed}


__all__ = ["FsmPolicy", "play_episode"]
