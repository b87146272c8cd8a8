"""Many different setups at once: the batch path of robustness campaigns.

Each setup may differ in everything the kernel reads from its state and parameter vectors — initial pose and
velocity, controller and gains, the plant (mass, inertia, com_offset, wheel_radius, half_track), the nominal
model, torque limit, disturbance amplitude and frequency. Setups that share a controller and a reference table
(the same trajectory, dt and number of steps) run together, in parallel over setups with numba's prange, keeping no time
series. Row i of the result holds exactly the metrics `simulate(setups[i]).metrics` gives: the controller's
compiled `run` (`wmrlab.core.specialise`) integrates each row.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from wmrlab.core import controllers, kernel, realistic_kernel
from wmrlab.core.gains import gains_vector
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import (BatchMetrics, kernel_initial_state, kernel_parameters, noise_table, realism_vector,
                                  reference_table, simulate_batch)
from wmrlab.core.specialise import kernel_for


def _group_key(setup: SimulationSetup) -> tuple:
    return setup.trajectory, setup.dt, setup.steps, setup.controller, setup.realistic, setup.engine


def simulate_ensemble(setups: Sequence[SimulationSetup]) -> BatchMetrics:
    """Metrics of every setup, in order (one row each, columns `kernel.M_NAMES`), without time series.

    Setups are grouped by controller and reference (trajectory, dt, steps); each group is one parallel call
    of the controller's kernel. A setup in another physics engine (`setup.engine`) runs there, one by one.
    Raises SpecError (field `trajectory`) when a reference is not finite, as `simulate` does.
    """
    realistic = any(setup.realistic for setup in setups)
    names = realistic_kernel.REALISTIC_M_NAMES if realistic else kernel.M_NAMES
    out = np.full((len(setups), len(names)), np.nan)  # the realism metrics of a thesis setup: NaN
    groups: dict[tuple, list[int]] = {}
    for i, setup in enumerate(setups):
        groups.setdefault(_group_key(setup), []).append(i)
    for (trajectory, dt, steps, controller, layers, engine), rows in groups.items():
        if engine is not None or not controllers.get(controller).compiled:  # one run per setup
            batch = [simulate_batch(setups[i], gains_vector(setups[i].gains)[None, :]) for i in rows]
            out[rows, :batch[0].values.shape[1]] = np.concatenate([m.values for m in batch])
            continue
        ref = reference_table(trajectory, dt, steps)
        S0 = np.stack([kernel_initial_state(setups[i]) for i in rows])
        G = np.stack([gains_vector(setups[i].gains) for i in rows])
        P = np.stack([kernel_parameters(setups[i]) for i in rows])
        compiled = kernel_for(controller)
        if layers:
            R = np.stack([realism_vector(setups[i]) for i in rows])
            noise = _stacked_noise([noise_table(setups[i]) for i in rows])
            metrics = np.empty((len(rows), realistic_kernel.N_REALISTIC_METRICS))
            compiled.run_realistic_ensemble(S0, ref, G, P, R, noise, metrics)
        else:
            metrics = np.empty((len(rows), kernel.N_METRICS))
            compiled.run_ensemble(S0, ref, G, P, metrics)
        out[rows, :metrics.shape[1]] = metrics
    return BatchMetrics(values=out, names=names)


def _stacked_noise(tables: list[np.ndarray]) -> np.ndarray:
    """The setups' noise tables as one (setups, samples, 3) array, shorter ones padded with zeros."""
    out = np.zeros((len(tables), max(t.shape[0] for t in tables), 3))
    for i, table in enumerate(tables):
        out[i, :table.shape[0]] = table
    return out
