"""The realism layers of the compiled loop against their limits, hand-worked values and independent twins."""

from dataclasses import replace

import numpy as np
import pytest

from wmrlab.core.control_rate import SampledControl
from wmrlab.core.motor import Actuator
from tests.oracles.motor_ode import simulate_motor_reference
from tests.oracles.sampled_ode import simulate_sampled_reference
from wmrlab.core.sensors import Sensors
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import simulate, simulate_batch
from wmrlab.core.gains import gains_vector
from wmrlab.core.trajectories import Eight, Linear
from wmrlab.errors import SpecError

MODERATE = {"kx": 2.0, "ky": 4.0, "kth": 3.0, "kp1": 8.0, "ki1": 1.0, "kd1": 0.5, "kp2": 8.0, "ki2": 1.0,
            "kd2": 0.5}


def _moderate(controller: str, **fields) -> SimulationSetup:
    from wmrlab.core.gains import CONTROLLERS, gain_names
    names = gain_names(controller)
    values = {n: MODERATE.get(n, 8.0) for n in names}
    return SimulationSetup(controller, gains=CONTROLLERS[controller](**values), **fields)


def _path(result):
    return np.column_stack([result["x"], result["y"], result["theta"]])


def test_sampled_control_tends_to_the_continuous_model_at_first_order_in_the_period():
    base = _moderate("bsc_npid", duration=2.0, initial_pose=(0.5, -0.5, 0.3))
    continuous = _path(simulate(base))
    deviation = {m: np.abs(_path(simulate(replace(base, control=SampledControl(1000.0 / m)))) - continuous).max()
                 for m in (2, 4, 8)}
    assert deviation[8] < 0.05
    for coarse, fine in ((8, 4), (4, 2)):
        assert 1.6 < deviation[coarse] / deviation[fine] < 2.5  # halving T_s halves the deviation


def test_dc_motor_with_a_vanishing_time_constant_and_no_limits_tends_to_the_ideal_actuator():
    unlimited = dict(current_limit=1e9, voltage_limit=1e12, resistance=1.0)
    base = _moderate("bsc_pid", duration=1.0, dt=1e-4, initial_pose=(0.3, -0.2, 0.0))
    ideal = _path(simulate(base))
    deviation = {}
    for tau_e in (4e-4, 1e-4):
        motor = Actuator("dc_motor", inductance=tau_e, **unlimited)
        deviation[tau_e] = np.abs(_path(simulate(replace(base, actuator=motor))) - ideal).max()
    assert deviation[1e-4] < 1e-3
    assert 2.5 < deviation[4e-4] / deviation[1e-4] < 6.0  # first order in L_a/R_a


@pytest.mark.parametrize("controller", ["bsc", "bsc_pid", "bsc_npid"])
def test_continuous_dc_motor_agrees_with_the_dop853_twin(controller):
    """At 0.5 m/s from a small offset: the limits clip only in the first tenth of a second."""
    setup = _moderate(controller, duration=2.0, trajectory=Linear(0.3, 0.4), initial_pose=(0.05, -0.05, 0.9),
                      actuator=Actuator("dc_motor"))
    result = simulate(setup)
    twin = simulate_motor_reference(setup)
    assert not result.metrics.diverged and 0 < result.metrics.current_limit_time < 0.1
    np.testing.assert_allclose(_path(result), twin["state"][:, :3], atol=2e-7)
    # the currents' first milliseconds: RK4 at dt = 0.6 L_a/R_a follows the step of the voltage to 3 mA
    currents = np.column_stack([result["i_r"], result["i_l"]])
    np.testing.assert_allclose(currents, twin["state"][:, 9:11], atol=3e-3)
    settled = result["t"] > 0.2
    np.testing.assert_allclose(currents[settled], twin["state"][settled, 9:11], atol=1e-5)
    np.testing.assert_allclose(np.column_stack([result["u_r"], result["u_l"]])[settled], twin["voltage"][settled],
                               atol=1e-4)


def test_continuous_dc_motor_at_its_limits_agrees_with_the_twin():
    """The thesis's gains drive current and voltage into their limits almost throughout: the clipped drive
    switches within steps, so RK4 at dt and DOP853 agree only to the first order of those switches."""
    setup = SimulationSetup("bsc_npid", duration=1.0, actuator=Actuator("dc_motor"))
    result = simulate(setup)
    twin = simulate_motor_reference(setup, rtol=1e-9, atol=1e-10)
    assert result.metrics.current_limit_time > 0.5 and result.metrics.peak_current == pytest.approx(4.0, rel=0.01)
    np.testing.assert_allclose(_path(result), twin["state"][:, :3], atol=2e-3)


@pytest.mark.parametrize("controller, delay, actuator", [
    ("bsc", 0, Actuator()), ("bsc_pid", 2, Actuator()), ("bsc_npid", 3, Actuator("dc_motor")),
    ("bsc_pid", 0, Actuator("dc_motor")),
])
def test_sampled_control_agrees_with_the_independent_twin(controller, delay, actuator):
    setup = _moderate(controller, duration=1.5, initial_pose=(0.3, -0.2, 0.2), actuator=actuator,
                      control=SampledControl(50.0, delay=delay))
    result = simulate(setup)
    twin = simulate_sampled_reference(setup)
    at_samples = _path(result)[::20]
    np.testing.assert_allclose(at_samples, twin["state"][:, :3], atol=1e-8)
    held = np.column_stack([result["u_r"], result["u_l"]] if actuator.is_motor else
                           [result["tau_c_r"], result["tau_c_l"]])[::20]
    np.testing.assert_allclose(held, twin["applied"], atol=1e-7)


def test_delay_holds_zero_until_the_first_command_arrives_then_shifts_by_whole_samples():
    base = _moderate("bsc_pid", duration=0.5, control=SampledControl(100.0, delay=3))
    result = simulate(base)
    t, tau = result["t"], result["tau_c_r"]
    assert np.all(tau[t < 0.03 - 1e-12] == 0.0) and tau[np.searchsorted(t, 0.03 - 1e-12)] != 0.0
    # piecewise constant over each sample period [t_k, t_{k+1})
    per_sample = tau[:-1].reshape(-1, 10)
    assert np.all(per_sample == per_sample[:, :1])


def test_encoder_velocities_from_hand_worked_counts():
    """Coasting at v = 0.5 m/s (no command before the delay ends): φ = v t / r, 1024 ticks, 100 Hz.

    Ticks at t_k = 0.01 k: ⌊0.5·0.01k/0.135 / (2π/1024)⌋ = ⌊6.03626 k⌋ = 6, 12, 18, …, 162 (k = 27), 169 (k = 28).
    ṽ_k = r·Δ·(ticks_k − ticks_{k−1})/T_s: 0 at k = 0, 0.135·0.0061359·6/0.01 = 0.49701 m/s for k = 1…27,
    then 7 ticks: 0.57984 m/s at k = 28.
    """
    setup = SimulationSetup("bsc", duration=0.3, initial_velocity=(0.5, 0.0), initial_pose=(0.0, 0.0, 1.1071487),
                            control=SampledControl(100.0, delay=29), sensors=Sensors(encoder_ticks=1024))
    result = simulate(setup)
    v_m, w_m = result["v_m"][::10], result["omega_m"][::10]
    expected = [0.0] + [0.135 * (2 * np.pi / 1024) * 6 / 0.01] * 27 + [0.135 * (2 * np.pi / 1024) * 7 / 0.01]
    np.testing.assert_allclose(v_m[:29], expected, rtol=1e-12)
    assert v_m[1] == pytest.approx(0.49701, abs=1e-5) and v_m[28] == pytest.approx(0.57984, abs=1e-5)
    np.testing.assert_array_equal(w_m[:29], 0.0)


def test_pose_noise_is_the_same_for_a_seed_and_differs_between_seeds():
    base = _moderate("bsc_npid", duration=1.0, control=SampledControl(100.0),
                     sensors=Sensors(pose_noise=(0.01, 0.01, 0.005)), seed=7)
    first, again = simulate(base), simulate(base)
    other = simulate(replace(base, seed=8))
    quiet = simulate(replace(base, sensors=Sensors()))
    np.testing.assert_array_equal(first.series, again.series)
    assert not np.array_equal(first.series, other.series)
    assert not np.array_equal(first.series, quiet.series)
    silent = simulate(replace(base, sensors=Sensors(pose_noise=(0.0, 0.0, 0.0))))
    np.testing.assert_array_equal(silent.series, quiet.series)


def test_a_stiff_motor_refuses_a_step_it_cannot_resolve_and_says_which_would_do():
    stiff = Actuator("dc_motor", inductance=1e-4, resistance=6.0)
    with pytest.raises(SpecError, match=r"dt <= 4.17e-05 s") as caught:
        SimulationSetup("bsc", actuator=stiff)
    assert caught.value.field == "dt"
    SimulationSetup("bsc", actuator=stiff, dt=4e-5)  # accepted


def test_a_rate_that_is_not_a_whole_multiple_of_dt_is_refused():
    with pytest.raises(SpecError, match=r"333.333 or 250 Hz") as caught:
        SimulationSetup("bsc", control=SampledControl(300.0))
    assert caught.value.field == "control.rate"
    with pytest.raises(SpecError):
        SimulationSetup("bsc", sensors=Sensors(encoder_ticks=4096))  # sensors need a rate


def test_batch_rows_equal_single_realistic_runs():
    setup = SimulationSetup("bsc_npid", trajectory=Eight(), duration=3.0, initial_pose=(1.0, 2.0, 1.5708),
                            control=SampledControl(200.0, delay=1), actuator=Actuator("dc_motor"),
                            sensors=Sensors(encoder_ticks=4096, pose_noise=(0.001, 0.001, 0.001)), seed=3)
    gains = [setup.gains, replace(setup.gains, kx=3.0, ky=5.0, kth=2.0, kp1=10.0, kp2=10.0)]
    batch = simulate_batch(setup, np.stack([gains_vector(g) for g in gains]))
    for row, g in zip(batch.to_list(), gains):
        assert row == simulate(replace(setup, gains=g)).metrics
