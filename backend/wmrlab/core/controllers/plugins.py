"""Controllers from installed packages, found through the entry-point group `wmrlab.controllers`.

An entry point names a `Controller` (or a module exporting `CONTROLLER`), the same record the built-in
controllers are. Each is checked before it is registered: its law is compiled with numba and run once on a
test state off the reference, and must return eight finite floats. A plug-in that fails to import, is not a
Controller, clashes with a registered name, cannot be compiled, returns the wrong shape or non-finite values is
refused with one line naming it and why; the others load regardless. Code is only ever loaded from installed
packages, never from anything a request or a scenario names.

The discovery and the verdict of a passed check are remembered between processes (`plugin_cache`), so an
installed plug-in costs a process its import, not a numba compile; its code is imported afresh every time.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from importlib.metadata import EntryPoint, entry_points

import numpy as np

from wmrlab.core import kernel
from wmrlab.core.controllers import plugin_cache
from wmrlab.core.controllers.base import Controller
from wmrlab.core.robot import RobotParams

GROUP = "wmrlab.controllers"
LAW_OUTPUTS = ("u_v", "u_w", "v_c", "w_c", "dc0", "dc1", "dc2", "dc3")

logger = logging.getLogger("wmrlab.plugins")


class PluginRefused(Exception):
    """Why a plug-in controller was not registered (one line)."""


@dataclass(frozen=True)
class RefusedPlugin:
    """A plug-in that did not load: the entry point's name, the package it comes from, and why."""

    name: str
    source: str
    reason: str

    def as_dict(self) -> dict:
        return {"name": self.name, "source": self.source, "reason": self.reason}

    def line(self) -> str:
        return f"wmrlab: plug-in controller {self.name!r} from {self.source} refused: {self.reason}"


def source_of(entry_point: EntryPoint) -> str:
    """The installed distribution an entry point belongs to, as 'name version'."""
    dist = getattr(entry_point, "dist", None)
    return f"{dist.name} {dist.version}" if dist is not None else entry_point.value


def discover() -> list[tuple[EntryPoint, str]]:
    """The installed plug-ins' entry points, by name, each with its distribution (`source_of`): this
    environment's remembered discovery while its installed distributions are unchanged (`plugin_cache`)."""
    return plugin_cache.discovered(GROUP, _scan)


def _scan() -> list[tuple[EntryPoint, str]]:
    return [(point, source_of(point)) for point in sorted(entry_points(group=GROUP), key=lambda e: e.name)]


def load_all(register: Callable[[Controller], Controller]) -> tuple[list[Controller], list[RefusedPlugin]]:
    """Register every installed plug-in controller that passes `check` (or passed it as it now reads:
    `plugin_cache.check_once`); return (loaded, refused)."""
    loaded, refused = [], []
    for entry_point, source in discover():
        try:
            controller = replace(_controller_of(entry_point), source=source)
            plugin_cache.check_once(controller, check)
            loaded.append(register(controller))
        except Exception as error:  # noqa: BLE001 - a broken plug-in must never take the host down
            reason = _one_line(error)
            refused.append(RefusedPlugin(entry_point.name, source, reason))
            logger.warning(refused[-1].line())
    return loaded, refused


def _controller_of(entry_point: EntryPoint) -> Controller:
    try:
        target = entry_point.load()
    except Exception as error:  # noqa: BLE001
        raise PluginRefused(f"cannot be imported ({entry_point.value}): {_one_line(error)}") from error
    controller = target if isinstance(target, Controller) else getattr(target, "CONTROLLER", None)
    if not isinstance(controller, Controller):
        raise PluginRefused(f"{entry_point.value} is {type(target).__name__}, not a wmrlab Controller "
                            "(nor a module exporting CONTROLLER)")
    return controller


def test_parameters() -> np.ndarray:
    """The kernel's parameter vector for the test state: Table 3.1's robot, the default options, dt = 1 ms."""
    P = np.zeros(kernel.P_SIZE)
    robot = RobotParams()
    physical = (robot.mass, robot.inertia, robot.wheel_radius, robot.half_track, robot.com_offset)
    P[kernel.P_NOMINAL: kernel.P_NOMINAL + 5] = physical
    P[kernel.P_PLANT: kernel.P_PLANT + 5] = physical
    P[kernel.P_DT], P[kernel.P_STEPS] = 1e-3, 1.0
    P[kernel.P_TORQUE_LIMIT], P[kernel.P_NPID_DELTA], P[kernel.P_FILTER_N] = math.inf, 1.0, 100.0
    return P


# Robot 0.3 m beside and behind the linear reference of eq. 5.1 at t = 0.5 s, turning, controller states set.
TEST_STATE = (0.5, 0.3, 0.8, 0.4, 0.5, 0.1, 0.01, -0.02, 0.03, -0.04)
TEST_REFERENCE = (0.5, 1.0, math.atan2(2.0, 1.0), math.sqrt(5.0), 0.0, 0.0, 0.0)


def check(controller: Controller) -> tuple[float, ...]:
    """Compile the law with numba and run it once on the test state: eight finite floats, or PluginRefused."""
    from numba import njit

    try:
        compiled = njit(controller.law)
        G = np.zeros(controller.gain_width)
        G[: len(controller.gains)] = [g.default for g in controller.gains]
        out = compiled(*TEST_STATE, *TEST_REFERENCE, G, test_parameters())
    except Exception as error:  # noqa: BLE001 - numba's typing errors, or the law raising
        raise PluginRefused(f"its law cannot be compiled or run by numba: {_one_line(error)}") from error
    if not isinstance(out, tuple) or len(out) != len(LAW_OUTPUTS):
        shape = f"{len(out)} values" if isinstance(out, tuple) else type(out).__name__
        raise PluginRefused(f"its law returns {shape}; expected {len(LAW_OUTPUTS)}: ({', '.join(LAW_OUTPUTS)})")
    values = tuple(float(v) for v in out)
    bad = [n for n, v in zip(LAW_OUTPUTS, values) if not math.isfinite(v)]
    if bad:
        raise PluginRefused(f"its law returns non-finite {', '.join(bad)} (so non-finite torques) at the test "
                            f"state of wmrlab.core.controllers.plugins")
    return values


def _one_line(error: BaseException) -> str:
    text = str(error).strip() or type(error).__name__
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    return lines[0] if len(lines) == 1 else f"{lines[0]} … {lines[-1]}"
