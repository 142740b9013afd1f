"""The range of a seed the user gives: one bound, that every consumer accepts.

Seeds end up in SQLite (a signed 64-bit integer), in NumPy's SeedSequence (non-negative) and, in
eval, as `seed * EPISODE_SEED_STRIDE + episode` for up to MAX_EPISODES episodes (a tournament's
`seed + k` is far smaller); SEED_MAX keeps all of them in range.
"""

from __future__ import annotations

from robotstadium.errors import BadInput

INT64_MAX = 2**63 - 1
#: eval's episode k plays seed * EPISODE_SEED_STRIDE + k
EPISODE_SEED_STRIDE = 100_003
#: the most episodes one eval runs
MAX_EPISODES = 100_000
SEED_MAX = (INT64_MAX - MAX_EPISODES) // EPISODE_SEED_STRIDE


def check_seed(value: int | None, option: str = "--seed") -> int | None:
    """`value` unchanged if it is a usable seed (None: not given); else BadInput naming it."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= SEED_MAX:
        raise BadInput(f"{option} must be an integer in 0..{SEED_MAX}, got {value!r}")
    return value


__all__ = ["check_seed", "SEED_MAX", "EPISODE_SEED_STRIDE", "MAX_EPISODES", "INT64_MAX"]
