"""Entry points of the core: one simulation with its full time series, or a batch of gain vectors."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from wmrlab.core import controllers, kernel, realistic_kernel
from wmrlab.core.gains import gains_vector
from wmrlab.core.metrics import Metrics
from wmrlab.core.reference_table import ReferenceStream, build_reference_table
from wmrlab.core.setup import SETTLING_FLOOR, SETTLING_FRACTION, SimulationSetup
from wmrlab.core.specialise import kernel_for
from wmrlab.core.trajectories import Trajectory
from wmrlab.errors import SpecError

CHANNELS = kernel.CHANNELS


@dataclass(frozen=True)
class SimulationResult:
    """Every channel at every sample (rows of `series`, columns named by CHANNELS) and the metrics."""

    setup: SimulationSetup
    series: np.ndarray
    metrics: Metrics
    channel_names: tuple[str, ...] = CHANNELS  # realistic runs add `realistic_kernel.EXTRA_CHANNELS`
    notes: tuple[str, ...] = ()  # e.g. that the law ran in Python, outside the compiled loop (slower)

    def __getitem__(self, channel: str) -> np.ndarray:
        return self.series[:, self.channel_names.index(channel)]

    @property
    def e_pose(self) -> np.ndarray:
        return np.hypot(self["e_x"], self["e_y"])

    def channels(self) -> dict[str, np.ndarray]:
        return {name: self.series[:, i] for i, name in enumerate(self.channel_names)}


@dataclass(frozen=True)
class BatchMetrics:
    """Metrics of a batch: one row per gain vector, columns named by `names`."""

    values: np.ndarray
    names: tuple[str, ...] = kernel.M_NAMES

    def __getitem__(self, name: str) -> np.ndarray:
        return self.values[:, self.names.index(name)]

    def __len__(self) -> int:
        return self.values.shape[0]

    def to_list(self) -> list[Metrics]:
        return [Metrics.from_vector(row) for row in self.values]


# Tables up to this many steps are kept for reuse (8 of them: at most ~90 MB); longer ones are built per call.
_CACHED_STEPS = 200_000


def reference_table(trajectory: Trajectory, dt: float, steps: int) -> np.ndarray:
    """The reference at the half-steps t = j·dt/2, j = 0..2n, shared by every simulation of a scenario.

    Read-only. Raises SpecError (field `trajectory`) when the reference or a derivative of it is not finite.
    """
    if steps <= _CACHED_STEPS:
        return _cached_reference_table(trajectory, dt, steps)
    return _build_reference_table(trajectory, dt, steps)


def _build_reference_table(trajectory: Trajectory, dt: float, steps: int) -> np.ndarray:
    ref, first_bad = build_reference_table(trajectory, 0.5 * dt, 2 * steps + 1)
    _refuse_non_finite(trajectory, first_bad, dt)
    ref.setflags(write=False)
    return ref


def _refuse_non_finite(trajectory: Trajectory, first_bad: int, dt: float) -> None:
    """SpecError (field `trajectory`) when the reference has a non-finite row (index `first_bad` ≥ 0)."""
    if first_bad >= 0:
        bad = first_bad * (0.5 * dt)
        raise SpecError("trajectory", trajectory.as_dict(),
                        f"the reference and its first three derivatives must be finite on [0, duration]; "
                        f"they are not at t = {bad:g} s")


_cached_reference_table = lru_cache(maxsize=8)(_build_reference_table)


def _parameters(setup: SimulationSetup) -> np.ndarray:
    P = np.zeros(kernel.P_SIZE)
    nominal, plant = setup.robot, setup.plant_params
    P[kernel.P_CONTROLLER] = controllers.names().index(setup.controller)
    P[kernel.P_DYNAMICS] = 0.0 if setup.dynamics == "appendix" else 1.0
    P[kernel.P_DT] = setup.dt
    P[kernel.P_STEPS] = setup.steps
    for base, p in ((kernel.P_NOMINAL, nominal), (kernel.P_PLANT, plant)):
        P[base: base + 5] = (p.mass, p.inertia, p.wheel_radius, p.half_track, p.com_offset)
    for wheels, p in ((kernel.P_NOMINAL_WHEEL, nominal), (kernel.P_PLANT_WHEEL, plant)):
        P[wheels: wheels + 5] = (p.wheel_mass, p.wheel_spin_inertia, *p.wheel_friction, p.friction_smoothing)
    P[kernel.P_TORQUE_LIMIT] = math.inf if plant.torque_limit is None else plant.torque_limit
    P[kernel.P_DIST_AMP] = setup.disturbance.amplitude
    P[kernel.P_DIST_FREQ] = setup.disturbance.frequency
    P[kernel.P_NPID_DELTA] = setup.npid_delta
    P[kernel.P_FILTER_N] = setup.derivative_filter
    P[kernel.P_BOUND] = setup.divergence_bound
    P[kernel.P_SETTLE_FRACTION] = SETTLING_FRACTION
    P[kernel.P_SETTLE_FLOOR] = SETTLING_FLOOR
    return P


def _initial_state(setup: SimulationSetup) -> np.ndarray:
    s0 = np.zeros(realistic_kernel.N_REALISTIC_STATE if setup.realistic else kernel.N_STATE)
    s0[:3] = setup.initial_pose
    s0[3:5] = setup.initial_velocity
    return s0


def realism_vector(setup: SimulationSetup) -> np.ndarray:
    """The realistic kernel's vector R (layout `realistic_kernel.R_*`)."""
    R = np.zeros(realistic_kernel.R_SIZE)
    control, sensors, motor = setup.control, setup.sensors, setup.actuator
    if control.sampled:
        R[realistic_kernel.R_STEPS_PER_SAMPLE] = control.steps_per_sample(setup.dt)
        R[realistic_kernel.R_DELAY] = control.delay
    R[realistic_kernel.R_TICK] = sensors.tick_angle
    R[realistic_kernel.R_NOISE] = 0.0 if sensors.pose_noise is None else 1.0
    R[realistic_kernel.R_MOTOR] = (realistic_kernel.DRIVE_MOTOR if motor.is_motor else realistic_kernel.DRIVE_SERVO
                                   if motor.is_servo else realistic_kernel.DRIVE_IDEAL)
    R[realistic_kernel.R_SERVO_TIME: realistic_kernel.R_SERVO_TORQUE + 1] = (
        motor.speed_time_constant, motor.speed_limit, motor.servo_torque_limit)
    R[realistic_kernel.R_RESISTANCE: realistic_kernel.R_CURRENT_LIMIT + 1] = (
        motor.resistance, motor.inductance, motor.torque_constant, motor.back_emf_constant, motor.gear_ratio,
        motor.voltage_limit, motor.current_limit)
    return R


def noise_table(setup: SimulationSetup) -> np.ndarray:
    """Pose noise per controller sample, drawn from the scenario's seed (one row of zeros without noise)."""
    if setup.sensors.pose_noise is None:
        return np.zeros((1, 3))
    samples = setup.steps // setup.control.steps_per_sample(setup.dt) + 1
    return setup.sensors.noise_table(setup.seed, samples)


# The kernel's inputs for one setup, shared with the ensemble entry point (`wmrlab.core.ensemble`).
kernel_parameters = _parameters
kernel_initial_state = _initial_state


def simulate(setup: SimulationSetup) -> SimulationResult:
    """Run one scenario; the series holds every sample up to the end or to divergence.

    A run too long for the table cache takes its reference a span of steps at a time (`_simulate_in_spans`)."""
    steps = setup.steps
    if setup.engine is not None:
        return _simulate_in_engine(setup)
    if not controllers.get(setup.controller).compiled:
        from wmrlab.core.python_loop import simulate_python

        return simulate_python(setup)
    if steps > _CACHED_STEPS and not setup.realistic:
        result = _simulate_in_spans(setup)
        if result is not None:
            return result
    ref = reference_table(setup.trajectory, setup.dt, steps)
    if setup.realistic:
        return _simulate_realistic(setup, ref)
    series = np.empty((steps + 1, kernel.N_CHANNELS))
    epose = np.empty(steps + 1)
    metrics = np.empty(kernel.N_METRICS)
    count = kernel_for(setup.controller).run(_initial_state(setup), ref, gains_vector(setup.gains), _parameters(setup), series, True,
                       epose, metrics)
    return SimulationResult(setup=setup, series=series[:count], metrics=Metrics.from_vector(metrics))


# Steps per span of a run taken span by span: its reference block holds 2·_SPAN_STEPS + 1 rows (230 kB).
_SPAN_STEPS = 2048


def _simulate_in_spans(setup: SimulationSetup) -> SimulationResult | None:
    """`simulate` with the reference built a block at a time while the loop runs (`kernel.run_span`): the same
    numbers bit for bit, no table the length of the run. None when the reference stands still through its
    whole first block (a later first motion sets the heading of every row before it: the whole table it is)."""
    n, dt = setup.steps, setup.dt
    total = 2 * n + 1
    stream = ReferenceStream(setup.trajectory, 0.5 * dt, total)
    block = np.empty((2 * _SPAN_STEPS + 1, 7))
    stream.fill(block, min(len(block), total))
    if stream.standing and stream.next_row < total:
        return None
    loop = kernel_for(setup.controller)
    s0, G, P = _initial_state(setup), gains_vector(setup.gains), _parameters(setup)
    S, C = s0.copy(), kernel.start_carry()
    series, epose, metrics = np.empty((n + 1, kernel.N_CHANNELS)), np.empty(n + 1), np.empty(kernel.N_METRICS)
    bound = kernel.divergence_bound(s0, block, P)
    first = 0
    while True:
        end = min(first + _SPAN_STEPS, n + 1)
        if not loop.run_span(S, C, first, end, block, G, P, series, True, epose, bound) or end > n:
            break
        block[0] = block[2 * _SPAN_STEPS]  # the next span's first sample is this one's last row
        stream.fill(block[1:], min(2 * _SPAN_STEPS, total - stream.next_row))
        first = end
    while stream.next_row < total:  # a run that diverged early: the rest of the reference is checked all the same
        stream.fill(block, min(len(block), total - stream.next_row))
    _refuse_non_finite(setup.trajectory, stream.first_bad, dt)
    count = kernel.finish_carry(metrics, C, epose, P)
    return SimulationResult(setup=setup, series=series[:count], metrics=Metrics.from_vector(metrics))


def _simulate_realistic(setup: SimulationSetup, ref: np.ndarray) -> SimulationResult:
    steps = setup.steps
    series = np.empty((steps + 1, realistic_kernel.N_REALISTIC_CHANNELS))
    epose = np.empty(steps + 1)
    metrics = np.empty(realistic_kernel.N_REALISTIC_METRICS)
    count = kernel_for(setup.controller).run_realistic(_initial_state(setup), ref, gains_vector(setup.gains),
                                                       _parameters(setup),
                                 realism_vector(setup), noise_table(setup), series, True, epose, metrics)
    return SimulationResult(setup=setup, series=series[:count], metrics=Metrics.from_vector(metrics),
                            channel_names=realistic_kernel.REALISTIC_CHANNELS)


def _simulate_in_engine(setup: SimulationSetup) -> SimulationResult:
    """A run whose plant is another physics engine's (`wmrlab.core.engines`)."""
    from wmrlab.core.engines import engine_module

    engine = engine_module(setup.engine.name)
    series, metrics = engine.simulate(setup, reference_table(setup.trajectory, setup.dt, setup.steps))
    return SimulationResult(setup=setup, series=series, metrics=metrics, channel_names=engine.CHANNELS)


def simulate_batch(setup: SimulationSetup, gain_rows: np.ndarray) -> BatchMetrics:
    """Metrics of `setup` for each row of `gain_rows` (kernel layout, see `gains.gains_matrix`), in parallel."""
    gain_rows = np.ascontiguousarray(np.atleast_2d(gain_rows), dtype=float)
    width = controllers.get(setup.controller).gain_width
    if gain_rows.shape[1] != width:
        raise ValueError(f"gain_rows: expected {width} columns in kernel layout, got {gain_rows.shape[1]}")
    if setup.engine is not None:  # one run per row: an engine's plant has no compiled batch
        from wmrlab.core.engines import engine_module

        ref = reference_table(setup.trajectory, setup.dt, setup.steps)
        return BatchMetrics(*engine_module(setup.engine.name).simulate_batch(setup, ref, gain_rows))
    if not controllers.get(setup.controller).compiled:
        return _simulate_python_batch(setup, gain_rows)
    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    if setup.realistic:
        out = np.empty((gain_rows.shape[0], realistic_kernel.N_REALISTIC_METRICS))
        kernel_for(setup.controller).run_realistic_batch(_initial_state(setup), ref, gain_rows, _parameters(setup),
                                                         realism_vector(setup), noise_table(setup), out)
        return BatchMetrics(values=out, names=realistic_kernel.REALISTIC_M_NAMES)
    out = np.empty((gain_rows.shape[0], kernel.N_METRICS))
    kernel_for(setup.controller).run_batch(_initial_state(setup), ref, gain_rows, _parameters(setup), out)
    return BatchMetrics(values=out)


def _simulate_python_batch(setup: SimulationSetup, gain_rows: np.ndarray) -> BatchMetrics:
    """One run per gain row of a controller whose law runs in Python (no compiled batch)."""
    names = realistic_kernel.REALISTIC_M_NAMES if setup.realistic else kernel.M_NAMES
    gains_type = controllers.get(setup.controller).gains_type
    count = len(gains_type.__dataclass_fields__)
    out = np.empty((gain_rows.shape[0], len(names)))
    for i, row in enumerate(gain_rows):
        metrics = simulate(setup.with_gains(gains_type(*(float(g) for g in row[:count])))).metrics.as_dict()
        metrics["diverged_at"] = -1.0 if metrics["diverged_at"] is None else metrics["diverged_at"]
        out[i] = [float(metrics[name]) for name in names]
    return BatchMetrics(values=out, names=names)
