"""The realistic loop's metrics, kept by the same running sums as the thesis loop's, against numpy over its
recorded series: the shared bookkeeping reads the wheel torques and errors the series shows."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmrlab.core.control_rate import SampledControl
from wmrlab.core.metrics import METRIC_NAMES, metrics_from_series
from wmrlab.core.motor import Actuator
from wmrlab.core.realistic_kernel import N_REALISTIC_CHANNELS
from wmrlab.core.sensors import Sensors
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import CHANNELS, simulate
from wmrlab.core.trajectories import Eight, Linear

SETUPS = {
    "motors-continuous": SimulationSetup("bsc_npid", trajectory=Linear(), duration=3.0,
                                         initial_pose=(0.3, -0.2, 0.4), actuator=Actuator("dc_motor")),
    "every-layer": SimulationSetup("bsc_pid", trajectory=Eight(), duration=3.0, initial_pose=(1.0, 2.0, math.pi / 2),
                                   control=SampledControl(200.0, delay=1), actuator=Actuator("dc_motor"),
                                   sensors=Sensors(encoder_ticks=4096, pose_noise=(0.001, 0.001, 0.001)), seed=2),
    "sampled-ideal": SimulationSetup("bsc", trajectory=Eight(), duration=3.0, initial_pose=(0.5, 0.5, 0.0),
                                     control=SampledControl(100.0, delay=2)),
}


@pytest.mark.parametrize("name", SETUPS)
def test_realistic_running_sums_equal_numpy_over_the_series(name):
    result = simulate(SETUPS[name])
    assert result.series.shape[1] == N_REALISTIC_CHANNELS
    from_series = metrics_from_series(result.series[:, :len(CHANNELS)]).as_dict()
    ours = result.metrics.as_dict()
    for metric in METRIC_NAMES:
        assert ours[metric] == pytest.approx(from_series[metric], rel=1e-11, abs=1e-14), metric
    power = result["u_r"] * result["i_r"] + result["u_l"] * result["i_l"]
    assert ours["electrical_energy"] == pytest.approx(np.trapezoid(power, result["t"]), rel=1e-11, abs=1e-14)
    assert ours["samples"] == len(result.series)
