"""Checking a formula reference when a scenario is accepted: on a bounded grid, never the whole horizon.

A formula's derivative tree holds one array per node while it is evaluated; on the simulation's full
half-step grid that is one run-length array per node (a product of ten tanh terms over 200 s took 3.45 GB).
Here the reference and its first three derivatives are evaluated at no more than CHECK_SAMPLES of the
simulation's own half-step times, evenly strided and always with both ends, so a request costs a few MB
whatever the duration. Short horizons are checked at every half-step as before; a long one's full table is
built, and checked again, where it is simulated.
"""

from __future__ import annotations

import numpy as np

from wmrlab.core.trajectories import Trajectory, reference_profile
from wmrlab.errors import SpecError

CHECK_SAMPLES = 2049


def check_times(dt: float, steps: int, samples: int = CHECK_SAMPLES) -> np.ndarray:
    """At most `samples` of the half-step times j·dt/2, j = 0..2·steps, evenly strided, both ends included."""
    last = 2 * steps
    stride = max(1, -(-last // (samples - 1)))
    j = np.arange(0, last + 1, stride)
    if j[-1] != last:
        j = np.append(j, last)
    return j * (0.5 * dt)


def check_reference(trajectory: Trajectory, dt: float, steps: int) -> None:
    """SpecError (field `trajectory`) where the reference or a derivative of it is not finite on the grid."""
    t = check_times(dt, steps)
    finite = np.isfinite(reference_profile(trajectory, t)).all(axis=1)
    if not finite.all():
        raise SpecError("trajectory", trajectory.as_dict(),
                        f"the reference and its first three derivatives must be finite on [0, duration]; "
                        f"they are not at t = {t[~finite][0]:g} s")
