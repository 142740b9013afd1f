"""GameStateBehavior: the tracked game state mapped to the player's top-level decision."""

from __future__ import annotations

import math

import pytest

from robotstadium.gamecontroller.constants import GameState, Penalty, SecondaryState
from robotstadium.behavior.game_state import GameStateBehavior, GameStateLayerConfig
from robotstadium.gamecontroller.sender import MatchSetup, PacketBuilder
from robotstadium.gamecontroller.tracker import GameStateTracker, TrackedGameState, TrackerConfig


def _game(**values) -> TrackedGameState:
    return TrackedGameState(heard=True, connected=True, team_number=5, **values)


@pytest.mark.parametrize(
    "state, action",
    [
        (GameState.INITIAL, "stand"),
        (GameState.READY, "go_to_kickoff_position"),
        (GameState.SET, "stand"),
        (GameState.PLAYING, "play"),
        (GameState.FINISHED, "stop"),
    ],
)
def test_each_state_maps_to_its_action(state, action):
    decision = GameStateBehavior().decide(_game(state=state, own_kick_off=True), 100.0)
    assert decision.action == action
    assert decision.may_play_ball == (action == "play")


def test_no_game_controller_plays_alone_or_waits():
    assert GameStateBehavior().decide(TrackedGameState(), 0.0).action == "play"
    waiting = GameStateBehavior(GameStateLayerConfig(play_without_game_controller=False))
    assert waiting.decide(TrackedGameState(), 0.0).action == "stand"


def test_kick_off_positions_by_role_and_kick_off_and_half():
    ready_own = _game(state=GameState.READY, own_kick_off=True)
    ready_theirs = _game(state=GameState.READY, own_kick_off=False)
    striker = GameStateBehavior(GameStateLayerConfig(role="striker"))
    own = striker.decide(ready_own, 0.0).target
    theirs = striker.decide(ready_theirs, 0.0).target
    assert own is not None and theirs is not None
    assert -0.6 < own.x_m < 0.0  # inside the circle, on our side of the ball
    assert theirs.x_m <= -0.6  # outside the centre circle (radius 0.6 m)
    keeper = GameStateBehavior(GameStateLayerConfig(role="goalkeeper")).decide(ready_own, 0.0).target
    assert keeper is not None and keeper.x_m < -2.4  # in front of our own goal at x = -3
    # second half: the sides swap, our goal is at +x and we face -x
    second = GameStateBehavior(GameStateLayerConfig(role="goalkeeper")).decide(
        _game(state=GameState.READY, own_kick_off=True, first_half=False), 0.0
    )
    assert second.target is not None and second.target.x_m > 2.4
    assert math.isclose(abs(second.target.theta_rad), math.pi) and not second.attack_positive_x


def test_penalised_stands_still_then_re_enters_then_plays():
    builder = PacketBuilder(MatchSetup(team_numbers=(5, 9)))
    tracker = GameStateTracker(TrackerConfig(team_number=5, player_number=2))
    behavior = GameStateBehavior(GameStateLayerConfig(role="supporter"))
    tracker.feed(builder.build(GameState.PLAYING, kick_off_team=5), 0.0)
    assert behavior.decide(tracker.state(0.0), 0.0).action == "play"
    penalty = {(0, 2): (Penalty.PICKUP_OR_INCAPABLE, 30)}
    tracker.feed(builder.build(GameState.PLAYING, kick_off_team=5, penalties=penalty), 20.0)
    decision = behavior.decide(tracker.state(20.0), 20.0)
    assert decision.action == "stand_still" and not decision.may_play_ball
    tracker.feed(builder.build(GameState.PLAYING, kick_off_team=5), 50.0)
    decision = behavior.decide(tracker.state(50.5), 50.5)
    assert decision.action == "re_enter" and decision.target is not None
    assert decision.target.x_m < 0 and abs(decision.target.y_m) == pytest.approx(2.0)  # own half, touch line
    behavior.reentry_done(tracker.state(55.0))
    assert behavior.decide(tracker.state(55.0), 55.0).action == "play"
    # without the acknowledgement the re-entry is asked for at most reentry_timeout_s
    fresh = GameStateBehavior(GameStateLayerConfig(role="supporter", reentry_timeout_s=20.0))
    assert fresh.decide(tracker.state(69.0), 69.0).action == "re_enter"
    assert fresh.decide(tracker.state(71.0), 71.0).action == "play"


def test_penalty_ending_before_playing_needs_no_re_entry():
    game = _game(state=GameState.PLAYING, state_since_s=30.0, unpenalised_at_s=20.0, own_kick_off=True)
    assert GameStateBehavior().decide(game, 31.0).action == "play"


def test_their_kick_off_and_their_set_piece_forbid_the_ball():
    behavior = GameStateBehavior(GameStateLayerConfig(their_kick_off_wait_s=10.0))
    theirs = _game(state=GameState.PLAYING, state_since_s=100.0, own_kick_off=False)
    assert not behavior.decide(theirs, 105.0).may_play_ball
    assert behavior.decide(theirs, 110.5).may_play_ball
    ours = _game(state=GameState.PLAYING, state_since_s=100.0, own_kick_off=True)
    assert behavior.decide(ours, 100.5).may_play_ball
    their_throw_in = _game(state=GameState.PLAYING, secondary_state=SecondaryState.THROW_IN, secondary_state_team=9)
    our_corner = _game(state=GameState.PLAYING, secondary_state=SecondaryState.CORNER_KICK, secondary_state_team=5)
    assert not behavior.decide(their_throw_in, 500.0).may_play_ball
    # not even our own set piece is played before it is executed (the sub-modes below)
    assert not behavior.decide(our_corner, 500.0).may_play_ball
    assert behavior.decide(our_corner, 500.0).secondary_state_name == "CORNER_KICK"


@pytest.mark.parametrize("team", [5, 9])
def test_set_piece_sub_modes_stand_position_stand_then_play(team):
    """THROW_IN [team, 0] -> [team, 1] -> [team, 2] -> NORMAL, as measured on the real GameController."""
    behavior = GameStateBehavior()
    piece = dict(state=GameState.PLAYING, secondary_state=SecondaryState.THROW_IN, secondary_state_team=team)
    actions = [behavior.decide(_game(**piece, set_piece_mode=mode), 500.0) for mode in (0, 1, 2)]
    assert [d.action for d in actions] == ["stand", "set_piece_position", "stand"]
    assert all(not d.may_play_ball and d.own_set_piece == (team == 5) for d in actions)
    after = behavior.decide(_game(state=GameState.PLAYING, set_piece_mode=None), 500.0)
    assert after.action == "play" and after.may_play_ball and after.own_set_piece is None


def test_set_piece_mode_comes_from_the_second_info_byte():
    tracker = GameStateTracker(TrackerConfig(team_number=5, player_number=2))
    builder = PacketBuilder(MatchSetup(team_numbers=(5, 9)))
    for mode in (0, 1, 2):
        tracker.feed(builder.build(GameState.PLAYING, secondary_state=SecondaryState.GOAL_KICK,
                                   secondary_state_info=(9, mode, 0, 0)), float(mode))
        assert tracker.state(float(mode)).set_piece_mode == mode
        assert GameStateBehavior().decide(tracker.state(float(mode)), float(mode)).own_set_piece is False
    tracker.feed(builder.build(GameState.PLAYING, secondary_state_info=(9, 2, 0, 0)), 3.0)
    assert tracker.state(3.0).set_piece_mode is None  # NORMAL: the byte means nothing


def test_finished_beats_penalty_and_penalty_beats_ready():
    behavior = GameStateBehavior()
    assert behavior.decide(_game(state=GameState.FINISHED, penalty=Penalty.SERVICE), 0.0).action == "stop"
    assert behavior.decide(_game(state=GameState.READY, penalty=Penalty.SERVICE), 0.0).action == "stand_still"
