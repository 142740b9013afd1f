"""Rows collected tick by tick and sent to Rerun as columns.

One `rr.log` call costs about 150 us; at 100 ticks a second for every body of six robots that
would be more than the simulation itself. A `ColumnBuffer` keeps the rows of one entity and
sends them with one `send_columns` call now and then, each row with as many instances as it has
(zero instances: nothing there at that time, e.g. no valid pose estimate).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import rerun as rr

TIMELINE = "sim_time"


class ColumnBuffer:
    def __init__(self, stream: rr.RecordingStream, entity_path: str, archetype: type,
                 fields: tuple[str, ...] = (), **constant: Any) -> None:
        """`fields`: the values every row has (an empty row must empty them, or the last
        non-empty one would still be shown); `constant`: values the same for every instance."""
        self.stream = stream
        self.entity_path = entity_path
        self.archetype = archetype
        self.constant = constant  # per-instance values that never change (a colour, a radius)
        self.times_s: list[float] = []
        self.lengths: list[int] = []
        self.fields: dict[str, list] = {name: [] for name in fields}
        self.rows_sent = 0

    def add(self, time_s: float, **values: Any) -> None:
        """One row; each value is a list (or array) of instances, all of the same length."""
        count = None
        for name, value in values.items():
            items = list(value) if not isinstance(value, np.ndarray) else value
            if count is None:
                count = len(items)
            self.fields.setdefault(name, []).append(items)
        self.times_s.append(time_s)
        self.lengths.append(count or 0)

    def add_empty(self, time_s: float) -> None:
        """A row with no instance: what was shown before is gone from then on."""
        for items in self.fields.values():
            items.append([])
        self.times_s.append(time_s)
        self.lengths.append(0)

    def __len__(self) -> int:
        return len(self.times_s)

    def flush(self) -> None:
        if not self.times_s:
            return
        total = sum(self.lengths)
        columns: dict[str, Any] = {}
        for name, rows in self.fields.items():
            flat = [item for row in rows for item in row]
            columns[name] = np.asarray(flat) if flat and not isinstance(flat[0], (str, bytes)) else flat
        for name, value in self.constant.items():
            columns[name] = [value] * total
        if total == 0:
            columns = {name: [] for name in columns}
        self.stream.send_columns(
            self.entity_path,
            indexes=[rr.TimeColumn(TIMELINE, duration=np.asarray(self.times_s))],
            columns=self.archetype.columns(**columns).partition(self.lengths),
        )
        self.rows_sent += len(self.times_s)
        self.times_s, self.lengths = [], []
        self.fields = {name: [] for name in self.fields}
