"""The goalkeeper: its table (goalkeeper_table.py) run by the shared tick.

It stays in its goal area, stands on the line between the ball and its goal centre, side-steps
to block a shot (a fast ball whose path crosses the goal mouth, from the ball filter's velocity)
and clears a ball that lies in its area with a kick towards the opponents' goal, unless a teammate
is nearer the ball (it plays it; the keeper guards).

Same split as the field player's: a guard (`decide`) returns (event, cause) or None; an action
(`act`) returns the MotionRequest. Sweeps, ball tracking, the kick stance and the get-up are the
field player's own routines, called with the keeper's common configuration. There is no dive in
the motion set: a block is the fastest side-step.
"""

from __future__ import annotations

import math

from robotstadium.behavior import head, kick_plan
from robotstadium.behavior.field_player_actions import LEVEL_HEAD
from robotstadium.behavior.field_player_guards import (ball_cause, ball_seen_in_state, fallen_cause, pass_done,
                                                       stood_up_cause)
from robotstadium.behavior.geometry import field_to_robot
from robotstadium.behavior.goalkeeper_config import (DEFAULT_GOALKEEPER, GoalkeeperConfig, field_sign, guard_spot,
                                                     in_goal_area, own_colour, predict_crossing,
                                                     spot_clear_of_robots, teammate_nearer_ball)
from robotstadium.behavior.goalkeeper_table import GOALKEEPER_TABLE
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.kick_approach import kick_request, step_to_kick, walk
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.behavior.table_behavior import Fired, TableBehavior
from robotstadium.behavior.walk_control import walk_velocities
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.representations import MotionRequest, RobotPose


# --- guards --------------------------------------------------------------------------------------
def shot_on_goal(s: Situation, c: GoalkeeperConfig, field: FieldConfig) -> dict | None:
    """The ball rolls fast towards the goal mouth and will get there soon: the cause, else None."""
    if s.ball_field is None or s.ball_age_s > c.common.ball_lost_s:
        return None
    own = own_colour(s.attack_colour)
    vx, vy = s.ball_velocity_mps
    if -vx * field_sign(own) < c.shot_speed_mps:
        return None
    crossing = predict_crossing(s.ball_field, (vx, vy), field.goal_x_m(own), c)
    if crossing is None:
        return None
    y_m, time_s = crossing
    if abs(y_m) > field.post_centre_y_m + c.shot_margin_m or time_s > c.shot_horizon_s:
        return None
    return {"ball_speed_mps": round(math.hypot(vx, vy), 3), "cross_y_m": round(y_m, 3), "cross_in_s": round(time_s, 3)}


def _leave_g1(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> Fired | None:
    if ball_seen_in_state(s):
        return "K2", ball_cause(s)
    if pass_done(s, m, c.common):
        return "K1", {"sweep_index": s.motion.sweep_index}
    return None


def _leave_guard_or_clear(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> Fired | None:
    """G2 (guard) and G4 (clear) share their exits: the ball lost, a shot, the ball in or out of the area."""
    own = own_colour(s.attack_colour)
    if s.ball_rel is None or s.ball_age_s > c.ball_lost_s:
        return "K3", ball_cause(s)
    shot = shot_on_goal(s, c, field)
    if shot:
        return "K4", shot
    inside = s.ball_field is not None and in_goal_area(s.ball_field, field, own, c.area_entry_margin_m)
    if s.state == "G2" and inside and not _teammate_plays(s, c, 0.0):
        return "K6", ball_cause(s)
    if s.state == "G4" and m.phase != "kick" and _teammate_plays(s, c, c.yield_margin_m):
        return "K7", {**ball_cause(s), "reason": "teammate_nearer"}
    if s.state == "G4" and s.ball_field is not None and not in_goal_area(s.ball_field, field, own,
                                                                         c.area_exit_margin_m):
        return "K7", {**ball_cause(s), "reason": "out_of_area"}
    if s.state == "G4" and m.phase == "kick" and s.motion_finished(m.request_id) and s.phase_time_s > 0.05:
        return "K7", {**ball_cause(s), "reason": "kicked", "foot": m.kick_foot}
    return None


def _teammate_plays(s: Situation, c: GoalkeeperConfig, margin_m: float) -> bool:
    """A teammate nearer the ball (by `margin_m`) plays it: the keeper guards instead of clearing."""
    if not c.yield_to_teammate or s.ball_field is None or s.pose is None:
        return False
    return teammate_nearer_ball(s.ball_field, (s.pose.x_m, s.pose.y_m), s.robots, margin_m)


def _leave_g3(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> Fired | None:
    speed = math.hypot(*s.ball_velocity_mps)
    if speed < c.stopped_speed_mps or s.time_in_state_s > c.block_timeout_s or not shot_on_goal(s, c, field):
        return "K5", {**ball_cause(s), "ball_speed_mps": round(speed, 3)}
    return None


def _leave_g5(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> Fired | None:
    cause = stood_up_cause(s, m, c.common)
    return ("K9", cause) if cause else None


#: state -> the guard that decides when to leave it (a fall is checked above all of them)
GUARDS = {"G1": _leave_g1, "G2": _leave_guard_or_clear, "G3": _leave_g3, "G4": _leave_guard_or_clear,
          "G5": _leave_g5}


def decide(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> Fired | None:
    cause = fallen_cause(s, m, c.common, getting_up=s.state == "G5")
    if cause:
        return "K8", cause
    return GUARDS[s.state](s, m, c, field)


# --- entry and actions ---------------------------------------------------------------------------
def enter(state: str, event: str | None, s: Situation, m: BehaviorMemory, c: GoalkeeperConfig) -> None:
    if state == "G1" and event == "K1":  # the motion's sweep goes on with its next pass
        m.sweep_target += c.common.sweep_positions_per_pass
        m.pass_started_s = s.time_s
        return
    m.start_phase({"G1": "sweep", "G2": "guard", "G3": "block", "G4": "approach", "G5": "get_up"}[state], s.time_s)
    if state == "G1":
        m.sweep_target, m.pass_started_s = c.common.sweep_positions_per_pass, s.time_s
    elif state == "G2":
        m.settled = False
    elif state == "G4":
        m.kick_style, m.kick_side_sign, m.positioned_since_s, m.settled = "forward", 0.0, None, False
        m.fine_request_id = -1
        m.kick_foot = kick_plan.choose_foot("forward", 0.0, s.ball_rel)


def _walk_to(s: Situation, spot: tuple[float, float], face: float, c: GoalkeeperConfig, look, m) -> MotionRequest:
    """To the spot without turning, then a turn in place to `face` (sideways steps while turning
    topple the walk); once standing there, only a spot or a ball moved beyond the hysteresis
    starts the walk again (a start from a standstill is the walk's riskiest moment)."""
    target = field_to_robot(s.pose, *spot)
    distance = math.hypot(*target)
    if m.settled and distance < c.reposition_beyond_m and abs(face) < c.reface_beyond_rad:
        return MotionRequest("stand", head=look, request_id=m.request_id)
    if distance < c.position_deadband_m and abs(face) < c.face_ball_deadband_rad:
        m.settled = True
        return MotionRequest("stand", head=look, request_id=m.request_id)
    m.settled = False
    w = c.common.walk
    if distance > w.face_target_beyond_m:
        vx, vy, vth = walk_velocities(target, None, w)  # far: face the spot and walk forwards
    elif distance > c.position_deadband_m:
        vx, vy, vth = walk_velocities(target, 0.0, w)  # near: step there, keeping the heading
        vth = 0.0
    else:
        vx, vy = 0.0, 0.0
        vth = max(-w.max_vtheta_radps, min(w.max_vtheta_radps, w.turn_gain_per_s * face))
    previous = m.walk_command if m.walk_command is not None and m.walk_request_id == m.request_id else (0.0, 0.0, 0.0)
    if distance <= w.face_target_beyond_m:  # the walk ramps: one motion has stopped before the other starts
        if vth != 0.0 and math.hypot(*previous[:2]) > 1e-9:
            vth = 0.0
        elif previous[2] != 0.0 and math.hypot(vx, vy) > 0.0:
            vx = vy = 0.0
    return walk(s, m, vx, vy, vth, look, w)


def _act_g1(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> MotionRequest:
    own = own_colour(s.attack_colour)
    sweep = head.sweep(c.common.ball_sweep_pitch_rad)
    if s.pose is not None and not in_goal_area((s.pose.x_m, s.pose.y_m), field, own, 0.0):
        return _walk_to(s, guard_spot(None, field, own, c), 0.0, c, sweep, m)  # back into the area
    return MotionRequest("stand", head=sweep, request_id=m.request_id)


def _act_g2(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig, look) -> MotionRequest:
    face = math.atan2(s.ball_rel[1], s.ball_rel[0])
    own = own_colour(s.attack_colour)
    spot = spot_clear_of_robots(guard_spot(s.ball_field, field, own, c), s.robots, field, own, c)
    return _walk_to(s, spot, face, c, look, m)


def _act_g3(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig, look) -> MotionRequest:
    # Side-step to where the ball will cross the keeper's own line (no dive in the motion set).
    crossing = predict_crossing(s.ball_field, s.ball_velocity_mps, s.pose.x_m, c)
    if crossing is None:
        return MotionRequest("stand", head=look, request_id=m.request_id)
    y_max = field.post_centre_y_m
    lateral = field_to_robot(s.pose, s.pose.x_m, min(max(crossing[0], -y_max), y_max))[1]
    vy = max(-c.block_vy_mps, min(c.block_vy_mps, c.common.walk.position_gain_per_s * 3.0 * lateral))
    return walk(s, m, 0.0, vy, 0.0, look, c.common.walk)


def _act_g4(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig, look) -> MotionRequest:
    # Step to the ball and kick it towards the opponents' goal, away from one's own.
    cc = c.common
    if m.phase == "approach" and kick_plan.positioned(s, m, cc, field) is not None:
        m.start_phase("kick", s.time_s)
    if m.phase == "kick":
        return kick_request(s, m, cc)
    return step_to_kick(s, m, cc, field)


def _act_g5(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> MotionRequest:
    return MotionRequest("get_up", head=LEVEL_HEAD, request_id=m.request_id)


def _following_ball(action):
    """G2-G4 keep the ball in view, and stand while the pose or the ball is unknown."""

    def act_state(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> MotionRequest:
        look = head.follow_ball(s, m, c.common)
        if s.pose is None or s.ball_rel is None:
            return MotionRequest("stand", head=look, request_id=m.request_id)
        return action(s, m, c, field, look)

    return act_state


#: state -> the action that gives its MotionRequest
ACTIONS = {"G1": _act_g1, "G2": _following_ball(_act_g2), "G3": _following_ball(_act_g3),
           "G4": _following_ball(_act_g4), "G5": _act_g5}


def act(s: Situation, m: BehaviorMemory, c: GoalkeeperConfig, field: FieldConfig) -> MotionRequest:
    return ACTIONS[s.state](s, m, c, field)


class GoalkeeperBehavior(TableBehavior):
    """`step(inputs) -> (MotionRequest, fired_events)`, one call per control tick."""

    act_first = frozenset({"K1", "K8"})

    def __init__(self, config: GoalkeeperConfig = DEFAULT_GOALKEEPER, field: FieldConfig = DEFAULT_FIELD,
                 start_time_s: float = 0.0) -> None:
        super().__init__(GOALKEEPER_TABLE, config.common, config.common.max_events_per_tick, BehaviorMemory(),
                         start_time_s)
        self.config = config
        self.field = field

    def on_start(self, inputs: BehaviorInputs) -> None:
        if self.config.assume_start_on_guard_spot and not inputs.pose.valid:
            # The game places the keeper in its goal: until the world model has a pose, that is it.
            own = own_colour(inputs.attack_colour)
            x, y = guard_spot(None, self.field, own, self.config)
            facing = 0.0 if own == "blue" else math.pi
            self.memory.located = RobotPose(x, y, facing, 0.3, 0.2, True)
            self.memory.located_odometry = inputs.motion.odometry
            self.memory.located_source = "assumed_start"

    def decide(self, s: Situation) -> Fired | None:
        return decide(s, self.memory, self.config, self.field)

    def enter(self, state: str, event: str | None, s: Situation) -> None:
        enter(state, event, s, self.memory, self.config)

    def act(self, s: Situation, inputs: BehaviorInputs) -> MotionRequest:
        return act(s, self.memory, self.config, self.field)
