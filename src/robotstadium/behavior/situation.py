"""The field player's working memory and its view of the moment (`Situation`), rebuilt each tick.

`observe` is the only place where percepts enter the behavior: it remembers posts and ball
sightings, then derives the robot-relative and field positions that the guards and actions use,
from the robot's own estimates only (percepts, world model, odometry).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from robotstadium.behavior.geometry import Point, carry_point, carry_pose, field_to_robot, robot_to_field
from robotstadium.behavior.inputs import BehaviorInputs, RememberedPost
from robotstadium.behavior.field_player_config import FieldPlayerConfig
from robotstadium.localization.camera_geometry import in_image, point_to_pixel
from robotstadium.geometry import wrap_rad
from robotstadium.representations import (BallPercept, GoalPostPercept, HeadRequest, MotionStatus, Odometry,
                                          RobotPose)


@dataclass
class BehaviorMemory:
    """What a behavior carries from tick to tick: the one mutable object, owned by the behavior."""

    posts: dict[str, RememberedPost] = field(default_factory=dict)
    #: a post of the attacked goal whose side neither the crossbar nor a second post told: a robot
    #: standing in the goal mouth sees each post alone, cut by the image's top and bottom
    sideless_post: RememberedPost | None = None
    located: RobotPose | None = None  # E2's fix ...
    located_odometry: Odometry = field(default_factory=Odometry)  # ... and the odometry of then
    located_source: str = "none"  # "triangulation" | "world_model" | "none"
    heading_correction_rad: float = 0.0  # E6: from the first post's sighting
    ball_seen_s: float = -math.inf
    ball_seen_rel: Point | None = None
    ball_seen_odometry: Odometry = field(default_factory=Odometry)
    #: since when the ball has been missing from images it should have been in (None: not missed)
    ball_missed_since_s: float | None = None
    last_head: HeadRequest = field(default_factory=HeadRequest)
    #: does the player deliver the bottom camera when asked? None until known
    bottom_camera_ok: bool | None = None
    bottom_asked_since_s: float | None = None
    request_id: int = 0
    phase: str = ""
    phase_started_s: float = 0.0
    attempts: int = 0  # consecutive T1 or T4 in the current search
    sweep_target: int = 0  # the pass is over when the motion's sweep_index reaches this
    pass_started_s: float = 0.0
    turn_rad: float = 0.0  # the search turn in progress
    step_out_target: tuple[float, float, float] = (0.0, 0.0, 0.0)  # E1: a few steps for another view
    kick_style: str = "forward"
    kick_foot: str = "right"
    kick_side_sign: float = 0.0  # side kick: +1 the kick goes to the robot's left, -1 right
    positioned_since_s: float | None = None
    settled: bool = False  # standing still inside the kick tolerances
    settled_s: float = 0.0  # since when (the end of the last step, or the stand asked for)
    fine_request_id: int = -1  # the walk_to request of the last fine step
    fine_plan_ball: Point | None = None  # the ball (robot frame) that step was planned on ...
    fine_plan_odometry: Odometry = field(default_factory=Odometry)  # ... at this odometry
    fine_target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    fine_started_s: float = 0.0
    no_walk_until_s: float = -math.inf  # settling after a kick or a get-up
    walk_command: tuple[float, float, float] | None = None  # the last velocity walk sent ...
    walk_command_s: float = 0.0  # ... when, ...
    walk_request_id: int = -1  # ... and under which request id
    sent_request_id: int = -1  # the id and kind of the last request sent to the motion
    sent_kind: str = ""
    plan_ball: Point | None = None  # the ball position the current approach is built on
    #: E5 built a new plan on a ball estimated more than replan_distance_m from the last plan's
    #: ball: seen to move while walking, or found elsewhere after a search (a kick starts afresh)
    replans: int = 0
    paper_leg: tuple[str, float, float] | None = None  # the paper's walk: the leg being walked ...
    paper_leg_request_id: int = -1  # ... under this request id
    approach_goal: Point | None = None  # E5's walk_to: the field point it was sent to ...
    approach_request_id: int = -1  # ... under this request id, ...
    approach_turn_first: bool = False  # ... turning on the spot before it walks there

    def new_request(self) -> int:
        self.request_id += 1
        return self.request_id

    def start_phase(self, phase: str, time_s: float) -> None:
        self.phase, self.phase_started_s = phase, time_s
        self.new_request()


@dataclass(frozen=True)
class Situation:
    time_s: float
    state: str
    time_in_state_s: float
    phase_time_s: float
    motion: MotionStatus
    attack_colour: str
    pose: RobotPose | None  # best own pose (heading corrected), None before any localisation
    ball_rel: Point | None  # robot frame
    ball_field: Point | None
    ball_age_s: float  # since the ball was last seen, inf if never
    #: how long the ball has been absent from every image that should have shown it (0: not missed)
    ball_missed_s: float
    ball_velocity_mps: tuple[float, float]  # field frame, from the ball filter; (0, 0) without one
    ball_percept: BallPercept | None  # seen in this tick's frame
    ball_camera: str | None
    frame_arrived: bool
    frame_time_s: float | None  # when this tick's image was taken
    posts_seen: tuple[GoalPostPercept, ...]  # of the attacked goal, in this tick's frame
    robots: tuple[tuple[float, float, bool], ...] = ()  # BehaviorInputs.robots

    @property
    def fallen(self) -> bool:
        return self.motion.fallen in ("fallen_front", "fallen_back")

    def motion_finished(self, request_id: int) -> bool:
        return self.motion.request_id == request_id and self.motion.done


def _remember_posts(inputs: BehaviorInputs, memory: BehaviorMemory, config: FieldPlayerConfig) -> None:
    now = inputs.time_s
    # Forget old posts, and those of the other goal (the teams change ends at half-time).
    for side in [s for s, p in memory.posts.items()
                 if now - p.time_s > config.post_memory_s or p.colour != inputs.attack_colour]:
        del memory.posts[side]
    if inputs.percepts is None:
        return
    odometry = inputs.motion.odometry
    posts = [p for p in inputs.percepts.posts if p.colour == inputs.attack_colour]
    unknown = sorted((p for p in posts if p.side == "unknown"), key=lambda p: p.bearing_rad)
    labelled: list[tuple[str, GoalPostPercept]] = [(p.side, p) for p in posts if p.side != "unknown"]
    if len(unknown) == 2 and unknown[1].bearing_rad - unknown[0].bearing_rad > config.min_post_separation_rad:
        # Two posts of one goal in one image: the one more to the left (larger bearing) is left.
        labelled += [("right", unknown[0]), ("left", unknown[1])]
    elif len(unknown) == 1 and len(memory.posts) == 1:
        known_side, known = next(iter(memory.posts.items()))
        gap = wrap_rad(unknown[0].bearing_rad - _bearing_now(known, odometry))
        if abs(gap) > config.min_post_separation_rad:
            side = "left" if gap > 0 else "right"
            if side != known_side:
                labelled.append((side, unknown[0]))
    elif len(unknown) == 1 and not memory.posts:
        # Two sideless posts seen one after the other: the one more to the left is left.
        earlier = memory.sideless_post
        if earlier is not None and now - earlier.time_s <= config.post_memory_s:
            gap = wrap_rad(unknown[0].bearing_rad - _bearing_now(earlier, odometry))
            if abs(gap) > config.min_post_separation_rad:
                side, other = ("left", "right") if gap > 0 else ("right", "left")
                labelled.append((side, unknown[0]))
                memory.posts[other] = replace(earlier, side=other)
                memory.sideless_post = None
        if not labelled:  # the first of the two, or the same one again: keep the latest sighting
            p = unknown[0]
            memory.sideless_post = RememberedPost("unknown", p.colour, p.bearing_rad, p.distance_m, p.head_yaw_rad,
                                                  p.head_pitch_rad, odometry, now)
    for goal in inputs.percepts.goals:  # both posts in one image: perception has told them apart
        if goal.colour == inputs.attack_colour:
            labelled += [("left", goal.left), ("right", goal.right)]
    for side, p in labelled:
        memory.posts[side] = RememberedPost(side, p.colour, p.bearing_rad, p.distance_m, p.head_yaw_rad,
                                            p.head_pitch_rad, odometry, now)


def _bearing_now(post: RememberedPost, odometry: Odometry) -> float:
    """A remembered post's bearing carried to now by the odometry's turn (the robot turns in place)."""
    return post.bearing_rad + post.odometry.theta_rad - odometry.theta_rad


def should_show_ball(view, ball_rel: Point, config: FieldPlayerConfig) -> bool:
    """Would an image taken with this camera pose show a ball lying at ball_rel? Well inside
    the image (not cut by its edge), near enough to be detected for sure, and in front: beside
    or behind the robot its own shoulder and arm hide a near ball from a head turned to it."""
    distance = math.hypot(*ball_rel)
    if not config.ball_missed_min_m <= distance <= config.ball_missed_max_m:
        return False
    if abs(math.atan2(ball_rel[1], ball_rel[0])) > config.ball_missed_max_bearing_rad:
        return False
    pixel = point_to_pixel(view, (ball_rel[0], ball_rel[1], config.ball_radius_m))
    return in_image(view, pixel, config.ball_missed_margin_px)


def _note_missed_ball(inputs: BehaviorInputs, memory: BehaviorMemory, percept: BallPercept | None,
                      expected_rel: Point | None, config: FieldPlayerConfig) -> None:
    """A ball taken away (the paper's moved ball) is noticed by its absence where it should be:
    far sooner than by waiting for its memory to age."""
    if percept is not None:
        memory.ball_missed_since_s = None
        return
    if inputs.percepts is None:
        return  # no new image this tick: nothing learnt either way
    view = inputs.percepts.view
    if view is None or expected_rel is None or not should_show_ball(view, expected_rel, config):
        memory.ball_missed_since_s = None
    elif memory.ball_missed_since_s is None:
        memory.ball_missed_since_s = inputs.time_s


def _filter_pose(inputs: BehaviorInputs, config: FieldPlayerConfig) -> RobotPose | None:
    """The world model's pose, when the behavior acts on it (pose_source "filter") and it has one."""
    return inputs.pose if inputs.pose.valid and config.pose_source == "filter" else None


def _own_pose(inputs: BehaviorInputs, memory: BehaviorMemory, config: FieldPlayerConfig) -> RobotPose | None:
    if _filter_pose(inputs, config) is not None:
        pose = inputs.pose
    elif memory.located is not None:
        pose = carry_pose(memory.located, memory.located_odometry, inputs.motion.odometry)
    else:
        return None
    if memory.heading_correction_rad:
        pose = RobotPose(pose.x_m, pose.y_m, pose.theta_rad + memory.heading_correction_rad,
                         pose.std_xy_m, pose.std_theta_rad, pose.valid)
    return pose


def observe(inputs: BehaviorInputs, memory: BehaviorMemory, state: str, entered_at_s: float,
            config: FieldPlayerConfig) -> Situation:
    _remember_posts(inputs, memory, config)
    odometry = inputs.motion.odometry
    percept = inputs.percepts.ball if inputs.percepts is not None else None
    if inputs.percepts is not None and inputs.percepts.camera == "CameraBottom":
        memory.bottom_camera_ok = True
    if percept is not None:
        memory.ball_seen_s = inputs.time_s
        memory.ball_seen_rel = (percept.x_m, percept.y_m)
        memory.ball_seen_odometry = odometry
    pose = _own_pose(inputs, memory, config)
    filter_pose = _filter_pose(inputs, config)
    estimate = inputs.ball
    carried_age_s = inputs.time_s - memory.ball_seen_s
    if percept is not None:
        ball_rel: Point | None = (percept.x_m, percept.y_m)
    elif memory.ball_seen_rel is not None and carried_age_s < config.ball_carry_s:
        # A recent sighting moved by odometry beats the estimate seen through the pose's noise.
        ball_rel = carry_point(memory.ball_seen_rel, memory.ball_seen_odometry, odometry)
    elif estimate.valid and filter_pose is not None:
        ball_rel = field_to_robot(filter_pose, estimate.x_m, estimate.y_m)
    elif memory.ball_seen_rel is not None:
        ball_rel = carry_point(memory.ball_seen_rel, memory.ball_seen_odometry, odometry)
    else:
        ball_rel = None
    # The filter's field position is only as good as the world model's pose it was made with;
    # without that pose, the ball goes into the field through the behavior's own pose, so that
    # ball and robot are always in one consistent frame.
    if estimate.valid and filter_pose is not None:
        ball_field: Point | None = (estimate.x_m, estimate.y_m)
    elif pose is not None and ball_rel is not None:
        ball_field = robot_to_field(pose, *ball_rel)
    else:
        ball_field = None
    _note_missed_ball(inputs, memory, percept, ball_rel, config)
    last_seen = max(memory.ball_seen_s, estimate.last_seen_s if estimate.valid else -math.inf)
    posts = tuple(p for p in inputs.percepts.posts if p.colour == inputs.attack_colour) if inputs.percepts else ()
    return Situation(
        time_s=inputs.time_s, state=state, time_in_state_s=inputs.time_s - entered_at_s,
        phase_time_s=inputs.time_s - memory.phase_started_s, motion=inputs.motion,
        attack_colour=inputs.attack_colour, pose=pose, ball_rel=ball_rel, ball_field=ball_field,
        ball_age_s=inputs.time_s - last_seen, ball_percept=percept,
        ball_missed_s=0.0 if memory.ball_missed_since_s is None else inputs.time_s - memory.ball_missed_since_s,
        ball_velocity_mps=(estimate.vx_mps, estimate.vy_mps) if estimate.valid else (0.0, 0.0),
        ball_camera=inputs.percepts.camera if percept is not None else None,
        frame_arrived=inputs.percepts is not None,
        frame_time_s=inputs.percepts.time_s if inputs.percepts is not None else None, posts_seen=posts,
        robots=inputs.robots,
    )
