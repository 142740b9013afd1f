"""E5 plans behind where a rolling ball will rest; a ball too far to score is kicked with a looser aim."""

from __future__ import annotations

import math

from robotstadium.behavior import kick_plan
from robotstadium.behavior.field_player_actions import ball_rest_point
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER as C
from robotstadium.behavior.situation import Situation
from robotstadium.field import DEFAULT_FIELD
from robotstadium.representations import MotionStatus, RobotPose


def _situation(ball_field, velocity=(0.0, 0.0)) -> Situation:
    return Situation(time_s=1.0, state="E5", time_in_state_s=0.5, phase_time_s=0.5, motion=MotionStatus("walk", False),
                     attack_colour="yellow", pose=RobotPose(0.0, 0.0, 0.0), ball_rel=ball_field,
                     ball_field=ball_field, ball_age_s=0.0, ball_missed_s=0.0, ball_velocity_mps=velocity,
                     ball_percept=None, ball_camera=None, frame_arrived=True, frame_time_s=1.0, posts_seen=())


def test_a_ball_at_rest_is_planned_where_it_lies_a_rolling_one_where_it_stops():
    assert ball_rest_point(_situation((1.0, 0.5)), C, DEFAULT_FIELD) == (1.0, 0.5)
    assert ball_rest_point(_situation((1.0, 0.5), (0.1, 0.0)), C, DEFAULT_FIELD) == (1.0, 0.5)  # filter noise
    x, y = ball_rest_point(_situation((0.0, 0.0), (0.84, 0.0)), C, DEFAULT_FIELD)
    assert math.isclose(x, 0.84**2 / (2 * DEFAULT_FIELD.ball.rolling_deceleration_mps2)) and y == 0.0
    # it rests on the field at most (a ball rolling out is thrown in by the referee)
    far = ball_rest_point(_situation((2.5, 0.0), (0.0, 3.0)), C, DEFAULT_FIELD)
    assert far == (2.5, DEFAULT_FIELD.half_width_m)


def test_the_aim_is_loose_only_for_a_ball_one_kick_cannot_score():
    near = kick_plan.heading_tolerance_rad(_situation((1.5, 0.0)), C, DEFAULT_FIELD)
    far = kick_plan.heading_tolerance_rad(_situation((-2.0, 0.0)), C, DEFAULT_FIELD)
    assert near == C.kick_heading_tolerance_rad < far == C.far_kick_heading_tolerance_rad
    assert kick_plan.heading_tolerance_rad(_situation(None), C, DEFAULT_FIELD) == C.kick_heading_tolerance_rad
