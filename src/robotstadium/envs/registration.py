"""The environments' ids, registered with Gymnasium.

Importing `robotstadium.envs` registers them. Gymnasium 1.x reads no `gymnasium.envs` entry
points any more (its plugin loader went in 1.0), so without an import first the id takes the
module in front, which Gymnasium imports itself:
`gymnasium.make("robotstadium.envs:robotstadium/NaoSoccer-v0")`. The package still declares the
`gymnasium.envs` entry point (pointing here), for loaders that read it.
"""

from __future__ import annotations

ENV_IDS = {
    "robotstadium/NaoSoccer-v0": "robotstadium.envs.nao_soccer:NaoSoccerEnv",
    "robotstadium/NaoSoccerJoints-v0": "robotstadium.envs.nao_soccer_joints:NaoSoccerJointsEnv",
}


def register_envs() -> None:
    """Register every id (safe to call twice)."""
    from gymnasium.envs.registration import register, registry

    for env_id, entry_point in ENV_IDS.items():
        if env_id not in registry:
            # no max_episode_steps: the environment truncates at its own time_limit_s
            register(id=env_id, entry_point=entry_point, disable_env_checker=False)


__all__ = ["ENV_IDS", "register_envs"]
