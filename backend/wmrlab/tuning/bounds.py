"""Default search bounds of each gain: Table 4.1 of the thesis."""

from __future__ import annotations

from wmrlab.core.gains import gain_names

# Table 4.1: LB = 0 for every gene; UB = 100 for the proportional-type gains, 1 for the integral and
# derivative gains of the velocity loops. (Table 5.2's PID gains Ki1 = 1.5982, Kd1 = 9.1775 lie outside.)
_NARROW_GAINS = frozenset({"ki1", "kd1", "ki2", "kd2"})


def default_bounds(controller: str) -> dict[str, tuple[float, float]]:
    """Table 4.1's [lo, hi] for every gain of `controller`, in `gain_names` order."""
    return {name: (0.0, 1.0) if name in _NARROW_GAINS else (0.0, 100.0) for name in gain_names(controller)}
