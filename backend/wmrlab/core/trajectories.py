"""Reference trajectories with exact derivatives up to third order, and the reference profile (eqs. 4.1–4.4)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar, Protocol

import numpy as np

from wmrlab.core.formula import derivative_chain

# Below this squared reference speed [m²/s²] the heading is undefined: θ_r holds and ω_r is 0.
_MIN_SPEED_SQ = 1e-12


class Trajectory(Protocol):
    kind: ClassVar[str]

    def derivatives(self, t: np.ndarray) -> np.ndarray:
        """Array (4, 2, len(t)): [order][x or y][sample], orders 0..3."""

    def as_dict(self) -> dict: ...


@dataclass(frozen=True)
class Linear:
    """x_r = vx·t, y_r = vy·t (eq. 5.1: vx = 1, vy = 2)."""

    vx: float = 1.0
    vy: float = 2.0
    kind: ClassVar[str] = "linear"

    def derivatives(self, t):
        t = np.asarray(t, dtype=float)
        out = np.zeros((4, 2, t.size))
        out[0] = [self.vx * t, self.vy * t]
        out[1, 0], out[1, 1] = self.vx, self.vy
        return out

    def as_dict(self):
        return {"type": self.kind, "vx": self.vx, "vy": self.vy}


@dataclass(frozen=True)
class Eight:
    """x_r = −ax·sin(t/tx), y_r = ay·sin(t/ty) (eq. 5.2: ax = 5, tx = 5, ay = 10, ty = 10)."""

    ax: float = 5.0
    ay: float = 10.0
    tx: float = 5.0
    ty: float = 10.0
    kind: ClassVar[str] = "eight"

    def derivatives(self, t):
        t = np.asarray(t, dtype=float)
        out = np.empty((4, 2, t.size))
        for axis, (amp, period, sign) in enumerate(((self.ax, self.tx, -1.0), (self.ay, self.ty, 1.0))):
            phase = t / period
            s, c = np.sin(phase), np.cos(phase)
            a = sign * amp
            out[0, axis] = a * s
            out[1, axis] = a * c / period
            out[2, axis] = -a * s / period**2
            out[3, axis] = -a * c / period**3
        return out

    def as_dict(self):
        return {"type": self.kind, "ax": self.ax, "ay": self.ay, "tx": self.tx, "ty": self.ty}


@dataclass(frozen=True)
class Circle:
    """x_r = R sin(Ωt), y_r = R (1 − cos(Ωt)): starts at the origin heading along +x."""

    radius: float = 2.0
    omega: float = 0.5
    kind: ClassVar[str] = "circle"

    def derivatives(self, t):
        t = np.asarray(t, dtype=float)
        R, W = self.radius, self.omega
        s, c = np.sin(W * t), np.cos(W * t)
        out = np.empty((4, 2, t.size))
        out[0] = [R * s, R * (1 - c)]
        out[1] = [R * W * c, R * W * s]
        out[2] = [-R * W**2 * s, R * W**2 * c]
        out[3] = [-R * W**3 * c, -R * W**3 * s]
        return out

    def as_dict(self):
        return {"type": self.kind, "radius": self.radius, "omega": self.omega}


@dataclass(frozen=True)
class Formula:
    """x_r(t), y_r(t) given as expressions in t; derivatives are taken symbolically from the parsed tree."""

    x: str
    y: str
    kind: ClassVar[str] = "formula"
    _trees: tuple = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        trees = tuple(derivative_chain(getattr(self, name), field=f"trajectory.{name}")
                      for name in ("x", "y"))
        object.__setattr__(self, "_trees", trees)

    def derivatives(self, t):
        t = np.asarray(t, dtype=float)
        out = np.empty((4, 2, t.size))
        with np.errstate(all="ignore"):
            for axis, chain in enumerate(self._trees):
                memo: dict = {}  # the orders share subtrees: each is evaluated once
                for order, expr in enumerate(chain):
                    out[order, axis] = np.broadcast_to(expr.evaluate(t, memo), t.shape)
        return out

    def as_dict(self):
        return {"type": self.kind, "x": self.x, "y": self.y}


TRAJECTORY_TYPES: dict[str, type] = {c.kind: c for c in (Linear, Eight, Circle, Formula)}


def reference_profile(trajectory: Trajectory, t: np.ndarray) -> np.ndarray:
    """Reference pose and velocities at times t, shape (len(t), 7): x_r, y_r, θ_r, v_r, ω_r, v̇_r, ω̇_r.

    θ_r = atan2(ẏ_r, ẋ_r) kept continuous, v_r = √(ẋ_r² + ẏ_r²), ω_r = (ÿ_r ẋ_r − ẍ_r ẏ_r)/(ẋ_r² + ẏ_r²)
    (eqs. 4.1–4.4); v̇_r and ω̇_r exact from the third derivatives.
    """
    D = trajectory.derivatives(t)
    with np.errstate(all="ignore"):  # a formula may leave its domain; the caller checks finiteness
        (x, y), (dx, dy), (ddx, ddy), (dddx, dddy) = D
        speed_sq = dx * dx + dy * dy
        moving = speed_sq > _MIN_SPEED_SQ
        safe_sq = np.where(moving, speed_sq, 1.0)
        theta = np.unwrap(np.arctan2(dy, dx))
        if not moving.all():
            theta = _hold_heading(theta, moving)
        v = np.sqrt(speed_sq)
        cross = ddy * dx - ddx * dy
        omega = np.where(moving, cross / safe_sq, 0.0)
        dot = dx * ddx + dy * ddy
        v_dot = np.where(moving, dot / np.sqrt(safe_sq), 0.0)
        cross_dot = dddy * dx - dddx * dy  # d/dt (ÿẋ − ẍẏ)
        omega_dot = np.where(moving, (cross_dot * speed_sq - 2.0 * cross * dot) / (safe_sq * safe_sq), 0.0)
        return np.column_stack([x, y, theta, v, omega, v_dot, omega_dot])


def _hold_heading(theta: np.ndarray, moving: np.ndarray) -> np.ndarray:
    """Where the reference stands still its heading is undefined: keep the last defined one."""
    idx = np.where(moving, np.arange(theta.size), 0)
    np.maximum.accumulate(idx, out=idx)
    first = np.argmax(moving) if moving.any() else 0
    held = theta[idx]
    held[: first] = theta[first] if moving.any() else 0.0
    return held
