"""MJCF of one Nao V3.3 H21 built from primitive shapes and the published numbers in `nao.py`.

Each link carries its published mass and centre of mass (explicit <inertial>, the geoms are
massless shapes); joints have the published axes and limits; position servos are limited to the
geared stall torques. RHipYawPitch is a real joint tied to LHipYawPitch by an equality constraint
(one motor drives both on the real robot). Every name is prefixed `r{index}_`.
"""

from __future__ import annotations

from dataclasses import dataclass

from robotstadium import nao
from robotstadium.field import COLOURS_RGBA
from robotstadium.stadium.field_model import WORLD_CONTYPE

MM = 1e-3


@dataclass(frozen=True)
class ServoConfig:
    kp_nm_per_rad: float = 100.0  # SPEC 4a: kp 50 fell, 200 was worse
    kv_nms_per_rad: float = 1.0
    joint_damping_nms_per_rad: float = 0.1
    armature_kgm2: float = 0.005
    foot_friction: float = 1.0


#: rough box dimensions (m) of each link, only to give it a plausible inertia tensor
_LINK_BOX_M = {
    "torso": (0.10, 0.14, 0.18), "neck": (0.03, 0.03, 0.05), "head": (0.10, 0.10, 0.10),
    "Shoulder": (0.04, 0.04, 0.04), "Bicep": (0.10, 0.05, 0.05), "Elbow": (0.04, 0.04, 0.04),
    "ForeArm": (0.11, 0.045, 0.045), "Pelvis": (0.04, 0.04, 0.04), "Hip": (0.04, 0.04, 0.04),
    "Thigh": (0.06, 0.06, 0.10), "Tibia": (0.055, 0.055, 0.10), "Ankle": (0.04, 0.04, 0.04),
    "Foot": (0.15, 0.08, 0.03),
}


def _inertial(link: str) -> str:
    mass, com = nao.LINK_MASSES[link]
    key = link if link in _LINK_BOX_M else link[1:]
    a, b, c = _LINK_BOX_M[key]
    ixx, iyy, izz = mass / 12 * (b * b + c * c), mass / 12 * (a * a + c * c), mass / 12 * (a * a + b * b)
    return (
        f'<inertial pos="{com[0]:.5f} {com[1]:.5f} {com[2]:.5f}" mass="{mass:.5f}" '
        f'diaginertia="{ixx:.3e} {iyy:.3e} {izz:.3e}"/>'
    )


def _vec(v) -> str:
    return " ".join(f"{x:.5f}" for x in v)


def collision_bits(index: int, robot_count: int) -> tuple[int, int]:
    """contype/conaffinity: a robot touches the world, the ball and the other robots, not itself."""
    own = 1 << (index + 1)
    others = sum(1 << (j + 1) for j in range(robot_count) if j != index)
    return own, WORLD_CONTYPE | others


def _rgba(name: str) -> str:
    return " ".join(f"{c:.3f}" for c in COLOURS_RGBA[name])


def robot_body_xml(index: int, robot_count: int, pos, quat, team_colour: str, number: int) -> str:
    """The robot as a <body> tree with a free joint, placed at pos/quat."""
    p = f"r{index}_"
    ct, ca = collision_bits(index, robot_count)
    coll = f'contype="{ct}" conaffinity="{ca}"'
    grey = f'rgba="{_rgba("robot_grey")}"'
    light = 'rgba="0.75 0.75 0.78 1"'
    vis = 'contype="0" conaffinity="0"'

    def geoms(link: str) -> str:
        side = 1.0 if link.startswith("L") else -1.0
        key = link[1:] if link[0] in "LR" and link[1:] in _LINK_BOX_M else link
        g = {
            "torso": [
                f'<geom name="{p}torso" type="box" pos="-0.01 0 0.03" size="0.045 0.065 0.09" {grey} {coll}/>',
                f'<geom name="{p}{team_colour}_marker" type="box" pos="-0.01 0 -0.03" size="0.047 0.067 0.014" '
                f'rgba="{_rgba(team_colour)}" {vis}/>',
                f'<site name="{p}imu" pos="0 0 0" size="0.005"/>',
            ]
            + [
                f'<geom name="{p}number_{k}" type="box" pos="-0.057 {(k - (number - 1) / 2) * 0.025:.3f} 0.07" '
                f'size="0.002 0.008 0.008" rgba="1 1 1 1" {vis}/>'
                for k in range(number)
            ],
            "head": [f'<geom name="{p}head" type="sphere" pos="0 0 0.05" size="0.05" {light} {coll}/>'],
            "Shoulder": [f'<geom name="{p}{link}" type="sphere" size="0.025" {grey} {coll}/>'],
            "Bicep": [f'<geom name="{p}{link}" type="capsule" fromto="0.01 0 0 0.09 {side * 0.012:.3f} 0" size="0.024" {light} {coll}/>'],
            "ForeArm": [f'<geom name="{p}{link}" type="capsule" fromto="0.01 0 0 0.10 0 0" size="0.021" {light} {coll}/>'],
            "Thigh": [f'<geom name="{p}{link}" type="capsule" fromto="0 0 -0.015 0 0 -0.085" size="0.03" {light} {coll}/>'],
            "Tibia": [f'<geom name="{p}{link}" type="capsule" fromto="0 0 -0.015 0 0 -0.09" size="0.027" {grey} {coll}/>'],
            "Foot": [
                f'<geom name="{p}{link}_sole" type="box" pos="{nao.SOLE_CENTER_X_M} 0 {-nao.FOOT_HEIGHT_M + 0.011:.4f}" '
                f'size="{nao.SOLE_LENGTH_M / 2} {nao.SOLE_WIDTH_M / 2} 0.011" {light} {coll} friction="1 0.005 0.0001"/>',
                f'<geom name="{p}{link}_ankle" type="capsule" fromto="0 0 -0.005 0.01 0 -0.03" size="0.02" {grey} {vis}/>',
            ]
            + _fsr_sites(p, link, side),
        }.get(key, [])
        return "".join(g)

    def joint(spec: nao.JointSpec) -> str:
        return (
            f'<joint name="{p}{spec.name}" type="hinge" axis="{_vec(spec.axis)}" '
            f'range="{spec.lower_rad:.5f} {spec.upper_rad:.5f}" limited="true"/>'
        )

    def chain(parent: str) -> str:
        out = []
        for spec in list(nao.JOINTS.values()) + [nao.R_HIP_YAW_PITCH]:
            if spec.parent_link != parent:
                continue
            out.append(
                f'<body name="{p}{spec.link}" pos="{_vec(nao.JOINT_OFFSETS_M[spec.name])}">'
                f"{_inertial(spec.link)}{joint(spec)}{geoms(spec.link)}{_cameras(p) if spec.link == 'head' else ''}"
                f"{chain(spec.link)}</body>"
            )
        return "".join(out)

    return (
        f'<body name="{p}torso" pos="{_vec(pos)}" quat="{_vec(quat)}"><freejoint name="{p}root"/>'
        f'{_inertial("torso")}{geoms("torso")}{chain("torso")}</body>'
    )


def _fsr_sites(p: str, link: str, side: float) -> list[str]:
    """Four touch zones tiling the sole (a little larger, so contacts at the corners count)."""
    z = -nao.FOOT_HEIGHT_M
    sites = []
    for corner, x_sensor, y_sensor in nao.FSR_POSITIONS_M:
        x0, x1 = (nao.SOLE_CENTER_X_M, 0.1) if x_sensor > 0 else (-0.06, nao.SOLE_CENTER_X_M)
        ys = y_sensor * side
        y0, y1 = (0.0, 0.045) if ys > 0 else (-0.045, 0.0)
        sites.append(
            f'<site name="{p}{link[0]}Fsr{corner}" type="box" pos="{(x0 + x1) / 2:.4f} {(y0 + y1) / 2:.4f} {z:.4f}" '
            f'size="{(x1 - x0) / 2:.4f} {(y1 - y0) / 2:.4f} 0.012" rgba="0 0 0 0"/>'
        )
    return sites


def _cameras(p: str) -> str:
    fovy = nao.vertical_fov_rad() * 180 / 3.141592653589793
    out = []
    import math

    for cam in nao.CAMERA_NAMES:
        t = nao.CAMERA_TILT_RAD[cam]
        # MuJoCo cameras look along -z with y up: x_cam = -y_body, y_cam = up tilted forward
        xy = (0, -1, 0, math.sin(t), 0, math.cos(t))
        out.append(f'<camera name="{p}{cam}" pos="{_vec(nao.CAMERA_OFFSETS_M[cam])}" xyaxes="{_vec(xy)}" fovy="{fovy:.4f}"/>')
    return "".join(out)


def robot_actuators_xml(index: int, servo: ServoConfig) -> str:
    p = f"r{index}_"
    out = []
    for name in nao.JOINT_NAMES:
        spec = nao.JOINTS[name]
        out.append(
            f'<position name="{p}{name}" joint="{p}{name}" kp="{servo.kp_nm_per_rad}" kv="{servo.kv_nms_per_rad}" '
            f'ctrlrange="{spec.lower_rad:.5f} {spec.upper_rad:.5f}" forcerange="{-spec.max_torque_nm} {spec.max_torque_nm}" '
            f'forcelimited="true"/>'
        )
    return "".join(out)


def robot_equality_xml(index: int) -> str:
    p = f"r{index}_"
    return f'<joint name="{p}hyp_coupling" joint1="{p}RHipYawPitch" joint2="{p}LHipYawPitch" polycoef="0 1 0 0 0"/>'


def robot_sensors_xml(index: int) -> str:
    p = f"r{index}_"
    out = [
        f'<accelerometer name="{p}accelerometer" site="{p}imu"/>',
        f'<gyro name="{p}gyro" site="{p}imu"/>',
        f'<framequat name="{p}inertial" objtype="body" objname="{p}torso"/>',
    ]
    out += [f'<jointpos name="{p}{n}_sensor" joint="{p}{n}"/>' for n in nao.JOINT_NAMES]
    out += [f'<touch name="{p}{n}" site="{p}{n}"/>' for n in nao.FSR_NAMES]
    return "".join(out)
