"""The "machine" suite: the benchmark suite's references on robots as built, each at its own controller rate.

    turtlebot3_burger/eight-origin      the TurtleBot3 Burger as built (its motors, encoders, 30 Hz)
    turtlebot3_waffle_pi/eight-origin   the TurtleBot3 Waffle Pi as built (30 Hz)
    thesis/eight-origin                 the thesis robot with its DC motors, its controller at 100 Hz

Each robot runs the suite's undisturbed shapes (the thesis's τ_d = 4 sin(2t) N·m is a fifth of the thesis
robot's torque and beyond a TurtleBot's) scaled in space by k = min(1, SPEED_SHARE · top speed / the
reference's peak speed over the horizon): positions and start offsets shrink by k, so the reference keeps its
timing and bends and peaks at SPEED_SHARE of the robot's top speed. The top speed is the preset's published
one, else its DC motor's no-load speed at V_max (the thesis robot's 7.1 m/s: its references are not scaled).
The horizon is the suite's 5 s. No scenario sets dt: each takes the largest step ≤ 1 ms that divides its
sample period (0.98 ms at 30 Hz, 1 ms at 100 Hz). The motors allow up to 2.5 L_a/R_a (2.5 ms on the
TurtleBots); at 2.38 ms the ITAE of the default gains of BSC, BSC+PID and BSC+NPID on the 30 scenarios
differed from the one at 0.98–1 ms by a median of 0.02 %, but by up to 11 % (Burger, rounded square).
"""

from __future__ import annotations

import functools

import numpy as np

from wmrlab.benchmark.suite import HORIZON, SHAPES
from wmrlab.errors import SpecError

SPEED_SHARE = 0.8  # the reference's peak speed, as a share of the robot's top speed
# robot preset -> the controller rate it runs at (None: the preset's own)
ROBOTS: dict[str, float | None] = {"turtlebot3_burger": None, "turtlebot3_waffle_pi": None, "thesis": 100.0}
SEPARATOR = "/"


def machine_names() -> tuple[str, ...]:
    """Every machine scenario, robot by robot: `robot/shape` for each undisturbed suite shape."""
    return tuple(f"{robot}{SEPARATOR}{shape}" for robot in ROBOTS for shape in SHAPES)


def is_machine_name(name: str) -> bool:
    robot, _, shape = name.partition(SEPARATOR)
    return robot in ROBOTS and shape in SHAPES


def machine_scenario(name: str) -> dict:
    """The scenario document of a machine name (without controller)."""
    if not is_machine_name(name):
        raise SpecError("scenarios", name, f"allowed: {', '.join(machine_names())}")
    robot, _, shape = name.partition(SEPARATOR)
    description, document = SHAPES[shape]
    rate = _rate(robot)
    scale = reference_scale(robot, shape)
    trajectory = scaled_trajectory(document["trajectory"], scale)
    x, y, heading = document["initial_pose"]
    words = f", scaled × {scale:.3g}" if scale < 1 else ""
    return {"name": f"{robot} as built at {rate:g} Hz: {description}{words}, {HORIZON:g} s",
            "robot": robot, "as_built": True, "control": {"rate": rate},
            "duration": HORIZON,
            "initial_pose": [scale * x, scale * y, heading], "trajectory": trajectory}


def _rate(robot: str) -> float:
    from wmrlab.scenario import robots

    rate = ROBOTS[robot] if ROBOTS[robot] is not None else robots.get(robot).control_rate
    if rate is None:
        raise SpecError(f"machine suite.{robot}", None, "a controller rate (the preset has none)")
    return rate


def top_speed(robot: str) -> float:
    """The robot's top speed [m/s]: the preset's published one, else its motors' no-load speed at V_max."""
    from wmrlab.scenario import robots

    preset = robots.get(robot)
    if preset.max_speed is not None:
        return preset.max_speed
    motor = preset.motor
    return motor.voltage_limit / (motor.back_emf_constant * motor.gear_ratio) * preset.robot.wheel_radius


@functools.cache
def reference_scale(robot: str, shape: str) -> float:
    """k = min(1, SPEED_SHARE · top speed / the unscaled reference's peak speed over the horizon)."""
    return min(1.0, SPEED_SHARE * top_speed(robot) / peak_speed(SHAPES[shape][1]["trajectory"]))


def peak_speed(trajectory: dict, samples: int = 2001) -> float:
    """max |ṗ_r| [m/s] of a trajectory table over the suite's horizon, from its exact first derivatives."""
    from wmrlab.core import controllers
    from wmrlab.scenario import ScenarioSpec

    any_controller = controllers.names()[0]  # the reference alone matters here
    spec = ScenarioSpec.parse({"controller": any_controller, "duration": HORIZON, "trajectory": trajectory})
    derivatives = spec.trajectory.build().derivatives(np.linspace(0.0, HORIZON, samples))
    return float(np.max(np.hypot(derivatives[1, 0], derivatives[1, 1])))


def scaled_trajectory(trajectory: dict, scale: float) -> dict:
    """The trajectory table with every position × `scale` (the timing kept)."""
    if scale == 1.0:
        return dict(trajectory)
    kind = trajectory["type"]
    lengths = {"linear": ("vx", "vy"), "eight": ("ax", "ay"), "circle": ("radius",)}
    if kind in lengths:
        return {**trajectory, **{key: scale * trajectory[key] for key in lengths[kind]}}
    if kind == "formula":
        factor = repr(float(scale))
        return {**trajectory, "x": f"{factor}*({trajectory['x']})", "y": f"{factor}*({trajectory['y']})"}
    raise SpecError("trajectory.type", kind, "allowed in the machine suite: linear, eight, circle, formula")

