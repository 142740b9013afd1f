"""Capture-point step adjustment: where a swing foot lands after a shove, and when."""

from __future__ import annotations

import math

import pytest

from robotstadium.motion import footsteps as fs
from dataclasses import replace

import numpy as np

from robotstadium.motion.step_adjust import CaptureError, StepAdjustConfig, adjusted_landing, com_shift
from robotstadium.tools.motion_bench_push_survival import PushSurvivalConfig

CONFIG = StepAdjustConfig()
SUPPORT = fs.Pose2D(0.0, -0.05, 0.0)  # the right foot carries, the left swings
NOMINAL = fs.Pose2D(0.09, 0.05, 0.0)


def test_small_errors_leave_the_landing_alone():
    error = CaptureError(0.5 * CONFIG.dead_band_forward_m, 0.5 * CONFIG.dead_band_side_m)
    assert adjusted_landing(NOMINAL, SUPPORT, "left", error, CONFIG) == NOMINAL


def test_a_shove_towards_the_swing_side_widens_the_step_within_reach():
    land = adjusted_landing(NOMINAL, SUPPORT, "left", CaptureError(0.0, 0.05), CONFIG)
    assert land.y_m == pytest.approx(NOMINAL.y_m + CONFIG.gain * (0.05 - CONFIG.dead_band_side_m))
    far = adjusted_landing(NOMINAL, SUPPORT, "left", CaptureError(0.0, 1.0), CONFIG)
    assert far.y_m - SUPPORT.y_m == pytest.approx(0.10 + CONFIG.max_outward_m)


def test_the_swing_foot_never_crosses_the_support_foot():
    land = adjusted_landing(NOMINAL, SUPPORT, "left", CaptureError(0.0, -1.0), CONFIG)
    assert land.y_m - SUPPORT.y_m == pytest.approx(CONFIG.min_width_m)
    right = adjusted_landing(fs.Pose2D(0.09, -0.05), fs.Pose2D(0.0, 0.05), "right", CaptureError(0.0, 1.0), CONFIG)
    assert 0.05 - right.y_m == pytest.approx(CONFIG.min_width_m)


def test_a_shove_backwards_shortens_the_step_in_the_support_foots_axes():
    turned = fs.Pose2D(0.0, 0.0, math.pi / 2)
    nominal = turned.compose(fs.Pose2D(0.09, 0.10))
    land = adjusted_landing(nominal, turned, "left", CaptureError(-0.2, 0.0), CONFIG)
    rel = land.relative_to(turned)
    assert rel.x_m == pytest.approx(0.09 - CONFIG.max_backward_m)
    assert rel.y_m == pytest.approx(0.10)


def test_the_centre_of_mass_moves_against_a_sideways_error_beyond_the_band_within_its_limit():
    shifting = replace(CONFIG, com_shift_gain=1.0)
    assert np.all(com_shift(CaptureError(0.0, 0.5 * CONFIG.dead_band_side_m), 0.0, shifting) == 0.0)
    left = com_shift(CaptureError(0.0, CONFIG.dead_band_side_m + 0.01), 0.0, shifting)
    assert left == pytest.approx([0.0, -0.01])  # the body rolls to the left: the hips go right
    far = com_shift(CaptureError(0.0, 1.0), math.pi / 2, shifting)  # facing +y, the robot's left is -x
    assert far == pytest.approx([shifting.com_shift_max_m, 0.0], abs=1e-12)
    assert np.all(com_shift(CaptureError(0.0, 1.0), 0.0, replace(CONFIG, com_shift_gain=0.0)) == 0.0)


@pytest.mark.parametrize("field,value", [("walking_impulse_ns", math.nan), ("standing_impulse_ns", -1.0),
                                         ("walking_impulse_ns", math.inf), ("standing_impulse_ns", 0.0)])
def test_push_bench_impulses_must_be_finite_and_positive(field, value):
    with pytest.raises(ValueError, match=field):
        PushSurvivalConfig(**{field: value})
