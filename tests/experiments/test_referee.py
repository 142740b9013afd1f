"""The simulated referee's decisions on scripted ball positions, and its packets."""

import math
from dataclasses import replace

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.experiments import ball_rules
from robotstadium.experiments.referee import Referee, RefereeConfig
from robotstadium.field import DEFAULT_FIELD
from robotstadium.gamecontroller.codec import decode_game_control_data
from robotstadium.gamecontroller.constants import GameState, SecondaryState
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig

STAND = ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT), ())


@pytest.fixture(scope="module")
def sim():
    return Simulation(StadiumConfig.for_robots(2))


def _playing(sim, **kw):
    sim.reset(0, [Placement(-1.0, 1.0, 0.0), Placement(1.0, -1.0, 3.14)])
    ref = Referee(RefereeConfig(initial_s=0.05, ready_s=0.05, set_s=0.05, players_per_team=1, **kw))
    for _ in range(20):
        sim.step([STAND, STAND])
        ref.tick(sim)
    assert ref.state == GameState.PLAYING
    return ref


def _ticks(sim, ref, n=5):
    for _ in range(n):
        sim.step([STAND, STAND])
        ref.tick(sim)


def test_goal_when_the_whole_ball_is_in_the_goal(sim):
    ref = _playing(sim)
    sim.place_ball(3.0, 0.2)  # on the line: not yet
    _ticks(sim, ref)
    assert ref.score == [0, 0]
    sim.place_ball(3.2, 0.2)
    _ticks(sim, ref)
    assert ref.score == [1, 0] and ref.state == GameState.READY
    assert ref.kick_off_team_index == 1  # the team that conceded kicks off


def test_out_over_a_touch_line_is_a_throw_in(sim):
    ref = _playing(sim)
    sim.place_ball(0.5, 2.2)
    _ticks(sim, ref)
    kinds = [e.kind for e in ref.events]
    assert "throw_in" in kinds
    b = sim.truth().ball
    assert abs(b.y_m) < DEFAULT_FIELD.half_width_m and abs(b.y_m) > 1.5
    packet = decode_game_control_data(ref.packet(sim.time_s))
    assert packet.secondary_state == SecondaryState.THROW_IN


def test_out_over_a_goal_line_beside_the_goal_is_a_goal_kick_or_corner(sim):
    ref = _playing(sim)
    sim.place_ball(3.2, 1.5)
    _ticks(sim, ref)
    assert ref.score == [0, 0]
    assert any(e.kind in ("goal_kick", "corner_kick") for e in ref.events)
    assert DEFAULT_FIELD.inside_field(sim.truth().ball.x_m, sim.truth().ball.y_m)


def test_ball_rules_without_the_simulator():
    f = DEFAULT_FIELD
    assert ball_rules.goal_scored(f, 3.1, 0.0, 0.03) == "yellow"
    assert ball_rules.goal_scored(f, -3.1, 0.3, 0.03) == "blue"
    assert ball_rules.goal_scored(f, 3.1, 0.9, 0.03) is None  # beside the post
    assert ball_rules.goal_scored(f, 3.1, 0.0, 1.2) is None  # over the crossbar
    corner = ball_rules.ball_out(f, 0.0, 3.1, 1.5, 0.03, last_touch_attacks="blue")
    assert corner.kind == "corner_kick"
    goal_kick = ball_rules.ball_out(f, 0.0, 3.1, 1.5, 0.03, last_touch_attacks="yellow")
    assert goal_kick.kind == "goal_kick"


def test_packets_reach_every_robot_every_half_second(sim):
    ref = _playing(sim)
    received = 0
    for _ in range(100):
        frames = sim.step([STAND, STAND])
        ref.tick(sim)
        received += len(frames[1].received)
    assert received == 2
    assert decode_game_control_data(ref.packet(sim.time_s)).state == GameState.PLAYING


def test_a_robot_off_the_field_too_long_is_removed_then_returns(sim):
    ref = _playing(sim, off_field_after_s=0.2, removal_s=0.5)
    sim.place_robot(0, Placement(0.0, 2.6, 0.0))
    _ticks(sim, ref, 40)
    assert any(e.kind == "penalty" and e.detail["robot"] == 0 for e in ref.events)
    _ticks(sim, ref, 60)
    assert any(e.kind == "unpenalised" for e in ref.events)


class _Hand:
    """Only the referee's hand of a simulator: records where robots are put."""

    def __init__(self):
        self.placed = []

    def place_robot(self, robot, placement, stand_up=False):
        self.placed.append((robot, placement))


def _robot(upright):
    from robotstadium.stadium.truth import RobotTruth

    return RobotTruth(0.5, 0.5, 0.0, 0.3 if upright else 0.1, 0.0, 0.0 if upright else 1.5, upright, not upright)


@pytest.mark.parametrize("up_s, removed", [(0.5, True), (3.0, False)])
def test_failed_get_up_attempts_do_not_reset_the_incapable_count(up_s, removed):
    from robotstadium.stadium.truth import WorldTruth

    ref = Referee(RefereeConfig(players_per_team=1))
    hand = _Hand()
    t = 0.0
    while t < 30.0:  # lying 4 s, then up for up_s, again and again
        upright = (t % (4.0 + up_s)) >= 4.0
        ref._watch_robots(hand, t, truth=WorldTruth(t, (_robot(upright), _robot(True)), None))
        t = round(t + 0.1, 1)
    assert (0 in ref.penalties) == removed
    if removed:
        assert hand.placed == [] and list(ref.hand.pending) == [0]  # the hand comes a moment after the call
        ref.hand.lift_due(hand, ref.hand.pending[0][0])
        assert [r for r, _ in hand.placed] == [0]
        event = next(e for e in ref.events if e.kind == "penalty")
        assert 20.0 <= event.time_s <= 21.0 and event.detail["why"] == "fallen too long"


def test_set_piece_sub_modes_in_the_packets_and_ready_to_execute_from_the_taking_team(sim):
    from robotstadium.gamecontroller.codec import encode_return_data
    from robotstadium.gamecontroller.constants import ReturnMessage
    from robotstadium.gamecontroller.packets import ReturnData
    from robotstadium.gamecontroller.set_piece import SetPieceTimings

    fast = SetPieceTimings(signal_s=0.1, min_position_s=0.3, max_position_s=5.0, prepare_s=0.1)
    ref = _playing(sim, set_piece=fast)
    sim.place_ball(0.5, 2.2)
    _ticks(sim, ref, 2)
    assert ref.set_piece is not None and ref.gc_commands[-1] == "THROWIN:1"  # nobody touched: team 0's
    modes = []
    for k in range(120):
        if k == 20:  # in sub-mode 1: the taking team says it is ready
            ref.receive_return(0, encode_return_data(ReturnData(1, 1, ReturnMessage.READY_TO_EXECUTE)))
        _ticks(sim, ref, 1)
        packet = decode_game_control_data(ref.packet(sim.time_s))
        modes.append(packet.set_piece_mode)
    firsts = [m for i, m in enumerate(modes) if i == 0 or m != modes[i - 1]]
    assert firsts == [0, 1, 2, None]
    assert modes.index(2) <= 10 + 30 + 2  # PREPARE at 0.3 s after READY, not at 5 s
    assert ref.gc_commands[-3:] == ["THROWIN:1:READY", "THROWIN:1:PREPARE", "THROWIN:1:EXECUTE"]


def test_goalkeeper_return_message_moves_the_flag(sim):
    from robotstadium.gamecontroller.codec import encode_return_data
    from robotstadium.gamecontroller.constants import ReturnMessage
    from robotstadium.gamecontroller.packets import ReturnData

    ref = _playing(sim)
    assert decode_game_control_data(ref.packet(sim.time_s)).teams[1].player(1).goalkeeper == 1
    ref.receive_return(1, encode_return_data(ReturnData(2, 3, ReturnMessage.GOALKEEPER)))
    ref.receive_return(1, encode_return_data(ReturnData(1, 2, ReturnMessage.GOALKEEPER)))  # not its team: ignored
    team = decode_game_control_data(ref.packet(sim.time_s)).teams[1]
    assert (team.player(1).goalkeeper, team.player(3).goalkeeper) == (0, 1)
    assert decode_game_control_data(ref.packet(sim.time_s)).teams[0].player(1).goalkeeper == 1


def test_the_hand_sets_a_lying_robot_down_on_its_feet(sim):
    from robotstadium.experiments.match import start_placements

    lying = [replace(p, lying="front") if r == 0 else p for r, p in enumerate(start_placements(1))]
    sim.reset(0, lying, ball_xy_m=(0.0, 0.0))
    sim.step([STAND, STAND])
    assert not sim.truth().robots[0].upright
    sim.place_robot(0, Placement(0.0, -2.15, math.pi / 2), stand_up=True)
    for _ in range(150):  # 1.5 s of stand commands
        sim.step([STAND, STAND])
    robot = sim.truth().robots[0]
    assert robot.upright and math.hypot(robot.x_m, robot.y_m + 2.15) < 0.05
