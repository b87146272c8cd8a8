"""A second, independent implementation of the closed-loop model, integrated by scipy's `solve_ivp`.

It shares with the compiled kernel only the parameter records, the matrices of Appendix A1 and the
trajectories' exact derivatives (which are checked against finite differences on their own): the plant's
accelerations are solved from H̄ ẇ + C̄ w = Ē τ with `np.linalg.solve` (not the closed form),
the torque of eq. 4.42 likewise from the nominal model's matrices (both with the wheels' inertia and gear
friction of `wheel_terms`), the controllers are written again from
the thesis's equations, the reference is evaluated from the trajectory's derivatives at the solver's own
times (no half-step table), and the metrics are computed from the sampled series with numpy
(`metrics_from_series`), not from running sums. Slow (plain Python per right-hand side); it exists to check
the kernel (and to time it against, in scripts/bench_oracles.py).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from tests.oracles.wheel_terms import accelerations, inverse_torque
from wmrlab.core.controllers import bsc, bsc_npid, bsc_pid
from wmrlab.core.kernel import CHANNELS
from wmrlab.core.metrics import Metrics, metrics_from_series
from wmrlab.core.robot import RobotParams, reduced_matrices
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.trajectories import Trajectory
from wmrlab.errors import SpecError

# State: x, y, θ, v, ω, then the velocity loops' integrators z₁, z₂ and derivative filters f₁, f₂.
_N_STATE = 9


def heading_error(theta_r: float, theta: float) -> float:
    """e_θ = θ_r − θ (eq. 4.24) brought into [−π, π)."""
    return (theta_r - theta + math.pi) % (2.0 * math.pi) - math.pi


def reference_at(trajectory: Trajectory, t: float) -> tuple[float, ...]:
    """x_r, y_r, θ_r, v_r, ω_r, v̇_r, ω̇_r at one time from the trajectory's derivatives (eqs. 4.1–4.4).

    θ_r is atan2(ẏ_r, ẋ_r) in (−π, π]; only its value modulo 2π matters to the controllers.
    """
    (x, y), (dx, dy), (ddx, ddy), (dddx, dddy) = trajectory.derivatives(np.array([t]))[:, :, 0]
    speed_sq = dx * dx + dy * dy
    v_r = math.sqrt(speed_sq)
    theta_r = math.atan2(dy, dx)
    if speed_sq <= 1e-12:  # standing still: no heading rate
        return x, y, theta_r, v_r, 0.0, 0.0, 0.0
    omega_r = (ddy * dx - ddx * dy) / speed_sq
    v_r_dot = (dx * ddx + dy * ddy) / v_r
    # d/dt of (ÿẋ − ẍẏ)/(ẋ² + ẏ²): the ÿẍ terms cancel in the numerator's derivative
    omega_r_dot = (dddy * dx - dddx * dy) / speed_sq - 2.0 * omega_r * (dx * ddx + dy * ddy) / speed_sq
    return x, y, theta_r, v_r, omega_r, v_r_dot, omega_r_dot


class ClosedLoop:
    """The right-hand side ṡ = f(t, s) of robot + controller, and the signals recorded at a sample."""

    def __init__(self, setup: SimulationSetup):
        self.setup = setup
        self.nominal: RobotParams = setup.robot
        self.plant: RobotParams = setup.plant_params
        self.gains = setup.gains
        self.velocity_law = self.law_for(setup.controller)
        # The matrices depend on the physical parameters only, not on the actuator limit.
        self.same_model = _physical(self.nominal) == _physical(self.plant)

    def law_for(self, controller: str):
        """The twin's own equations for `controller` (a subclass covers other controllers)."""
        return _velocity_law(controller)

    def control(self, t: float, s: np.ndarray, matrices: tuple | None = None) -> dict:
        """Controller outputs at state s: errors, w_c, wheel torques (saturated), controller-state rates."""
        x, y, theta, v, omega = s[:5]
        reference = reference_at(self.setup.trajectory, t)
        x_r, y_r, theta_r, v_r, omega_r = reference[:5]
        g = self.gains
        # eq. 4.24: pose error in the robot frame
        e_x = math.cos(theta) * (x_r - x) + math.sin(theta) * (y_r - y)
        e_y = -math.sin(theta) * (x_r - x) + math.cos(theta) * (y_r - y)
        e_theta = heading_error(theta_r, theta)
        # eq. 4.36: auxiliary velocity w_c
        w_c = np.array([g.kx * e_x + v_r * math.cos(e_theta),
                        omega_r + g.ky * v_r * e_y + g.kth * v_r * math.sin(e_theta)])
        w = np.array([v, omega])
        e_c = w_c - w  # velocity tracking error (e_1, e_2)
        u, controller_rates = self.velocity_law(self, s, reference, (e_x, e_y, e_theta), e_c)
        return {"reference": (x_r, y_r, theta_r), "w_c": w_c, "e_p": (e_x, e_y, e_theta), "e_c": e_c,
                "tau": self.computed_torque(u, s, matrices), "controller_rates": controller_rates}

    def computed_torque(self, u: np.ndarray, s: np.ndarray, matrices: tuple | None = None) -> np.ndarray:
        """eq. 4.42: τ = Ē⁻¹ (H̄ u + C̄ w) with the controller's nominal model, clipped at the plant's limit."""
        theta, v, omega = s[2], s[3], s[4]
        if matrices is None:
            matrices = reduced_matrices(self.nominal, theta, v, omega, self.setup.dynamics)
        tau = inverse_torque(self.nominal, matrices, v, omega, u)
        limit = self.plant.torque_limit
        if limit is not None:
            tau = np.clip(tau, -limit, limit)
        return tau

    def __call__(self, t: float, s: np.ndarray) -> np.ndarray:
        theta, v, omega = s[2], s[3], s[4]
        nominal = reduced_matrices(self.nominal, theta, v, omega, self.setup.dynamics)
        out = self.control(t, s, nominal)
        p = self.plant
        # section 5.2.3: τ_d = A sin(f t) on both wheels, in the plant only
        disturbance = self.setup.disturbance.amplitude * math.sin(self.setup.disturbance.frequency * t)
        tau = out["tau"] + disturbance
        # reduced dynamics H̄ ẇ + C̄ w = Ē τ (Appendix A1 / eq. 3.88), solved for ẇ
        if self.same_model:
            H_bar, C_bar, E_bar = nominal
        else:
            H_bar, C_bar, E_bar = reduced_matrices(p, theta, v, omega, self.setup.dynamics)
        w = np.array([v, omega])
        w_dot = accelerations(p, (H_bar, C_bar, E_bar), v, omega, tau)
        # eq. 3.34: q̇ = S(q) w
        S = np.array([[math.cos(theta), -p.com_offset * math.sin(theta)],
                      [math.sin(theta), p.com_offset * math.cos(theta)],
                      [0.0, 1.0]])
        return np.concatenate([S @ w, w_dot, out["controller_rates"]])

    def sample(self, t: float, s: np.ndarray) -> np.ndarray:
        """One row of the series (columns CHANNELS) at state s."""
        out = self.control(t, s)
        return np.array([t, s[0], s[1], s[2], *out["reference"], s[3], s[4], *out["w_c"], *out["e_p"],
                         *out["e_c"], *out["tau"]])


def _backstepping_velocity_loops(loop: ClosedLoop, s, reference, e_p, e_c):
    """BSC: u = ẇ_c + K_b (w_c − w) (eq. 4.46) with ẇ_c from eq. 4.49; no controller states."""
    g, v, omega = loop.gains, s[3], s[4]
    v_r, omega_r, v_r_dot, omega_r_dot = reference[3:]
    e_x, e_y, e_theta = e_p
    # eq. 4.32: pose-error dynamics with the robot's actual v, ω and d
    e_p_dot = np.array([omega * e_y - v + v_r * math.cos(e_theta),
                        -omega * (loop.nominal.com_offset + e_x) + v_r * math.sin(e_theta),
                        omega_r - omega])
    # eq. 4.49, second form: feed-forward part + Jacobian · ė_p
    feed = np.array([v_r_dot * math.cos(e_theta),
                     omega_r_dot + v_r_dot * (g.ky * e_y + g.kth * math.sin(e_theta))])
    jacobian = np.array([[g.kx, 0.0, -v_r * math.sin(e_theta)],
                         [0.0, g.ky * v_r, g.kth * v_r * math.cos(e_theta)]])
    w_c_dot = feed + jacobian @ e_p_dot
    return w_c_dot + np.array([g.k1, g.k2]) * e_c, np.zeros(4)


def _pid_velocity_loops(loop: ClosedLoop, s, reference, e_p, e_c, nonlinear: bool = False):
    """A (nonlinear) PID per velocity loop (eqs. 4.64 / 4.67–4.68); states: integrators, derivative filters."""
    g = loop.gains
    n = loop.setup.derivative_filter
    z, f = s[5:7], s[7:9]
    derivative = n * (e_c - f)  # filtered derivative D = N (e − f), ḟ = D
    if nonlinear:
        delta = loop.setup.npid_delta
        z_dot = np.exp(-e_c**2 / (2.0 * delta**2)) * e_c  # eqs. 4.67–4.68 (Appendix A5)
    else:
        z_dot = e_c  # eq. 4.64
    kp = np.array([g.kp1, g.kp2])
    ki = np.array([g.ki1, g.ki2])
    kd = np.array([g.kd1, g.kd2])
    u = kp * e_c + ki * z + kd * derivative  # eqs. 4.64 / 4.67 per loop
    return u, np.concatenate([z_dot, derivative])


def _nonlinear_pid_velocity_loops(loop: ClosedLoop, s, reference, e_p, e_c):
    return _pid_velocity_loops(loop, s, reference, e_p, e_c, nonlinear=True)


# The velocity loops written again from the thesis, per controller of the registry that this twin covers.
_VELOCITY_LAWS = {
    bsc.CONTROLLER.name: _backstepping_velocity_loops,
    bsc_pid.CONTROLLER.name: _pid_velocity_loops,
    bsc_npid.CONTROLLER.name: _nonlinear_pid_velocity_loops,
}


def _velocity_law(controller: str):
    try:
        return _VELOCITY_LAWS[controller]
    except KeyError:
        raise SpecError("controller", controller,
                        f"the independent twin implements only {', '.join(_VELOCITY_LAWS)}") from None


def _physical(p: RobotParams) -> tuple[float, ...]:
    return (p.mass, p.inertia, p.wheel_radius, p.half_track, p.com_offset, p.wheel_inertia, p.wheel_friction,
            p.friction_smoothing)


def simulate_reference(setup: SimulationSetup, method: str = "DOP853", rtol: float = 1e-10,
                       atol: float = 1e-12, loop: ClosedLoop | None = None) -> tuple[np.ndarray, Metrics]:
    """Integrate `setup` with `solve_ivp` and return (series at t_k = k·dt, metrics from that series).

    `loop` is the right-hand side (default: `ClosedLoop(setup)`, the thesis's controllers).

    The run ends early, like the kernel's, when the position error grows `setup.divergence_bound` beyond the
    initial one or the solver fails; the series then stops before that time and the metrics say diverged.
    """
    loop = ClosedLoop(setup) if loop is None else loop
    t_samples = np.arange(setup.steps + 1) * setup.dt
    s0 = np.zeros(_N_STATE)
    s0[:3] = setup.initial_pose
    s0[3:5] = setup.initial_velocity

    x_r0, y_r0 = reference_at(setup.trajectory, 0.0)[:2]
    bound = setup.divergence_bound + math.hypot(x_r0 - s0[0], y_r0 - s0[1])

    def position_error(t, s):
        x_r, y_r = reference_at(setup.trajectory, t)[:2]
        return bound - math.hypot(x_r - s[0], y_r - s[1])

    position_error.terminal = True
    solution = solve_ivp(loop, (0.0, t_samples[-1]), s0, method=method, rtol=rtol, atol=atol,
                         dense_output=True, events=position_error)
    end = solution.t[-1]
    kept = t_samples[t_samples <= end] if solution.status != 0 else t_samples
    states = solution.sol(kept).T if kept.size > 1 else s0[None, :]
    rows = [loop.sample(t, s) for t, s in zip(kept, states)]
    finite = [bool(np.isfinite(row).all()) for row in rows]
    count = finite.index(False) if False in finite else len(rows)
    series = np.array(rows[:count]).reshape(count, len(CHANNELS))
    theta_r = CHANNELS.index("theta_r")
    series[:, theta_r] = np.unwrap(series[:, theta_r])
    diverged = count < t_samples.size
    diverged_at = float(t_samples[count]) if diverged else None
    return series, metrics_from_series(series, diverged_at=diverged_at)
