"""The game-state layer: the top of the player's behavior, above the role's automaton.

It maps the game as tracked from the packets (`TrackedGameState`) to what the player should do:
INITIAL stand · READY go to the role's kick-off position · SET stand · PLAYING play the role ·
a set piece by its sub-mode: stand, position (ours: take the ball; theirs: keep the distance),
stand, and play once executed · penalised stand still · unpenalised re-enter from the touch
line · FINISHED stop.
It never sees the referee object; the team player (team_player.py) wires its decision to the
role's automaton and the motion layer. Positions are configured in the *attacking frame* (x
towards the goal we attack) and returned in the field frame, so the side swap at half time is one
sign; the kick-off spots are derived from the field's lines (`kick_off_positions`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from robotstadium import team_setup
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.gamecontroller.constants import GameState, SecondaryState, SetPieceMode, name_of
from robotstadium.gamecontroller.packets import SET_PIECE_STATES
from robotstadium.gamecontroller.tracker import TrackedGameState

Action = Literal["stand", "go_to_kickoff_position", "play", "stand_still", "re_enter", "stop", "set_piece_position"]
Role = Literal["goalkeeper", "striker", "supporter", "single"]

#: secondary states during which only the team named in secondaryStateInfo[0] may touch the ball
SET_PIECES = SET_PIECE_STATES


@dataclass(frozen=True)
class FieldPose:
    x_m: float
    y_m: float
    theta_rad: float


@dataclass(frozen=True)
class KickOffPositions:
    """(x, y, heading) in the attacking frame, one spot per role and kick-off (`kick_off_positions`
    derives them from the field)."""

    goalkeeper: tuple[float, float, float]
    striker_own_kick_off: tuple[float, float, float]
    striker_their_kick_off: tuple[float, float, float]
    supporter_own_kick_off: tuple[float, float, float]
    supporter_their_kick_off: tuple[float, float, float]

    def for_role(self, role: Role, own_kick_off: bool) -> tuple[float, float, float]:
        if role == "goalkeeper":
            return self.goalkeeper
        if role == "supporter":
            return self.supporter_own_kick_off if own_kick_off else self.supporter_their_kick_off
        # a single player (the paper's) takes the striker's place
        return self.striker_own_kick_off if own_kick_off else self.striker_their_kick_off


@dataclass(frozen=True)
class KickOffLayout:
    """Where each role stands at a kick-off, measured from the field's lines *(choice)*: all in the
    own half, the goalkeeper in front of its goal line, the striker just behind the ball at its own
    kick-off and outside the centre circle at theirs (the rules keep the defenders out of it), the
    supporter behind the circle."""

    keeper_from_goal_line_m: float = 0.25
    striker_behind_ball_m: float = 0.2
    striker_outside_circle_m: float = 0.3
    #: (behind the centre circle, y) of the supporter at its own and at their kick-off
    supporter_own_m: tuple[float, float] = (0.4, 0.9)
    supporter_their_m: tuple[float, float] = (1.0, -0.7)


def kick_off_positions(field: FieldConfig = DEFAULT_FIELD, layout: KickOffLayout = KickOffLayout()) -> KickOffPositions:
    """The kick-off spots on `field` (any size), in the attacking frame, facing the goal attacked."""
    circle_m = field.centre_circle_diameter_m / 2

    def spot(x_m: float, y_m: float) -> tuple[float, float, float]:
        return (round(x_m, 3), round(y_m, 3), 0.0)  # a spot is marked to the millimetre

    return KickOffPositions(
        goalkeeper=spot(-field.half_length_m + layout.keeper_from_goal_line_m, 0.0),
        striker_own_kick_off=spot(-layout.striker_behind_ball_m, 0.0),
        striker_their_kick_off=spot(-(circle_m + layout.striker_outside_circle_m), 0.0),
        supporter_own_kick_off=spot(-(circle_m + layout.supporter_own_m[0]), layout.supporter_own_m[1]),
        supporter_their_kick_off=spot(-(circle_m + layout.supporter_their_m[0]), layout.supporter_their_m[1]),
    )


@dataclass(frozen=True)
class GameStateLayerConfig:
    role: Role = "single"
    attack_positive_x_in_first_half: bool = True  # the yellow goal is at +x (SPEC section 1)
    kick_off_positions: KickOffPositions = field(default_factory=kick_off_positions)
    #: after the opponents' kick-off the ball is not ours to touch until it is in play (rules: 10 s)
    their_kick_off_wait_s: float = 10.0
    #: an unpenalised robot walks in from the touch line of its own half (attacking frame, facing
    #: in); the team player takes its own from team_setup.reentry_point
    reentry_pose: tuple[float, float, float] = (-1.0, -DEFAULT_FIELD.half_width_m, math.pi / 2)
    #: longest the re-entry is asked for when the team player does not say it is done
    reentry_timeout_s: float = 20.0
    #: with no GameController ever heard (the paper's experiment) play at once
    play_without_game_controller: bool = True


@dataclass(frozen=True)
class GameStateDecision:
    action: Action
    reason: str
    role: Role
    state_name: str = "INITIAL"
    secondary_state_name: str = "NORMAL"
    target: FieldPose | None = None  # field frame: kick-off position or re-entry point
    attack_positive_x: bool = True
    own_kick_off: bool | None = None  # None: dropped ball or no GameController
    may_play_ball: bool = True  # False while the ball is the opponents' (their kick-off, set piece)
    own_set_piece: bool | None = None  # during a set piece: whether our team takes it


class GameStateBehavior:
    """Stateless but for one memory: which end of a penalty the player said it has re-entered."""

    def __init__(self, config: GameStateLayerConfig = GameStateLayerConfig()) -> None:
        self.config = config
        self._reentry_acknowledged_at_s: float | None = None

    def reentry_done(self, game: TrackedGameState) -> None:
        """The player is back on the field: stop asking it to re-enter after this penalty."""
        self._reentry_acknowledged_at_s = game.unpenalised_at_s

    def attack_positive_x(self, game: TrackedGameState) -> bool:
        first = self.config.attack_positive_x_in_first_half
        return first if game.first_half else not first  # halves swap sides

    def to_field(self, pose: tuple[float, float, float], attack_positive_x: bool) -> FieldPose:
        return FieldPose(*team_setup.to_field(pose, attack_positive_x))

    def decide(self, game: TrackedGameState, time_s: float) -> GameStateDecision:
        role = self.config.role
        attack = self.attack_positive_x(game)
        base = dict(
            role=role,
            state_name=name_of(GameState, game.state),
            secondary_state_name=name_of(SecondaryState, game.secondary_state),
            attack_positive_x=attack,
            own_kick_off=game.own_kick_off,
        )
        if not game.heard:
            if self.config.play_without_game_controller:
                return GameStateDecision("play", "no GameController heard: play alone", **base)
            return GameStateDecision("stand", "waiting for the GameController", **base)
        if game.state == GameState.FINISHED:
            return GameStateDecision("stop", "the game is finished", may_play_ball=False, **base)
        if game.penalised:
            return GameStateDecision("stand_still", f"penalised ({game.penalty})", may_play_ball=False, **base)
        if game.state == GameState.INITIAL:
            return GameStateDecision("stand", "initial", may_play_ball=False, **base)
        if game.state == GameState.READY:
            # a dropped ball: both teams stay outside the circle, as for the opponents' kick-off
            spot = self.config.kick_off_positions.for_role(role, game.own_kick_off is True)
            target = self.to_field(spot, attack)
            return GameStateDecision("go_to_kickoff_position", "ready", target=target, may_play_ball=False, **base)
        if game.state == GameState.SET:
            return GameStateDecision("stand", "set", may_play_ball=False, **base)
        if game.state != GameState.PLAYING:
            return GameStateDecision("stand", f"unknown state {game.state}", may_play_ball=False, **base)
        if game.secondary_state in SET_PIECES:
            own = game.secondary_state_team == game.team_number
            if game.set_piece_mode == SetPieceMode.POSITION:
                why = "our set piece: position" if own else "their set piece: keep the distance"
                return GameStateDecision("set_piece_position", why, may_play_ball=False, own_set_piece=own, **base)
            # sub-modes 0 and 2 (and any newer one): still until the piece is executed
            mode = name_of(SetPieceMode, game.set_piece_mode if game.set_piece_mode is not None else -1)
            return GameStateDecision("stand", f"set piece, {mode}", may_play_ball=False, own_set_piece=own, **base)
        if self._reentering(game, time_s):
            target = self.to_field(self.config.reentry_pose, attack)
            return GameStateDecision("re_enter", "unpenalised: walk back in", target=target, **base)
        return GameStateDecision("play", "playing", may_play_ball=self._may_play_ball(game, time_s), **base)

    def _reentering(self, game: TrackedGameState, time_s: float) -> bool:
        ended = game.unpenalised_at_s
        if ended is None or ended == self._reentry_acknowledged_at_s:
            return False
        # a penalty that ended before PLAYING began needs no re-entry: READY placed the robot
        return ended >= game.state_since_s and time_s - ended < self.config.reentry_timeout_s

    def _may_play_ball(self, game: TrackedGameState, time_s: float) -> bool:
        if game.secondary_state in SET_PIECES:
            return game.secondary_state_team == game.team_number
        if game.own_kick_off is False and time_s - game.state_since_s < self.config.their_kick_off_wait_s:
            return False
        return True
