"""Train a small policy to walk to the ball from the robot's own camera, and plot its learning
curve against a random policy's. Not run by the tests: it takes minutes to hours.

    pip install torch==2.13.0          # first: the CPU build (a plain `torch` pulls a CUDA one)
    pip install -e '.[rl]'             # gymnasium, pettingzoo, stable-baselines3
    python examples/ppo_walk_to_ball.py --timesteps 20000 --out runs/ppo

The task: NaoSoccer-v0 with the `robot_to_ball` shaping (reward = metres come nearer the ball),
20 s episodes from seeded random starts. Stable-Baselines3 takes no Dict actions, so the policy
drives the walk and the head (5 numbers in [-1, 1]) through the top camera, no kicks; it sees the
camera image (a small CNN), the joints, the IMU and the motion state. Writes `curve.png`,
`curve.json` (episode returns of PPO while it learns and of a random policy on the same seeds)
and `ppo.zip`.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import robotstadium.envs  # noqa: F401  (registers robotstadium/NaoSoccer-v0)

EPISODE_S = 20.0
SHAPING = {"robot_to_ball": 1.0}
OBS_KEYS = ("camera", "joints", "imu", "motion")


class WalkAndLook(gym.Wrapper):
    """The skills action as one Box: walk vx, vy, omega and head yaw, pitch; top camera, no kick.
    The observation keeps OBS_KEYS (the odometry's drift is no help to find a ball)."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (5,), np.float32)
        self.observation_space = gym.spaces.Dict({k: env.observation_space[k] for k in OBS_KEYS})

    def _obs(self, obs: dict) -> dict:
        return {k: obs[k] for k in OBS_KEYS}

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        return self._obs(obs), info

    def step(self, action):
        a = np.clip(np.asarray(action, np.float32), -1.0, 1.0)
        obs, reward, terminated, truncated, info = self.env.step({"walk": a[:3], "head": a[3:], "camera": 0, "kick": 0})
        return self._obs(obs), reward, terminated, truncated, info


def make_env() -> gym.Env:
    return WalkAndLook(gym.make("robotstadium/NaoSoccer-v0", time_limit_s=EPISODE_S, reward_shaping=SHAPING))


def random_returns(episodes: int, seed: int) -> list[float]:
    env = make_env()
    env.action_space.seed(seed)
    returns = []
    for k in range(episodes):
        env.reset(seed=seed + k)
        total, done = 0.0, False
        while not done:
            _, reward, terminated, truncated, _ = env.step(env.action_space.sample())
            total += reward
            done = terminated or truncated
        returns.append(total)
    env.close()
    return returns


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timesteps", type=int, default=20_000, help="PPO environment steps (0.1 s each)")
    parser.add_argument("--random-episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("runs/ppo"))
    parser.add_argument("--torch-threads", type=int, default=1,
                        help="torch's threads (the stadium needs a core too; more threads than cores stall)")
    args = parser.parse_args(argv)
    if args.timesteps < 256 or args.random_episodes < 1:
        print("error: --timesteps must be at least 256 and --random-episodes at least 1", file=sys.stderr)
        return 2
    try:
        from stable_baselines3 import PPO
        from stable_baselines3.common.monitor import Monitor
    except ModuleNotFoundError:
        print("error: needs stable-baselines3 and torch: pip install torch==2.13.0 && pip install -e '.[rl]'",
              file=sys.stderr)
        return 2
    import torch

    torch.set_num_threads(max(1, args.torch_threads))
    args.out.mkdir(parents=True, exist_ok=True)
    wall0 = time.perf_counter()
    env = Monitor(make_env())
    env.reset(seed=args.seed)
    model = PPO("MultiInputPolicy", env, n_steps=256, batch_size=64, n_epochs=4, learning_rate=3e-4,
                gamma=0.98, seed=args.seed, verbose=0)
    model.learn(total_timesteps=args.timesteps)
    model.save(args.out / "ppo.zip")
    ppo = [float(r) for r in env.get_episode_rewards()]
    train_s = time.perf_counter() - wall0
    rand = random_returns(args.random_episodes, args.seed + 10_000)
    window = max(1, len(ppo) // 10)
    summary = {
        "timesteps": args.timesteps, "ppo_episodes": len(ppo), "train_wall_s": round(train_s, 1),
        "ppo_return_first_window_mean": round(float(np.mean(ppo[:window])), 4) if ppo else None,
        "ppo_return_last_window_mean": round(float(np.mean(ppo[-window:])), 4) if ppo else None,
        "random_return_mean": round(float(np.mean(rand)), 4), "random_return_std": round(float(np.std(rand)), 4),
        "ppo_returns": [round(r, 4) for r in ppo], "random_returns": [round(r, 4) for r in rand],
    }
    (args.out / "curve.json").write_text(json.dumps(summary, indent=1) + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    if ppo:
        smooth = np.convolve(ppo, np.ones(window) / window, mode="valid")
        ax.plot(np.arange(len(ppo)), ppo, ".", alpha=0.3, label="PPO episode return")
        ax.plot(np.arange(window - 1, len(ppo)), smooth, label=f"PPO, mean of {window}")
    ax.axhline(np.mean(rand), color="k", linestyle="--", label=f"random policy (mean of {len(rand)})")
    ax.set_xlabel("training episode (20 s each)")
    ax.set_ylabel("return: metres walked towards the ball")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out / "curve.png", dpi=120)
    print(json.dumps({k: v for k, v in summary.items() if not k.endswith("_returns")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
