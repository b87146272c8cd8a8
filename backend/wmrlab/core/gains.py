"""Typed controller gains, named as in the thesis, defaulting to its GA results.

Index 1 is the linear-velocity loop, 2 the angular-velocity loop.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

import numpy as np


@dataclass(frozen=True)
class BSCGains:
    """Backstepping controller gains (eqs. 4.36, 4.46); defaults from Table 5.9."""

    kx: float = 9.7540
    ky: float = 79.0517
    kth: float = 24.5095
    k1: float = 35.1660
    k2: float = 87.0829


@dataclass(frozen=True)
class PIDGains:
    """Backstepping kinematic law (eq. 4.36) + PID velocity loops (eq. 4.64); defaults from Table 5.2."""

    kx: float = 9.1938
    ky: float = 53.4033
    kth: float = 14.2411
    kp1: float = 48.1210
    ki1: float = 1.5982
    kd1: float = 9.1775
    kp2: float = 96.3155
    ki2: float = 0.0193
    kd2: float = 1.1368


@dataclass(frozen=True)
class NPIDGains:
    """Backstepping kinematic law (eq. 4.36) + nonlinear PID loops (eqs. 4.67–4.68); defaults from Table 5.1."""

    kx: float = 33.3095
    ky: float = 98.7610
    kth: float = 10.2058
    kp1: float = 71.4881
    ki1: float = 0.0441
    kd1: float = 0.9483
    kp2: float = 99.8071
    ki2: float = 0.0251
    kd2: float = 0.1802


Gains = BSCGains | PIDGains | NPIDGains

CONTROLLERS: dict[str, type] = {"bsc": BSCGains, "bsc_pid": PIDGains, "bsc_npid": NPIDGains}
CONTROLLER_LABELS = {"bsc": "BSC", "bsc_pid": "BSC+PID", "bsc_npid": "BSC+NPID"}
CONTROLLER_CODES = {"bsc": 0, "bsc_pid": 1, "bsc_npid": 2}


def gain_names(controller: str) -> tuple[str, ...]:
    return tuple(f.name for f in fields(CONTROLLERS[controller]))


def thesis_gains(controller: str) -> Gains:
    """The thesis's GA-tuned gains for a controller (Tables 5.1, 5.2, 5.9)."""
    return CONTROLLERS[controller]()


def gains_for(controller: str, **overrides: float) -> Gains:
    """The thesis's gains for `controller` with any subset replaced."""
    return CONTROLLERS[controller](**overrides)


def gains_dict(gains: Gains) -> dict[str, float]:
    return asdict(gains)


def gains_vector(gains: Gains) -> np.ndarray:
    """Kernel layout: [kx, ky, kth, k1, k2, 0, 0, 0, 0] for BSC, [kx, ky, kth, kp1, ki1, kd1, kp2, ki2, kd2] else."""
    values = np.zeros(9)
    row = [getattr(gains, f.name) for f in fields(gains)]
    values[: len(row)] = row
    return values


def gains_matrix(controller: str, rows: np.ndarray) -> np.ndarray:
    """Pad a (P, n_gains) array of one controller's gains, in `gain_names` order, to the kernel layout."""
    rows = np.atleast_2d(np.asarray(rows, dtype=float))
    n = len(gain_names(controller))
    if rows.shape[1] != n:
        raise ValueError(f"gains: expected {n} columns {gain_names(controller)}, got {rows.shape[1]}")
    out = np.zeros((rows.shape[0], 9))
    out[:, :n] = rows
    return out
