"""Controllers whose law runs in Python, outside the compiled loop (an optimisation-based law, a learned policy).

Interface
---------
A Python-level controller is a `Controller` (registered like any other: a module of this package defining
``CONTROLLER``, `controllers.register`, or a plug-in entry point) made with `python_controller`, whose `make`
builds its law for one run::

    class MyLaw:                               # anything with these two methods (the `PythonLaw` protocol)
        def __init__(self, setup): ...         # setup: the run's SimulationSetup (setup.gains, setup.robot, …)
        def reset(self) -> None: ...           # states to zero; called once before the run's first sample
        def step(self, t, pose, velocity, reference) -> tuple[float, float]:
            ...                                # (τ_r, τ_l) [N·m] at the control instant t
        # optional: self.command = (v_c, ω_c) after each step, recorded as the v_c, ω_c channels

    CONTROLLER = python_controller(name="my_law", label="My law", colour="#444444",
                                   gains=(Gain("k", "k", "1/s", 1.0, (0.0, 10.0)),), make=MyLaw,
                                   equations=("…",))

How the simulator calls it (`wmrlab.core.python_loop`): one law per run, `make(setup)` then `reset()`; at each
control instant t_k = k·T_s (T_s = 1/control.rate, or every dt for a continuous setup) `step(t_k, pose,
velocity, reference)` with the measured pose (x, y, θ) and velocity (v, ω) (encoders and pose noise applied
as for the compiled laws) and the reference row (x_r, y_r, θ_r, v_r, ω_r, v̇_r, ω̇_r) at t_k. The returned
torques are saturated by the torque limit, applied `control.delay` samples later and held for one period,
exactly as a compiled law's command (through the DC-motor drive when `[actuator] type = "dc_motor"`). The
plant, metrics and series are the realistic loop's; `simulate_batch` and ensembles run one such run per row.
`wmrlab.controller(...)` (the stepping runtime) returns the same law object's commands. Such runs are slower
than the compiled ones (one Python call per sample and per RK4 step) and say so
(`SimulationResult.notes`, `Controller.compiled` is False).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from wmrlab.core.controllers.base import Controller, Gain
from wmrlab.errors import SpecError

SLOWER_NOTE = "runs outside the compiled loop (its law is called from Python at the control rate): slower"


class PythonLaw(Protocol):
    """A control law stepped from Python: `reset()`, then `step(t, pose, velocity, reference) -> (τ_r, τ_l)`."""

    def reset(self) -> None: ...

    def step(self, t: float, pose: tuple[float, float, float], velocity: tuple[float, float],
             reference: tuple[float, ...]) -> tuple[float, float]: ...


def velocity_command(law: PythonLaw, name: str, reference,
                     required_by: tuple[str, object, str] | None = None) -> tuple[float, float]:
    """The (v_c, ω_c) the law of controller `name` reports as `command` after its step, else the reference's
    (v_r, ω_r). What needs the law's own — a velocity servo, wheel-speed output — names itself in
    `required_by` (field, value, what is allowed instead): without a command, a SpecError on that field."""
    command = getattr(law, "command", None)
    if command is not None:
        return float(command[0]), float(command[1])
    if required_by is not None:
        field, value, allowed = required_by
        raise SpecError(field, value, f"{name} runs in Python and reports no velocity command (its law sets no "
                        f"`command` = (v_c, ω_c)), which {value} needs: allowed: {allowed}")
    return float(reference[3]), float(reference[4])


def outside_compiled_loop(t, x, y, th, v, w, c0, c1, c2, c3, xr, yr, thr, vr, wr, vrd, wrd, G, P):
    """The compiled loop's placeholder for a Python-level law: the simulator never runs it (zero command)."""
    return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0


def python_controller(*, name: str, label: str, colour: str, gains: tuple[Gain, ...],
                      make: Callable[..., PythonLaw], equations: tuple[str, ...], description: str = "",
                      **fields) -> Controller:
    """A `Controller` whose law is `make(setup)`, run in Python at the control rate.

    Parameters
    ----------
    name, label, colour, gains, equations, description
        As for `Controller`; the description gains a note that its runs are slower.
    make : callable
        ``make(setup) -> PythonLaw``: the law of one run of `setup` (its gains are ``setup.gains``).
    **fields
        Any other `Controller` field (`options`, `validate`, `source`, `gains_table`, …).
    """
    text = f"{description} ({SLOWER_NOTE})" if description else SLOWER_NOTE
    return Controller(name=name, label=label, colour=colour, gains=gains, law=outside_compiled_loop,
                      equations=equations, description=text, python_law=make, **fields)
