"""The team player: the game state from packets (lost, mutilated, foreign), roles over team messages.

The player is driven through `TeamPlayer.decide` with SensorFrames carrying the datagrams and a
stub motion status, so the game-state layer is tested without physics (test_match runs it whole).
"""

from __future__ import annotations

import math
import random

import numpy as np
import pytest

from robotstadium import team_setup
from robotstadium.behavior.goalkeeper import GoalkeeperBehavior
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.gamecontroller.constants import GameState, Penalty
from robotstadium.gamecontroller.sender import MatchSetup, PacketBuilder
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import BallEstimate, MotionRequest, MotionStatus, RobotPose, SensorFrame
from robotstadium.team_player import TeamPlayer, TeamPlayerConfig
from robotstadium.gamecontroller.team_message import RoleIntent, TeamMessage, decode_team_message, encode_team_message
from robotstadium.team_roles import NO_BALL_TIME_S, RoleClaim, choose_striker

SETUP = MatchSetup(team_numbers=(11, 12))
UPRIGHT = MotionStatus(motion="stand", done=True)
# (from s, state, penalty of player 2 of team 11, the action the player must take)
SCRIPT = [
    (0.0, GameState.INITIAL, Penalty.NONE, "stand"),
    (3.0, GameState.READY, Penalty.NONE, "go_to_kickoff_position"),
    (9.0, GameState.SET, Penalty.NONE, "stand"),
    (12.0, GameState.PLAYING, Penalty.NONE, "play"),
    (18.0, GameState.PLAYING, Penalty.PICKUP_OR_INCAPABLE, "stand_still"),
    (24.0, GameState.PLAYING, Penalty.NONE, "re_enter"),
    (30.0, GameState.FINISHED, Penalty.NONE, "stop"),
]
END_S = 34.0


def _frame(t: float, received: tuple[bytes, ...] = ()) -> SensorFrame:
    z = np.zeros(3)
    return SensorFrame(t, STAND_POSE_RAD.copy(), np.array([0, 0, 9.81]), z, 0.0, 0.0, np.zeros(8), {}, received)


def _tick(player: TeamPlayer, t: float, received=(), pose=None, ball=None) -> MotionRequest:
    """One decision as Player.step would make it, with a stub motion status (no physics)."""
    player.status = UPRIGHT
    if pose is not None:
        player.pose = pose
    if ball is not None:
        player.ball = ball
    inputs = BehaviorInputs(t, None, player.pose, player.ball, player.status, player.config.attack)
    return player.decide(_frame(t, tuple(received)), inputs)


def _scripted(t: float):
    return [row for row in SCRIPT if row[0] <= t][-1]


def _packet(builder: PacketBuilder, t: float) -> bytes:
    _, state, penalty, _ = _scripted(t)
    penalties = {(0, 2): (penalty, 5)} if penalty != Penalty.NONE else {}
    return builder.build(state, kick_off_team=11, penalties=penalties)


def _garbage(rng: random.Random, good: bytes) -> bytes:
    """A packet the player must drop: cut, padded, wrong header/version, foreign, unknown state."""
    kind = rng.randrange(6)
    if kind == 0:
        return good[: rng.randrange(len(good))]
    if kind == 1:
        return good + bytes(rng.randrange(1, 40))
    if kind == 2:
        return bytes([good[0] ^ 0x20]) + good[1:]
    if kind == 3:
        return good[:4] + bytes([good[4] + 1]) + good[5:]
    if kind == 4:
        return PacketBuilder(MatchSetup(team_numbers=(7, 8))).build(GameState.FINISHED)
    return good[:9] + bytes([9]) + good[10:]  # state byte (offset 9) beyond FINISHED


def _player(**kw) -> TeamPlayer:
    return TeamPlayer(TeamPlayerConfig(team_number=11, player_number=2, team_index=0,
                                       start_pose=team_setup.start_spot(3, 2, True), **kw))


def test_game_states_followed_within_2_s_with_half_the_packets_lost_and_garbage_between():
    rng = random.Random(6)
    player, builder = _player(), PacketBuilder(SETUP)
    lost_in_a_row, lags, t = 0, [], 0.0
    kinds_seen = set()
    while t < END_S:
        received = []
        if abs(t / 0.5 - round(t / 0.5)) < 1e-6:  # the GameController sends twice a second
            packet = _packet(builder, t)
            lose = rng.random() < 0.5 and lost_in_a_row < 3  # never 2 s of silence: 4 lost in a row
            lost_in_a_row = lost_in_a_row + 1 if lose else 0
            if not lose:
                received.append(packet)
            received.insert(rng.randrange(len(received) + 1), _garbage(rng, packet))
        request = _tick(player, t, received)
        since, _, _, expected = _scripted(t)
        kinds_seen.add((player.decision.action, request.kind))
        if player.decision.action != expected:
            lags.append(t - since)
        t = round(t + 0.01, 2)
    assert max(lags) <= 2.0 + 1e-9
    assert ("go_to_kickoff_position", "walk") in kinds_seen  # READY walks in from the touch line
    assert ("stand_still", "stand") in kinds_seen and ("stop", "stand") in kinds_seen
    assert player.tracker.rejections  # the garbage was seen and dropped
    assert player.tracker.state(t).state == GameState.FINISHED


def test_garbage_alone_never_changes_the_game_state():
    rng = random.Random(7)
    player, builder = _player(), PacketBuilder(SETUP)
    good = builder.build(GameState.PLAYING, kick_off_team=11)
    _tick(player, 0.0, [good])
    before = player.tracker.state(0.0)
    for k in range(2000):
        _tick(player, 0.01 * (k + 1), [_garbage(rng, good), bytes(rng.randrange(256) for _ in range(rng.randrange(30)))])
        assert player.decision.action == "play"
    after = player.tracker.state(0.5)
    assert (after.state, after.penalty, after.first_half, after.own_kick_off) == \
        (before.state, before.penalty, before.first_half, before.own_kick_off)
    assert after.packet_number == before.packet_number  # nothing after the good packet was applied


def test_penalised_player_stands_on_the_removal_spot_in_its_belief():
    player, builder = _player(), PacketBuilder(SETUP)
    _tick(player, 0.0, [builder.build(GameState.PLAYING, kick_off_team=11)], pose=RobotPose(1.0, 1.0, 0.0, 0.1, 0.1, True))
    request = _tick(player, 0.5, [builder.build(GameState.PLAYING, kick_off_team=11,
                                                penalties={(0, 2): (Penalty.PICKUP_OR_INCAPABLE, 30)})])
    assert request.kind == "stand" and request.head.kind == "fixed"
    spot = team_setup.removal_spot(3, 2, attack_positive_x=True)
    pose = player.self_locator.pose
    assert math.hypot(pose.x_m - spot[0], pose.y_m - spot[1]) < 0.3
    assert abs(math.remainder(pose.theta_rad - spot[2], 2 * math.pi)) < 0.4
    # ... and claims no ball while removed: its teammate strikes
    player.role = "striker"
    player.ball = BallEstimate(spot[0], spot[1] + 0.5, 0.0, 0.0, 0.05, 0.4, True)  # beside its touch-line spot
    (message,) = [decode_team_message(d) for d in player.outgoing(_frame(1.0)) if d[:4] == b"RStm"]
    assert message.role == RoleIntent.NONE and message.time_to_ball_s == NO_BALL_TIME_S


def _pair_tick(a: TeamPlayer, b: TeamPlayer, t: float, packet: bytes, inbox: dict, state: dict) -> None:
    for me, other in ((a, b), (b, a)):
        _tick(me, t, [packet] + inbox.pop(me.team_config.player_number, []), state[me][0], state[me][1])
        sent = [d for d in me.outgoing(_frame(t)) if d[:4] == b"RStm"]
        inbox.setdefault(other.team_config.player_number, []).extend(sent)


@pytest.mark.parametrize("seed", range(8))
def test_two_field_players_hearing_each_other_agree_on_one_striker(seed):
    rng = np.random.default_rng(seed)
    a, b = (TeamPlayer(TeamPlayerConfig(team_number=11, player_number=n, team_index=0)) for n in (2, 3))
    builder = PacketBuilder(SETUP)
    ball = BallEstimate(*rng.uniform(-2.0, 2.0, 2), std_m=0.1, last_seen_s=0.0, valid=True)
    state = {p: (RobotPose(*rng.uniform(-2.5, 2.5, 2), rng.uniform(-3, 3), 0.1, 0.1, True), ball) for p in (a, b)}
    inbox: dict = {}
    roles = []
    for k in range(12):
        t = 0.5 * k
        _pair_tick(a, b, t, builder.build(GameState.PLAYING, kick_off_team=11), inbox, state)
        roles.append((a.role, b.role))
    assert all(sorted(r) == ["striker", "supporter"] for r in roles[2:])  # after one exchange
    assert len(set(roles[2:])) == 1  # and it does not flap while nothing changes


def test_a_field_player_who_hears_no_teammate_is_its_own_striker():
    player, builder = _player(), PacketBuilder(SETUP)
    ball = BallEstimate(2.0, 1.5, std_m=0.1, last_seen_s=0.0, valid=True)
    for k in range(5):
        _tick(player, 0.5 * k, [builder.build(GameState.PLAYING, kick_off_team=11)], RobotPose(-2.5, -1.5, 3.0, 0.1, 0.1, True), ball)
    assert player.role == "striker" and player.behavior.last_situation is not None  # the paper's automaton ran


def test_role_rule_hysteresis_and_falls():
    near, far = RoleClaim(2, 10.0, False, False), RoleClaim(3, 11.0, True, False)
    assert choose_striker([near, far]) == 3  # the striker keeps the role: 1 s is within the bonus
    assert choose_striker([RoleClaim(2, 5.0, False, False), far]) == 2  # 6 s faster takes it over
    assert choose_striker([RoleClaim(2, 1.0, True, True), RoleClaim(3, 50.0, False, False)]) == 3  # a fallen one never
    assert choose_striker([RoleClaim(3, 60.0, False, False), RoleClaim(2, 60.0, False, False)]) == 2  # tie: lower number


def test_goalkeeper_plays_its_own_automaton():
    keeper = TeamPlayer(TeamPlayerConfig(team_number=11, player_number=1, team_index=1,
                                         start_pose=team_setup.start_spot(3, 1, False)))
    assert isinstance(keeper.goalkeeper, GoalkeeperBehavior) and keeper.role == "goalkeeper"
    _tick(keeper, 0.0, [PacketBuilder(SETUP).build(GameState.PLAYING, kick_off_team=12)])
    assert keeper.goalkeeper.last_situation is not None and keeper.behavior.last_situation is None


def test_motion_request_ids_change_with_the_motion_and_get_up_falls_back_to_standing():
    player = _player()
    stand = player._mine(MotionRequest("stand"))
    walk = player._mine(MotionRequest("walk", vx_mps=0.1))
    steer = player._mine(MotionRequest("walk", vx_mps=0.05, vtheta_radps=0.2))
    assert stand.request_id != walk.request_id == steer.request_id  # the engine starts new ids only
    player.can_get_up = False
    assert player._theirs(MotionRequest("get_up", request_id=3)).kind == "stand"
    player.can_get_up = True
    assert player._theirs(MotionRequest("get_up", request_id=3)).kind == "get_up"


def test_a_get_up_that_ended_with_the_robot_still_lying_is_asked_for_again_with_a_new_id():
    player = _player()
    first = player._mine(MotionRequest("get_up"), gently=False)
    player.status = MotionStatus(motion="get_up_back", done=False, fallen="fallen_back", request_id=first.request_id)
    assert player._mine(MotionRequest("get_up"), gently=False).request_id == first.request_id  # getting up: go on
    player.status = MotionStatus(motion="fallen", done=False, fallen="fallen_back", request_id=first.request_id)
    again = player._mine(MotionRequest("get_up"), gently=False)
    assert again.kind == "get_up" and again.request_id != first.request_id  # the next attempt


@pytest.mark.parametrize("players", [1, 2, 3])
def test_touch_line_spots_are_in_the_own_half_and_the_removal_spot_outside_the_field(players):
    field = TeamPlayer(TeamPlayerConfig(11, 1, 0)).field
    for attack_positive_x in (True, False):
        own = -1.0 if attack_positive_x else 1.0
        for n in range(1, players + 1):
            start, removal = team_setup.start_spot(players, n, attack_positive_x), team_setup.removal_spot(players, n, attack_positive_x)
            assert start[0] * own > 0 and removal[0] * own > 0
            assert field.inside_field(start[0], start[1]) and not field.inside_field(removal[0], removal[1])
            assert field.inside_carpet(removal[0], removal[1])
    with pytest.raises(ValueError):
        team_setup.start_spot(4, 1, True)


def _walked(player, pose, target, heading, seconds=3.0, dt=0.02):
    """The layer's request to go to `target` after walking there for `seconds` (its walks ramp up)."""
    for _ in range(int(seconds / dt)):
        player._now_s += dt
        request = player._mine(player._go_to(pose, target, heading))
    return request


def test_walking_to_a_spot_turns_first_then_walks_straight_then_turns_on_the_spot():
    player = _player()
    behind = _walked(player, RobotPose(0.0, 0.0, math.pi, 0.1, 0.1, True), (2.0, 0.0), 0.0)
    assert behind.kind == "walk" and behind.vx_mps == 0.0 and behind.vy_mps == 0.0 and behind.vtheta_radps != 0.0
    ahead = _walked(player, RobotPose(0.0, 0.0, 0.05, 0.1, 0.1, True), (2.0, 0.0), 0.0)
    assert ahead.vx_mps > 0.1 and ahead.vtheta_radps == 0.0  # small errors are left to the walk
    on_spot = _walked(player, RobotPose(2.0, 0.0, 1.0, 0.1, 0.1, True), (2.0, 0.0), 0.0)
    assert on_spot.vx_mps == on_spot.vy_mps == 0.0 and on_spot.vtheta_radps < 0.0
    there = player._go_to(RobotPose(2.05, 0.0, 0.1, 0.1, 0.1, True), (2.0, 0.0), 0.0)
    assert there.kind == "stand"
    assert player._go_to(RobotPose(2.2, 0.0, 0.1, 0.1, 0.1, True), (2.0, 0.0), 0.0).kind == "stand"  # no dithering
    assert player._go_to(RobotPose(0.0, 0.0, 0.0), (2.0, 0.0), 0.0).kind == "stand"  # lost: look around


def test_a_walk_to_a_spot_turns_early_round_a_robot_on_the_line_and_walks_straight_once_past():
    from robotstadium.localization.robot_map import RobotObstacle
    player = _player()
    player.obstacles = (RobotObstacle(1.0, 0.0, False, "seen", 0.0),)
    facing = RobotPose(0.0, 0.0, 0.0, 0.1, 0.1, True)
    round_it = _walked(player, facing, (2.0, 0.0), 0.0)
    assert round_it.vtheta_radps < 0.0  # turns right, 1 m before the robot (keep right)
    past = _walked(player, RobotPose(1.3, -0.5, 0.0, 0.1, 0.1, True), (2.0, 0.0), 0.0)
    assert player._detour is None and past.vtheta_radps >= 0.0  # beside it: straight for the spot


def test_the_layers_walks_ramp_up_from_a_standstill_and_wait_for_a_kick_to_settle():
    player, w = _player(), TeamPlayerConfig(11, 2, 0).walk
    pose = RobotPose(0.0, 0.0, math.pi, 0.1, 0.1, True)  # the spot behind: a turn at the full rate is wanted
    speeds = []
    for _ in range(40):
        player._now_s += 0.02
        speeds.append(player._mine(player._go_to(pose, (2.0, 0.0), 0.0)).vtheta_radps)
    assert speeds[0] == 0.0 and abs(speeds[-1]) == w.max_vtheta_radps
    assert all(abs(b - a) <= w.angular_accel_radps2 * 0.02 + 1e-9 for a, b in zip(speeds, speeds[1:]))
    player._settle_until_s = player._now_s + 1.0  # a kick has just ended
    assert player._mine(player._go_to(pose, (2.0, 0.0), 0.0)).kind == "stand"
    player._now_s += 1.01
    assert player._mine(player._go_to(pose, (2.0, 0.0), 0.0)).vtheta_radps == 0.0  # from a standstill again


def test_a_robot_lifted_upright_from_its_fall_posture_gets_its_motion_back():
    player = _player()
    player.status = MotionStatus(motion="fallen", done=False, fallen="upright")
    inputs = BehaviorInputs(0.0, None, player.pose, player.ball, player.status)
    player.decide(_frame(0.0), inputs)
    assert player.motion.motion == "stand"


def test_a_stand_while_walking_fast_slows_the_walk_down_first():
    player, w = _player(), TeamPlayerConfig(11, 2, 0).walk
    pose = RobotPose(0.0, 0.0, 0.0, 0.1, 0.1, True)  # facing the spot 2 m ahead: full speed wanted
    for _ in range(60):
        player._now_s += 0.02
        walking = player._mine(player._go_to(pose, (2.0, 0.0), 0.0))
    assert walking.kind == "walk" and walking.vx_mps > 0.1
    speeds = []
    for _ in range(60):  # now a stand is wanted (SET, say)
        player._now_s += 0.02
        request = player._mine(MotionRequest("stand"))
        speeds.append(request.vx_mps if request.kind == "walk" else None)
    slowing = [v for v in speeds if v is not None]
    assert slowing and speeds[-1] is None  # slowed down, then stood
    assert all(b < a and a - b <= w.accel_mps2 * 0.02 + 1e-9 for a, b in zip([walking.vx_mps] + slowing, slowing))
    assert speeds.index(None) == len(slowing)  # no walk again once standing
    assert request.request_id != walking.request_id


def test_in_the_half_time_break_the_player_knows_it_is_carried_to_its_start_spot_of_the_new_half():
    player = _player()
    first = (player.self_locator.pose.x_m, player.self_locator.pose.y_m)
    assert first == pytest.approx(team_setup.start_spot(3, 2, True)[:2], abs=0.05)
    second_half = PacketBuilder(SETUP).build(GameState.INITIAL, first_half=False)
    request = _tick(player, 100.0, [second_half])
    pose = player.self_locator.pose
    assert request.kind == "stand" and (pose.x_m, pose.y_m) == pytest.approx(team_setup.start_spot(3, 2, False)[:2], abs=0.05)
    assert pose.x_m > 0  # team 0 defends the +x half after the swap


def _keeper_message(fallen: bool = False) -> bytes:
    return encode_team_message(TeamMessage(
        team=11, player=1, pose_x_m=-2.6, pose_y_m=0.0, pose_theta_rad=0.0, pose_valid=True, ball_x_m=-2.7,
        ball_y_m=0.3, ball_valid=True, ball_age_s=0.0, role=RoleIntent.GOALKEEPER, time_to_ball_s=1.0,
        fallen=fallen, sequence=1))


def test_a_ball_in_our_goal_area_is_left_to_the_keeper_while_it_is_up():
    builder = PacketBuilder(SETUP)
    pose, ball = RobotPose(-1.5, 0.5, math.pi, 0.1, 0.1, True), BallEstimate(-2.7, 0.3, 0.0, 0.0, 0.05, 0.0, True)
    player = _player()
    for k in range(10):
        _tick(player, 0.1 * k, [builder.build(GameState.PLAYING, kick_off_team=11), _keeper_message()], pose=pose, ball=ball)
    assert player.role == "striker" and player._keepers_ball
    wait = player._walk_target
    assert wait is not None and abs(wait[0] - (-3.0 + 0.6 + 0.4)) < 1e-6 and wait[1] < 0.3 - 0.5  # off the clearance's line
    assert player.goalkeeper is None and player.team_config.keeper_owns_area
    keeper = TeamPlayer(TeamPlayerConfig(team_number=11, player_number=1, team_index=0))
    assert keeper.goalkeeper.config.yield_to_teammate is False  # nobody waits for it to yield
    fallen = _player()
    for k in range(10):
        _tick(fallen, 0.1 * k, [builder.build(GameState.PLAYING, kick_off_team=11), _keeper_message(fallen=True)], pose=pose, ball=ball)
    assert not fallen._keepers_ball  # a fallen keeper: the striker plays the ball
