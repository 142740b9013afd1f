"""What a robot's software knew and did in one tick, for the replay (never fed back to it).

A `MindProbe` reads a player after its step and returns a `MindSnapshot`: plain numbers and
strings, small enough to cross from a worker process every tick. What its vision found is sent
only on the tick an image was looked at, without the image (the main process has the images).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Detections:
    """What the vision found in one image, in image pixels."""

    camera: str
    time_s: float
    #: (colour, side, centre x, top y or None, bottom y or None, width or None)
    posts: tuple[tuple[str, str, float, float | None, float | None, float | None], ...]
    beacons: tuple[tuple[str, float], ...]  # (name, x)
    ball: tuple[float, float, float] | None  # (x, y, radius)


@dataclass(frozen=True)
class MindSnapshot:
    state: str  # the automaton's state
    motion: str  # the motion being executed
    pose: tuple[float, float, float, bool]  # believed x_m, y_m, theta_rad, valid
    ball: tuple[float, float, bool]  # believed ball x_m, y_m, valid
    role: str | None = None  # team players: goalkeeper, striker, supporter
    game_action: str | None = None  # team players: what the game state asks for (play, stand_still ...)
    detections: Detections | None = None  # only on a tick whose image was looked at
    transitions: tuple[tuple[float, str, str, str], ...] = ()  # fired since the last snapshot: t, from, event, to


def _detections(percepts) -> Detections:
    posts = tuple((p.colour, p.side, float(p.image_x_px), p.image_top_px, p.image_bottom_px, p.width_px)
                  for p in percepts.posts)
    beacons = tuple((b.name, float(b.image_x_px)) for b in percepts.beacons)
    ball = percepts.ball
    return Detections(percepts.camera, float(percepts.time_s), posts, beacons,
                      None if ball is None else (float(ball.image_x_px), float(ball.image_y_px), float(ball.radius_px)))


class MindProbe:
    """Reads players after their step. Keeps per player what it has already reported, so one
    probe serves the players of one process (each worker gets its own copy)."""

    def __init__(self) -> None:
        self._seen: dict[int, tuple[object, object, int]] = {}  # player id -> (percepts, automaton, log length)

    def __call__(self, player) -> MindSnapshot | None:
        player = getattr(player, "player", player)  # the player inside a crash guard
        automaton = getattr(player, "goalkeeper", None) or getattr(player, "behavior", None)
        if automaton is None or not hasattr(automaton, "log"):
            return None  # a player of someone else's: nothing to show but its body
        last_percepts, last_automaton, logged = self._seen.get(id(player), (None, None, 0))
        if automaton is not last_automaton:
            logged = 0  # a team player starts its automaton afresh at every return to play
        log = automaton.log
        transitions = tuple((r.time_s, r.from_state, r.event, r.to_state) for r in log[logged:])
        percepts = player.percepts
        detections = _detections(percepts) if percepts is not None and percepts is not last_percepts else None
        self._seen[id(player)] = (percepts, automaton, len(log))
        pose, ball = player.pose, player.ball
        decision = getattr(player, "decision", None)
        return MindSnapshot(
            state=automaton.state, motion=player.status.motion,
            pose=(float(pose.x_m), float(pose.y_m), float(pose.theta_rad), bool(pose.valid)),
            ball=(float(ball.x_m), float(ball.y_m), bool(ball.valid)),
            role=getattr(player, "role", None), game_action=None if decision is None else str(decision.action),
            detections=detections, transitions=transitions)
