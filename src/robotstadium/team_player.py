"""A player in a refereed match: the game-state layer and team roles above the role's automaton.

    received bytes -> GameStateTracker (GameController packets only) -> GameStateBehavior
                   -> TeamMessageReceiver (teammates)                -> striker / supporter
    INITIAL, SET: stand · READY: walk to the kick-off spot · PLAYING: the goalkeeper automaton, or
    the paper's field-player automaton (striker; alone when no teammate is heard), or a supporting
    position · penalised: stand still · FINISHED: stop.

The team player knows the game only from the packets it receives (never the referee object).
Its touch-line spots are set-up knowledge (team_setup.py): it starts on one, in the half-time
break it is carried to the one of the new half, and while penalised it stands on one, so its
self-locator is put there (it cannot sense being carried).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from robotstadium.behavior.avoid import AvoidConfig, Detour, avoid, detour
from robotstadium.behavior.goalkeeper_config import in_goal_area
from robotstadium.behavior.head_glance import GlanceConfig, HeadGlance
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.roles import ROLES
from robotstadium.behavior.set_piece import SetPieceConfig, at_spot, defender_spot, taker_spot
from robotstadium.behavior.walk_control import WalkControlConfig, walk_velocities
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.gamecontroller import relay
from robotstadium.gamecontroller.constants import ReturnMessage
from robotstadium.behavior.game_state import GameStateBehavior, GameStateLayerConfig, KickOffLayout, kick_off_positions
from robotstadium.gamecontroller.team_message import RoleIntent, TeamMessage, TeamMessageReceiver, encode_team_message
from robotstadium.gamecontroller.tracker import GameStateTracker, TrackerConfig
from robotstadium.motion.get_up import motion_for
from robotstadium.motion.keyframes import MOTIONS_DIR
from robotstadium.localization.post_triangulator import make_triangulator
from robotstadium.localization.robot_map import RobotMap
from robotstadium.player import Player, PlayerConfig
from robotstadium.player_settings import DEFAULT_PLAYER_SETTINGS, PlayerSettings
from robotstadium.representations import HeadRequest, MotionRequest, RobotPose, SensorFrame
from robotstadium.team_roles import (
    CAUTIOUS_WALK, NO_BALL_TIME_S, RoleClaim, RoleConfig, TeamTuning, choose_striker, claims_from_messages, support_target, team_ball, time_to_ball_s,
)
from robotstadium import team_setup
from robotstadium.geometry import wrap_rad

#: the supporter's own kick-off spot on the side it walks in from, so READY's walk is short
KICK_OFF_LAYOUT = KickOffLayout(supporter_own_m=(0.4, -0.9))


def get_up_available() -> bool:
    """Whether the get-up motions exist as data (a robot that cannot get up waits for removal)."""
    return all((MOTIONS_DIR / f"{motion_for(side)}.json").exists() for side in ("fallen_back", "fallen_front"))


@dataclass(frozen=True)
class TeamPlayerConfig:
    team_number: int
    player_number: int  # 1-based
    team_index: int  # 0 attacks the yellow goal (+x) in the first half, 1 the blue one
    players_per_team: int = 3
    team_message_interval_s: float = 0.5  # 24 bytes twice a second: 384 bit/s, far below 1 Mbit/s
    start_pose: tuple[float, float, float] | None = None  # field frame, known at set-up
    roles: RoleConfig = field(default_factory=RoleConfig)
    walk: WalkControlConfig = CAUTIOUS_WALK
    kick_off_layout: KickOffLayout = KICK_OFF_LAYOUT  # the spots themselves come from the field
    arrive_m: float = 0.12  # nearer than this (and heading within arrive_rad): stand
    arrive_rad: float = 0.25
    leave_m: float = 0.30  # a standing robot walks again only beyond this (no dithering)
    leave_rad: float = 0.6
    stop_below_mps: float = TeamTuning.stop_below_mps  # behavior.team's
    stop_below_radps: float = TeamTuning.stop_below_radps
    heading_deadband_rad: float = math.radians(10.0)  # walking to a spot, smaller errors are left alone
    spot_std_xy_m: float = 0.10  # how well the referee's hand puts a robot on its spot
    spot_std_theta_rad: float = 0.15
    set_piece: SetPieceConfig = field(default_factory=SetPieceConfig)
    avoid: AvoidConfig = field(default_factory=AvoidConfig)
    #: within this of the ball the striker contests it: an opponent near it is only not walked
    #: into (`contest_avoid`: a standstill just short of touching, no step aside)
    contest_ball_within_m: float = 0.5
    contest_avoid: AvoidConfig = field(default_factory=lambda: AvoidConfig(
        look_ahead_m=0.45, stop_m=0.22, corridor_half_width_m=0.2, side_step_mps=0.0))
    #: the supporter's spot moves this far sideways off a robot standing on it
    support_clearance_m: float = 0.5
    #: a ball in our goal area is the keeper's while it is up and heard: the field players wait
    #: outside (a striker and its own keeper at one ball were 5 of a match's 6 falls between
    #: teammates), and the keeper clears it without leaving it to them
    #: (entering and leaving the area at the keeper's own margins, GoalkeeperConfig.area_*_margin_m)
    keeper_owns_area: bool = True
    #: the striker waiting for the keeper's clearance stands this far in front of the goal area
    #: and this far towards the middle from the ball, off the clearance's line
    keeper_wait_front_m: float = 0.4
    keeper_wait_side_m: float = 0.8
    glance: GlanceConfig = field(default_factory=GlanceConfig)
    #: False: the paper's field player on every robot (no goalkeeper, no striker/supporter split),
    #: under the same game-state layer; the team a tournament plays the roles against
    roles_enabled: bool = True
    relay_gamecontroller_packets: bool = TeamTuning.relay_gamecontroller_packets  # behavior.team's
    #: no glance away while the ball is nearer than this (the striker is about to kick)
    glance_ball_beyond_m: float = 1.0

    @property
    def goalkeeper_number(self) -> int:
        return team_setup.goalkeeper_number(self.players_per_team)

    @property
    def kick_off_role(self) -> str:
        """The role whose kick-off spot this player takes in READY."""
        if self.player_number == self.goalkeeper_number:
            return "goalkeeper"
        first_field_player = self.goalkeeper_number + 1
        return "striker" if self.player_number == first_field_player else "supporter"


class TeamPlayer(Player):
    def __init__(self, config: TeamPlayerConfig, settings: PlayerSettings = DEFAULT_PLAYER_SETTINGS,
                 field: FieldConfig = DEFAULT_FIELD) -> None:
        self.team_config = config
        self.is_goalkeeper = config.roles_enabled and config.player_number == config.goalkeeper_number
        super().__init__(PlayerConfig(attack="yellow" if config.team_index == 0 else "blue", settings=settings),
                         field=field)
        c = config
        self.touch_line_spots = team_setup.touch_line_spots(self.field)
        reentry = team_setup.reentry_point(c.player_number, self.touch_line_spots)
        self.layer = GameStateBehavior(GameStateLayerConfig(
            role=c.kick_off_role, attack_positive_x_in_first_half=c.team_index == 0,
            kick_off_positions=kick_off_positions(self.field, c.kick_off_layout), reentry_pose=reentry))
        self.tracker = GameStateTracker(TrackerConfig(c.team_number, c.player_number))
        self.mates = TeamMessageReceiver(c.team_number, c.player_number, range(1, c.players_per_team + 1))
        self.role = "goalkeeper" if self.is_goalkeeper else ("striker" if c.kick_off_role == "striker" else "supporter")
        self.goalkeeper = None
        self.can_get_up = get_up_available()
        self.decision = None
        self._new_automata(0.0)
        self._next_message_s = 0.0
        self._relays: list[bytes] = []  # packets heard since the last tick, for the teammates
        self._sequence = 0
        self._my_id = 1_000_000  # the automata count their own request ids from 0
        self._last_sent: MotionRequest | None = None
        self._last_was_mine = False
        self._last_action: str | None = None
        self._standing_at: tuple[float, float] | None = None
        self._set_piece_ready = False  # our taker stands at the ball: tell the GameController
        self.robot_map = RobotMap("cyan" if c.team_index == 0 else "magenta")
        self.obstacles: tuple = ()
        self._walk_target: tuple[float, float] | None = None
        self._detour: Detour | None = None  # the robot we walk round on the way to a spot
        self._keepers_ball = False  # the ball lies in our goal area and the keeper plays it
        self._now_s = 0.0
        self._last_sent_s = 0.0
        self._settle_until_s = -math.inf  # no walk of the layer's own before a kick or a get-up has settled
        self.glance = HeadGlance(self.field, c.glance)
        if c.start_pose is not None:
            self._put_at(c.start_pose)

    def _new_automata(self, time_s: float) -> None:
        """Every return to play starts the role's automaton afresh (its memories are stale)."""
        walk = self.team_config.walk
        striker = replace(self.settings.role_config("field_player"), walk=walk)
        self.behavior = ROLES["field_player"].build(striker, self.field, make_triangulator(self.field, config=self.settings.localization.triangulation), time_s)
        if self.is_goalkeeper:
            keeper = self.settings.role_config("goalkeeper")
            keeper = replace(keeper, common=replace(keeper.common, walk=walk))
            if self.team_config.keeper_owns_area:
                keeper = replace(keeper, yield_to_teammate=False)  # they wait outside: nobody to yield to
            self.goalkeeper = ROLES["goalkeeper"].build(keeper, self.field, None, time_s)

    def _put_at(self, pose: tuple[float, float, float]) -> None:
        c = self.team_config
        self.self_locator.reset(RobotPose(*pose, c.spot_std_xy_m, c.spot_std_theta_rad, True))
        self.pose = self.self_locator.pose

    # --- the top layer -------------------------------------------------------------------------
    def decide(self, frame: SensorFrame, inputs: BehaviorInputs) -> MotionRequest:
        self._walk_target = None
        self._now_s = frame.time_s
        if inputs.motion.motion.startswith(("kick", "get_up")):
            settle_s = self.settings.role_config("field_player").settle_after_motion_s
            self._settle_until_s = frame.time_s + settle_s
        self._know_robots(frame.time_s, inputs)
        inputs = replace(inputs, robots=tuple((o.x_m, o.y_m, o.teammate) for o in self.obstacles))
        request = self._decide(frame, inputs)
        request = self._around_robots(inputs, request)
        return self._glance(frame.time_s, inputs, request)

    def _glance(self, t: float, inputs: BehaviorInputs, request: MotionRequest) -> MotionRequest:
        """The head to a landmark for a moment when the pose grows uncertain (not near the ball,
        not while the striker's automaton seeks goals or kicks, only walking or standing)."""
        decision = self.decision
        ball = inputs.ball
        far = not ball.valid or math.hypot(ball.x_m - inputs.pose.x_m, ball.y_m - inputs.pose.y_m) > self.team_config.glance_ball_beyond_m
        striking = self.goalkeeper is None and self.role == "striker" and decision is not None and decision.action == "play"
        allowed = (decision is not None and decision.action in ("play", "re_enter", "go_to_kickoff_position")
                   and request.kind in ("walk", "stand") and far and inputs.motion.fallen == "upright"
                   and (not striking or self.behavior.state == "E5"))
        head = self.glance.head(t, inputs.pose, allowed)
        return request if head is None else replace(request, head=head)

    def _know_robots(self, t: float, inputs: BehaviorInputs) -> None:
        """The world model's robots: those we see, and our teammates where they say they are."""
        self.robot_map.see(inputs.percepts, inputs.pose)
        told = {p: (m.pose_x_m, m.pose_y_m, t) for p, m in self.mates.heard_from(t).items() if m.pose_valid}
        self.obstacles = self.robot_map.obstacles(t, told)

    def _around_robots(self, inputs: BehaviorInputs, request: MotionRequest) -> MotionRequest:
        """Every walk bent round the robots we know of; near the ball an opponent is contested
        (the walk only stops short of touching it: walked into, it falls and the foul is ours),
        a teammate walked round (walked into, a fall for nothing)."""
        if request.kind != "walk":
            return request
        c = self.team_config
        target = self._walk_target
        ball = inputs.ball
        obstacles, contested = self.obstacles, ()
        if target is None and ball.valid:  # the automaton walks to the ball
            if math.hypot(ball.x_m - inputs.pose.x_m, ball.y_m - inputs.pose.y_m) < c.contest_ball_within_m:
                obstacles = tuple(o for o in self.obstacles if o.teammate)
                contested = tuple(o for o in self.obstacles if not o.teammate)
            target = (ball.x_m, ball.y_m)
        velocity = (request.vx_mps, request.vy_mps, request.vtheta_radps)
        bent, blocked = avoid(velocity, inputs.pose, [(o.x_m, o.y_m) for o in obstacles], target, c.avoid)
        if contested:
            bent, stopped = avoid(bent, inputs.pose, [(o.x_m, o.y_m) for o in contested], None, c.contest_avoid)
            blocked = blocked or stopped
        return replace(request, vx_mps=bent[0], vy_mps=bent[1], vtheta_radps=bent[2]) if blocked else request

    def _decide(self, frame: SensorFrame, inputs: BehaviorInputs) -> MotionRequest:
        t = frame.time_s
        for datagram in frame.received:
            if self.tracker.feed(datagram, t) and self.team_config.relay_gamecontroller_packets \
                    and self.team_config.players_per_team > 1:
                self._relays.append(relay.wrap(datagram))
        self.tracker.feed_many([p for p in map(relay.unwrap, frame.received) if p is not None], t)
        self.mates.feed_many(frame.received, t)
        game = self.tracker.state(t)
        self.decision = decision = self.layer.decide(game, t)
        attack = "yellow" if decision.attack_positive_x else "blue"
        inputs = replace(inputs, attack_colour=attack)
        if self.status.motion in ("falling", "fallen") and self.status.fallen == "upright":
            # Lifted upright by the referee while the engine still held the fall posture: the
            # engine only leaves it through a get-up, so it is restarted (as a picked-up Nao is).
            self.motion.reset(frame)
        if decision.action != self._last_action and decision.action in ("play", "re_enter"):
            self._new_automata(t)
        self._last_action = decision.action
        if decision.action == "stand_still":
            spot = team_setup.removal_spot(self.team_config.players_per_team, self.team_config.player_number,
                                           decision.attack_positive_x, self.touch_line_spots)
            self._put_at(spot)
            return self._mine(self._stand(head=HeadRequest("fixed")), gently=False)  # lifted off the field
        if decision.action == "stop":
            return self._mine(self._stand(head=HeadRequest("fixed")))
        if decision.state_name == "INITIAL" and not game.first_half:
            # the half-time break: the referee's hand carries us to our start spot of the new half
            spot = team_setup.start_spot(self.team_config.players_per_team, self.team_config.player_number,
                                         decision.attack_positive_x, self.touch_line_spots)
            self._put_at(spot)
            return self._mine(self._stand(head=HeadRequest("fixed")))
        if decision.action == "play":
            return self._play(t, inputs, decision)
        if inputs.motion.fallen != "upright":
            return self._mine(MotionRequest("get_up") if self.can_get_up else self._stand(), gently=False)
        if decision.action in ("go_to_kickoff_position", "re_enter") and decision.target is not None:
            target = decision.target
            request = self._go_to(inputs.pose, (target.x_m, target.y_m), target.theta_rad)
            if decision.action == "re_enter" and self._near(inputs.pose, (target.x_m, target.y_m), 0.3):
                self.layer.reentry_done(game)
            return self._mine(request)
        if decision.action == "set_piece_position":
            return self._mine(self._set_piece(t, inputs, decision))
        return self._mine(self._stand())

    def _set_piece(self, t: float, inputs: BehaviorInputs, decision) -> MotionRequest:
        """Sub-mode 1: our striker walks behind the ball; their robots near it walk out."""
        self._set_piece_ready = False
        ball = team_ball(inputs.ball, self.mates.heard_from(t), t, self.team_config.roles)
        pose = inputs.pose
        if not (ball.valid and pose.valid):
            return self._stand()
        attack, sp = decision.attack_positive_x, self.team_config.set_piece
        if decision.own_set_piece:
            if self.role != "striker":
                return self._stand()
            spot = taker_spot((ball.x_m, ball.y_m), attack, self.field, sp)
            self._set_piece_ready = at_spot((pose.x_m, pose.y_m, pose.theta_rad), spot, sp)
        else:
            spot = defender_spot((pose.x_m, pose.y_m), (ball.x_m, ball.y_m), attack, self.field, sp)
            if spot is None:
                return self._stand()
        return self._go_to(pose, spot[:2], spot[2])

    def _play(self, t: float, inputs: BehaviorInputs, decision) -> MotionRequest:
        heard = self.mates.heard_from(t)
        if self.goalkeeper is not None:
            return self._theirs(self.goalkeeper.step(inputs)[0])
        self.role = self._choose_role(t, inputs, heard)
        ball = team_ball(inputs.ball, heard, t, self.team_config.roles)
        self._keepers_ball = self._keeper_plays(t, ball, heard, decision.attack_positive_x)
        if self.role == "striker" and decision.may_play_ball and not self._keepers_ball:
            return self._theirs(self.behavior.step(inputs)[0])
        if inputs.motion.fallen != "upright":
            return self._mine(MotionRequest("get_up") if self.can_get_up else self._stand(), gently=False)
        if not decision.may_play_ball:
            return self._mine(self._stand())
        if not ball.valid:
            return self._mine(self._stand())
        own_goal_x = -self.field.half_length_m if decision.attack_positive_x else self.field.half_length_m
        if self._keepers_ball and self.role == "striker":
            x, y, heading = self._wait_for_keeper((ball.x_m, ball.y_m), own_goal_x)
            return self._mine(self._go_to(inputs.pose, (x, y), heading))
        x, y, heading = support_target((ball.x_m, ball.y_m), own_goal_x, self.team_config.roles)
        x, y = self._clear_of_robots(x, y)
        return self._mine(self._go_to(inputs.pose, (x, y), heading))

    def _keeper_plays(self, t: float, ball, heard: dict[int, TeamMessage], attack_positive_x: bool) -> bool:
        """Whether the ball is the keeper's: in our goal area (entering and leaving at the keeper's
        own margins) while the keeper is heard (within the last 2 s), up and in play."""
        c = self.team_config
        if not (c.keeper_owns_area and c.roles_enabled and ball.valid) or c.goalkeeper_number == 0:
            return False
        keeper = heard.get(c.goalkeeper_number)
        if keeper is None or keeper.fallen or not keeper.pose_valid or keeper.role != RoleIntent.GOALKEEPER:
            return False
        own = "blue" if attack_positive_x else "yellow"
        area = self.settings.role_config("goalkeeper")
        margin = area.area_exit_margin_m if self._keepers_ball else area.area_entry_margin_m
        return in_goal_area((ball.x_m, ball.y_m), self.field, own, margin)

    def _wait_for_keeper(self, ball_xy: tuple[float, float], own_goal_x: float) -> tuple[float, float, float]:
        """In front of our goal area, towards the middle from the ball (off the clearance's line), facing it."""
        c, f = self.team_config, self.field
        sign = 1.0 if own_goal_x < 0 else -1.0
        x = own_goal_x + sign * (f.goal_area_depth_m + c.keeper_wait_front_m)
        side = -1.0 if ball_xy[1] > 0 else 1.0
        y = max(-f.half_width_m + 0.3, min(f.half_width_m - 0.3, ball_xy[1] + side * c.keeper_wait_side_m))
        return x, y, math.atan2(ball_xy[1] - y, ball_xy[0] - x)

    def _clear_of_robots(self, x: float, y: float) -> tuple[float, float]:
        """A support spot with a robot on it moves sideways, to the side with more field."""
        clearance = self.team_config.support_clearance_m
        for o in self.obstacles:
            if math.hypot(o.x_m - x, o.y_m - y) < clearance:
                side = 1.0 if o.y_m <= y else -1.0
                y = max(-self.field.half_width_m + 0.2, min(self.field.half_width_m - 0.2, y + side * clearance))
        return x, y

    def _choose_role(self, t: float, inputs: BehaviorInputs, heard: dict[int, TeamMessage]) -> str:
        c = self.team_config
        others = claims_from_messages(heard, c.goalkeeper_number)
        if not others or not c.roles_enabled:
            return "striker"  # nobody heard: the paper's single player
        mine = RoleClaim(c.player_number, self._time_to_ball(t), self.role == "striker", inputs.motion.fallen != "upright")
        return "striker" if choose_striker(others + [mine], c.roles) == c.player_number else "supporter"

    def _time_to_ball(self, t: float) -> float:
        """From our own ball, or a teammate's when we do not see it (at the kick-off the ball lies
        below the striker's top camera, while the supporter sees it from behind)."""
        ball = team_ball(self.ball, self.mates.heard_from(t), t, self.team_config.roles)
        return time_to_ball_s(self.pose, ball, self.status.fallen == "upright", self.team_config.roles)

    # --- motion requests ---------------------------------------------------------------------------
    def _go_to(self, pose: RobotPose, target_xy: tuple[float, float], heading_rad: float) -> MotionRequest:
        """Walk to a spot (turn first, then straight, then the final heading); stand once there."""
        c = self.team_config
        if not pose.valid:
            return self._stand()
        self._walk_target = target_xy
        dx, dy = target_xy[0] - pose.x_m, target_xy[1] - pose.y_m
        cos, sin = math.cos(pose.theta_rad), math.sin(pose.theta_rad)
        rel = (cos * dx + sin * dy, -sin * dx + cos * dy)
        turn = wrap_rad(heading_rad - pose.theta_rad)
        moved = self._standing_at is not None and math.dist(self._standing_at, target_xy) > c.leave_m
        if self._standing_at is not None and not moved and math.hypot(*rel) < c.leave_m and abs(turn) < c.leave_rad:
            return self._stand(head=HeadRequest("sweep", pitch_rad=0.35))
        if math.hypot(*rel) < c.arrive_m and abs(turn) < c.arrive_rad:
            self._standing_at = target_xy
            return self._stand(head=HeadRequest("sweep", pitch_rad=0.35))
        self._standing_at = None
        w = c.walk
        self._detour = detour((pose.x_m, pose.y_m), target_xy, [(o.x_m, o.y_m) for o in self.obstacles], self._detour,
                              c.avoid, self.field.half_width_m)
        if self._detour is not None:  # aim beside the robot in the way, facing the aim
            ax, ay = self._detour.aim_xy[0] - pose.x_m, self._detour.aim_xy[1] - pose.y_m
            aim = (cos * ax + sin * ay, -sin * ax + cos * ay)
            vx, vy, vth = walk_velocities(aim, None, w)
            if abs(math.atan2(aim[1], aim[0])) < c.heading_deadband_rad:
                vth = 0.0
            return self._ramped_walk(vx, vy, vth)
        if math.hypot(*rel) > w.face_target_beyond_m:
            vx, vy, vth = walk_velocities(rel, None, w)  # turn to face the spot, then walk straight
            if abs(math.atan2(rel[1], rel[0])) < c.heading_deadband_rad:
                vth = 0.0  # the torso sways in yaw with every step: chasing the sway makes it worse
        elif math.hypot(*rel) > c.arrive_m:
            vx, vy, vth = walk_velocities(rel, 0.0, w)  # the last steps without turning
        else:  # on the spot: turn in place (sideways steps while turning topple the walk)
            vx, vy, vth = 0.0, 0.0, max(-w.max_vtheta_radps, min(w.max_vtheta_radps, w.turn_gain_per_s * turn))
        return self._ramped_walk(vx, vy, vth)

    def _ramped_walk(self, vx: float, vy: float, vth: float,
                     head: HeadRequest = HeadRequest("sweep", pitch_rad=0.3)) -> MotionRequest:
        """The layer's walks start, change speed and stop as gently as the automata's
        (kick_approach.walk), from whatever the engine walks now (an automaton's walk too), and wait
        for a kick or a get-up to settle: a full-rate turn from a standstill, or just after a kick,
        toppled the supporter with nobody near."""
        t, w = self._now_s, self.team_config.walk
        if t < self._settle_until_s:
            return self._stand(head=head)
        px, py, pth, pt = self._walking_at()
        linear, angular = w.accel_mps2 * (t - pt), w.angular_accel_radps2 * (t - pt)
        vx, vy = (min(max(v, p - linear), p + linear) for v, p in ((vx, px), (vy, py)))
        vth = min(max(vth, pth - angular), pth + angular)
        return MotionRequest("walk", vx_mps=vx, vy_mps=vy, vtheta_radps=vth, head=head)

    def _walking_at(self) -> tuple[float, float, float, float]:
        """(vx, vy, vtheta, time sent) of the walk last asked for (ours or an automaton's); zeros
        now after anything else."""
        last = self._last_sent
        if last is not None and last.kind == "walk":
            return last.vx_mps, last.vy_mps, last.vtheta_radps, self._last_sent_s
        return 0.0, 0.0, 0.0, self._now_s

    def _stop_gently(self, request: MotionRequest) -> MotionRequest:
        """A stand while still walking faster than `stop_below` becomes a walk slowing down."""
        vx, vy, vth, _ = self._walking_at()
        c = self.team_config
        if request.kind != "stand" or (math.hypot(vx, vy) <= c.stop_below_mps and abs(vth) <= c.stop_below_radps):
            return request
        return self._ramped_walk(0.0, 0.0, 0.0, head=request.head)

    def _near(self, pose: RobotPose, xy: tuple[float, float], radius_m: float) -> bool:
        return pose.valid and math.hypot(pose.x_m - xy[0], pose.y_m - xy[1]) < radius_m

    @staticmethod
    def _stand(head: HeadRequest = HeadRequest("sweep", pitch_rad=0.35)) -> MotionRequest:
        return MotionRequest("stand", head=head)

    def _mine(self, request: MotionRequest, gently: bool = True) -> MotionRequest:
        """Ids for the layer's own requests: a new id whenever the motion changes (the engine starts
        a request only on a new id); a walk keeps its id while its velocities change (it steers);
        a walk the engine reports finished is renewed, and so is a get-up that has ended with the
        robot still lying (the next attempt, as the automaton's E8 -> T12 -> E8). A stand stops the
        walk gently first."""
        if gently:
            request = self._stop_gently(request)
        last = self._last_sent
        same = (self._last_was_mine and last is not None and last.kind == request.kind
                and (request.kind == "walk" or last == replace(request, request_id=last.request_id)))
        answered = self.status.request_id == self._my_id
        renew = answered and ((request.kind == "walk" and self.status.done)
                              or (request.kind == "get_up" and self.status.motion == "fallen"))
        if not same or renew:
            self._my_id += 1
        request = replace(request, request_id=self._my_id)
        self._last_sent, self._last_was_mine, self._last_sent_s = request, True, self._now_s
        return request

    def _theirs(self, request: MotionRequest) -> MotionRequest:
        """An automaton's request, passed on; a get-up without its motion data becomes a wait."""
        if request.kind == "get_up" and not self.can_get_up:
            return self._mine(self._stand(), gently=False)  # lying: nothing to slow down
        self._last_sent, self._last_was_mine, self._last_sent_s = request, False, self._now_s
        return request

    # --- what the robot sends --------------------------------------------------------------------
    def outgoing(self, frame: SensorFrame) -> tuple[bytes, ...]:
        t = frame.time_s
        out = []
        due = self.tracker.return_packet_due(t, self._return_message(t))
        if due is not None:
            out.append(due)
        out.extend(self._relays)
        self._relays = []
        if t + 1e-9 >= self._next_message_s:
            self._next_message_s = t + self.team_config.team_message_interval_s
            self._sequence = (self._sequence + 1) % 256
            out.append(encode_team_message(self._message(t)))
        return tuple(out)

    def _return_message(self, t: float) -> int:
        """GOALKEEPER while we keep goal unflagged; READY_TO_EXECUTE while our taker is in place."""
        game = self.tracker.state(t)
        if self.is_goalkeeper and game.heard and not game.goalkeeper:
            return ReturnMessage.GOALKEEPER
        decision = self.decision
        if self._set_piece_ready and decision is not None and decision.action == "set_piece_position":
            return ReturnMessage.READY_TO_EXECUTE
        return ReturnMessage.ALIVE

    def _message(self, t: float) -> TeamMessage:
        pose, ball = self.pose, self.ball
        intent = {"goalkeeper": RoleIntent.GOALKEEPER, "striker": RoleIntent.STRIKER,
                  "supporter": RoleIntent.SUPPORTER}.get(self.role, RoleIntent.NONE)
        # removed from the field: no claim on the ball (a striker standing on the touch line
        # kept its role and its bonus, and its teammate stayed supporter while nobody played)
        removed = self.decision is not None and self.decision.action == "stand_still"
        if removed and intent != RoleIntent.GOALKEEPER:
            intent = RoleIntent.NONE
        return TeamMessage(
            team=self.team_config.team_number, player=self.team_config.player_number,
            pose_x_m=_clip(pose.x_m), pose_y_m=_clip(pose.y_m), pose_theta_rad=wrap_rad(_clip(pose.theta_rad)),
            pose_valid=pose.valid, ball_x_m=_clip(ball.x_m), ball_y_m=_clip(ball.y_m), ball_valid=ball.valid,
            ball_age_s=min(60.0, max(0.0, t - ball.last_seen_s)) if ball.valid else 60.0,
            role=intent, time_to_ball_s=NO_BALL_TIME_S if removed else self._time_to_ball(t),
            fallen=self.status.fallen != "upright", sequence=self._sequence,
        )


def _clip(v: float, limit: float = 9.9) -> float:
    return max(-limit, min(limit, float(v))) if math.isfinite(v) else 0.0


__all__ = ["TeamPlayer", "TeamPlayerConfig", "get_up_available"]
