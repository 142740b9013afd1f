"""Set pieces and the return messages 3 and 4, as the team player lives them (no physics)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from robotstadium import team_setup
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.set_piece import SetPieceConfig, at_spot, defender_spot, taker_spot
from robotstadium.gamecontroller.codec import decode_return_data
from robotstadium.gamecontroller.constants import RETURN_HEADER, GameState, ReturnMessage, SecondaryState
from robotstadium.gamecontroller.sender import MatchSetup, PacketBuilder
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import BallEstimate, MotionStatus, RobotPose, SensorFrame
from robotstadium.team_player import TeamPlayer, TeamPlayerConfig

SETUP = MatchSetup(team_numbers=(11, 12))
BALL = BallEstimate(0.5, 1.7, std_m=0.05, last_seen_s=0.0, valid=True)


def _frame(t: float, received: tuple[bytes, ...] = ()) -> SensorFrame:
    z = np.zeros(3)
    return SensorFrame(t, STAND_POSE_RAD.copy(), np.array([0, 0, 9.81]), z, 0.0, 0.0, np.zeros(8), {}, received)


def _tick(player: TeamPlayer, t: float, received=(), pose=None):
    player.status = MotionStatus(motion="stand", done=True)
    if pose is not None:
        player.pose = pose
    player.ball = BallEstimate(BALL.x_m, BALL.y_m, std_m=0.05, last_seen_s=t, valid=True)
    inputs = BehaviorInputs(t, None, player.pose, player.ball, player.status, player.config.attack)
    return player.decide(_frame(t, tuple(received)), inputs)


def _returns(player: TeamPlayer, t: float) -> list[int]:
    return [decode_return_data(d).message for d in player.outgoing(SimpleNamespace(time_s=t)) if d[:4] == RETURN_HEADER]


def _throw_in(builder: PacketBuilder, team: int, mode: int, **kw) -> bytes:
    return builder.build(GameState.PLAYING, kick_off_team=11, secondary_state=SecondaryState.THROW_IN,
                         secondary_state_info=(team, mode, 0, 0), **kw)


def _player(number: int = 2) -> TeamPlayer:
    return TeamPlayer(TeamPlayerConfig(team_number=11, player_number=number, team_index=0,
                                       start_pose=team_setup.start_spot(3, number, True)))


def test_our_taker_stands_in_modes_0_and_2_walks_behind_the_ball_in_1_and_says_ready_there():
    player, builder = _player(), PacketBuilder(SETUP)
    far = RobotPose(-1.0, 0.0, 0.0, 0.05, 0.05, True)
    assert _tick(player, 0.0, [_throw_in(builder, 11, 0)], far).kind == "stand"
    assert player.role == "striker"
    assert _tick(player, 0.5, [_throw_in(builder, 11, 1)], far).kind == "walk"
    assert _returns(player, 0.5) == [ReturnMessage.ALIVE]  # not in place yet
    x, y, heading = taker_spot((BALL.x_m, BALL.y_m), attack_positive_x=True)
    there = RobotPose(x, y, heading, 0.05, 0.05, True)
    assert _tick(player, 2.0, [_throw_in(builder, 11, 1)], there).kind == "stand"
    assert _returns(player, 2.0) == [ReturnMessage.READY_TO_EXECUTE]
    assert _tick(player, 3.0, [_throw_in(builder, 11, 2)], there).kind == "stand"
    assert _returns(player, 4.0) == [ReturnMessage.ALIVE]  # sub-mode 2: nothing more to say


def test_a_defender_inside_the_distance_walks_out_one_outside_stays():
    player, builder = _player(), PacketBuilder(SETUP)
    near = RobotPose(BALL.x_m - 0.3, BALL.y_m - 0.2, 0.0, 0.05, 0.05, True)
    assert _tick(player, 0.0, [_throw_in(builder, 12, 1)], near).kind == "walk"
    out = defender_spot((near.x_m, near.y_m), (BALL.x_m, BALL.y_m), attack_positive_x=True)
    assert math.dist(out[:2], (BALL.x_m, BALL.y_m)) >= SetPieceConfig().keep_distance_m
    assert out[0] < BALL.x_m  # between the ball and our own goal (-x)
    far = RobotPose(BALL.x_m - 1.5, BALL.y_m - 0.5, 0.0, 0.05, 0.05, True)
    assert _tick(player, 1.0, [_throw_in(builder, 12, 1)], far).kind == "stand"
    assert defender_spot((far.x_m, far.y_m), (BALL.x_m, BALL.y_m), True) is None


def test_play_goes_on_only_after_execution():
    player, builder = _player(), PacketBuilder(SETUP)
    pose = RobotPose(-1.0, 0.0, 0.0, 0.05, 0.05, True)
    for t, mode in ((0.0, 0), (0.5, 1), (1.0, 2)):
        _tick(player, t, [_throw_in(builder, 11, mode)], pose)
        assert not player.decision.may_play_ball
    _tick(player, 1.5, [builder.build(GameState.PLAYING, kick_off_team=11)], pose)
    assert player.decision.action == "play" and player.decision.may_play_ball


def test_a_goalkeeper_the_gamecontroller_does_not_list_says_so_until_it_does():
    keeper = team_setup.goalkeeper_number(3)
    player, builder = _player(keeper), PacketBuilder(MatchSetup(team_numbers=(11, 12), goalkeepers=(keeper + 1, 1)))
    _tick(player, 0.0, [builder.build(GameState.PLAYING, kick_off_team=11)])
    assert _returns(player, 0.0) == [ReturnMessage.GOALKEEPER]
    fixed = PacketBuilder(MatchSetup(team_numbers=(11, 12), goalkeepers=(keeper, 1)))
    _tick(player, 1.0, [fixed.build(GameState.PLAYING, kick_off_team=11)])
    assert _returns(player, 1.0) == [ReturnMessage.ALIVE]


def test_spots_geometry():
    x, y, heading = taker_spot((2.9, 1.9), attack_positive_x=True)  # a corner kick: pulled onto the field
    assert abs(x) <= 2.9 and abs(y) <= 1.9
    assert at_spot((x, y, heading), (x, y, heading)) and not at_spot((x, y, heading + 1.0), (x, y, heading))
    x, y, heading = taker_spot((0.0, 0.0), attack_positive_x=False)
    assert x > 0.0 and abs(heading - math.pi) < 1e-9  # behind the ball, facing the blue goal
