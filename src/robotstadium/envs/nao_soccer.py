"""`robotstadium/NaoSoccer-v0`: the paper's scenario, played through the motion engine's skills.

One robot, one ball, the goal to attack. Every step the action (skills.py) becomes the motion
engine's request for `decision_period_s` (default 0.1 s = 10 ticks of 10 ms); the engine walks,
kicks, moves the head and gets the robot up, the stadium simulates, and the last tick brings the
chosen camera's image. Reward +1 for a goal, -1 for an own goal, 0 otherwise (plus the optional
shaping of config.py); terminated on a goal, truncated at `time_limit_s`. `render_mode="rgb_array"`
gives the spectator's overview image. Keyword arguments: `config.SoccerEnvConfig`.

`info` is empty on the steps in between and at reset. The step that ends the episode (terminated
or truncated) brings the episode's statistics, `episode_info()`: sim_time_s, outcome ("goal",
"own_goal", "timeout"), falls, ball_moves, pushes, throw_ins, time_to_goal_s (None without a
goal), and physics_error where the physics blew up. A vectorised environment pickles every step's
info through a pipe and merges it key by key, so statistics on every step would cost each step
(made with `info_every_step=True` they come on every step and at reset all the same);
`env.unwrapped.episode_info()` gives them on request at any time.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
from gymnasium.error import ResetNeeded

from robotstadium.envs.config import SoccerEnvConfig, config_from_kwargs
from robotstadium.envs.observations import ObservationBuilder, observation_space
from robotstadium.envs.scenario import SoccerScenario
from robotstadium.envs.skills import SkillDriver, action_space, decode_action, walk_limits
from robotstadium.motion.engine import MotionEngine
from robotstadium.representations import ActuatorCommand, MotionStatus
from robotstadium.stadium.simulation import PhysicsError, Simulation, StadiumConfig

OVERVIEW_SIZE_PX = (640, 480)


class StadiumEnv(gym.Env):
    """What both single-robot environments share: the stadium, the scenario, reset and render."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    skills = True  # whether a motion engine runs inside (NaoSoccer-v0) or the policy drives the joints

    def __init__(self, render_mode: str | None = None, config_defaults: SoccerEnvConfig = SoccerEnvConfig(),
                 **kwargs: Any) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        known = None if not self.skills else tuple(k for k in SoccerEnvConfig.__dataclass_fields__ if k != "camera")
        self.config = config_from_kwargs(kwargs, config_defaults, known=known)
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.config.decision_period_s, 3)}
        self.decision_period_s = self.config.decision_period_s
        self.sim = Simulation(StadiumConfig())
        self.scenario = SoccerScenario(self.config)
        self.observation_space = observation_space(skills=self.skills, camera=self._camera_on)
        self._builder = ObservationBuilder(skills=self.skills, camera=self._camera_on)
        self._needs_reset = True

    @property
    def _camera_on(self) -> bool:
        return True

    # --- the episode -----------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if options:
            raise ValueError(f"reset takes no options, got {sorted(options)}")
        episode_seed = int(self.np_random.integers(0, 2**31 - 1))
        frames = self.scenario.start(self.sim, episode_seed)
        self.frame = frames[0]
        self._builder.reset()
        self._start_robot()
        self._needs_reset = False
        return self._observation(), (self.episode_info() if self.config.info_every_step else {})

    def episode_info(self) -> dict:
        """The episode's statistics so far (what the step that ends the episode returns as info)."""
        return self.scenario.info(self.sim)

    def _first_image(self, camera: str) -> None:
        """The camera's first frame at the start (the stadium delivers the next ones at its rate)."""
        self._builder.put_image(camera, self.sim.render_camera(0, camera))

    def _tick(self, command: ActuatorCommand) -> float:
        self.frame = self.sim.step([command])[0]
        return self.scenario.after_tick(self.sim)

    def step(self, action):
        if self._needs_reset:
            raise ResetNeeded("Cannot call env.step() before env.reset() or after the episode ended "
                              "(terminated or truncated): call env.reset() first")
        decoded = self._decode(action)
        reward, info_extra = 0.0, {}
        try:
            reward = self._run(decoded)
        except PhysicsError as exc:  # a wild joint command can blow up the physics: the episode ends
            info_extra["physics_error"] = str(exc)
        terminated = self.scenario.done or "physics_error" in info_extra
        truncated = not terminated and self.sim.time_s >= self.config.time_limit_s - 1e-9
        if truncated:
            self.scenario.stats.outcome = "timeout"
        self._needs_reset = terminated or truncated
        info = {**self.episode_info(), **info_extra} if self._needs_reset or self.config.info_every_step else {}
        return self._observation(), float(reward), terminated, truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self.sim.render_overview(*OVERVIEW_SIZE_PX)

    # --- what the two environments do differently ------------------------------------------------
    def _start_robot(self) -> None:
        raise NotImplementedError

    def _decode(self, action):
        raise NotImplementedError

    def _run(self, decoded) -> float:
        raise NotImplementedError

    def _observation(self) -> dict:
        raise NotImplementedError


class NaoSoccerEnv(StadiumEnv):
    """The skills environment (module docstring); `FsmPolicy` plays it with the paper's automaton."""

    def __init__(self, render_mode: str | None = None, **kwargs: Any) -> None:
        super().__init__(render_mode, **kwargs)
        self.limits = walk_limits()
        self.action_space = action_space()

    def _start_robot(self) -> None:
        self.engine = MotionEngine()
        self.engine.reset(self.frame)
        self.driver = SkillDriver()
        self.status = MotionStatus(motion="stand", done=True)
        self.camera = "CameraTop"
        self._first_image(self.camera)

    def _decode(self, action):
        return decode_action(action, self.limits, self.config.clip_actions)

    def _run(self, command) -> float:
        reward = 0.0
        self.camera = command.camera
        ticks = self.config.ticks_per_step
        self.driver.begin_step()
        for k in range(ticks):
            request = self.driver.next_request(command, self.status)
            act, self.status = self.engine.step(self.frame, request)
            cameras = (command.camera,) if k == ticks - 1 else ()
            reward += self._tick(ActuatorCommand(act.joint_targets_rad, act.stiffness, cameras))
            if self.scenario.done:
                break
        return reward

    def _observation(self) -> dict:
        return self._builder.build(self.frame, self.camera, self.status)


__all__ = ["NaoSoccerEnv", "StadiumEnv"]
