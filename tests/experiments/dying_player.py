"""A player whose process dies (as if killed) when it attacks the blue goal: for the backends'
tests. Deterministic, so a backend that replays the episodes in flight finds the same one again."""

import os

from robotstadium.builtin_players import paper


class Dying:
    def __init__(self, context):
        self.inner, self.attack = paper(context), context.attack

    def step(self, frame):
        if self.attack == "blue" and frame.time_s > 0.2:
            os._exit(3)
        return self.inner.step(frame)


def make(context):
    return Dying(context)
