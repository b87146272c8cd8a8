"""A benchmark's results in words: counts of problems and tunings won, and the corrected p-value, against data
whose answer is built in and scipy's test on it."""

from __future__ import annotations

import numpy as np
from scipy import stats

from wmrlab.benchmark import BenchmarkSpec, benchmark_report
from wmrlab.benchmark.findings import p_words
from wmrlab.benchmark.result import CellResult

SPEC = BenchmarkSpec.parse({"controllers": ["bsc", "bsc_npid"], "scenarios": ["circle"],
                            "optimizers": ["ga", "cmaes"], "seeds": 10})


def _cell(controller, scenario, optimizer, seed, best):
    return CellResult(controller=controller, scenario=scenario, optimizer=optimizer, seed=seed,
                      best_objective=float(best), best_gains={}, evaluations=1, elapsed=0.0, stopped_by="budget",
                      diverged_best=False, anytime=[[1, float(best)]])


def test_optimizer_and_controller_sentences_count_the_wins_and_quote_the_corrected_p():
    # 20 problems (10 "scenarios" × 2 controllers, one seed): CMA-ES lower on exactly 14 of them
    rng = np.random.default_rng(7)
    ga = rng.uniform(1, 2, 20)
    cmaes = ga + np.where(np.arange(20) < 14, -0.5, 0.1)
    cells = [_cell(c, f"s{k}", o, 1, values[2 * k + i]) for k in range(10) for i, c in enumerate(("bsc", "bsc_npid"))
             for o, values in (("ga", ga), ("cmaes", cmaes))]
    # one scenario where BSC+NPID is lower than BSC in 9 of the 10 (optimizer, seed) blocks
    bsc = rng.uniform(1, 2, 10)
    npid = bsc - np.where(np.arange(10) < 9, 0.3, -0.3)
    cells += [_cell("bsc", "circle", "ga", seed, v) for seed, v in enumerate(bsc)]
    cells += [_cell("bsc_npid", "circle", "ga", seed, v) for seed, v in enumerate(npid)]
    report = benchmark_report(SPEC, [c for c in cells if c.scenario != "circle"])
    optimizers = [f for f in report["findings"] if f["kind"] == "optimizers" and f["test"] == "wilcoxon"]
    assert len(optimizers) == 1
    p = stats.wilcoxon(ga, cmaes).pvalue  # one pair: Holm leaves it as it is
    assert optimizers[0]["text"] == (f"CMA-ES finds better gains than the GA on 14 of 20 problems; the difference "
                                     f"is {'significant' if p < 0.05 else 'not significant'} after correction "
                                     f"({p_words(p)}).")
    report = benchmark_report(SPEC, [c for c in cells if c.scenario == "circle"])
    (controllers,) = [f for f in report["findings"] if f["kind"] == "controllers"]
    p = stats.wilcoxon(bsc, npid).pvalue
    assert controllers["text"].startswith("On circle, BSC+NPID tracks better than BSC (lower ITAE) in 9 of 10 "
                                          "tunings of equal effort; the difference is ")
    assert controllers["text"].endswith(f"after correction ({p_words(p)}).") and controllers["better"] == "bsc_npid"


def test_the_side_lower_on_more_problems_is_named_first_even_when_its_median_is_higher():
    # DE lower on 3 of 4 problems by a little, much higher on the fourth: the sentence follows the count
    ga, de = np.array([1.0, 2.0, 3.0, 4.0]), np.array([0.9, 1.9, 5.0, 3.9])  # medians 2.5 and 2.9
    cells = [_cell(c, s, o, 1, values[2 * k + i]) for k, s in enumerate(("a", "b")) for i, c in
             enumerate(("bsc", "bsc_npid")) for o, values in (("ga", ga), ("de", de))]
    spec = SPEC.model_copy(update={"optimizers": SPEC.optimizers[:1]})
    (finding,) = [f for f in benchmark_report(spec, cells)["findings"] if f["kind"] == "optimizers"]
    assert finding["text"].startswith("DE finds better gains than the GA on 3 of 4 problems; ")


def test_p_values_in_words():
    assert [p_words(p) for p in (0.0031, 0.0004, 1.0, 0.05)] == ["p = 0.0031", "p < 0.001", "p = 1", "p = 0.05"]
