"""The best of the run records handed, metric by metric, as the thesis's Tables 5.10–5.15 mark it.

For every ranked metric (lower is better; the time of the peak and the settling time are not ranked, see
`wmrlab.core.metric_definitions`) the best run is marked and its improvement over each other run is given as
the reduction (other − best)/other in percent (`reports.reduction`, the tables' own). Diverged and lost runs
(wmrlab.core.limits) are never ranked, nor improved on.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from wmrlab.core.limits import lost_tracking
from wmrlab.core.metric_definitions import ranked_metrics
from wmrlab.records.runs import RUN_METRICS, RunRecord
from wmrlab.reports.reduction import reduction

RANKED = frozenset(ranked_metrics())


@dataclass(frozen=True)
class Comparison:
    runs: list[RunRecord]
    metrics: list[str]
    best: dict[str, int | None]  # metric -> id of the best run (None when no run has a value)
    improvement: dict[str, dict[int, float | None]]  # metric -> run id -> % reduction by the best run


def compare(runs: Sequence[RunRecord], metrics: Sequence[str] = RUN_METRICS) -> Comparison:
    """The best run of each metric and its improvement over the others, in the order the runs are handed."""
    best: dict[str, int | None] = {}
    gains: dict[str, dict[int, float | None]] = {}
    # a diverged run's metrics stop where it stopped, and a lost one ends far off: neither is ranked
    failed = {r.id for r in runs if r.diverged or lost_tracking(r.metrics.get("final_epose"), r.diverged)}
    for metric in metrics:
        values = {r.id: r.metrics.get(metric) for r in runs}
        finite = {i: v for i, v in values.items() if v is not None and math.isfinite(v) and i not in failed}
        if not finite or metric not in RANKED:
            best[metric], gains[metric] = None, {}
            continue
        winner = min(finite, key=lambda i: (finite[i], list(values).index(i)))
        best[metric] = winner
        gains[metric] = {i: reduction(finite[winner], v) for i, v in finite.items() if i != winner}
    return Comparison(runs=list(runs), metrics=list(metrics), best=best, improvement=gains)
