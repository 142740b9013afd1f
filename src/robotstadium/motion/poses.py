"""Named whole-body poses (joint angles, rad), shared by the walk and the keyframe motions."""

from __future__ import annotations

import math

import numpy as np

from robotstadium import nao

DEG = math.pi / 180.0


def pose_from_degrees(**angles_deg: float) -> np.ndarray:
    """Joint array (JOINT_NAMES order) from name=degrees keywords; unspecified joints are 0."""
    q = np.zeros(nao.JOINT_COUNT)
    for name, value in angles_deg.items():
        if name not in nao.JOINT_INDEX:
            raise KeyError(f"unknown joint name {name!r}")
        q[nao.JOINT_INDEX[name]] = value * DEG
    return q


#: The ready stance: knees bent 30 deg (SPEC 4a: stands with default contacts), arms down and
#: slightly out so that they clear the hips when the torso sways.
STAND_POSE_RAD = pose_from_degrees(
    HeadPitch=0.0,
    LShoulderPitch=90.0, RShoulderPitch=90.0,
    LShoulderRoll=10.0, RShoulderRoll=-10.0,
    LElbowYaw=-90.0, RElbowYaw=90.0,
    LElbowRoll=-30.0, RElbowRoll=30.0,
    LHipPitch=-15.0, RHipPitch=-15.0,
    LKneePitch=30.0, RKneePitch=30.0,
    LAnklePitch=-15.0, RAnklePitch=-15.0,
)
