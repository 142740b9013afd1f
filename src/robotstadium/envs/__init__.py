"""Learning to play: Gymnasium and PettingZoo environments with the robot's own camera.

    robotstadium/NaoSoccer-v0        the paper's scenario through the motion engine's skills
    robotstadium/NaoSoccerJoints-v0  the same scenario with 21 joint targets at 50 Hz
    match_parallel_env(...)          the refereed match as a PettingZoo ParallelEnv
    FsmPolicy                        the paper's automaton playing NaoSoccer-v0 from its observations
    async_vector_env(n, ...)         n environments in gymnasium's AsyncVectorEnv (a core per worker if asked)

Needs the `[rl]` extra (gymnasium, pettingzoo). Importing this package registers the ids.
"""

from __future__ import annotations

from robotstadium.envs.registration import ENV_IDS, register_envs

register_envs()


def __getattr__(name: str):
    # the policy and the match pull in the player and the referee: only when asked for
    if name == "FsmPolicy":
        from robotstadium.envs.fsm_policy import FsmPolicy

        return FsmPolicy
    if name in ("match_parallel_env", "MatchParallelEnv"):
        from robotstadium.envs import match_env

        return getattr(match_env, name)
    if name == "async_vector_env":
        from robotstadium.envs.vector import async_vector_env

        return async_vector_env
    if name in ("NaoSoccerEnv", "NaoSoccerJointsEnv"):
        from robotstadium.envs import nao_soccer, nao_soccer_joints

        return getattr(nao_soccer, name, None) or getattr(nao_soccer_joints, name)
    raise AttributeError(f"module 'robotstadium.envs' has no attribute {name!r}")


__all__ = ["ENV_IDS", "FsmPolicy", "async_vector_env", "MatchParallelEnv", "NaoSoccerEnv", "NaoSoccerJointsEnv", "match_parallel_env",
           "register_envs"]
