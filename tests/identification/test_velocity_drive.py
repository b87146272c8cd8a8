"""A velocity-commanded robot's drive from a log of known truth: v and ω made from smooth commands by
first-order lags of known time constants (closed form), logged as CSV without torques, with noise and a
gap."""

from __future__ import annotations

import numpy as np
import pytest

from tests.logs.bags import write_csv
from wmrlab.identification.velocity_drive import identify_velocity_drive
from wmrlab.logs import read_log

T_V, T_W = 0.25, 0.12


def _lagged(t, command, constant):
    """The exact response of x' = (u − x)/T, x(0) = 0, to the command u sampled finely (scipy's lsim)."""
    from scipy import signal

    return signal.lsim(([1.0], [constant, 1.0]), command, t)[1]


def _log(noise: float, seed: int = 0) -> dict[str, np.ndarray]:
    t = np.arange(0.0, 30.0, 0.001)
    v_c = 0.2 + 0.15 * np.sin(0.7 * t) + 0.05 * np.sign(np.sin(0.23 * t))
    w_c = 0.8 * np.sin(0.5 * t) * np.cos(1.3 * t)
    channels = {"t": t, "v_c": v_c, "omega_c": w_c, "v": _lagged(t, v_c, T_V), "omega": _lagged(t, w_c, T_W)}
    channels = {k: a[::20] for k, a in channels.items()}  # 50 Hz
    rng = np.random.default_rng(seed)
    channels["v"] = channels["v"] + rng.normal(0, noise, channels["v"].size)
    channels["omega"] = channels["omega"] + rng.normal(0, 2 * noise, channels["omega"].size)
    keep = (channels["t"] < 12.0) | (channels["t"] >= 12.4)
    return {k: a[keep] for k, a in channels.items()}


def test_the_lags_are_found_within_3_percent_and_within_their_intervals(tmp_path):
    clean = identify_velocity_drive(read_log(write_csv(tmp_path / "clean.csv", _log(0.0))))
    # the square wave in v_c steps between samples: the logged command is linear there, the truth is not
    assert clean.lag("v").time_constant == pytest.approx(T_V, rel=0.03)
    assert clean.lag("omega").time_constant == pytest.approx(T_W, rel=0.03)
    noisy = identify_velocity_drive(read_log(write_csv(tmp_path / "noisy.csv", _log(0.003))))
    for lag, truth in ((noisy.lag("v"), T_V), (noisy.lag("omega"), T_W)):
        assert lag.low <= truth <= lag.high, lag
    assert noisy.heldout["lag"]["rms_v"] < noisy.heldout["instant"]["rms_v"]
    assert noisy.heldout["lag"]["rms_omega"] < noisy.heldout["instant"]["rms_omega"]
    assert clean.lag("v").peak == pytest.approx(np.max(np.abs(_log(0.0)["v"])), rel=1e-6)


def test_identify_prints_the_drive_of_a_log_without_torques(tmp_path):
    from tests.cli_runner import cli_runner
    from wmrlab.cli.main import app

    path = write_csv(tmp_path / "drive.csv", _log(0.0))
    done = cli_runner().invoke(app, ["identify", str(path)])
    assert done.exit_code == 0 and "first-order lags" in done.output and "0.2490" in done.output, done.output
