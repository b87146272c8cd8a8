"""Metrics: the kernel's running sums against numpy over the recorded series, and the batch entry point."""

import math
from dataclasses import astuple, replace

import numpy as np
import pytest

from wmrlab.core import SimulationSetup, simulate, simulate_batch
from wmrlab.core.gains import gain_names, gains_matrix, thesis_gains
from wmrlab.core.metrics import METRIC_NAMES, metrics_from_series
from wmrlab.core.robot import RobotParams
from wmrlab.core.setup import SETTLING_FLOOR, SETTLING_FRACTION, Disturbance
from wmrlab.core.simulate import CHANNELS
from wmrlab.core.trajectories import Circle, Eight, Linear

SETUPS = {
    "bsc-linear-offset": SimulationSetup("bsc", trajectory=Linear(), duration=6.0,
                                         initial_pose=(0.5, -0.5, 0.3)),
    "pid-eight": SimulationSetup("bsc_pid", trajectory=Eight(), duration=8.0,
                                 initial_pose=(1.0, 2.0, math.pi / 2)),
    "npid-circle-disturbed": SimulationSetup("bsc_npid", trajectory=Circle(), duration=8.0,
                                             disturbance=Disturbance(4.0, 2.0)),
}


def _column(series: np.ndarray, name: str) -> np.ndarray:
    return series[:, CHANNELS.index(name)]


@pytest.mark.parametrize("name", SETUPS)
def test_running_sums_equal_numpy_over_the_series(name):
    result = simulate(SETUPS[name])
    from_series = metrics_from_series(result.series).as_dict()
    ours = result.metrics.as_dict()
    for metric in METRIC_NAMES:
        assert ours[metric] == pytest.approx(from_series[metric], rel=1e-11, abs=1e-14), metric
    assert ours["samples"] == len(result.series)


@pytest.mark.parametrize("name", SETUPS)
def test_energy_peaks_and_itae_by_hand(name):
    result = simulate(SETUPS[name])
    t, m = result["t"], result.metrics
    energy = np.trapezoid(result["tau_r"] ** 2 + result["tau_l"] ** 2, t)
    assert m.control_energy == pytest.approx(energy, rel=1e-12)
    e_pose = np.sqrt(result["e_x"] ** 2 + result["e_y"] ** 2)
    assert m.peak_epose == pytest.approx(e_pose.max(), rel=1e-15)
    assert m.peak_epose_time == t[np.argmax(e_pose)]
    assert m.peak_torque == max(np.abs(result["tau_r"]).max(), np.abs(result["tau_l"]).max())
    # eq. 4.70 as Appendix B1 integrates it: trapezoid of t·(|e_x| + |e_y| + |e_θ| + |e_v| + |e_ω|)
    errors = [result[c] for c in ("e_x", "e_y", "e_theta", "e_v", "e_omega")]
    ea = sum(t * np.abs(e) for e in errors)
    itae = sum(0.5 * (ea[i - 1] + ea[i]) * (t[i] - t[i - 1]) for i in range(1, len(t)))
    assert m.itae == pytest.approx(itae, rel=1e-11)
    mean_square = np.mean(result["e_x"] ** 2 + result["e_y"] ** 2)
    assert m.rms_epose == pytest.approx(math.sqrt(mean_square), rel=1e-12)


class TestSettlingTime:
    def test_definition_on_a_known_decay(self):
        """e_pose = e^(−t): band max(2 % of the peak 1, 1 mm) = 0.02 is entered for good at t = ln 50."""
        t = np.arange(0, 8001) * 1e-3
        series = np.zeros((t.size, len(CHANNELS)))
        series[:, CHANNELS.index("t")] = t
        series[:, CHANNELS.index("e_x")] = np.exp(-t) * 0.6
        series[:, CHANNELS.index("e_y")] = np.exp(-t) * 0.8
        m = metrics_from_series(series)
        assert SETTLING_FRACTION == 0.02 and SETTLING_FLOOR == 1e-3
        assert m.peak_epose == pytest.approx(1.0) and m.peak_epose_time == 0.0
        assert m.settling_time == pytest.approx(math.log(50), abs=1e-3)

    @pytest.mark.parametrize("name", ["bsc-linear-offset", "pid-eight"])
    def test_kernel_follows_the_definition(self, name):
        result = simulate(SETUPS[name])
        m = result.metrics
        e_pose = np.hypot(result["e_x"], result["e_y"])
        band = max(SETTLING_FRACTION * m.peak_epose, SETTLING_FLOOR)
        after = result["t"] >= m.settling_time
        assert (e_pose[after] <= band).all()
        assert 0.0 < m.settling_time < SETUPS[name].duration
        just_before = np.flatnonzero(~after)[-1]
        assert e_pose[just_before] > band

    def test_on_the_reference_from_the_start_is_settled_at_zero(self):
        x_r, y_r, theta_r = 0.0, 0.0, math.atan2(2.0, 1.0)
        setup = SimulationSetup("bsc", trajectory=Linear(), duration=3.0, initial_pose=(x_r, y_r, theta_r),
                                initial_velocity=(math.sqrt(5.0), 0.0), robot=RobotParams(com_offset=0.0))
        assert simulate(setup).metrics.settling_time == 0.0

    def test_disturbance_above_the_floor_never_settles(self):
        """A 4 N·m disturbance keeps e_pose around 5 mm, above the 1-mm floor, to the end."""
        result = simulate(SETUPS["npid-circle-disturbed"])
        assert np.hypot(result["e_x"], result["e_y"])[-1] > SETTLING_FLOOR
        assert result.metrics.settling_time == pytest.approx(SETUPS["npid-circle-disturbed"].duration)

    def test_never_settling_run_reports_the_horizon(self):
        """Under the real actuator limit the thesis's gains do not track (interpretation, item 4)."""
        setup = SimulationSetup("bsc_npid", trajectory=Eight(), duration=10.0,
                                robot=RobotParams(torque_limit=20.45))
        m = simulate(setup).metrics
        assert m.rms_epose > 0.5
        assert m.settling_time == pytest.approx(setup.duration)


class TestBatch:
    @pytest.mark.parametrize("controller", ["bsc", "bsc_pid", "bsc_npid"])
    def test_batch_rows_equal_single_simulations(self, controller):
        setup = SimulationSetup(controller, trajectory=Eight(), duration=5.0,
                                initial_pose=(1.0, 2.0, math.pi / 2))
        rng = np.random.default_rng(7)
        base = np.array(astuple(thesis_gains(controller)))
        rows = base * rng.uniform(0.5, 1.5, size=(7, base.size))
        rows[0] = base
        batch = simulate_batch(setup, gains_matrix(controller, rows))
        assert len(batch) == 7
        gains_cls = type(thesis_gains(controller))
        for i, row in enumerate(rows):
            single = simulate(setup.with_gains(gains_cls(**dict(zip(gain_names(controller), row))))).metrics
            for name, value in single.as_dict().items():
                expected = float(value) if value is not None else -1.0
                if name == "diverged_at" and value is None:
                    continue
                assert batch[name][i] == expected, (i, name)
            assert batch.to_list()[i] == single

    def test_batch_reports_a_diverging_row_alone(self):
        setup = SimulationSetup("bsc", duration=3.0)
        rows = np.array([astuple(thesis_gains("bsc")), (9.754, 79.05, 24.5, 1e5, 1e5)])
        batch = simulate_batch(setup, gains_matrix("bsc", rows)).to_list()
        assert not batch[0].diverged and batch[0].samples == setup.steps + 1
        assert batch[1].diverged and batch[1].diverged_at < 0.1
        assert all(math.isfinite(v) for v in astuple(batch[1]) if isinstance(v, float))

    def test_batch_with_one_row_and_bad_layout(self):
        setup = replace(SETUPS["bsc-linear-offset"], duration=1.0)
        one = simulate_batch(setup, gains_matrix("bsc", astuple(thesis_gains("bsc"))))
        assert one.to_list()[0] == simulate(setup).metrics
        with pytest.raises(ValueError, match="9 columns"):
            simulate_batch(setup, np.ones((2, 5)))
