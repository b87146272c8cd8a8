"""A formula reference is checked at submission on a bounded grid: the request's memory does not grow with the
horizon (the whole horizon is the worker's, where it is simulated)."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from wmrlab.scenario import ScenarioSpec, SpecValidationError
from wmrlab.scenario.reference_check import CHECK_SAMPLES, check_times

TEN_TANH = "*".join(f"tanh(t/{k})" for k in range(1, 11))


def peak_bytes_of(action) -> int:
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        before = tracemalloc.get_traced_memory()[0]
        action()
        return tracemalloc.get_traced_memory()[1] - before
    finally:
        tracemalloc.stop()


def test_a_product_of_ten_tanh_terms_at_200_s_is_validated_in_a_few_megabytes():
    scenario = {"controller": "bsc", "duration": 200.0,
                "trajectory": {"type": "formula", "x": TEN_TANH, "y": TEN_TANH.replace("t/1)", "t/11)")}}
    spec = ScenarioSpec.parse(scenario)  # parse once first: the parser's caches are not the check's growth
    peak = peak_bytes_of(lambda: ScenarioSpec.parse(scenario))
    # 400,001 half-steps × 8 bytes is 3.2 MB per node array alone; the check holds a 2049-sample array per node
    assert peak < 64e6, f"validation grew the process by {peak / 1e6:.0f} MB"
    assert spec.duration == 200.0


def test_the_check_grid_is_a_bounded_subset_of_the_simulation_half_steps_with_both_ends():
    dt, steps = 0.001, 200_000
    t = check_times(dt, steps)
    j = t / (0.5 * dt)
    assert len(t) <= CHECK_SAMPLES and t[0] == 0.0 and t[-1] == pytest.approx(200.0)
    assert np.allclose(j, np.round(j)) and np.all(np.diff(j) > 0)
    short = check_times(0.001, 1000)  # 2,001 half-steps: every one of them
    assert np.array_equal(short, np.arange(2001) * 0.0005)


@pytest.mark.parametrize("x, duration, before", [("log(t - 150)", 200.0, 150.0), ("1/(t - 0.5)", 1.0, 0.5001)])
def test_a_reference_that_leaves_its_domain_is_refused_with_the_time(x, duration, before):
    with pytest.raises(SpecValidationError) as caught:
        ScenarioSpec.parse({"controller": "bsc", "duration": duration,
                            "trajectory": {"type": "formula", "x": x, "y": "t"}})
    (error,) = caught.value.errors
    assert error["field"] == "trajectory" and "not at t = " in error["message"]
    assert float(error["message"].rsplit("t = ", 1)[1].split()[0]) < before
