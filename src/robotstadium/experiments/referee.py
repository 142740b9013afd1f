"""The simulated GameController and referee of a match (ground truth, the referee's door only).

INITIAL -> READY -> SET -> PLAYING -> (goal: READY, kick-off by the team that conceded) ...;
two halves with the side swap (of the half-time break only a short INITIAL is left, in which the
referee's hand carries every robot to its start spot of the new half), FINISHED at the end or at a
10-goal difference. The ball out is handled by `ball_rules` (throw-in, goal kick, corner).
A robot fallen for too long (incapable) or off the field for too long is removed for 30 s: the
referee's hand lifts it to the touch line of its own half a moment after the call, as the
RobotStadium supervisor did, and it walks back in when unpenalised. Every 0.5 s the same 688-byte packets that the real
GameController sends are handed to every robot through the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from robotstadium.experiments import ball_rules
from robotstadium.experiments.fouls import PushingConfig, PushingJudge
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.gamecontroller.codec import PacketDecoder, decode_return_data
from robotstadium.gamecontroller.constants import GameState, Penalty, ReturnMessage, SecondaryState
from robotstadium.gamecontroller.sender import MatchSetup, PacketBuilder
from robotstadium.gamecontroller.set_piece import SetPieceSequence, SetPieceTimings
from robotstadium.experiments.referee_hand import RefereeHand


@dataclass(frozen=True)
class RefereeConfig:
    half_s: float = 600.0
    initial_s: float = 2.0
    ready_s: float = 30.0  # walking to the kick-off positions: about 2 m at the cautious walk
    set_s: float = 3.0
    packet_interval_s: float = 0.5
    removal_s: float = 30.0
    #: the referee's hand lifts a robot this long after the call: by then the robot has heard it
    #: and stopped (lifted mid-step, it was stood on one foot in a walking posture, and fell)
    pickup_after_s: float = 1.5
    #: the half-time break, all that is left of it: INITIAL, while the hand carries every robot to
    #: its start spot of the new half (walking across, the teams ran into each other)
    half_time_s: float = 5.0
    incapable_after_s: float = 20.0  # fallen this long without getting up: removed
    #: upright this long ends a fall; a get-up attempt that rises and falls back does not
    recovered_after_s: float = 2.0
    off_field_after_s: float = 5.0
    off_field_margin_m: float = 0.4
    goal_difference_limit: int = 10
    pushing: PushingConfig = field(default_factory=PushingConfig)
    set_piece: SetPieceTimings = field(default_factory=SetPieceTimings)
    players_per_team: int = 3
    #: as a real GameController does (SPEC 7a): on with an external one, so both agree
    play_clears_penalties: bool = False
    field: FieldConfig = field(default_factory=lambda: DEFAULT_FIELD)


@dataclass
class RefereeEvent:
    time_s: float
    kind: str
    detail: dict

    def to_json(self) -> dict:
        return {"t": round(self.time_s, 2), "event": self.kind, **self.detail}


class Referee:
    """Call `tick(sim)` after every control tick; read `events`, `score`, `finished`."""

    def __init__(self, config: RefereeConfig = RefereeConfig(), setup: MatchSetup = MatchSetup()) -> None:
        self.config = config
        self.setup = setup
        self.builder = PacketBuilder(setup)
        self.state = GameState.INITIAL
        self.first_half = True
        self.state_since_s = 0.0
        self.half_started_s: float | None = None
        self.played_s = 0.0  # PLAYING time of the current half
        self.score = [0, 0]
        self.kick_off_team_index = 0
        self.set_piece: SetPieceSequence | None = None  # the throw-in, goal kick or corner under way
        self.penalties: dict[int, tuple[int, float]] = {}  # robot index -> (penalty, until time)
        self._fallen_since: dict[int, float] = {}
        self._up_since: dict[int, float] = {}
        self._off_since: dict[int, float] = {}
        self.hand = RefereeHand(config.players_per_team, config.field, config.pickup_after_s, self.team_of, self.attacks)
        self._last_touch_robot: int | None = None
        self._last_touch_s: float | None = None
        self._last_touch_xy: tuple[float, float] | None = None  # where the ball was then
        self._ball_placed_s = -1.0  # touches before the referee's hand last placed the ball are void
        self.pushing = PushingJudge(self.team_of, config.pushing)
        self._next_packet_s = 0.0
        self.events: list[RefereeEvent] = []
        self.goals: list[dict] = []
        self.finished = False
        #: False when a real GameController broadcasts instead (this referee then only commands it)
        self.broadcast = True
        #: the state the last packet broadcast carried (None before the first): a state the referee
        #: leaves before its next packet (e.g. a kick-off with 0.1 s of the half left) reaches no robot
        self.last_packet_state: int | None = None
        self.packets_sent = 0
        self._now_s = 0.0
        self.returns_received = 0
        self.return_decoder = PacketDecoder(decode_return_data)
        self.goalkeepers = list(setup.goalkeepers)
        #: every decision as the automatic-referee command a real GameController takes (SPEC 7a)
        self.gc_commands: list[str] = []

    # --- helpers -------------------------------------------------------------------------------
    def team_of(self, robot: int) -> int:
        return robot // self.config.players_per_team

    def attacks(self, team: int) -> str:
        """The goal colour a team attacks now: team 0 attacks yellow (+x) in the first half."""
        yellow = (team == 0) == self.first_half
        return "yellow" if yellow else "blue"

    def _event(self, t: float, kind: str, **detail) -> None:
        self.events.append(RefereeEvent(t, kind, detail))

    def _command(self, text: str) -> None:
        self.gc_commands.append(text)

    @property
    def _last_touch_team(self) -> int | None:
        return None if self._last_touch_robot is None else self.team_of(self._last_touch_robot)

    def _place_ball(self, sim, x_m: float, y_m: float) -> None:
        sim.place_ball(x_m, y_m)
        self._ball_placed_s = sim.time_s
        self._last_touch_robot = self._last_touch_s = None

    def _enter(self, state: int, t: float) -> None:
        word = {GameState.READY: "READY", GameState.SET: "SET", GameState.PLAYING: "PLAY", GameState.FINISHED: "FINISH"}
        if state in word:
            self._command(f"STATE:{word[state]}")
        if state == GameState.PLAYING:
            self.set_piece = None
            if self.config.play_clears_penalties:
                for r in list(self.penalties):
                    self.penalties[r] = (self.penalties[r][0], t)  # released by the next tick
        self.state, self.state_since_s = state, t
        self._event(t, "state", state=GameState(state).name, first_half=self.first_half, score=list(self.score))

    # --- one tick ------------------------------------------------------------------------------
    def tick(self, sim) -> None:
        t = self._now_s = sim.time_s
        cfg = self.config
        if self.finished:
            self._send(sim, t)
            return
        self.hand.lift_due(sim, t)
        if self.state == GameState.INITIAL and t - self.state_since_s >= (cfg.initial_s if self.first_half else cfg.half_time_s):
            self._command(f"KICKOFF:{self.setup.team_numbers[self.kick_off_team_index]}")
            self._enter(GameState.READY, t)
        elif self.state == GameState.READY and t - self.state_since_s >= cfg.ready_s:
            self._place_ball(sim, 0.0, 0.0)
            self._enter(GameState.SET, t)
        elif self.state == GameState.SET and t - self.state_since_s >= cfg.set_s:
            self._enter(GameState.PLAYING, t)
        elif self.state in (GameState.READY, GameState.SET):
            truth = sim.truth()
            self._watch_contacts(sim, t, truth)
            self._watch_robots(sim, t, off_field=False, truth=truth)  # a robot that fell walking in is removed too
        elif self.state == GameState.PLAYING:
            self.played_s += sim.config.control_timestep_s
            truth = sim.truth()  # once a tick: it walks MuJoCo's contact list
            self._watch_contacts(sim, t, truth)
            self._watch_ball(sim, t, truth)
            self._step_set_piece(t)
            self._watch_robots(sim, t, truth=truth)
            if self.played_s >= cfg.half_s and not self.finished:
                self._end_half(sim, t)
        self._release_penalties(sim, t)
        self._send(sim, t)

    def _watch_contacts(self, sim, t: float, truth) -> None:
        """The last touch and the pushing foul, both from the physics contacts."""
        touch = truth.ball_last_touch
        if touch is not None and touch.time_s > self._ball_placed_s and touch.robot not in self.penalties:
            if touch.time_s != self._last_touch_s:
                self._last_touch_xy = (round(truth.ball.x_m, 2), round(truth.ball.y_m, 2))
            self._last_touch_robot, self._last_touch_s = touch.robot, touch.time_s
        for foul in self.pushing.update(truth, ignore=set(self.penalties)):
            self._event(t, "pushing", pusher=foul.pusher, victim=foul.victim, team=self.team_of(foul.pusher),
                        pusher_approach_mps=foul.pusher_approach_mps, victim_approach_mps=foul.victim_approach_mps)
            if foul.pusher not in self.penalties:
                self._penalise(sim, foul.pusher, t, Penalty.PHYSICAL_CONTACT, "pushing")

    def _watch_ball(self, sim, t: float, truth) -> None:
        b = truth.ball
        last_attacks = None if self._last_touch_team is None else self.attacks(self._last_touch_team)
        event = ball_rules.ball_out(self.config.field, t, b.x_m, b.y_m, b.z_m, last_attacks)
        if event is None:
            return
        if event.kind in ("goal_yellow", "goal_blue"):
            colour = event.kind[5:]
            team = 0 if self.attacks(0) == colour else 1
            self.score[team] += 1
            self.goals.append({"t": round(t, 2), "team": team, "goal": colour,
                               "touched_last_by_robot": self._last_touch_robot,
                               "touched_last_by_team": self._last_touch_team,
                               "last_touch_s": None if self._last_touch_s is None else round(self._last_touch_s, 3),
                               "last_touch_from": "contacts",
                               "own_goal": self._last_touch_team not in (None, team),
                               "last_touch_xy_m": self._last_touch_xy if self._last_touch_robot is not None else None,
                               "defenders": self._defenders(1 - team, truth)})
            self._event(t, "goal", team=team, score=list(self.score))
            self._command(f"SCORE:{self.setup.team_numbers[team]}")
            self.set_piece = None
            self.kick_off_team_index = 1 - team
            if abs(self.score[0] - self.score[1]) >= self.config.goal_difference_limit:
                self._finish(t, "goal difference")
                return
            self._place_ball(sim, 0.0, 0.0)
            self._enter(GameState.READY, t)
            return
        for_team = 1 - self._last_touch_team if self._last_touch_team is not None else 0
        self._place_ball(sim, *event.replace_xy_m)
        secondary = {"throw_in": SecondaryState.THROW_IN, "goal_kick": SecondaryState.GOAL_KICK,
                     "corner_kick": SecondaryState.CORNER_KICK}[event.kind]
        self.set_piece = SetPieceSequence(secondary, for_team, t, self.config.set_piece)
        self._command(self.set_piece.command(self.setup.team_numbers[for_team]))
        self._event(t, event.kind, for_team=for_team, x_m=round(event.x_m, 2), y_m=round(event.y_m, 2),
                    placed=[round(v, 2) for v in event.replace_xy_m])

    def _defenders(self, team: int, truth) -> list[dict]:
        """Where the conceding team's robots stood when the goal fell (how goals are conceded)."""
        n = self.config.players_per_team
        return [{"robot": r, "x_m": round(truth.robots[r].x_m, 2), "y_m": round(truth.robots[r].y_m, 2),
                 "upright": bool(truth.robots[r].upright), "penalised": r in self.penalties}
                for r in range(team * n, (team + 1) * n)]

    def _step_set_piece(self, t: float) -> None:
        """Sub-modes 0 -> 1 -> 2 -> NORMAL with the GameController's timings (SPEC 7a)."""
        piece = self.set_piece
        step = piece.due(t) if piece is not None else None
        if piece is None or step is None:
            return
        piece.take(step, t)
        self._command(piece.command(self.setup.team_numbers[piece.team_index], step))
        self._event(t, "set_piece", step=step, for_team=piece.team_index, team_was_ready=piece.team_ready)
        if piece.executed:
            self.set_piece = None

    def receive_return(self, robot: int, data: bytes) -> None:
        """A robot's return packet: 3 moves its team's goalkeeper flag, 4 readies its set piece."""
        packet = self.return_decoder.decode(data)
        self.returns_received += 1
        if packet is None:
            return
        team = self.team_of(robot)
        if packet.team != self.setup.team_numbers[team]:
            return  # a robot speaking for another team: the GameController ignores it too
        if packet.message == ReturnMessage.GOALKEEPER and self.goalkeepers[team] != packet.player:
            self.goalkeepers[team] = packet.player
            self.builder.setup = replace(self.builder.setup, goalkeepers=tuple(self.goalkeepers))
            self._event(self._now_s, "goalkeeper", team=team, player=packet.player)
        elif packet.message == ReturnMessage.READY_TO_EXECUTE and self.set_piece is not None \
                and self.set_piece.team_index == team:
            self.set_piece.team_says_ready()

    def _watch_robots(self, sim, t: float, off_field: bool = True, truth=None) -> None:
        cfg = self.config
        f = cfg.field
        for r, robot in enumerate((truth or sim.truth()).robots):
            if r in self.penalties:
                continue
            if not robot.upright:
                self._fallen_since.setdefault(r, t)
                self._up_since.pop(r, None)
            elif t - self._up_since.setdefault(r, t) >= cfg.recovered_after_s:
                self._fallen_since.pop(r, None)  # up for good, not a failed get-up attempt
            off = off_field and not f.inside_field(robot.x_m, robot.y_m, margin_m=-cfg.off_field_margin_m)
            if off:
                self._off_since.setdefault(r, t)
            else:
                self._off_since.pop(r, None)
            if t - self._fallen_since.get(r, t) >= cfg.incapable_after_s:
                self._penalise(sim, r, t, Penalty.PICKUP_OR_INCAPABLE, "fallen too long")
            elif t - self._off_since.get(r, t) >= cfg.off_field_after_s:
                self._penalise(sim, r, t, Penalty.PICKUP_OR_INCAPABLE, "off the field too long")

    def _penalise(self, sim, r: int, t: float, penalty: int, why: str) -> None:
        self.penalties[r] = (penalty, t + self.config.removal_s)
        self._fallen_since.pop(r, None)
        self._off_since.pop(r, None)
        self.hand.lift(sim, r, t, self.hand.removal_spot(r))
        player = r % self.config.players_per_team + 1
        self._event(t, "penalty", robot=r, team=self.team_of(r), player=player,
                    penalty=Penalty(penalty).name, why=why, seconds=self.config.removal_s)
        word = {Penalty.PICKUP_OR_INCAPABLE: "INCAPABLE" if "fallen" in why else "PICKUP",
                Penalty.BALL_MANIPULATION: "BALL_MANIPULATION", Penalty.PHYSICAL_CONTACT: "PHYSICAL_CONTACT"}
        self._command(f"PENALTY:{self.setup.team_numbers[self.team_of(r)]}:{player}:{word.get(penalty, 'PICKUP')}")

    def _sideline(self, sim, r: int) -> None:
        """The referee's hand stands the robot on its removal spot now."""
        self.hand.place(sim, r, self.hand.removal_spot(r))

    def _release_penalties(self, sim, t: float) -> None:
        for r, (penalty, until) in list(self.penalties.items()):
            if t >= until:
                del self.penalties[r]
                self.hand.cancel(r)  # released before the hand came: it stays where it is
                self._event(t, "unpenalised", robot=r, team=self.team_of(r))

    def _end_half(self, sim, t: float) -> None:
        if self.first_half:
            self._event(t, "half_time", score=list(self.score))
            self.first_half = False
            self.played_s = 0.0
            self.kick_off_team_index = 1
            self.set_piece = None
            self._command("STATE:FINISH")
            self._command("STATE:SECOND-HALF")
            self._place_ball(sim, 0.0, 0.0)
            for r in range(2 * self.config.players_per_team):  # the sides are swapped now
                self.hand.lift(sim, r, t, self.hand.removal_spot(r) if r in self.penalties else self.hand.start_spot(r))
            self._enter(GameState.INITIAL, t)  # its end sends the kick-off and READY
        else:
            self._finish(t, "end of the second half")

    def _finish(self, t: float, why: str) -> None:
        self.finished = True
        self._enter(GameState.FINISHED, t)
        self._event(t, "finished", why=why, score=list(self.score))

    # --- the network ---------------------------------------------------------------------------
    def secs_remaining(self) -> int:
        return int(max(0.0, self.config.half_s - self.played_s))

    def packet(self, t: float) -> bytes:
        piece = self.set_piece
        sec_state = piece.kind if piece is not None else SecondaryState.NORMAL
        info = (self.setup.team_numbers[piece.team_index], piece.mode, 0, 0) if piece is not None else (0, 0, 0, 0)
        penalties = {(self.team_of(r), r % self.config.players_per_team + 1): (p, int(max(0, until_p - t)))
                     for r, (p, until_p) in self.penalties.items()}
        return self.builder.build(
            self.state, first_half=self.first_half,
            kick_off_team=self.setup.team_numbers[self.kick_off_team_index],
            secondary_state=sec_state,
            secondary_state_info=info,
            secs_remaining=self.secs_remaining(), scores=(self.score[0], self.score[1]), penalties=penalties,
        )

    def _send(self, sim, t: float) -> None:
        if not self.broadcast or t + 1e-9 < self._next_packet_s:
            return
        self._next_packet_s = t + self.config.packet_interval_s
        data = self.packet(t)
        self.packets_sent += 1
        self.last_packet_state = self.state
        for r in range(sim.robot_count):
            sim.deliver(r, data)
