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

from wmrlab.errors import SpecError
from wmrlab.lab.inputs import Source, scenario_spec

if TYPE_CHECKING:
    from wmrlab.core.runtime import SteppingController
    from wmrlab.scenario import ScenarioSpec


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


def runtime_of(spec: ScenarioSpec, gains: Mapping[str, float] | None, output: str, provenance: str
               ) -> SteppingController:
    """The stepping runtime of `spec` with `gains` over its own, labelled with `provenance`."""
    from wmrlab.core.runtime import SteppingController

    if gains:
        unknown = sorted(set(gains) - set(spec.full_gains()))
        if unknown:
            raise SpecError(f"gains.{unknown[0]}", gains[unknown[0]],
                            f"unknown gain for {spec.controller}; allowed: {', '.join(spec.full_gains())}")
        spec = spec.with_controller(spec.controller, {**spec.full_gains(), **dict(gains)})
    runtime = SteppingController(spec.to_setup(), output=output)
    runtime.provenance = provenance
    return runtime


def stored_runtime(db, *, run: int | None = None, tuning: int | None = None,
                   gains: Mapping[str, float] | None = None, output: str = "torque") -> SteppingController:
    """The runtime of stored run `run` (its scenario and gains) or of tuning `tuning` (its first scenario with
    the best gains found); exactly one of them."""
    from wmrlab.scenario import ScenarioSpec

    if (run is None) == (tuning is None):
        raise SpecError("source", {"run": run, "tuning": tuning}, "give exactly one of run or tuning")
    if run is not None:
        from wmrlab.db.repositories import RunStore

        record = RunStore(db).get(run)
        spec = ScenarioSpec.parse(record.scenario)
        return runtime_of(spec.with_controller(record.controller, dict(record.gains)), gains, output,
                          f"run {record.id} (scenario {record.scenario_hash[:12]})")
    from wmrlab.db.repositories import TuningStore
    from wmrlab.tuning import TuningSpec

    record = TuningStore(db).get(tuning)
    if not record.best_gains:
        raise SpecError("tuning", tuning, "this tuning has no best gains yet (not finished)")
    spec = TuningSpec.parse(record.spec, max_work=None).scenarios[0][0]
    return runtime_of(spec.with_controller(record.controller, dict(record.best_gains)), gains, output,
                      f"tuning {record.id} (best objective {record.best_objective:.6g})")
