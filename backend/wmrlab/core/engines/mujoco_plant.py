"""A run with MuJoCo as the plant: the controller's compiled sampled law at each control instant, MuJoCo's
rigid bodies with wheel–ground contact in between.

The model is the setup's MJCF (`PlantEngine.model`) or one generated from the plant's parameters
(`mjcf.generated_model`). Torque motors drive the wheel joints: any actuator the model has on them is
replaced, its other actuators stay (at zero command). A wheel joint's positive direction is the engine spec's
sign, else the one whose turn rolls the robot forward (its axis along the robot's left). The pose is the point
`com_offset` ahead of the axle midpoint (the midpoint of the two wheel joints' anchors), the heading is
perpendicular to the axle, v is the midpoint's forward speed and ω the chassis's yaw rate: wmrlab's own
coordinates of the robot, read from whatever the user's model calls its frames. The sensors are the realism
layer's: encoders read the wheel joints' angles, pose noise is added to the pose at each sample. With the
realism layer's DC motors (`[actuator] type = "dc_motor"`) the drive turns each torque command into a voltage
and the motors' currents give the joint torques (`motors.WheelMotors`, stepped at MuJoCo's step). A velocity
servo (`[actuator] type = "velocity_servo"`) is sent wheel-speed setpoints and applies the torques of its own
speed loop, at each MuJoCo step from the wheel joints' speeds (`servo.WheelServo`).

Recorded at every dt sample: the realistic loop's channels (currents and voltages, 0 with ideal actuators; the
measured velocities and applied torque commands as held), plus per wheel the slip (the speed of the wheel's material
at its contact point, taken under the axle on flat ground, over the rim speed r|φ̇| floored at SLIP_FLOOR) and
the vertical load (the contact forces on the wheel body). The metrics are computed from the series
(`metrics.metrics_from_series`), as for any series.
"""

from __future__ import annotations

import logging
import math
import xml.etree.ElementTree as ET

import mujoco
import numpy as np

from wmrlab.core import kernel, realistic_kernel
from wmrlab.core.engines.mjcf import check_self_contained, generated_model
from wmrlab.core.engines.motors import WheelMotors, drive
from wmrlab.core.engines.servo import WheelServo
from wmrlab.core.engines.spec import ENGINE_CHANNELS
from wmrlab.core.gains import gains_vector
from wmrlab.core.metrics import MachineMetrics, metrics_from_series
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.specialise import kernel_for
from wmrlab.errors import SpecError

# the realistic loop's channels (no currents or voltages with torque motors: zero), then slip and wheel loads
EXTRA_CHANNELS = ENGINE_CHANNELS["mujoco"]
CHANNELS = realistic_kernel.REALISTIC_CHANNELS + EXTRA_CHANNELS
SLIP_FLOOR = 0.01  # m/s: the rim speed below which slip is taken relative to this speed
_Z = np.array([0.0, 0.0, 1.0])
_log = logging.getLogger(__name__)


def _log_warning(message: str) -> None:
    """MuJoCo's warnings go to logging instead of a MUJOCO_LOG.TXT in the working directory; a run tells its own
    divergence from its data's warning counters."""
    _log.warning("mujoco: %s", message)


mujoco.set_mju_user_warning(_log_warning)


def model_text(setup: SimulationSetup) -> str:
    """The MJCF text the run compiles: the given model, else one generated from the plant."""
    engine = setup.engine
    if engine.model is not None:
        return engine.model
    return generated_model(setup.plant_params, engine.friction, engine.timestep or setup.dt)


def driven_model(text: str, wheels: tuple[str, str]) -> str:
    """`text` with torque motors `wmrlab_right`, `wmrlab_left` on the wheel joints in place of any actuator on
    them (the model's other actuators kept)."""
    root = check_self_contained(text)
    hinges = [joint.get("name") for joint in root.iter("joint")
              if joint.get("type", "hinge") == "hinge" and joint.get("name")]
    for name in wheels:
        if name not in hinges:
            raise SpecError("plant.wheels", name,
                            f"no hinge joint of that name; the model's: {', '.join(hinges)}")
    actuators = root.find("actuator")
    if actuators is None:
        actuators = ET.SubElement(root, "actuator")
    for element in list(actuators):
        if element.get("joint") in wheels:
            actuators.remove(element)
    for side, joint in zip(("right", "left"), wheels):
        ET.SubElement(actuators, "motor", name=f"wmrlab_{side}", joint=joint, gear="1")
    return ET.tostring(root, encoding="unicode")


class _Robot:
    """A compiled model with the ids wmrlab reads and drives."""

    def __init__(self, setup: SimulationSetup):
        engine = setup.engine
        text = driven_model(model_text(setup), engine.wheels)
        try:
            self.model = mujoco.MjModel.from_xml_string(text)
        except ValueError as exc:
            raise SpecError("plant.model", "MJCF", f"MuJoCo cannot compile it: {exc}") from None
        m = self.model
        m.opt.timestep = engine.timestep or setup.dt
        self.data = mujoco.MjData(m)
        self.joints = [self._hinge(name) for name in engine.wheels]
        self.wheel_bodies = [int(m.jnt_bodyid[j]) for j in self.joints]
        self.base = self._base(engine.base)
        self.qadr = [int(m.jnt_qposadr[j]) for j in self.joints]
        self.dofadr = [int(m.jnt_dofadr[j]) for j in self.joints]
        self.actuators = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"wmrlab_{side}")
                          for side in ("right", "left")]
        mujoco.mj_forward(m, self.data)
        self.signs = engine.wheel_signs or self._forward_signs()
        self.layout = _Layout(m)

    def _hinge(self, name: str) -> int:
        m, hinge = self.model, mujoco.mjtJoint.mjJNT_HINGE
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        if j < 0 or m.jnt_type[j] != hinge:
            hinges = [str(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, i)) for i in range(m.njnt)
                      if m.jnt_type[i] == hinge]
            raise SpecError("plant.wheels", name,
                            f"no hinge joint of that name; the model's: {', '.join(hinges)}")
        return j

    def _base(self, name: str | None) -> int:
        m = self.model
        if name is None:
            parents = {int(m.body_parentid[b]) for b in self.wheel_bodies}
            if len(parents) != 1:
                raise SpecError("plant.base", None,
                                "the wheels have different parent bodies: name the chassis body")
            body = parents.pop()
        else:
            body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)
            if body < 0:
                names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, i) for i in range(1, m.nbody)]
                raise SpecError("plant.base", name,
                                f"no body of that name; the model's: {', '.join(map(str, names))}")
        joint = int(m.body_jntadr[body])
        if joint < 0 or m.jnt_type[joint] != mujoco.mjtJoint.mjJNT_FREE:
            raise SpecError("plant.base", name, "the chassis body must have a free joint")
        self.free_q, self.free_v = int(m.jnt_qposadr[joint]), int(m.jnt_dofadr[joint])
        return body

    def _forward_signs(self) -> tuple[int, int]:
        """+1 where the joint's axis points to the robot's left (a positive turn rolls forward), else -1."""
        right, left = (self.data.xanchor[j] for j in self.joints)
        lateral = left - right
        return tuple(1 if float(np.dot(self.data.xaxis[j], lateral)) > 0 else -1 for j in self.joints)

    def pose(self, d: float) -> tuple[float, float, float]:
        right, left = (self.data.xanchor[j] for j in self.joints)
        fwd = np.cross(left - right, _Z)
        heading = math.atan2(fwd[1], fwd[0])
        mid = 0.5 * (right + left)
        return mid[0] + d * math.cos(heading), mid[1] + d * math.sin(heading), heading

    def place(self, pose, velocity, d: float, wheel_radius: float, half_track: float) -> None:
        """Put the robot at pose (x, y, θ) moving at (v, ω), its wheels rolling."""
        m, data = self.model, self.data
        q = self.free_q
        turn = pose[2] - self.pose(d)[2]
        spin = np.array([math.cos(turn / 2), 0.0, 0.0, math.sin(turn / 2)])
        quat = np.empty(4)
        mujoco.mju_mulQuat(quat, spin, data.qpos[q + 3: q + 7].copy())
        data.qpos[q + 3: q + 7] = quat
        mujoco.mj_forward(m, data)
        x, y, _ = self.pose(d)
        data.qpos[q] += pose[0] - x
        data.qpos[q + 1] += pose[1] - y
        mujoco.mj_forward(m, data)
        v, w = velocity
        if v or w:
            right, left = (data.xanchor[j] for j in self.joints)
            mid, th = 0.5 * (right + left), pose[2]
            arm = data.xpos[self.base] - mid
            heading = np.array([math.cos(th), math.sin(th), 0.0])
            data.qvel[self.free_v: self.free_v + 3] = v * heading + np.cross(w * _Z, arm)
            data.qvel[self.free_v + 3: self.free_v + 6] = data.xmat[self.base].reshape(3, 3).T @ (w * _Z)
            for sign, dof, speed in zip(self.signs, self.dofadr, ((v + half_track * w) / wheel_radius,
                                                                  (v - half_track * w) / wheel_radius)):
                data.qvel[dof] = sign * speed
            mujoco.mj_forward(m, data)

    def velocity(self, d: float) -> tuple[float, float]:
        """(v, ω): the axle midpoint's forward speed and the chassis's yaw rate."""
        res = np.empty(6)
        mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_BODY, self.base, res, 0)
        right, left = (self.data.xanchor[j] for j in self.joints)
        mid = 0.5 * (right + left)
        lin = res[3:] + np.cross(res[:3], mid - self.data.xpos[self.base])
        fwd = np.cross(left - right, _Z)
        fwd /= np.linalg.norm(fwd)
        return float(np.dot(fwd, lin)), float(res[2])

    def refresh(self) -> None:
        """The positions and velocities of the bodies at the current state: `mj_step` leaves those of the
        state it stepped from (read after it, v and ω lagged the torques by a step)."""
        m, data = self.model, self.data
        mujoco.mj_kinematics(m, data)
        mujoco.mj_comPos(m, data)
        mujoco.mj_comVel(m, data)

    def angles(self) -> tuple[float, float]:
        return tuple(s * self.data.qpos[a] for s, a in zip(self.signs, self.qadr))

    def wheel_speeds(self) -> tuple[float, float]:
        """φ̇_R, φ̇_L: the wheel joints' speeds, positive forward."""
        return tuple(s * self.data.qvel[a] for s, a in zip(self.signs, self.dofadr))

    def record(self, row: np.ndarray, wheels: bool = True) -> None:
        """Write the raw state that `_channels` reads into `row` (layout `_Layout`); without `wheels`, only
        what the pose and velocities need (the wheels' slip and loads left 0)."""
        m, data, lay = self.model, self.data, self.layout
        row[lay.anchor: lay.anchor + 3 * m.njnt] = data.xanchor.ravel()
        row[lay.xpos: lay.xpos + 3 * m.nbody] = data.xpos.ravel()
        bodies = (self.base, *self.wheel_bodies) if wheels else (self.base,)
        for body, first in zip(bodies, lay.velocities):
            mujoco.mj_objectVelocity(m, data, mujoco.mjtObj.mjOBJ_BODY, body, row[first: first + 6], 0)
        if wheels:
            mujoco.mj_rnePostConstraint(m, data)
            row[lay.qvel: lay.qvel + m.nv] = data.qvel
            row[lay.load: lay.load + m.nbody] = data.cfrc_ext[:, 5]


class _Layout:
    """Columns of the raw rows recorded at each sample: the joints' anchors, the bodies' positions, the
    velocities, the bodies' vertical external forces, then the 6-D velocities of the base and the two
    wheels."""

    def __init__(self, model):
        self.anchor = 0
        self.xpos = self.anchor + 3 * model.njnt
        self.qvel = self.xpos + 3 * model.nbody
        self.load = self.qvel + model.nv
        first = self.load + model.nbody
        self.velocities = (first, first + 6, first + 12)
        self.width = first + 18


def _channels(raw: np.ndarray, robot: _Robot, d: float, r: float, theta0: float):
    """(x, y, θ, v, ω, slip_R, slip_L, load_R, load_L) per raw row (the module's docstring), θ continuous
    from θ₀."""
    lay = robot.layout
    anchors = [raw[:, lay.anchor + 3 * j: lay.anchor + 3 * j + 3] for j in robot.joints]
    lateral = anchors[1] - anchors[0]
    heading = np.unwrap(np.arctan2(-lateral[:, 0], lateral[:, 1]))
    heading += 2.0 * np.pi * np.round((theta0 - heading[0]) / (2.0 * np.pi)) if len(heading) else 0.0
    fwd = np.stack([np.cos(heading), np.sin(heading), np.zeros_like(heading)], axis=1)
    mid = 0.5 * (anchors[0] + anchors[1])
    base = lay.velocities[0]
    ang, lin = raw[:, base: base + 3], raw[:, base + 3: base + 6]
    base_pos = raw[:, lay.xpos + 3 * robot.base: lay.xpos + 3 * robot.base + 3]
    v = np.einsum("ij,ij->i", fwd, lin + np.cross(ang, mid - base_pos))
    out = [mid[:, 0] + d * fwd[:, 0], mid[:, 1] + d * fwd[:, 1], heading, v, ang[:, 2]]
    slips = []
    for anchor, body, dof, first in zip(anchors, robot.wheel_bodies, robot.dofadr, lay.velocities[1:]):
        contact = anchor - r * _Z
        centre = raw[:, lay.xpos + 3 * body: lay.xpos + 3 * body + 3]
        material = raw[:, first + 3: first + 6] + np.cross(raw[:, first: first + 3], contact - centre)
        rim = np.maximum(r * np.abs(raw[:, lay.qvel + dof]), SLIP_FLOOR)
        slips.append(np.linalg.norm(material, axis=1) / rim)
    loads = [raw[:, lay.load + body] for body in robot.wheel_bodies]
    return out + slips + loads


def _refuse_unsupported(setup: SimulationSetup) -> None:
    if setup.dynamics != "appendix":
        raise SpecError("dynamics", setup.dynamics, "with plant.engine = mujoco: allowed: appendix")


def simulate_batch(setup: SimulationSetup, ref: np.ndarray, gain_rows: np.ndarray):
    """The metrics of `setup` for each row of `gain_rows` (kernel layout), one run after another: (values,
    names), the layout of `simulate.BatchMetrics` (the realistic loop's names when a realism layer is on)."""
    names = realistic_kernel.REALISTIC_M_NAMES if setup.realistic else kernel.M_NAMES
    rows = []
    for row in gain_rows:
        values = simulate(setup, ref, row, wheels=False)[1].as_dict()
        values["diverged_at"] = -1.0 if values["diverged_at"] is None else values["diverged_at"]
        rows.append([float(values[name]) for name in names])
    return np.array(rows).reshape(len(gain_rows), len(names)), names


def simulate(setup: SimulationSetup, ref: np.ndarray, gain_row: np.ndarray | None = None, wheels: bool = True):
    """One run of `setup` (with the gains of `gain_row` in kernel layout, if given) in MuJoCo against the
    reference table `ref` (`simulate.reference_table`): (series rows × CHANNELS, Metrics). Without `wheels`
    the slip and load channels are left 0 (for the metrics alone, which do not read them)."""
    from wmrlab.core.simulate import kernel_parameters, noise_table, realism_vector

    _refuse_unsupported(setup)
    engine, plant, nominal = setup.engine, setup.plant_params, setup.robot
    robot = _Robot(setup)
    m, data = robot.model, robot.data
    substeps = engine.steps_per_sample(setup.dt)
    d, r, half_track = plant.com_offset, plant.wheel_radius, plant.half_track
    robot.place(setup.initial_pose, setup.initial_velocity, d, r, half_track)
    loop = kernel_for(setup.controller)
    G = gains_vector(setup.gains) if gain_row is None else np.ascontiguousarray(gain_row, dtype=float)
    P = kernel_parameters(setup)
    control, sensors = setup.control, setup.sensors
    per_sample = control.steps_per_sample(setup.dt) if control.sampled else 1
    period = per_sample * setup.dt
    delay = control.delay
    noise = noise_table(setup)
    tick = sensors.tick_angle
    amplitude, frequency = setup.disturbance.amplitude, setup.disturbance.frequency
    n = setup.steps
    x0, y0 = setup.initial_pose[:2]
    bound = P[kernel.P_BOUND] + math.hypot(ref[0, 0] - x0, ref[0, 1] - y0)
    raw = np.zeros((n + 1, robot.layout.width))
    commands = np.zeros((n + 1, len(_COMMANDS)))
    states = (0.0, 0.0, 0.0, 0.0)
    queue: list[tuple[float, ...]] = []
    read = robot.angles()
    motors = WheelMotors(setup.actuator, m.opt.timestep) if setup.actuator.is_motor else None
    if motors is not None:
        m.dof_damping[robot.dofadr] += motors.damping
    servo = None
    if setup.actuator.is_servo:
        servo = WheelServo(loop, P, realism_vector(setup), plant, m.opt.timestep)
    vc = wc = v_m = w_m = 0.0
    held = (0.0,) * 6  # torque commands (a servo's setpoints), voltages, whether the current/voltage limit clip
    th = setup.initial_pose[2]
    count = 0
    for k in range(n + 1):
        t = k * setup.dt
        if k % per_sample == 0:
            sample = k // per_sample
            x, y, heading = robot.pose(d)
            th += (heading - th + math.pi) % (2.0 * math.pi) - math.pi  # continuous, as the kernel's
            v, w = robot.velocity(d)
            error = math.hypot(ref[2 * k, 0] - x, ref[2 * k, 1] - y)
            if not (math.isfinite(x + y + th + v + w) and error <= bound
                    and data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number == 0):
                break
            x_m, y_m, th_m, v_m, w_m = x, y, th, v, w
            if sensors.pose_noise is not None:
                x_m, y_m, th_m = x + noise[sample, 0], y + noise[sample, 1], th + noise[sample, 2]
            if tick > 0.0:
                now = tuple(tick * math.floor(a / tick) for a in robot.angles())
                speeds = [(a - b) / period if sample > 0 else 0.0 for a, b in zip(now, read)]
                read = now
                v_m = nominal.wheel_radius * (speeds[0] + speeds[1]) / 2.0
                w_m = nominal.wheel_radius * (speeds[0] - speeds[1]) / (2.0 * nominal.half_track)
            else:
                speeds = robot.wheel_speeds()
            row = ref[2 * k]
            u1, u2, vc, wc, *states = loop.sampled_law(t, x_m, y_m, th_m, v_m, w_m, *states, *row[:7], G, P,
                                                       period)
            if servo is not None:
                queue.append((*servo.setpoints(vc, wc), 0.0, 0.0, 0.0, 0.0))
            else:
                tau = loop._computed_torque(u1, u2, v_m, w_m, P)
                queue.append(_command(tau, speeds, setup.actuator, motors))
            if sample >= delay:
                held = queue.pop(0)
        robot.record(raw[k], wheels)
        wheel = _wheel_torques(robot, held, motors, servo)
        currents = motors.currents if motors is not None else (0.0, 0.0)
        applied = wheel if servo is not None else held[:2]  # the command a servo applies: its own torque
        commands[k] = vc, wc, *applied, v_m, w_m, *currents, *held[2:4], *wheel, *held[4:]
        count += 1
        if k == n:
            break
        for step in range(substeps):
            dist = amplitude * math.sin(frequency * data.time) if amplitude else 0.0
            if motors is not None:
                torques = [motors.step(j, held[2 + j], speed) for j, speed in enumerate(robot.wheel_speeds())]
            else:  # at the first step those just recorded, at the same state
                torques = wheel if step == 0 else _wheel_torques(robot, held, None, servo)
            data.ctrl[robot.actuators[0]] = robot.signs[0] * (torques[0] + dist)
            data.ctrl[robot.actuators[1]] = robot.signs[1] * (torques[1] + dist)
            mujoco.mj_step(m, data)
        robot.refresh()
    return _series(setup, ref, robot, raw[:count], commands[:count], bound)


# the columns of the commands recorded at each sample beside the raw state
_COMMANDS = ("v_c", "omega_c", "tau_c_r", "tau_c_l", "v_m", "omega_m", "i_r", "i_l", "u_r", "u_l", "tau_r",
             "tau_l", "current_limited", "voltage_limited")


def _wheel_torques(robot, held, motors, servo) -> tuple[float, float]:
    """The wheel torques now: the motors' N_g k_m i, the servo's towards its held setpoints at the wheel
    joints' speeds, else the held torque commands."""
    if servo is not None:
        return servo.torques(held[:2], robot.wheel_speeds())
    return motors.wheel_torques() if motors is not None else held[:2]


def _command(torques, speeds, actuator, motors) -> tuple[float, ...]:
    """What a sample sends: the torque commands, and with motors the drive's voltages for them at the measured
    wheel speeds and whether the current and the voltage limit clip them (0.0 each with ideal actuators)."""
    if motors is None:
        return (*torques, 0.0, 0.0, 0.0, 0.0)
    (u_r, cur_r, volt_r), (u_l, cur_l, volt_l) = (drive(actuator, tau, speed)
                                                  for tau, speed in zip(torques, speeds))
    return (*torques, u_r, u_l, float(cur_r or cur_l), float(volt_r or volt_l))


def _series(setup, ref, robot, raw, commands, bound):
    """The series (CHANNELS) and metrics of the recorded rows, cut at the first sample that diverged."""
    plant = setup.plant_params
    x, y, th, v, w, slip_r, slip_l, load_r, load_l = _channels(raw, robot, plant.com_offset,
                                                               plant.wheel_radius, setup.initial_pose[2])
    rows = np.arange(len(raw))
    xr, yr, thr = ref[2 * rows, 0], ref[2 * rows, 1], ref[2 * rows, 2]
    c, s = np.cos(th), np.sin(th)
    ex, ey = c * (xr - x) + s * (yr - y), -s * (xr - x) + c * (yr - y)
    eth = (thr - th + np.pi) % (2.0 * np.pi) - np.pi
    vc, wc, tau_cr, tau_cl, v_m, w_m, i_r, i_l, u_r, u_l, tau_r, tau_l, current_limited, voltage_limited = (
        commands.T)
    series = np.stack([rows * setup.dt, x, y, th, xr, yr, thr, v, w, vc, wc, ex, ey, eth, vc - v, wc - w,
                       tau_r, tau_l, i_r, i_l, u_r, u_l, v_m, w_m, tau_cr, tau_cl, slip_r, slip_l, load_r,
                       load_l], axis=1)
    bad = ~(np.isfinite(series).all(axis=1) & (np.hypot(ex, ey) <= bound))
    diverged_at = None
    if bad.any() or len(raw) < setup.steps + 1:
        first = int(np.argmax(bad)) if bad.any() else len(raw)
        series = series[:first]
        diverged_at = first * setup.dt
    metrics = metrics_from_series(series[:, :kernel.N_CHANNELS], diverged_at)
    if not setup.realistic:
        return series, metrics
    return series, MachineMetrics(**metrics.as_dict(), **_machine_metrics(series, commands[:len(series)], setup))


def _machine_metrics(series, commands, setup) -> dict[str, float]:
    """The realistic loop's metrics beyond the thesis's, from the series and the recorded commands: peak |i|,
    peak |u|, ∫ Σ u_j i_j dt (trapezoids over the samples), the fractions of the samples that the torque, the
    current and the voltage limit clip."""
    if not len(series):
        return {}
    col = {name: commands[:, i] for i, name in enumerate(_COMMANDS)}
    limit = setup.actuator.servo_torque_limit if setup.actuator.is_servo else setup.plant_params.torque_limit
    limit = limit if limit is not None else math.inf
    power = col["u_r"] * col["i_r"] + col["u_l"] * col["i_l"]
    peak = {name: np.maximum(np.abs(col[f"{name}_r"]), np.abs(col[f"{name}_l"])) for name in ("i", "u", "tau_c")}
    return {"peak_current": float(peak["i"].max()), "peak_voltage": float(peak["u"].max()),
            "electrical_energy": float(0.5 * setup.dt * (power[1:] + power[:-1]).sum()),
            "torque_limit_time": float(np.mean(peak["tau_c"] >= limit)),
            "current_limit_time": float(np.mean(col["current_limited"])),
            "voltage_limit_time": float(np.mean(col["voltage_limited"]))}
