"""The NMPC problem, built once per run and solved at each control instant with warm start.

Multiple shooting over `steps` intervals of the horizon: decision variables the states X_0..X_N and the held
torques U_0..U_{N−1}; constraints X_0 = the measured state, X_{j+1} = F(X_j, U_j) (RK4 on the nominal model,
`wmrlab.core.nmpc.model`), |U_j| ≤ τ_max and, with DC motors, the drive's voltage limit (on a velocity servo,
its speed limit on the wheel speeds of X_1..X_N); cost
h Σ_j [w_pose |p_j − p_r,j|² + w_heading 2(1 − cos(θ_j − θ_r,j))
+ w_velocity ((v_j − v_r,j)² + (ω_j − ω_r,j)²) + w_torque |U_j|²/τ²], τ = τ_max (100 N·m without a limit). IPOPT solves it; each solve starts from the last
solution shifted by one interval (the multipliers as they were). The bounds are converted once per run, and
each solve passes only the new parameters and warm start to the compiled solver.
"""

from __future__ import annotations

import math
import time

import casadi as ca
import numpy as np

from wmrlab.core.motor import Actuator
from wmrlab.core.nmpc.model import discrete_step, drive_voltages, torque_limit, wheel_speeds
from wmrlab.core.nmpc.reference import reference_rows
from wmrlab.core.nmpc.settings import NmpcSettings
from wmrlab.core.robot import RobotParams
from wmrlab.core.trajectories import Trajectory

_INSIDE = 1e-6  # relative margin of the voltage bound
_UNLIMITED_SCALE = 100.0  # N·m: the torque weight's scale without a torque limit
_IPOPT = {"print_level": 0, "sb": "yes", "max_iter": 60, "tol": 1e-6, "acceptable_tol": 1e-4,
          "warm_start_init_point": "yes", "warm_start_bound_push": 1e-6, "warm_start_mult_bound_push": 1e-6,
          "mu_init": 1e-3, "linear_solver": "mumps",
          # the barrier parameter adapted each iteration, and no MUMPS scaling pass on this small, well-scaled
          # KKT system: about 1/3 of the solves' CPU time, the same solutions (`wmrlab bench --only nmpc`)
          "mu_strategy": "adaptive", "mumps_scaling": 0, "mumps_permuting_scaling": 0}


class NmpcSolver:
    """The NMPC of the module docstring for one robot, actuator and reference.

    Parameters
    ----------
    robot : RobotParams
        The controller's nominal model (and its torque limit).
    actuator : Actuator
        With DC motors, their current and voltage limits join the problem; with a velocity servo, its speed
        limit.
    dynamics : str
        "appendix" or "text" (`wmrlab.core.robot.DYNAMICS_VARIANTS`).
    settings : NmpcSettings
        Horizon, intervals and weights.
    trajectory : Trajectory
        The reference, read at the prediction nodes.
    """

    def __init__(self, robot: RobotParams, actuator: Actuator, dynamics: str, settings: NmpcSettings,
                 trajectory: Trajectory):
        self.settings, self.trajectory = settings, trajectory
        self.limit = torque_limit(robot, actuator)
        n, h = settings.steps, settings.interval
        scale = self.limit if math.isfinite(self.limit) else _UNLIMITED_SCALE
        F = discrete_step(robot, dynamics, h)
        X, U = ca.MX.sym("X", 5, n + 1), ca.MX.sym("U", 2, n)
        x0, ref = ca.MX.sym("x0", 5), ca.MX.sym("ref", 5, n + 1)
        stepped = F.map(n)(X[:, :n], U)
        g = [X[:, 0] - x0, ca.reshape(X[:, 1:] - stepped, -1, 1)]
        self.motor = actuator.is_motor
        if self.motor:
            volts = [drive_voltages(robot, actuator, X[:, j], U[:, j]) for j in range(n)]
            g.append(ca.reshape(ca.horzcat(*volts), -1, 1))
        servo = actuator.is_servo
        if servo:
            g.append(ca.reshape(ca.vertcat(*wheel_speeds(robot, X[:, 1:])), -1, 1))
        e = X[:, 1:] - ref[:, 1:]
        cost = (settings.w_pose * ca.sumsqr(e[0:2, :]) + settings.w_velocity * ca.sumsqr(e[3:5, :])
                + settings.w_heading * 2.0 * ca.sum2(1.0 - ca.cos(e[2, :]))
                + settings.w_torque * ca.sumsqr(U) / scale**2) * h
        problem = {"x": ca.veccat(X, U), "p": ca.veccat(x0, ref), "f": cost, "g": ca.vertcat(*g)}
        # expand: SX, evaluated fast; lam_p (the parameters' multipliers) is never read: not computed
        options = {"ipopt": _IPOPT, "print_time": False, "expand": True, "calc_lam_p": False}
        self._solve = ca.nlpsol("nmpc", "ipopt", problem, options)
        self._n, self._h = n, h
        self._offsets = h * np.arange(n + 1)
        bound = self.limit if math.isfinite(self.limit) else math.inf
        lbx = np.concatenate([np.full(5 * (n + 1), -math.inf), np.full(2 * n, -bound)])
        ubx = -lbx
        ubx[: 5 * (n + 1)] = math.inf
        # IPOPT may end on a bound relaxed by 1e-8 of it: plan just inside V_max so that the drive never clips
        voltage = actuator.voltage_limit * (1.0 - _INSIDE) if self.motor else 0.0
        speed = actuator.speed_limit if servo else 0.0
        lbg = np.concatenate([np.zeros(5 * (n + 1)), np.full(2 * n if self.motor else 0, -voltage),
                              np.full(2 * n if servo else 0, -speed)])
        # the arguments of every solve, converted once; each step replaces p and the warm start only
        self._args = {"lbx": ca.DM(lbx), "ubx": ca.DM(ubx), "lbg": ca.DM(lbg), "ubg": ca.DM(-lbg)}
        self._p = np.empty(5 * (n + 2))
        self.reset()

    def reset(self) -> None:
        """Forget the last solution (a cold start) and the solve times."""
        self._guess = None
        self.solve_times: list[float] = []
        self.failures = 0

    def step(self, t: float, state: tuple[float, ...], heading: float) -> tuple[float, float]:
        """(τ_r, τ_l) [N·m] to hold over the next interval from `state` = (x, y, θ, v, ω) at time t;
        `heading` is the reference's θ_r at t (used where the reference stands still). `next_velocity` is
        then the plan's (v, ω) at the end of that interval."""
        n, p = self._n, self._p
        ref = reference_rows(self.trajectory, t + self._offsets, heading)
        ref[:, 2] = state[2] + _wrapped(ref[:, 2] - state[2])  # θ_r next to θ (the cost reads cos only)
        p[:5], p[5:] = state, ref.ravel()
        args = self._args
        args["x0"], args["lam_x0"], args["lam_g0"] = self._initial_guess(p[:5], ref)
        args["p"] = p
        start = time.perf_counter()
        sol = self._solve.call(args)
        self.solve_times.append(time.perf_counter() - start)
        if not self._solve.stats()["success"]:
            self.failures += 1
        w = sol["x"].full().ravel()
        self._guess = (w, sol["lam_x"], sol["lam_g"])  # the multipliers go back as they came
        self.next_velocity = (float(w[8]), float(w[9]))  # X_1's v, ω (the states are stored node by node)
        return float(w[5 * (n + 1)]), float(w[5 * (n + 1) + 1])

    def _initial_guess(self, state: np.ndarray, ref: np.ndarray):
        """The last solution shifted by one interval, or the reference with zero torque on a cold start."""
        n = self._n
        if self._guess is None:
            X = ref.copy()
            X[0] = state
            return np.concatenate([X.ravel(), np.zeros(2 * n)]), 0.0, 0.0
        w, lam_x, lam_g = self._guess
        X, U = w[: 5 * (n + 1)].reshape(n + 1, 5), w[5 * (n + 1):].reshape(n, 2)
        X = np.vstack([state, X[2:], X[-1:]])
        U = np.vstack([U[1:], U[-1:]])
        return np.concatenate([X.ravel(), U.ravel()]), lam_x, lam_g


def _wrapped(angle: np.ndarray) -> np.ndarray:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
