"""The field player's automaton, Table I and Section IV.B of the paper, as data (SPEC section 6).

The paper's formal list reads "(E2, T2) = E2"; its text says T2 leads from E1 to E2, which is what
this table follows. T8 ("ball is lost") leaves both E5 and E6 for E3. T12 ("robot has fallen")
leads from every state, E8 included, to E8.
"""

from __future__ import annotations

from robotstadium.behavior.fsm import AutomatonTable

#: what the get-up does in this model (motion/get_up.py, GetUpConfig): it rises from the front,
#: and a robot lying on its back rolls over first. The paper does the opposite (it stands up only
#: from the back), which does not stand in this model; both tables show the code's way.
GET_UP_MEANING = "stand up from the front (roll over first when lying on the back)"

STATES: dict[str, str] = {
    "E1": "seek the opposite goal (both posts / left only / right only / none)",
    "E2": "self-localisation by triangulation from the posts and the neck angles",
    "E3": "seek the ball (orange blob, head sweeps at two elevations)",
    "E4": "ball localisation in the robot and field frames",
    "E5": "walk to the ball, keeping it in view",
    "E6": "adjust position: first post plus the offset to the goal centre",
    "E7": "kick to goal in the computed direction",
    "E8": GET_UP_MEANING,
}

EVENTS: dict[str, str] = {
    "T1": "goal not found",
    "T2": "goal found (both posts)",
    "T3": "robot located",
    "T4": "ball not found",
    "T5": "ball found",
    "T6": "ball is away",
    "T7": "ball is close",
    "T8": "ball is lost",
    "T9": "ball at the feet",
    "T10": "robot is positioned",
    "T11": "successful kick",
    "T12": "robot has fallen",
    "T13": "robot has stood up",
}

_TRANSITIONS: dict[tuple[str, str], str] = {
    ("E1", "T1"): "E1",
    ("E1", "T2"): "E2",
    ("E2", "T3"): "E3",
    ("E3", "T4"): "E3",
    ("E3", "T5"): "E4",
    ("E4", "T6"): "E5",
    ("E4", "T7"): "E6",
    ("E5", "T8"): "E3",
    ("E5", "T9"): "E6",
    ("E6", "T10"): "E7",
    ("E6", "T8"): "E3",
    ("E7", "T11"): "E1",
    ("E8", "T13"): "E1",
}
# A fall interrupts whatever the robot does, even a get-up.
_TRANSITIONS.update({(state, "T12"): "E8" for state in STATES})

FIELD_PLAYER_TABLE = AutomatonTable(
    name="field_player",
    states=STATES,
    events=EVENTS,
    transitions=_TRANSITIONS,
    initial="E1",
)
