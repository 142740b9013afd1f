"""One factory that assembles the stadium: field, ball and up to six robots, as one MuJoCo model."""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dc_field

import robotstadium.stadium.mujoco_gl  # noqa: F401  (the OpenGL backend, before mujoco)
import mujoco

from robotstadium.field import FieldConfig
from robotstadium.stadium import field_model, robot_model

MAX_ROBOTS = 6

#: segmentation classes, in label order; a geom's class is the first one its name contains
LABELS = ("unknown", "green", "white", "orange", "yellow", "blue", "cyan", "magenta", "robot")


@dataclass(frozen=True)
class WorldConfig:
    field: FieldConfig = dc_field(default_factory=FieldConfig)
    servo: robot_model.ServoConfig = dc_field(default_factory=robot_model.ServoConfig)
    physics_timestep_s: float = 0.002
    robot_count: int = 1
    team_colours: tuple[str, ...] = ("cyan", "cyan", "cyan", "magenta", "magenta", "magenta")
    numbers: tuple[int, ...] = (1, 2, 3, 1, 2, 3)


def world_xml(cfg: WorldConfig) -> str:
    if not 1 <= cfg.robot_count <= MAX_ROBOTS:
        raise ValueError(f"robot_count must be 1..{MAX_ROBOTS}, got {cfg.robot_count}")
    bodies, actuators, equalities, sensors = [], [], [], []
    for i in range(cfg.robot_count):
        # bodies start parked in a row off the carpet; reset() places them
        bodies.append(
            robot_model.robot_body_xml(
                i, cfg.robot_count, (-3.0 + i * 1.0, 3.5, 0.4), (1, 0, 0, 0), cfg.team_colours[i], cfg.numbers[i]
            )
        )
        actuators.append(robot_model.robot_actuators_xml(i, cfg.servo))
        equalities.append(robot_model.robot_equality_xml(i))
        sensors.append(robot_model.robot_sensors_xml(i))
    s = cfg.servo
    return f"""<mujoco model="robotstadium">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{cfg.physics_timestep_s}" integrator="implicitfast" cone="pyramidal"/>
  <statistic extent="5" center="0 0 0.3"/>
  <visual>
    <quality shadowsize="0" offsamples="0" numslices="8" numstacks="4" numquads="1"/>
    <map znear="0.002" zfar="3"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <default>
    <joint damping="{s.joint_damping_nms_per_rad}" armature="{s.armature_kgm2}"/>
    <geom solref="0.005 1"/>
  </default>
  <asset>{field_model.field_assets_xml(cfg.field)}</asset>
  <worldbody>
    {field_model.field_worldbody_xml(cfg.field)}
    {"".join(bodies)}
  </worldbody>
  <actuator>{"".join(actuators)}</actuator>
  <equality>{"".join(equalities)}</equality>
  <sensor>{"".join(sensors)}</sensor>
</mujoco>"""


def build_model(cfg: WorldConfig) -> mujoco.MjModel:
    assets = {field_model.CARPET_TEXTURE: field_model.carpet_texture_png(cfg.field)}
    return mujoco.MjModel.from_xml_string(world_xml(cfg), assets=assets)


def geom_labels(model: mujoco.MjModel) -> list[int]:
    """Segmentation class index of every geom, from its name."""
    out = []
    for g in range(model.ngeom):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        label = 0
        if name.startswith("r") and "_" in name and name.split("_", 1)[0][1:].isdigit():
            label = LABELS.index("robot")
        for k, cls in enumerate(LABELS[1:-1], start=1):
            if cls in name.split("_"):
                label = k
                break
        if name.startswith("net_"):
            label = 0
        out.append(label)
    return out
