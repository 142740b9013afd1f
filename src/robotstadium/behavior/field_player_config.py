"""Every threshold of the field player's guards and actions, in one typed configuration.

Values marked *(choice)* are the project's own where the paper is silent (SPEC: keep them in
configuration, not scattered in code). Where the project departs from what the paper does, a
switch names the mechanism and offers both: the paper's setting and ours (the default), so that
`paper-strict` (builtin_players.py) can play the paper's way and an ablation can measure each.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Literal

from robotstadium import nao
from robotstadium.field import DEFAULT_FIELD
from robotstadium.behavior.departures import PAPER_SETTINGS
from robotstadium.behavior.walk_control import WalkControlConfig
from robotstadium.motion.kicks import RIGHT_KICK_GEOMETRY, KickGeometry

DEG = math.pi / 180.0


@dataclass(frozen=True)
class KickSpots:
    """Where the ball must lie for each right-foot kick, and where it goes (the left kicks mirror
    it): the motion's own measurement, configurable as motion.kicks."""

    forward: KickGeometry = field(default_factory=lambda: RIGHT_KICK_GEOMETRY["forward"])
    side: KickGeometry = field(default_factory=lambda: RIGHT_KICK_GEOMETRY["side"])


SearchEvents = Literal["per_image", "per_sweep"]
BallSearch = Literal["paper", "near_first"]
PoseSource = Literal["filter", "triangulation"]


@dataclass(frozen=True)
class FieldPlayerConfig:
    # --- the paper's mechanisms, or ours ---------------------------------------------------
    #: T1 and T4: "per_image", the paper's (after each image, "a second image must be captured
    #: by means of a sweep"); "per_sweep" (ours): after a whole pass of the neck, one event each
    search_events: SearchEvents = "per_sweep"
    #: E1 turns the body by goal_search_turn_rad after a pass without both posts (ours; the paper
    #: only sweeps the head, which sees no goal behind the robot: beyond +-143 deg)
    goal_search_body_turn: bool = True
    #: E1 walks goal_search_step_out_m towards the centre every goal_search_step_out_every passes
    #: (ours; the paper has no such step)
    goal_search_step_out: bool = True
    #: E3's sweep. "paper": the optical axis 45 deg down (V.B.2), and 30 deg more elevation for
    #: the next pass (V.A.5), i.e. 15 deg down: the bottom camera (tilted 40 deg) at head pitch 5
    #: and -25 deg, inside the neck's -38.5..29.5 (the top camera could look 29.5 deg down at most).
    #: "near_first" (ours): the top camera 15 deg down, then as far down as the neck goes (29.5)
    ball_search: BallSearch = "near_first"
    paper_ball_axis_down_rad: float = 45.0 * DEG
    paper_ball_elevation_step_rad: float = 30.0 * DEG
    #: what the behavior acts on: "triangulation", the paper's (E2's fix, carried by odometry
    #: until the next E2), or "filter" (ours: the particle filter over posts and beacons, E2's fix
    #: seeding it and standing in while it has no pose)
    pose_source: PoseSource = "filter"
    # --- head sweeps (E1, E3) --------------------------------------------------------------
    #: sweep positions in one pass of the neck (motion.head_control: -120..120 deg in 40 deg steps)
    sweep_positions_per_pass: int = 7
    sweep_pass_timeout_s: float = 6.0  # a pass that reports no progress counts as done *(choice)*
    goal_sweep_pitch_rad: float = 0.0  # the paper: optical axis horizontal to find the posts
    goal_search_turn_rad: float = 40.0 * DEG  # E1: turn in place after a sweep without the goal
    #: every this many sweeps without both posts, walk this far towards the field's centre instead
    #: of turning *(choice)*: from some places the two posts never appear apart
    goal_search_step_out_every: int = 4
    goal_search_step_out_m: float = 0.6
    post_memory_s: float = 30.0  # remembered posts older than this are forgotten *(choice)*
    #: two posts of unknown side this far apart in bearing are told apart by their order
    min_post_separation_rad: float = 4.0 * DEG
    turn_timeout_s: float = 8.0
    # The motion's sweep adds the paper's 30 deg of elevation on every second pass by itself, as
    # far as the neck goes (29.5 deg down: 0.5-2.6 m). The first pass looks 15 deg down: 0.7 m to
    # the horizon. Level (pitch 0) it saw only beyond 1.6 m, and a ball put down near the robot,
    # the one it can reach soonest, waited for the second pass *(choice)*.
    ball_sweep_pitch_rad: float = 15.0 * DEG
    #: E3 entered with a ball seen this recently (during E1's sweep, say): the head looks where
    #: it was for at most ball_recall_look_s before sweeping, instead of a 1.5-2 s pass *(choice)*
    ball_recall_s: float = 5.0
    ball_recall_look_s: float = 0.6
    #: E3: after this many failed passes (both elevations) turn in place, looking at the feet
    ball_passes_before_turn: int = 2
    ball_search_turn_rad: float = 180.0 * DEG  # *(choice)*: a pass covers about +-140 deg
    feet_look_pitch_rad: float = 0.3  # bottom camera during the search turn: sees 0.1-0.6 m
    # --- localisation (E2) -----------------------------------------------------------------
    localize_timeout_s: float = 1.0  # then go on with the world model's pose, however poor
    # --- ball (E3, E4, E5, E6) -------------------------------------------------------------
    ball_close_m: float = 0.35  # E4: T7 below, T6 above
    ball_at_feet_m: float = 0.35  # E5: T9 below ...
    #: ... with the ball in front, within this bearing: a ball passed on the way round it (a
    #: detour from the goal side) is beside or behind the robot, not at its feet, and E6 took
    #: 10-17 s of side steps from there
    ball_at_feet_bearing_rad: float = 60.0 * DEG
    ball_lost_s: float = 3.0  # no sighting for this long: T8 *(choice)*
    #: a ball absent this long from every image that should have shown it is lost (T8): it was
    #: taken away. Only within these distances and this far inside the image *(choice)*
    ball_missed_lost_s: float = 0.6
    ball_missed_min_m: float = 0.1
    ball_missed_max_m: float = 3.0
    ball_missed_margin_px: float = 10.0
    #: beyond this bearing the body may hide the ball: a ball 0.35 m beside the robot, seen past
    #: its shoulder, was otherwise lost over and over (T8, search, E6 again)
    ball_missed_max_bearing_rad: float = 60.0 * DEG
    ball_radius_m: float = DEFAULT_FIELD.ball.radius_m  # the ball's centre is this high
    ball_carry_s: float = 1.0  # a sighting this recent, carried by odometry, is the ball's position
    replan_distance_m: float = 0.15  # the ball moved this far from the plan: replan
    #: faster than this the ball rolls: E5 plans behind where it will come to rest *(choice)*
    ball_rolling_mps: float = 0.25
    replan_arrived_m: float = 0.05  # the plan's end reached without T9: replan from the ball now
    inconsistent_m: float = 0.15  # ... and still this much beyond T9's distance: walk at the ball
    bottom_camera_below_m: float = 0.7  # track the ball with the bottom camera nearer than this
    camera_switch_timeout_s: float = 1.0  # asked for the bottom camera this long in vain: top only
    #: near the feet the ball is hardest to see (below the top camera's view): lost only later
    ball_near_feet_m: float = 0.5
    ball_lost_near_feet_s: float = 6.0
    image_width_px: int = nao.CAMERA_WIDTH_PX
    image_height_px: int = nao.CAMERA_HEIGHT_PX
    # --- approach and kick stance (E5, E6) -------------------------------------------------
    approach_behind_m: float = 0.25  # E5 walks to this far behind the ball, on the kick line ...
    #: ... through a point that leads it onto the line: this fraction of its distance farther
    #: behind, at most this much *(choice)*
    approach_lead_fraction: float = 0.4
    approach_lead_max_m: float = 0.6
    #: E5's walk: "walk_to", the point behind the ball sent to the walk as a target (re-sent when
    #: it moves by approach_retarget_m), which steers each step on odometry; "velocity", steered
    #: every tick with velocities, whose turn the walk integrates into a heading goal of its own
    #: (at the walk's 60 deg/s the heading swung +-35 deg around the path) *(choice)*
    approach_walk: Literal["walk_to", "velocity"] = "walk_to"
    approach_retarget_m: float = 0.08
    #: nearer the point than this with more than this turn left, turn on the spot first *(choice)*
    turn_first_within_m: float = 0.5
    turn_first_rad: float = 60.0 * DEG
    detour_radius_m: float = 0.35  # pass the ball at this distance when on its goal side
    #: E5 passing the ball on a detour is no T9, unless it comes nearer than this (then E6 takes
    #: over: a detour that cut closer walked into the ball and fell) *(choice)*
    detour_pass_m: float = 0.25
    #: where the ball must lie for each kick, and how precisely, is the motion's (motion.kicks);
    #: T10 wants it within this fraction of the kick's own tolerance
    kick_tolerance_scale: float = 1.0
    kick_heading_tolerance_rad: float = 7.0 * DEG  # 3 m away: 0.37 m off, inside the posts
    #: a ball farther than this from the kick's aim cannot score with one kick (the forward kick
    #: rolls 3.6-3.7 m, motion-bench) ...
    kick_reach_m: float = 3.3
    #: ... and is kicked towards the goal within this heading, then followed and kicked again
    far_kick_heading_tolerance_rad: float = 20.0 * DEG
    positioned_hold_s: float = 0.2  # inside the tolerances this long: T10
    #: T10 also wants the ball seen this recently: a ball carried by odometry alone may have been
    #: taken away (the paper's moved ball), and a kick at its old spot kicks the air
    kick_sighting_within_s: float = 0.5
    #: the paper has the side kick (V.A.4); off by default (ours): in stadium trials both side
    #: kicks after a walk toppled the robot at the end of the kick (standing still they did not);
    #: the forward kick never did
    side_kick_enabled: bool = False
    side_kick_window_rad: float = 20.0 * DEG  # goal direction within 90 +- this: side kick
    fine_position_within_m: float = 0.2  # nearer the stance: walk_to steps from the ball percept ...
    #: E6's first walk_to step is asked for while still walking (no stop to judge first)
    step_while_walking: bool = True
    fine_exit_factor: float = 2.0  # ... until the ball is this many times farther off the spot
    #: after a step has ended the ball is judged off the spot (another step) only this much later:
    #: at once, the walk's last sway put it 1-2 cm off and 3 cm steps followed each other for 6 s
    fine_judge_after_s: float = 0.3
    fine_step_timeout_s: float = 8.0  # a walk_to step not done by then: stand and judge again
    fine_replan_m: float = 0.08  # the ball this far from where the step plan expects it (beyond the sway): replan
    post_look_s: float = 0.8  # E6: look for the first post this long before stepping
    max_post_correction_rad: float = 15.0 * DEG  # larger: the sighting is not that post
    # --- kick and get-up (E7, E8) ----------------------------------------------------------
    kick_timeout_s: float = 8.0
    settle_after_motion_s: float = 1.0  # no walking this long after a kick or a get-up
    kick_retry_s: float = 0.5  # a refused kick is asked again after this
    get_up_timeout_s: float = 15.0
    # --- engine ----------------------------------------------------------------------------
    #: E2 and E4 decide at once: several events may fire in one tick, at most this many
    max_events_per_tick: int = 4
    walk: WalkControlConfig = field(default_factory=WalkControlConfig)
    #: the kicks' ball spots, as the motion measured them (the configuration tree keeps them in
    #: motion.kicks and hands them in here)
    kicks: KickSpots = field(default_factory=KickSpots)


DEFAULT_FIELD_PLAYER = FieldPlayerConfig()


def paper_rules(config: FieldPlayerConfig, keys: tuple[str, ...] | None = None) -> FieldPlayerConfig:
    """`config` with the paper's setting of every switch (or of those in `keys`): departures.py.
    The get-up has none: the model cannot stand up from the back, the paper's way."""
    chosen = PAPER_SETTINGS if keys is None else {k: PAPER_SETTINGS[k] for k in keys}
    top = {k: v for k, v in chosen.items() if not k.startswith("walk.")}
    walk = {k.removeprefix("walk."): v for k, v in chosen.items() if k.startswith("walk.")}
    return replace(config, walk=replace(config.walk, **walk), **top)
