"""What the walk grants, in one place: the behavior plans with these, the engine clamps to them.

They follow from the walk's step limits and step time (`RequestLimits.from_walk`); the bench
(`robotstadium motion-bench --sections walk,velocity`) measures how much of them a perturbed
robot really makes.
"""

from __future__ import annotations

from robotstadium.motion.engine_requests import RequestLimits
from robotstadium.motion.walk import WalkConfig

WALK_LIMITS: RequestLimits = RequestLimits.from_walk(WalkConfig())
