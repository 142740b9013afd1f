"""A sweep's episodes in SQLite and CSV, each with its point (index and parameters), written as
each finishes; `sweep.json` holds the sweep's definition so that `--resume` continues only the
same sweep."""

from __future__ import annotations

import csv
import json
import sqlite3
from pathlib import Path

from robotstadium.errors import BadInput
from robotstadium.experiments.evaluation import CSV_FIELDS, csv_row

DB_NAME, CSV_NAME, DEFINITION_NAME = "episodes.sqlite", "episodes.csv", "sweep.json"


class SweepStore:
    def __init__(self, out_dir: Path, definition: dict, resume: bool) -> None:
        """`definition`: what makes two sweeps the same (points, episodes, base configuration);
        without `resume` the folder's earlier sweep files are replaced."""
        out_dir.mkdir(parents=True, exist_ok=True)
        self.csv_path, definition_path = out_dir / CSV_NAME, out_dir / DEFINITION_NAME
        if resume and definition_path.exists():
            stored = json.loads(definition_path.read_text())
            if stored != definition:
                changed = sorted(k for k in definition if stored.get(k) != definition[k])
                raise BadInput(f"--resume: {out_dir} holds another sweep (its {', '.join(changed)} differ); "
                               "give the same options, or another --out")
        elif not resume:
            for name in (DB_NAME, CSV_NAME):
                (out_dir / name).unlink(missing_ok=True)
        definition_path.write_text(json.dumps(definition, indent=2) + "\n")
        self.db = sqlite3.connect(out_dir / DB_NAME)
        self.db.execute("CREATE TABLE IF NOT EXISTS episodes (point INTEGER, episode INTEGER, seed INTEGER, "
                        "parameters TEXT, summary TEXT, PRIMARY KEY (point, episode))")
        self.db.commit()

    def done(self) -> dict[tuple[int, int], dict]:
        rows = self.db.execute("SELECT point, episode, summary FROM episodes")
        return {(p, e): json.loads(s) for p, e, s in rows}

    def add(self, key: tuple[int, int], parameters: dict, summary: dict) -> None:
        point, episode = key
        self.db.execute("INSERT OR REPLACE INTO episodes VALUES (?, ?, ?, ?, ?)",
                        (point, episode, summary.get("seed"), json.dumps(parameters), json.dumps(summary)))
        self.db.commit()
        new = not self.csv_path.exists()
        with open(self.csv_path, "a", newline="") as fh:
            w = csv.DictWriter(fh, ("point", "parameters", *CSV_FIELDS), extrasaction="ignore")
            if new:
                w.writeheader()
            w.writerow(dict(csv_row(episode, summary), point=point, parameters=json.dumps(parameters)))


__all__ = ["SweepStore"]
