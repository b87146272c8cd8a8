"""Constraints as penalties: the objective of an individual that breaks them, and where they may be named."""

import numpy as np
import pytest

from wmrlab.core.simulate import simulate
from wmrlab.scenario import SpecValidationError
from wmrlab.tuning import TuningSpec, run_tuning
from wmrlab.tuning.objective import PopulationObjective

MOTOR_SCENARIO = {"duration": 2.0, "trajectory": {"type": "linear", "vx": 0.3, "vy": 0.4},
                  "actuator": {"type": "dc_motor"}, "control": {"rate": 100.0}}
GAINS = np.array([[2.0, 4.0, 3.0, 8.0, 8.0],       # moderate: within 3 A after the start
                  [9.754, 79.05, 24.51, 35.17, 87.08]])  # the thesis's: at the current limit


def _spec(constraints: dict | None, scenario: dict = MOTOR_SCENARIO, **extra) -> TuningSpec:
    data = {"controller": "bsc", "objective": "rms_epose", "scenario": scenario, **extra}
    if constraints is not None:
        data["constraints"] = constraints
    return TuningSpec.parse(data)


def test_an_individual_breaking_a_constraint_pays_the_exterior_penalty():
    constraints = {"peak_current": 3.0, "saturation_time": 0.05, "weight": 10.0}
    spec = _spec(constraints)
    plain = PopulationObjective.for_spec(_spec(None))(GAINS).objective
    penalised = PopulationObjective.for_spec(spec)(GAINS).objective
    setup = spec.scenarios[0][0].to_setup()
    for row, base, got in zip(GAINS, plain, penalised):
        m = simulate(setup.with_gains(type(setup.gains)(*row))).metrics
        clipped = max(m.torque_limit_time, m.current_limit_time, m.voltage_limit_time)
        violation = max(0.0, m.peak_current / 3.0 - 1.0) + max(0.0, clipped - 0.05)
        assert base == pytest.approx(m.rms_epose, rel=1e-12)
        assert got == pytest.approx(base * (1.0 + 10.0 * violation), rel=1e-12)
    assert penalised[1] > plain[1]  # the thesis's gains saturate


def test_divergence_penalty_may_be_set():
    spec = _spec({"divergence": 1e6}, scenario={"duration": 2.0, "control": {"rate": 20.0}})
    score = PopulationObjective.for_spec(spec)(GAINS[1:])
    assert score.diverged[0] and 1e6 <= score.objective[0] <= 2e6


@pytest.mark.parametrize("constraints, field", [
    ({"peak_current": 3.0}, "constraints.peak_current"),
    ({"saturation_time": 0.1}, "constraints.saturation_time"),
    ({"peak_torque": -1.0}, "constraints.peak_torque"),
    ({"peak_voltage": 3.0}, "constraints.peak_voltage"),
])
def test_constraints_are_validated_by_field(constraints, field):
    with pytest.raises(SpecValidationError) as caught:
        _spec(constraints, scenario={"duration": 1.0})
    assert caught.value.errors[0]["field"] == field


def test_a_spec_without_constraints_normalises_as_before():
    spec = _spec(None, scenario={"duration": 1.0})
    assert "constraints" not in spec.normalised()
    assert _spec({"peak_torque": 10.0}, scenario={"duration": 1.0}).content_hash() != spec.content_hash()


def test_the_ga_tunes_with_the_layers_on_through_the_batch_path():
    spec = _spec({"peak_current": 3.5}, population=8, generations=3, seed=5)
    result = run_tuning(spec)
    assert np.isfinite(result.best_objective) and not result.diverged_best
    setup = spec.scenarios[0][0].to_setup()
    best = simulate(setup.with_gains(type(setup.gains)(**result.best_gains))).metrics
    violation = max(0.0, best.peak_current / 3.5 - 1.0)
    assert result.best_objective == pytest.approx(best.rms_epose * (1.0 + 10.0 * violation), rel=1e-12)
