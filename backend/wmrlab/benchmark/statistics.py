"""A benchmark's statistics: per cell median, IQR and worst over seeds; anytime curves; Friedman and
pairwise Wilcoxon signed-rank tests with Holm's correction (Demšar 2006, Derrac et al. 2011).

Across optimizers the blocks are the problems (controller × scenario), each optimizer's value there its
median over seeds. Across controllers, per scenario, the blocks are (optimizer, seed): the same tuning
effort for every controller. Lower objectives are better.
"""

from __future__ import annotations

import warnings
from collections import defaultdict
from collections.abc import Sequence
from itertools import combinations

import numpy as np
from scipy import stats

from wmrlab.benchmark.result import CellResult, best_so_far_at

ANYTIME_POINTS = 30


def cell_summaries(results: Sequence[CellResult]) -> list[dict]:
    """Per (controller, scenario, optimizer): median, q25, q75, IQR, best and worst objective over seeds,
    the seed of the best tuning, and how many seeds ended diverged."""
    groups: dict[tuple, list[CellResult]] = defaultdict(list)
    for r in results:
        groups[(r.controller, r.scenario, r.optimizer)].append(r)
    out = []
    for (controller, scenario, optimizer), cells in groups.items():
        values = np.array([c.best_objective for c in cells])
        q25, median, q75 = np.percentile(values, [25, 50, 75])
        best = cells[int(np.argmin(values))]
        out.append({"controller": controller, "scenario": scenario, "optimizer": optimizer, "n": len(cells),
                    "median": float(median), "q25": float(q25), "q75": float(q75), "iqr": float(q75 - q25),
                    "best": float(values.min()), "worst": float(values.max()), "best_seed": best.seed,
                    "best_gains": best.best_gains, "diverged": sum(c.diverged_best for c in cells)})
    return out


def anytime_curves(results: Sequence[CellResult], budget: int, first: int,
                   points: int = ANYTIME_POINTS) -> list[dict]:
    """Per (controller, scenario, optimizer): the median (and quartiles) over seeds of the best objective so
    far at `points` evenly spaced simulation counts from `first` (every optimizer's first batch, the
    population) to the budget."""
    first = min(first, budget)
    spent = np.unique(np.linspace(first, budget, points).round().astype(int))
    groups: dict[tuple, list[np.ndarray]] = defaultdict(list)
    for r in results:
        groups[(r.controller, r.scenario, r.optimizer)].append(best_so_far_at(r.anytime, spent))
    out = []
    for (controller, scenario, optimizer), curves in groups.items():
        stacked = np.vstack(curves)
        stacked[~np.isfinite(stacked)] = np.nan  # before a seed's first generation
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # no seed there yet: None
            q25, median, q75 = np.nanpercentile(stacked, [25, 50, 75], axis=0)
        out.append({"controller": controller, "scenario": scenario, "optimizer": optimizer,
                    "simulations": spent.tolist(), "median": _finite(median), "q25": _finite(q25),
                    "q75": _finite(q75)})
    return out


def _finite(values: np.ndarray) -> list[float | None]:
    return [float(v) if np.isfinite(v) else None for v in values]


def holm(p_values: Sequence[float]) -> list[float]:
    """Holm's step-down adjusted p-values (Holm 1979): p_(i) · (m − i + 1), made monotone, capped at 1."""
    p = np.asarray(p_values, dtype=float)
    m = len(p)
    order = np.argsort(p, kind="stable")
    adjusted = np.empty(m)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p[i]))
        adjusted[i] = running
    return adjusted.tolist()


def compare(samples: dict[str, np.ndarray], alpha: float) -> dict:
    """Friedman's test over the groups (rows of every array are the same blocks) and pairwise two-sided
    Wilcoxon signed-rank tests, Holm-corrected; a pair's `better` is the group of lower median, `significant`
    when its adjusted p < alpha, `wins_a` and `wins_b` the blocks where a, b is the lower."""
    names = list(samples)
    blocks = len(next(iter(samples.values()))) if samples else 0
    friedman = None
    if len(names) >= 3 and blocks >= 2:
        statistic, p = stats.friedmanchisquare(*(samples[n] for n in names))
        friedman = {"statistic": _number(statistic), "p": _number(p), "groups": len(names), "blocks": blocks}
    pairs = []
    for a, b in combinations(names, 2):
        pairs.append({"a": a, "b": b, "median_a": float(np.median(samples[a])),
                      "median_b": float(np.median(samples[b])), "wins_a": int(np.sum(samples[a] < samples[b])),
                      "wins_b": int(np.sum(samples[b] < samples[a])), **_wilcoxon(samples[a], samples[b])})
    for pair, adjusted in zip(pairs, holm([pair["p"] for pair in pairs])):
        pair["p_holm"] = adjusted
        pair["better"] = pair["a"] if pair["median_a"] < pair["median_b"] else (
            pair["b"] if pair["median_b"] < pair["median_a"] else None)
        pair["significant"] = bool(adjusted < alpha and pair["better"] is not None)
    mean_ranks = None
    if blocks:
        ranks = stats.rankdata(np.column_stack([samples[n] for n in names]), axis=1)
        mean_ranks = dict(zip(names, ranks.mean(axis=0).tolist()))
    return {"groups": names, "blocks": blocks, "friedman": friedman, "pairs": pairs, "mean_ranks": mean_ranks}


def _wilcoxon(x: np.ndarray, y: np.ndarray) -> dict:
    if len(x) < 2 or np.all(x == y):
        return {"statistic": None, "p": 1.0}  # no differences: nothing to test
    statistic, p = stats.wilcoxon(x, y)
    return {"statistic": _number(statistic), "p": _number(p, default=1.0)}


def _number(value, default=None):
    value = float(value)
    return value if np.isfinite(value) else default


def optimizer_tests(summaries: Sequence[dict], alpha: float) -> dict:
    """Optimizers compared over the problems (controller × scenario) by their median objective."""
    problems = sorted({(s["controller"], s["scenario"]) for s in summaries})
    medians = {(s["controller"], s["scenario"], s["optimizer"]): s["median"] for s in summaries}
    optimizers = list(dict.fromkeys(s["optimizer"] for s in summaries))
    problems = [(c, s) for c, s in problems if all((c, s, o) in medians for o in optimizers)]  # complete ones
    samples = {o: np.array([medians[(c, s, o)] for c, s in problems]) for o in optimizers}
    return {"blocks_are": "controller × scenario (median over seeds)", **compare(samples, alpha)}


def controller_tests(results: Sequence[CellResult], alpha: float) -> list[dict]:
    """Per scenario, the controllers compared over (optimizer, seed) blocks: equal tuning effort."""
    values = {(r.controller, r.scenario, r.optimizer, r.seed): r.best_objective for r in results}
    out = []
    for scenario in dict.fromkeys(r.scenario for r in results):
        controllers = list(dict.fromkeys(r.controller for r in results if r.scenario == scenario))
        blocks = sorted({(r.optimizer, r.seed) for r in results if r.scenario == scenario})
        blocks = [(o, seed) for o, seed in blocks if all((c, scenario, o, seed) in values for c in controllers)]
        samples = {c: np.array([values[(c, scenario, o, seed)] for o, seed in blocks]) for c in controllers}
        out.append({"scenario": scenario, "blocks_are": "optimizer × seed", **compare(samples, alpha)})
    return out
