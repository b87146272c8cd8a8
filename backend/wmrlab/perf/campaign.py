"""Figures of robustness campaigns: the thesis's disturbance claim reproduced for the three controllers on both
references, and the 1,000-sample Monte Carlo of 10-s runs against sequential `simulate()` calls.

The Monte Carlo baseline is `simulate()` (one run with its full series, the way a script would loop) on the
first samples of the same campaign, extrapolated to all of them; ratio = baseline / value (>1: faster).
"""

from __future__ import annotations

import time

from wmrlab.campaigns import CampaignSpec, load_campaign, run_campaign
from wmrlab.campaigns.expansion import expand
from wmrlab.campaigns.quantities import apply_to_setup
from wmrlab.core import simulate
from wmrlab.paths import experiments_dir

DISTURBANCE_PRESETS = ("disturbance-linear", "disturbance-eight")
MONTE_CARLO = "monte-carlo-linear"
BASELINE_SAMPLES = 40  # samples simulated one by one per controller for the baseline


def _preset(name: str) -> CampaignSpec:
    return load_campaign(experiments_dir() / "campaigns" / f"{name}.toml")


def disturbance_figures(name: str) -> list[dict]:
    """Per controller: the amplitude at which RMS e_pose leaves the preset's band, and its rise at 12 N·m."""
    spec = _preset(name)
    result = run_campaign(spec)
    band = result.summary()["band"]
    reference = name.split("-", 1)[1]
    out = []
    for crossing in band["controllers"]:
        values = crossing["values"]
        rise = 100.0 * (values[-1] / values[0] - 1.0)
        figure = {"name": f"campaign: {reference}, {crossing['label']} leaves the band at", "unit": "N·m",
                  "note": f"band: {band['description']} (limit {crossing['limits'][1]:.5f} m); "
                          f"RMS e_pose {values[0]:.5f} m at 0, +{rise:.1f} % at 12 N·m"}
        if crossing["leaves_at"] is None:
            figure.update(value="-", note="inside up to 12 N·m; " + figure["note"])
        else:
            figure["value"] = crossing["leaves_at"]
        out.append(figure)
    out.append({"name": f"campaign: {reference} disturbance sweep", "value": result.elapsed, "unit": "s",
                "note": f"{result.evaluations} simulations of {spec.base.duration:g} s"})
    return out


def _sequential_baseline(spec: CampaignSpec, count: int) -> float:
    """Seconds per simulation of `simulate()` over the first `count` samples of every controller."""
    samples = expand(spec, spec.seed)
    setups = [apply_to_setup(c.scenario.to_setup(), samples.parameters(i))
              for c in spec.controllers for i in range(min(count, len(samples)))]
    start = time.perf_counter()
    for setup in setups:
        simulate(setup)
    return (time.perf_counter() - start) / len(setups)


def monte_carlo_figures(quick: bool) -> list[dict]:
    """The campaign and the baseline measured alternately, twice each, the best of each kept (the machine is
    shared: alternating keeps a busy moment from favouring one side)."""
    spec = _preset(MONTE_CARLO)
    if quick:
        spec = CampaignSpec.parse({**spec.normalised(), "samples": 100})
    count = 10 if quick else BASELINE_SAMPLES
    run_campaign(spec.model_copy(update={"samples": 1}))  # the compiled kernels loaded
    simulate(spec.controllers[0].scenario.to_setup())
    results, per_run = [], []
    for _ in range(2):
        per_run.append(_sequential_baseline(spec, count))
        results.append(run_campaign(spec))
    first, second = results
    elapsed = min(r.elapsed for r in results)
    baseline = min(per_run) * first.evaluations
    same = first.summary() == second.summary() and (first.arrays.metrics == second.arrays.metrics).all()
    p95 = {c["label"]: c["statistics"]["rms_epose"]["p95"] for c in first.summary()["controllers"]}
    return [
        {"name": f"campaign: Monte Carlo, {spec.sample_count} samples × {len(spec.controllers)} controllers",
         "value": elapsed, "unit": "s", "baseline": baseline, "ratio": baseline / elapsed,
         "note": f"{first.evaluations} runs of {spec.base.duration:g} s at dt {spec.base.dt:g} s (initial pose box, "
                 f"plant ±10 %), best of 2; target ≤ 20 s on 2 cores; baseline: sequential simulate() of {count} "
                 f"samples per controller (best of 2), extrapolated to {first.evaluations} runs"},
        {"name": "campaign: Monte Carlo, same seed twice", "value": "same samples and summary" if same else "DIFFERENT",
         "unit": "", "note": f"seed {first.seed}"},
        {"name": "campaign: Monte Carlo, 95th percentile of RMS e_pose", "value": p95.get("BSC+NPID"), "unit": "m",
         "note": ", ".join(f"{label} {value:.4f}" for label, value in p95.items())},
    ]


def figures(quick: bool = False) -> list[dict]:
    out = []
    for name in DISTURBANCE_PRESETS[:1] if quick else DISTURBANCE_PRESETS:
        out.extend(disturbance_figures(name))
    out.extend(monte_carlo_figures(quick))
    return out
