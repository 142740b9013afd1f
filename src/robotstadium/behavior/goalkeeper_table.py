"""The goalkeeper's automaton as data, in the style of the paper's Table I.

The paper leaves the goalkeeper to future work; this table is the project's own design *(choice)*.
States are G1..G5 and events K1..K9 so that they are never confused with the field player's
E1..E8 / T1..T13 in logs. As for the field player, a fall (K8) leads from every state to G5.
"""

from __future__ import annotations

from robotstadium.behavior.field_player_table import GET_UP_MEANING
from robotstadium.behavior.fsm import AutomatonTable

STATES: dict[str, str] = {
    "G1": "seek the ball (head sweep from the goal)",
    "G2": "guard: stand on the line between the ball and the goal centre, in the goal area",
    "G3": "block: step to where the shot will cross the goal line",
    "G4": "clear: walk to the ball in the goal area and kick it away",
    "G5": GET_UP_MEANING,
}

EVENTS: dict[str, str] = {
    "K1": "ball not found",
    "K2": "ball found",
    "K3": "ball is lost",
    "K4": "shot on goal (ball approaching fast)",
    "K5": "shot is over (ball stopped, blocked or passed)",
    "K6": "ball in the goal area, no teammate nearer it",
    "K7": "ball cleared (kicked, or out of the goal area), or a teammate nearer it",
    "K8": "robot has fallen",
    "K9": "robot has stood up",
}

_TRANSITIONS: dict[tuple[str, str], str] = {
    ("G1", "K1"): "G1",
    ("G1", "K2"): "G2",
    ("G2", "K3"): "G1",
    ("G2", "K4"): "G3",
    ("G2", "K6"): "G4",
    ("G3", "K5"): "G2",
    ("G4", "K3"): "G1",
    ("G4", "K4"): "G3",  # a shot while walking out to the ball: blocking comes first
    ("G4", "K7"): "G2",
    ("G5", "K9"): "G1",
}
_TRANSITIONS.update({(state, "K8"): "G5" for state in STATES})

GOALKEEPER_TABLE = AutomatonTable(
    name="goalkeeper",
    states=STATES,
    events=EVENTS,
    transitions=_TRANSITIONS,
    initial="G1",
)
