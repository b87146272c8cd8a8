"""Many different setups at once: the batch path of robustness campaigns.

Each setup may differ in everything the kernel reads from its state and parameter vectors — initial pose and
velocity, controller and gains, the plant (mass, inertia, com_offset, wheel_radius, half_track), the nominal
model, torque limit, disturbance amplitude and frequency. Setups that share a reference table (the same
trajectory, dt and number of steps) run together, in parallel over setups with numba's prange, keeping no time
series. Row i of the result holds exactly the metrics `simulate(setups[i]).metrics` gives: the same kernel
`run` integrates each row.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from numba import njit, prange

from wmrlab.core import kernel
from wmrlab.core.gains import gains_vector
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import BatchMetrics, kernel_initial_state, kernel_parameters, reference_table


def _source_version(path: str) -> int:
    """A number that changes with the kernel's source file."""
    return int.from_bytes(hashlib.sha256(Path(path).read_bytes()).digest()[:7], "little")


def _compile_ensemble(kernel_version: int):
    """The parallel loop over setups, compiled against the current `kernel.run`.

    numba's on-disk cache is invalidated by changes to this file only, not to `kernel.py` whose `run` it
    compiles in; its cache key does include the values a function closes over, so closing over the kernel
    source's hash makes a changed kernel compile afresh instead of loading stale machine code.
    """

    @njit(cache=True, parallel=True)
    def run_ensemble(S0, ref, G, P, out):
        if kernel_version < 0:  # never: the version only keys the cache
            return
        n = int(P[0, kernel.P_STEPS])
        empty = np.empty((0, kernel.N_CHANNELS))
        for i in prange(S0.shape[0]):
            epose = np.empty(n + 1)
            kernel.run(S0[i], ref, G[i], P[i], empty, False, epose, out[i])

    return run_ensemble


_run_ensemble = _compile_ensemble(_source_version(kernel.__file__))


def _group_key(setup: SimulationSetup) -> tuple:
    return setup.trajectory, setup.dt, setup.steps


def simulate_ensemble(setups: Sequence[SimulationSetup]) -> BatchMetrics:
    """Metrics of every setup, in order (one row each, columns `kernel.M_NAMES`), without time series.

    Setups are grouped by reference (trajectory, dt, steps); each group is one parallel call of the kernel.
    Raises SpecError (field `trajectory`) when a reference is not finite, as `simulate` does.
    """
    out = np.empty((len(setups), kernel.N_METRICS))
    groups: dict[tuple, list[int]] = {}
    for i, setup in enumerate(setups):
        groups.setdefault(_group_key(setup), []).append(i)
    for (trajectory, dt, steps), rows in groups.items():
        ref = reference_table(trajectory, dt, steps)
        S0 = np.stack([kernel_initial_state(setups[i]) for i in rows])
        G = np.stack([gains_vector(setups[i].gains) for i in rows])
        P = np.stack([kernel_parameters(setups[i]) for i in rows])
        metrics = np.empty((len(rows), kernel.N_METRICS))
        _run_ensemble(S0, ref, G, P, metrics)
        out[rows] = metrics
    return BatchMetrics(values=out)
