"""The refereed match as a PettingZoo ParallelEnv: every robot an agent, through the skills.

    env = robotstadium.envs.match_parallel_env(players_per_team=3, half_s=600.0)
    observations, infos = env.reset(seed=0)
    observations, rewards, terminations, truncations, infos = env.step(actions)

Agents "cyan_1" .. "cyan_N", "magenta_1" .. "magenta_N" (jersey numbers; cyan attacks yellow in
the first half). Each has NaoSoccer-v0's skills action space and observation, plus the
GameController state as the robot decodes it from the packets it received (never the referee
object): `game_state` (INITIAL .. FINISHED), `secondary_state` (NORMAL .. THROW_IN) and `game` =
first half (0/1), own kick-off (1, 0, -1 for a dropped ball), own score, opponent score, seconds
remaining, seconds until unpenalised (0 when playing). The referee is the match's own
(`experiments.referee`): goals, set pieces, removal of robots fallen or off the field too long.
Reward +1 to every player of the team that scored, -1 to the other team; all agents terminate
when the match is finished.
"""

from __future__ import annotations

import functools
from dataclasses import replace
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.error import ResetNeeded
from pettingzoo import ParallelEnv

from robotstadium import team_setup
from robotstadium.envs.config import CONTROL_TICK_S
from robotstadium.envs.observations import ObservationBuilder, observation_space
from robotstadium.envs.skills import SkillDriver, action_space, decode_action, walk_limits
from robotstadium.experiments.match import start_placements
from robotstadium.experiments.referee import Referee, RefereeConfig
from robotstadium.gamecontroller.sender import MatchSetup
from robotstadium.gamecontroller.tracker import GameStateTracker, TrackerConfig
from robotstadium.motion.engine import MotionEngine
from robotstadium.representations import ActuatorCommand, MotionStatus
from robotstadium.stadium.simulation import Simulation, StadiumConfig

TEAM_NAMES = ("cyan", "magenta")
_GAME_HIGH = np.array([1, 1, 255, 255, 32767, 255], np.float32)
_GAME_LOW = np.array([0, -1, 0, 0, 0, 0], np.float32)


class MatchParallelEnv(ParallelEnv):
    metadata = {"name": "robotstadium_match_v0", "render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, players_per_team: int = 3, half_s: float = 600.0, decision_period_s: float = 0.1,
                 referee: RefereeConfig | None = None, clip_actions: bool = False, camera_fps: float = 30.0,
                 render_mode: str | None = None) -> None:
        if not isinstance(players_per_team, int) or not 1 <= players_per_team <= team_setup.MAX_PLAYERS_PER_TEAM:
            raise ValueError(f"players_per_team must be 1..{team_setup.MAX_PLAYERS_PER_TEAM}, got {players_per_team!r}")
        if not isinstance(half_s, (int, float)) or not 1.0 <= half_s <= 3600.0:
            raise ValueError(f"half_s must be in [1, 3600], got {half_s!r}")
        ticks = decision_period_s / CONTROL_TICK_S if isinstance(decision_period_s, (int, float)) else -1
        if not (0.02 - 1e-9 <= decision_period_s <= 1.0) or abs(ticks - round(ticks)) > 1e-6:
            raise ValueError(f"decision_period_s must be a multiple of {CONTROL_TICK_S} s in [0.02, 1.0], "
                             f"got {decision_period_s!r}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if not isinstance(clip_actions, bool):
            raise ValueError(f"clip_actions must be True or False, got {clip_actions!r}")
        self.players_per_team = players_per_team
        self.decision_period_s = float(decision_period_s)
        self.ticks = int(round(ticks))
        self.clip_actions = clip_actions
        self.render_mode = render_mode
        self.referee_config = replace(referee or RefereeConfig(), half_s=float(half_s), players_per_team=players_per_team)
        self.possible_agents = [f"{team}_{k + 1}" for team in TEAM_NAMES for k in range(players_per_team)]
        self.agents: list[str] = []
        keeper = team_setup.goalkeeper_number(players_per_team)
        self.setup = MatchSetup(players_per_team=players_per_team, goalkeepers=(keeper, keeper))
        self.sim = Simulation(StadiumConfig.for_robots(2 * players_per_team, camera_fps=camera_fps))
        self.limits = walk_limits()
        self._observation_space = spaces.Dict({
            **observation_space(skills=True).spaces,
            "game_state": spaces.Discrete(5), "secondary_state": spaces.Discrete(10),
            "game": spaces.Box(_GAME_LOW, _GAME_HIGH, dtype=np.float32)})
        self._action_space = action_space()

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent: str) -> spaces.Space:
        return self._observation_space

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent: str) -> spaces.Space:
        return self._action_space

    # --- the match ------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        """A new match; `options` are not used."""
        if seed is None:
            seed = int(np.random.default_rng().integers(0, 2**31 - 1)) if not hasattr(self, "_rng") \
                else int(self._rng.integers(0, 2**31 - 1))
        self._rng = np.random.default_rng(seed)
        frames = self.sim.reset(seed, start_placements(self.players_per_team), ball_xy_m=(0.0, 0.0))
        self.referee = Referee(self.referee_config, self.setup)
        self.frames = frames
        self.engines = [MotionEngine() for _ in frames]
        for engine, frame in zip(self.engines, frames):
            engine.reset(frame)
        self.drivers = [SkillDriver() for _ in frames]
        self.status = [MotionStatus(motion="stand", done=True) for _ in frames]
        self.trackers = [GameStateTracker(TrackerConfig(self.setup.team_numbers[r // self.players_per_team],
                                                        r % self.players_per_team + 1)) for r in range(len(frames))]
        self.builders = [ObservationBuilder() for _ in frames]
        self.cameras = ["CameraTop"] * len(frames)
        for r, builder in enumerate(self.builders):
            builder.put_image("CameraTop", self.sim.render_camera(r, "CameraTop"))
        self.agents = list(self.possible_agents)
        self.referee.tick(self.sim)  # the first packets go out at once
        return {a: self._observation(r) for r, a in enumerate(self.possible_agents)}, {a: self._info() for a in self.agents}

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise ResetNeeded("Cannot call step() before reset() or after the match finished: call reset() first")
        for agent in actions:
            if agent not in self.agents:
                raise ValueError(f"action for unknown or finished agent {agent!r} (agents: {', '.join(self.agents)})")
        commands = []
        for r, agent in enumerate(self.possible_agents):
            if agent in actions:
                try:
                    commands.append(decode_action(actions[agent], self.limits, self.clip_actions))
                except ValueError as exc:
                    raise ValueError(f"{agent}: {exc}") from None
            else:  # no action: the robot stands, looking ahead
                commands.append(decode_action({"walk": np.zeros(3), "head": np.zeros(2), "camera": 0, "kick": 0},
                                              self.limits))
            self.cameras[r] = commands[-1].camera
            self.drivers[r].begin_step()
        score_before = list(self.referee.score)
        for k in range(self.ticks):
            out = []
            for r, command in enumerate(commands):
                request = self.drivers[r].next_request(command, self.status[r])
                act, self.status[r] = self.engines[r].step(self.frames[r], request)
                cameras = (command.camera,) if k == self.ticks - 1 else ()
                out.append(ActuatorCommand(act.joint_targets_rad, act.stiffness, cameras))
            self.frames = self.sim.step(out)
            for tracker, frame in zip(self.trackers, self.frames):  # every tick's datagrams
                tracker.feed_many(frame.received, frame.time_s)
            self.referee.tick(self.sim)
            self.sim.take_sent()  # the robots send nothing here; the outbox stays empty
            if self.referee.finished:
                break
        scored = [self.referee.score[t] - score_before[t] for t in (0, 1)]
        rewards = {a: float(scored[r // self.players_per_team] - scored[1 - r // self.players_per_team])
                   for r, a in enumerate(self.possible_agents) if a in self.agents}
        observations = {a: self._observation(r) for r, a in enumerate(self.possible_agents) if a in self.agents}
        done = self.referee.finished
        terminations = {a: done for a in self.agents}
        truncations = {a: False for a in self.agents}
        infos = {a: self._info() for a in self.agents}
        if done:
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def _observation(self, r: int) -> dict:
        frame = self.frames[r]
        game = self.trackers[r].state(frame.time_s)
        obs = self.builders[r].build(frame, self.cameras[r], self.status[r])
        obs["game_state"] = np.int64(min(int(game.state), 4))
        obs["secondary_state"] = np.int64(min(int(game.secondary_state), 9))
        kick_off = -1.0 if game.own_kick_off is None else float(game.own_kick_off)
        values = [float(game.first_half), kick_off, game.own_score, game.opponent_score, game.secs_remaining,
                  game.secs_till_unpenalised if game.penalised else 0]
        obs["game"] = np.clip(np.array(values, np.float32), _GAME_LOW, _GAME_HIGH)
        return obs

    def _info(self) -> dict:
        return {"score": list(self.referee.score), "sim_time_s": round(self.sim.time_s, 3),
                "state": ["INITIAL", "READY", "SET", "PLAYING", "FINISHED"][self.referee.state]}

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self.sim.render_overview(640, 480)

    def close(self) -> None:
        pass


def match_parallel_env(players_per_team: int = 3, **kwargs: Any) -> MatchParallelEnv:
    """The refereed match as a PettingZoo ParallelEnv (keyword arguments: MatchParallelEnv's)."""
    return MatchParallelEnv(players_per_team=players_per_team, **kwargs)


__all__ = ["MatchParallelEnv", "TEAM_NAMES", "match_parallel_env"]
