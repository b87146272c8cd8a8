"""`wmrlab.controller(…)`: a scenario's, a run's or a tuning's controller as a stepping runtime, to run off the lab.

    import wmrlab
    law = wmrlab.controller("thesis/linear-origin-bsc_npid")
    law.reset()
    tau_r, tau_l = law.step(t, (x, y, theta), (v, omega), law.reference_at(t))

A stored run or tuning comes through a `Store`: ``wmrlab.open(url).controller(run=12)``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from wmrlab.deploy import runtime_of
from wmrlab.lab.inputs import Source, scenario_spec

if TYPE_CHECKING:
    from wmrlab.core.runtime import SteppingController


def controller(source: Source, gains: Mapping[str, float] | None = None, *, output: str = "torque"
               ) -> SteppingController:
    """The discrete control law of a scenario, stepped one control instant at a time.

    Parameters
    ----------
    source : Source or Simulation
        A preset name (``"thesis/linear-origin-bsc"``), a path, a dict in the scenario schema, a ScenarioSpec,
        or a `Simulation` (the scenario it ran).
    gains : Mapping[str, float], optional
        Gains over the scenario's, by name.
    output : {"torque", "wheel_speed"}
        Wheel torques [N·m] (eq. 4.42), or the kinematic law's wheel-speed setpoints [rad/s].

    Returns
    -------
    SteppingController
        With ``reset()``, ``step(t, pose, velocity, reference) -> (u_r, u_l)``, ``period`` [s],
        ``reference_at(t)`` of the scenario's trajectory and ``provenance`` (where the law came from).

    Examples
    --------
    >>> import wmrlab
    >>> law = wmrlab.controller("thesis/linear-origin-bsc")
    >>> law.period
    0.001
    """
    from wmrlab.lab.simulation import Simulation

    if isinstance(source, Simulation):
        spec, where = source.spec, f"scenario {source.spec.name or source.spec.content_hash()[:12]}"
    else:
        spec = scenario_spec(source)
        where = f"scenario {source}" if isinstance(source, str) else f"scenario {spec.name or spec.content_hash()[:12]}"
    return runtime_of(spec, gains, output, where)
