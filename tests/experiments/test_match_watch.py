"""What the match's replay and video show of the game: the referee's state and its set piece."""

from __future__ import annotations

from robotstadium.experiments.match_watch import game_view
from robotstadium.experiments.referee import Referee
from robotstadium.gamecontroller.constants import GameState, SecondaryState
from robotstadium.gamecontroller.set_piece import SetPieceSequence


def test_the_game_view_shows_the_set_piece_the_referee_broadcasts():
    referee = Referee()
    referee.state = GameState.PLAYING
    assert game_view(referee, 10.0).secondary_state == "NORMAL"
    referee.set_piece = SetPieceSequence(SecondaryState.THROW_IN, 1, 10.0)
    view = game_view(referee, 10.5)
    assert view.secondary_state == "THROW_IN" and view.state == "1st half PLAYING" and view.score == (0, 0)
