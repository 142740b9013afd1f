"""The compiled model matches the published Nao (SPEC section 3) and the field (section 2)."""

import math

import mujoco
import numpy as np
import pytest

from robotstadium import nao
from robotstadium.field import DEFAULT_FIELD
from robotstadium.stadium.simulation import Simulation, StadiumConfig


@pytest.fixture(scope="module")
def sim():
    return Simulation(StadiumConfig())


def _joint(sim, name):
    return mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_JOINT, f"r0_{name}")


def test_model_compiles_with_21_motors_and_the_slaved_hip(sim):
    m = sim.model
    assert m.nu == 21
    hinges = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(m.njnt) if m.jnt_type[j] == 3]
    assert len(hinges) == 22 and "r0_RHipYawPitch" in hinges
    assert m.neq == 1


@pytest.mark.parametrize("name", nao.JOINT_NAMES)
def test_joint_limits_match_spec_within_2_percent(sim, name):
    spec = nao.JOINTS[name]
    lo, hi = sim.model.jnt_range[_joint(sim, name)]
    span = spec.upper_rad - spec.lower_rad
    assert abs(lo - spec.lower_rad) <= 0.02 * span and abs(hi - spec.upper_rad) <= 0.02 * span
    axis = sim.model.jnt_axis[_joint(sim, name)]
    assert np.allclose(axis, np.array(spec.axis) / np.linalg.norm(spec.axis), atol=1e-6)


def test_spec_limits_in_degrees_for_a_few_joints():
    # literal values from SPEC section 3, independent of nao.py's table
    assert math.degrees(nao.JOINTS["HeadPitch"].lower_rad) == pytest.approx(-38.5)
    assert math.degrees(nao.JOINTS["LKneePitch"].upper_rad) == pytest.approx(121.04)
    assert math.degrees(nao.JOINTS["RHipRoll"].lower_rad) == pytest.approx(-45.29)


def test_total_mass_matches_spec_within_2_percent(sim):
    bodies = sim._robot_bodies[0]
    total = float(sum(sim.model.body_mass[b] for b in bodies))
    assert total == pytest.approx(4.88, rel=0.02)


def test_torque_limits_follow_spec(sim):
    m = sim.model
    a = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "r0_LKneePitch")
    assert m.actuator_forcerange[a][1] == pytest.approx(7.8, rel=0.05)
    a = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "r0_LHipRoll")
    assert m.actuator_forcerange[a][1] == pytest.approx(12.0, rel=0.05)


def test_field_objects_have_their_real_sizes(sim):
    m = sim.model
    ball = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "orange_ball")
    assert m.geom_size[ball][0] == pytest.approx(0.0325)
    assert m.body_mass[m.geom_bodyid[ball]] == pytest.approx(0.055)
    post = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "yellow_post_left")
    assert m.geom_size[post][0] == pytest.approx(0.05)
    assert abs(m.geom_pos[post][1]) == pytest.approx(0.80)
    carpet = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "green_carpet")
    assert tuple(m.geom_size[carpet][:2]) == pytest.approx((3.7, 2.7))
    assert DEFAULT_FIELD.beacons()["beacon_left"][:2] == (0.0, 2.4)


def test_standing_camera_height_from_the_model(sim):
    sim.reset(0, joint_angles_rad=nao.clamp_to_limits(np.zeros(nao.JOINT_COUNT)))
    cam = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_CAMERA, "r0_CameraTop")
    assert sim.data.cam_xpos[cam][2] == pytest.approx(0.527, abs=0.01)
