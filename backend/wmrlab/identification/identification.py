"""`identify`: a log's torque-driven motion → the parameters it determines, with confidence intervals, the
fit's figures and the prediction on a held-out part of the log, and the identified robot.

The equations' fit (`regression`) gives the estimates and their intervals. The refinement by simulation error
(`refinement`) is run from them and reported beside them (its values, the simulation error before and after,
and its held-out prediction), not put in their place: a simulation integrates the torques' noise into a random
walk, whose optimum drifts and whose intervals understate it (on a noisy log of known truth it put the
Coulomb friction at 0 against 0.05 N·m, outside its own interval, where the equations' interval held it).
What the torques cannot separate is said and kept at the base robot's value. A log with the motors' currents
(and voltages) gives their constants too (`motor_constants`, over the whole log).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from scipy import stats

from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.errors import SpecError
from wmrlab.identification.estimates import CONFIDENCE, PARAMETERS, Estimate
from wmrlab.identification.motion import Motion, motion
from wmrlab.identification.motor_constants import MotorConstants, identify_motors
from wmrlab.identification.plant import body_with, coupling, effective
from wmrlab.identification.refinement import refine
from wmrlab.identification.regression import fit_equations
from wmrlab.identification.replay import replay
from wmrlab.logs import LogSeries

HOLDOUT = 0.3  # the last part of the log, kept out of the fit and predicted
SATURATED = 1e-3  # a torque within this fraction of the base's torque limit is taken as clipped


def structural_notes(base: RobotParams, motors: bool = False) -> list[str]:
    """What wheel torques and speeds can never separate, and so what stays at the base robot's value (and,
    without `motors` identified, that the motor constants are not)."""
    return [f"mass and wheel_inertia: the torques give only m_t + 2 J_w/r²; wheel_inertia stays at the "
            f"base's {base.wheel_inertia:g} kg·m² and mass is the rest",
            f"inertia, com_offset and wheel_inertia: the torques give only I − m_t d² + 2 J_w L²/r²; "
            f"com_offset stays at the base's {base.com_offset:g} m and inertia is the rest",
            f"wheel_radius {base.wheel_radius:g} m, half_track {base.half_track:g} m, friction_smoothing "
            f"{base.friction_smoothing:g} rad/s and torque_limit: the base's (the log's torques and speeds "
            "are read with them)"] + (
        [] if motors else ["motor constants: not identified (the log has no motor currents i_r, i_l)"])


@dataclass(frozen=True)
class Identification:
    """The result of `identify`: the estimates, the identified robot, the refinement's outcome, the fit's and
    the held-out prediction's figures, and where the log came from."""

    source: str
    base_name: str
    base: RobotParams
    robot: RobotParams
    estimates: list[Estimate]
    notes: list[str]
    refinement: dict
    fit: dict
    heldout: dict
    log: dict = field(default_factory=dict)
    residuals: dict = field(default_factory=dict)  # t, v, omega: the identified robot simulated − the log
    motors: MotorConstants | None = None  # from a log with the motors' currents, else None

    def estimate(self, name: str) -> Estimate:
        return next(e for e in self.estimates if e.name == name)

    def as_dict(self) -> dict:
        return {"source": self.source, "base": self.base_name, "robot": self.robot.as_dict(),
                "estimates": [e.as_dict() for e in self.estimates], "notes": self.notes,
                "refinement": self.refinement, "fit": self.fit, "heldout": self.heldout, "log": self.log,
                "confidence": CONFIDENCE, "motors": None if self.motors is None else self.motors.as_dict()}


def _unsaturated(m: Motion, limit: float | None) -> tuple[Motion, int]:
    """`m` without the samples whose torque sits at the base's torque limit (kept out of the equations' fit:
    a clipped torque bends where the samples do not show it), and how many they were."""
    if limit is None:
        return m, 0
    def clipped(tau):  # at the limit, not beyond it (a log beyond it was not clipped there)
        return np.abs(np.abs(tau) - limit) <= SATURATED * limit

    at_limit = m.valid & (clipped(m.tau_r) | clipped(m.tau_l))
    return replace(m, valid=m.valid & ~at_limit), int(at_limit.sum())


def _split(m: Motion, holdout: float) -> tuple[Motion, Motion]:
    cut = m.t[0] + (1.0 - holdout) * (m.t[-1] - m.t[0])
    return m.part(m.t < cut), m.part(m.t >= cut)


def identify(series: LogSeries, base: RobotParams, base_name: str = "", holdout: float = HOLDOUT,
             rigid_body: bool = False, motor: Actuator | None = None) -> Identification:
    """Identify a torque-driven robot from its log.

    Parameters
    ----------
    series : LogSeries
        The log (`wmrlab.logs.read_log`), with both wheels' efforts and velocities (or the odometry's twist).
    base : RobotParams
        The robot the log's robot is taken to be otherwise: its wheel radius, half track, centre of mass
        offset, wheel inertia and friction smoothing are used and kept.
    base_name : str
        What `base` is called (a preset's name), for the report.
    holdout : float
        The last fraction of the log kept out of the fit and predicted (0 < holdout < 1).
    rigid_body : bool
        Fit, refine and predict with the rigid body's terms m_t d ω² and m_t d ω v that wmrlab's appendix
        model leaves out (`plant`): a robot whose centre of mass is off its axle, as MuJoCo's plant is.
    motor : Actuator, optional
        The base robot's DC motor, whose gear ratio and limits a log with the motors' currents keeps (and
        whose values stand for what it does not determine); default wmrlab's (Table 3.1's).

    Returns
    -------
    Identification
    """
    if not 0.0 < holdout < 1.0:
        raise SpecError("holdout", holdout, "allowed: a fraction 0 < holdout < 1")
    whole = motion(series, base)
    train, test = _split(whole, holdout)
    eps, r, L = base.friction_smoothing, base.wheel_radius, base.half_track
    start = np.array([*effective(base), *base.wheel_friction], dtype=float)
    unclipped, saturated = _unsaturated(train, base.torque_limit)
    try:
        fit = fit_equations(unclipped, start, eps, r, L, coupling=coupling(base, rigid_body))
    except ValueError as exc:
        raise SpecError("log", series.source, f"too short to identify from: {exc} in the first "
                                              f"{1 - holdout:.0%}") from None
    values, covariance, dof = fit.values, fit.covariance, 2 * fit.windows - int(fit.free.sum())
    refined = refine(unclipped, fit.values, fit.free, eps, r, L, coupling(base, rigid_body))
    quantile = stats.t.ppf(0.5 + CONFIDENCE / 2, max(dof, 1))
    estimates = []
    for i, name in enumerate(PARAMETERS):
        if fit.free[i]:
            half = quantile * float(np.sqrt(covariance[i, i]))
            estimates.append(Estimate(name, float(values[i]), max(float(values[i] - half), 0.0),
                                      float(values[i] + half)))
        else:
            note = f"{fit.notes[name]}; kept at the base's value{_hint(base, rigid_body)}"
            estimates.append(Estimate(name, float(start[i]), None, None, False, note))
    robot = _robot(base, values)
    refinement = {"done": refined is not None}
    if refined is not None:
        refinement.update(values=dict(zip(PARAMETERS, refined.values.tolist())),
                          simulation_error_before=refined.start_cost, simulation_error_after=refined.cost,
                          heldout=replay(test, _robot(base, refined.values), rigid_body).figures())
    on_train, on_test = replay(train, robot, rigid_body), replay(test, robot, rigid_body)
    fitted = {"windows": fit.windows, "equation_rms": {"v": fit.scales[0], "omega": fit.scales[1]},
              "simulated": on_train.figures(), "samples": int(unclipped.valid.sum()),
              "saturated_samples": saturated, "dynamics": "rigid body" if rigid_body else "appendix"}
    heldout = {"from": float(test.t[0]) if test.t.size else None,
               "identified": on_test.figures(),
               "base": replay(test, base, rigid_body).figures()}
    log = {"duration": series.duration, "rate": series.rate, "samples": int(series.t.size),
           "gaps": len(series.gaps), "outliers": len(series.outliers), "speeds_from": whole.speeds_from}
    residuals = {"t": whole.t, "v": np.concatenate([on_train.v - train.v, on_test.v - test.v]),
                 "omega": np.concatenate([on_train.omega - train.omega, on_test.omega - test.omega])}
    motors = identify_motors(series, whole, motor or Actuator("dc_motor"))
    return Identification(series.source, base_name, base, robot, estimates,
                          structural_notes(base, motors is not None), refinement, fitted, heldout, log,
                          residuals, motors)


def _hint(base: RobotParams, rigid_body: bool) -> str:
    """What else may explain an unexplained equation: a centre of mass off the axle, whose terms only the
    rigid body's equations have (a log of MuJoCo's plant: 65 % of Δω explained without them, enough to
    identify J with them)."""
    if rigid_body or base.com_offset == 0:
        return ""
    return (f"; with the centre of mass {base.com_offset:g} m off the axle, the rigid body's equations "
            "(rigid_body, --rigid-body) may explain it")


def _robot(base: RobotParams, values: np.ndarray) -> RobotParams:
    robot = body_with(base, *values)
    if not robot.mass > 0 or not robot.inertia > robot.mass * robot.com_offset**2:
        raise SpecError("robot", base.as_dict(),
                        f"the identified effective mass {values[0]:.4g} kg and yaw inertia "
                        f"{values[1]:.4g} kg·m² leave no positive mass or I − m d² with this base's wheel "
                        "inertia and centre of mass: choose another base")
    return robot
