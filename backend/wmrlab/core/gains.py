"""Typed controller gains, derived from the controller registry (`wmrlab.core.controllers`).

Each controller's gains are one frozen dataclass (`Controller.gains_type`) whose fields are its gains in
registry order, defaulting to the thesis's GA results. Index 1 is the linear-velocity loop, 2 the angular one.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import asdict, fields

import numpy as np

from wmrlab.core import controllers
from wmrlab.core.controllers import bsc, bsc_npid, bsc_pid
from wmrlab.core.controllers.base import GainValues


class _RegistryView(Mapping):
    """A read-only `{name: attribute}` view of the controller registry that follows later registrations."""

    def __init__(self, attribute: Callable[[controllers.Controller], object]):
        self._attribute = attribute

    def __getitem__(self, name: str):
        if name not in controllers.names():
            raise KeyError(name)
        return self._attribute(controllers.get(name))

    def __iter__(self):
        return iter(controllers.names())

    def __len__(self) -> int:
        return len(controllers.names())

    def __repr__(self) -> str:
        return repr(dict(self.items()))


BSCGains = bsc.CONTROLLER.gains_type
PIDGains = bsc_pid.CONTROLLER.gains_type
NPIDGains = bsc_npid.CONTROLLER.gains_type

Gains = GainValues

CONTROLLERS: Mapping[str, type] = _RegistryView(lambda c: c.gains_type)
CONTROLLER_LABELS: Mapping[str, str] = _RegistryView(lambda c: c.label)


def gain_names(controller: str) -> tuple[str, ...]:
    return controllers.get(controller).gain_names


def thesis_gains(controller: str) -> Gains:
    """The thesis's GA-tuned gains for a controller (Tables 5.1, 5.2, 5.9)."""
    return controllers.get(controller).default_gains()


def gains_for(controller: str, **overrides: float) -> Gains:
    """The default gains of `controller` (the thesis's for its three) with any subset replaced."""
    return controllers.get(controller).gains_type(**overrides)


def gains_dict(gains: Gains) -> dict[str, float]:
    return asdict(gains)


def gains_vector(gains: Gains) -> np.ndarray:
    """Kernel layout: the controller's gains in registry order, zero-padded to its gain width."""
    controller = controllers.get(gains.controller_name)
    values = np.zeros(controller.gain_width)
    row = [getattr(gains, f.name) for f in fields(gains)]
    values[: len(row)] = row
    return values


def gains_matrix(controller: str, rows: np.ndarray) -> np.ndarray:
    """Pad a (P, n_gains) array of one controller's gains, in `gain_names` order, to the kernel layout."""
    spec = controllers.get(controller)
    rows = np.atleast_2d(np.asarray(rows, dtype=float))
    n = len(spec.gains)
    if rows.shape[1] != n:
        raise ValueError(f"gains: expected {n} columns {spec.gain_names}, got {rows.shape[1]}")
    out = np.zeros((rows.shape[0], spec.gain_width))
    out[:, :n] = rows
    return out
