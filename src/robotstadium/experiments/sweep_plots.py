"""A sweep's plots: goal rate (with its 95 % Wilson interval) and median time to goal against each
swept key, one PNG per key; points that differ in the other keys are drawn as separate series."""

from __future__ import annotations

import math
import re
from pathlib import Path


def _numeric(values: list) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def save_sweep_plots(out_dir: Path, results: list[dict]) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = list(results[0]["parameters"]) if results else []
    paths = []
    for key in keys:
        values = [r["parameters"][key] for r in results]
        numeric = _numeric(values)
        categories = list(dict.fromkeys(values))
        series: dict[str, list[dict]] = {}
        for r in results:
            label = ", ".join(f"{k}={v}" for k, v in r["parameters"].items() if k != key)
            series.setdefault(label, []).append(r)
        fig, (rate_ax, time_ax) = plt.subplots(1, 2, figsize=(11, 4))
        for label, rows in series.items():
            rows = sorted(rows, key=lambda r: r["parameters"][key] if numeric else categories.index(r["parameters"][key]))
            x = [r["parameters"][key] if numeric else categories.index(r["parameters"][key]) for r in rows]
            rate = [r["goal_rate"] if r["goal_rate"] is not None else math.nan for r in rows]
            low = [g - r["goal_rate_ci95"][0] if r["goal_rate_ci95"] else 0.0 for g, r in zip(rate, rows)]
            high = [r["goal_rate_ci95"][1] - g if r["goal_rate_ci95"] else 0.0 for g, r in zip(rate, rows)]
            rate_ax.errorbar(x, rate, yerr=[low, high], marker="o", capsize=4, label=label or None)
            median = [r["time_to_goal_s_median"] if r["time_to_goal_s_median"] is not None else math.nan for r in rows]
            time_ax.plot(x, median, marker="o", label=label or None)
        for ax, title in ((rate_ax, "goal rate (95 % Wilson interval)"), (time_ax, "median time to goal (s, simulated)")):
            ax.set_xlabel(key)
            ax.set_title(title)
            if not numeric:
                ax.set_xticks(range(len(categories)), [str(c) for c in categories])
            if len(series) > 1:
                ax.legend(fontsize="small")
        rate_ax.set_ylim(-0.02, 1.02)
        fig.suptitle(f"{results[0]['episodes']} episodes a point")
        fig.tight_layout()
        path = out_dir / f"sweep_{re.sub(r'[^A-Za-z0-9_.-]', '_', key)}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        paths.append(path)
    return paths


__all__ = ["save_sweep_plots"]
