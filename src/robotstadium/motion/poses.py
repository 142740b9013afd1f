"""Named whole-body poses (joint angles, rad), shared by the walk and the keyframe motions.

The stand pose is part of the robot's description (`nao.STAND_POSE_RAD`): the stadium builds
robots in it too.
"""

from __future__ import annotations

import math

import numpy as np

from robotstadium import nao
from robotstadium.nao import STAND_POSE_RAD, pose_from_degrees  # noqa: F401 (re-exported)

DEG = math.pi / 180.0


