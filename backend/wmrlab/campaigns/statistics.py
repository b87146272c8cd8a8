"""A campaign's summary per controller: distributions, worst cases, per-grid-point statistics, band crossing.

Statistics of a metric are taken over the samples that did not diverge (a diverged run's metrics cover only
its samples before the divergence); the fraction that diverged is reported beside them, and a diverged sample
ranks as worse than every converged one (earlier divergence worse). std is the sample standard deviation
(ddof = 1; 0 for one sample); percentiles interpolate linearly (numpy's default).
"""

from __future__ import annotations

import math
import warnings
from typing import Any

import numpy as np

from wmrlab.campaigns.band import BandSpec
from wmrlab.campaigns.quantities import QUANTITIES
from wmrlab.campaigns.result_arrays import ResultArrays
from wmrlab.core.limits import LOST_TRACKING_RULE
from wmrlab.core.metrics import METRIC_NAMES, REALISM_METRIC_NAMES
from wmrlab.errors import SpecError

PERCENTILES = (5, 25, 50, 75, 95)
STATISTICS = ("mean", "std", "min", "p5", "p25", "p50", "p75", "p95", "max")
WORST_CASES = 5


def describe(values: np.ndarray) -> dict[str, float] | None:
    """mean, std, min, p5 … p95, max of finite values; None when there are none."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    if values.size == 0:
        return None
    q = np.percentile(values, PERCENTILES)
    std = float(np.std(values, ddof=1)) if values.size > 1 else 0.0
    return {"mean": float(values.mean()), "std": std, "min": float(values.min()),
            **{f"p{p}": float(v) for p, v in zip(PERCENTILES, q)}, "max": float(values.max())}


def worst_cases(arrays: ResultArrays, slot: int, metric: str, count: int = WORST_CASES) -> list[dict[str, Any]]:
    """The `count` worst samples of one controller: diverged first (earliest first), then the largest metric."""
    values = arrays.metric(slot, metric)
    diverged = arrays.diverged(slot)
    at = arrays.metric(slot, "diverged_at")
    order = np.lexsort((-np.nan_to_num(values, nan=np.inf), np.where(diverged, at, np.inf), ~diverged))
    out = []
    for index in order[:count]:
        index = int(index)
        out.append({"sample": index, "parameters": arrays.sample_parameters(index),
                    "grid_index": [int(i) for i in arrays.grid_index[index]], "value": _finite(values[index]),
                    "diverged": bool(diverged[index]),
                    "diverged_at": float(at[index]) if diverged[index] else None})
    return out


def controller_summary(arrays: ResultArrays, slot: int, metric: str) -> dict[str, Any]:
    diverged = arrays.diverged(slot)
    lost = arrays.lost_tracking(slot)
    converged = ~diverged
    count = arrays.samples
    return {
        "label": arrays.labels[slot], "controller": arrays.controllers[slot], "count": count,
        "diverged": float(diverged.mean()) if count else 0.0, "diverged_count": int(diverged.sum()),
        "lost_tracking": float(lost.mean()) if count else 0.0, "lost_tracking_count": int(lost.sum()),
        "statistics": {name: describe(arrays.metric(slot, name)[converged]) for name in summary_metrics(arrays)},
        "worst": worst_cases(arrays, slot, metric),
    }


def summary_metrics(arrays: ResultArrays) -> tuple[str, ...]:
    """The metrics a summary describes: the thesis's, and the realism ones when the samples have the layers."""
    return METRIC_NAMES + REALISM_METRIC_NAMES if arrays.realistic else METRIC_NAMES


def point_statistics(arrays: ResultArrays, slot: int, metric: str) -> dict[str, list]:
    """Per grid point (flattened, C order): each statistic of the metric over its converged draws, and the
    fraction of its draws that diverged."""
    shape = arrays.grid_shape
    points = math.prod(shape)
    flat = np.ravel_multi_index(tuple(arrays.grid_index.T), shape) if shape else np.zeros(arrays.samples, int)
    counts = np.bincount(flat, minlength=points)
    width = max(int(counts.max()) if counts.size else 0, 1)
    matrix = np.full((points, width), np.nan)
    rank = np.zeros(arrays.samples, dtype=int)
    seen = np.zeros(points, dtype=int)
    for i, p in enumerate(flat):  # position of each sample among its point's draws
        rank[i] = seen[p]
        seen[p] += 1
    values = np.where(arrays.diverged(slot), np.nan, arrays.metric(slot, metric))
    matrix[flat, rank] = values
    diverged = np.zeros(points)
    np.add.at(diverged, flat, arrays.diverged(slot).astype(float))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # points with no converged draw give NaN: null
        finite = np.sum(np.isfinite(matrix), axis=1)
        stats = {
            "mean": np.nanmean(matrix, axis=1),
            "std": np.where(finite > 1, np.nanstd(matrix, axis=1, ddof=1), np.where(finite == 1, 0.0, np.nan)),
            "min": np.nanmin(matrix, axis=1),
            **{f"p{p}": np.nanpercentile(matrix, p, axis=1) for p in PERCENTILES},
            "max": np.nanmax(matrix, axis=1),
        }
    out = {name: [_finite(v) for v in column] for name, column in stats.items()}
    out["diverged"] = [float(d / c) if c else None for d, c in zip(diverged, counts)]
    out["count"] = [int(c) for c in counts]
    return out


def band_crossing(arrays: ResultArrays, slot: int, band: BandSpec,
                  points: dict[str, list] | None = None) -> dict[str, Any]:
    """Along the one grid axis: the first value at which the band's statistic of its metric leaves the band.

    A point where any draw diverged, or none converged, lies outside the band.
    """
    points = points or point_statistics(arrays, slot, band.metric)
    series = points[band.statistic]
    first = series[0]
    low, high = band.limits(first if first is not None else math.nan)
    axis = arrays.grid_values[0]
    leaves_at = last_inside = None
    for value, stat, diverged in zip(axis, series, points["diverged"]):
        outside = stat is None or bool(diverged) or not (low <= stat <= high)
        if outside:
            leaves_at = value
            break
        last_inside = value
    return {"label": arrays.labels[slot], "controller": arrays.controllers[slot], "leaves_at": leaves_at,
            "last_inside": last_inside, "limits": [_finite(low), _finite(high)], "values": series}


def summarise(arrays: ResultArrays, metric: str = "rms_epose", band: BandSpec | None = None) -> dict[str, Any]:
    """The whole summary: quantities, per-controller distributions and worst cases of `metric`, per-point
    statistics on a grid, and, for a 1-D sweep with a band, where each controller leaves it."""
    if metric not in summary_metrics(arrays):
        raise SpecError("metric", metric, f"allowed: {', '.join(summary_metrics(arrays))}")
    grid = None
    if arrays.grid_names:
        grid = {"names": list(arrays.grid_names), "values": [list(v) for v in arrays.grid_values],
                "shape": list(arrays.grid_shape)}
    quantities = [{"name": name, "unit": QUANTITIES[name].unit, "grid": name in arrays.grid_names}
                  for name in arrays.names]
    controllers = [controller_summary(arrays, slot, metric) for slot in range(len(arrays.labels))]
    points = [{"label": label, **point_statistics(arrays, slot, metric)} for slot, label in enumerate(arrays.labels)] \
        if grid else None
    band_summary = None
    if band is not None and len(arrays.grid_names) == 1 and arrays.samples:
        crossings = [band_crossing(arrays, slot, band, points[slot] if band.metric == metric else None)
                     for slot in range(len(arrays.labels))]
        band_summary = {**band.model_dump(mode="json"), "quantity": arrays.grid_names[0],
                        "description": band.describe(), "controllers": crossings}
    return {"metric": metric, "samples": arrays.samples, "quantities": quantities, "grid": grid,
            "controllers": controllers, "points": points, "band": band_summary,
            "lost_tracking_rule": LOST_TRACKING_RULE}


def _finite(value) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None
