"""Stored runs and comparisons as DataFrames, alike whether they come from a service or from a database."""

from __future__ import annotations

from typing import TYPE_CHECKING

from wmrlab.lab.frames import records_frame

if TYPE_CHECKING:
    import pandas as pd

_DROPPED = ("scenario", "provenance", "scenario_id", "channels")


def runs_frame(runs: list[dict]) -> pd.DataFrame:
    """One row per run, indexed by id: its columns, then one column per metric and per gain (`gain.kx`, …)."""
    rows = []
    for run in runs:
        row = {k: v for k, v in run.items() if k not in _DROPPED and k not in ("metrics", "gains")}
        row.update(run.get("metrics") or {})
        row.update({f"gain.{k}": v for k, v in (run.get("gains") or {}).items()})
        rows.append(row)
    return records_frame(rows, index="id")


def comparison_frame(comparison: dict) -> pd.DataFrame:
    """The runs of a comparison (GET /api/compare) by id: label, controller and each metric's value; the best
    run per metric and the improvement % are in `.attrs["best"]` and `.attrs["improvement"]`."""
    rows = [{"id": r["id"], "label": r["label"], "controller": r["controller"], **r["values"]}
            for r in comparison["runs"]]
    frame = records_frame(rows, index="id")
    frame.attrs["best"] = dict(comparison["best"])
    frame.attrs["improvement"] = {m: dict(per) for m, per in comparison["improvement"].items()}
    return frame
