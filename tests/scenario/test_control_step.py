"""A scenario with `[control] rate` and no `dt` runs at the largest step <= 1 ms that divides the sample
period."""

from fractions import Fraction

import pytest

from wmrlab.scenario.errors import SpecValidationError
from wmrlab.scenario.schema import ScenarioSpec


def _largest_dividing_step(rate: int) -> Fraction:
    """By counting: the first whole m whose T_s/m is at most 1 ms, in exact arithmetic."""
    period, m = Fraction(1, rate), 1
    while period / m > Fraction(1, 1000):
        m += 1
    return period / m


@pytest.mark.parametrize("rate", [1, 3, 7, 10, 30, 50, 60, 100, 125, 300, 400, 1000, 1024, 3000])
def test_the_step_is_the_largest_that_divides_the_sample_period(rate):
    spec = ScenarioSpec.parse({"controller": "bsc", "control": {"rate": float(rate)}})
    assert spec.dt == pytest.approx(float(_largest_dividing_step(rate)), rel=1e-12)
    assert spec.to_setup().control.steps_per_sample(spec.dt) == round(1 / (rate * spec.dt))


def test_a_rate_the_default_step_divides_keeps_it_bit_for_bit():
    for rate in (10.0, 50.0, 100.0, 200.0, 250.0, 1000.0):
        assert ScenarioSpec.parse({"controller": "bsc", "control": {"rate": rate}}).dt == 0.001


def test_the_step_it_chose_is_said_in_words():
    note = ScenarioSpec.parse({"controller": "bsc", "control": {"rate": 30.0}}).step_note()
    assert note.startswith("dt = 0.980392 ms = 1/34 of the 30 Hz") and "largest step" in note
    given = ScenarioSpec.parse({"controller": "bsc", "control": {"rate": 30.0}, "dt": 1 / 3000})
    assert given.step_note().endswith("(as set)") and "1/100 of the 30 Hz" in given.step_note()
    assert ScenarioSpec.parse({"controller": "bsc"}).step_note() is None


def test_a_step_that_does_not_divide_is_refused_with_the_nearest_that_do():
    with pytest.raises(SpecValidationError) as caught:
        ScenarioSpec.parse({"controller": "bsc", "control": {"rate": 30.0}, "dt": 0.001})
    error = caught.value.errors[0]
    assert error["field"] == "dt" and error["value"] == 0.001
    # 1/30 s is 33.3 steps of 1 ms: 1/990 s (33 steps) is nearer than 1/1020 s (34 steps)
    assert "nearest: 0.0010101 s (33 steps) or 0.000980392 s (34 steps)" in error["message"]
