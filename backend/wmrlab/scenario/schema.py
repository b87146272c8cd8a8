"""A scenario: one controller on one reference with one robot, as written in files and REST bodies."""

from __future__ import annotations

import hashlib
import json
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, Strict, ValidationError, field_validator, model_validator

from wmrlab import MODEL_VERSION
from wmrlab.core import controllers
from wmrlab.core.control_rate import DEFAULT_DT, divides, nearest_steps, step_for
from wmrlab.core.gains import gain_names
from wmrlab.core.setup import Disturbance, SimulationSetup
from wmrlab.errors import SpecError
from wmrlab.scenario import robots
from wmrlab.scenario.controller_name import ControllerName
from wmrlab.scenario.errors import SpecValidationError, describe_errors, field_error
from wmrlab.scenario.as_built import as_built
from wmrlab.scenario.realism import ActuatorSpec, ControlSpec, SensorsSpec
from wmrlab.scenario.reference_check import check_reference
from wmrlab.scenario.robot import PlantSpec, RobotSpec
from wmrlab.scenario.trajectory import TrajectorySpec, default_trajectory

MAX_STEPS = 2_000_000  # duration/dt: one scenario's work budget
MAX_GAIN = 1e5

# Numbers are strict (no strings, no booleans); a vector may be written as a list (JSON, TOML).
Pose = Annotated[tuple[float, float, float], Strict(False)]
Velocity = Annotated[tuple[float, float], Strict(False)]
_VECTOR_SHAPES = {"initial_pose": "[x m, y m, theta rad]", "initial_velocity": "[v m/s, omega rad/s]"}


class DisturbanceSpec(BaseModel):
    """τ_d = amplitude · sin(frequency · t) on both wheels [N·m, rad/s]."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    amplitude: float = Field(0.0, ge=-1e4, le=1e4)
    frequency: float = Field(2.0, ge=0, le=1e4)


class ScenarioSpec(BaseModel):
    """Every field but `controller` is optional; missing gains take the controller's defaults."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    controller: ControllerName
    name: str | None = Field(None, max_length=200)
    duration: float = Field(10.0, gt=0, le=3600)
    dt: float = Field(DEFAULT_DT, ge=1e-5, le=0.1)  # with a control.rate and no dt: step_for(rate)
    initial_pose: Pose = (0.0, 0.0, 0.0)
    initial_velocity: Velocity = (0.0, 0.0)
    npid_delta: float = Field(1.0, gt=0, le=1e4)
    derivative_filter: float = Field(100.0, gt=0, le=1e5)
    dynamics: Literal["appendix", "text"] = "appendix"
    gains: dict[str, float] = Field(default_factory=dict)
    trajectory: TrajectorySpec = Field(default_factory=default_trajectory)
    disturbance: DisturbanceSpec = Field(default_factory=DisturbanceSpec)
    robot: RobotSpec = Field(default_factory=RobotSpec)
    plant: PlantSpec | None = None
    # the realism layers, each off by default; `robot_preset` records `robot = "name"` (spec.robots)
    robot_preset: str | None = None
    as_built: bool = False  # beside `robot = "name"`: its motors, controller rate and encoders too
    control: ControlSpec = Field(default_factory=ControlSpec)
    sensors: SensorsSpec = Field(default_factory=SensorsSpec)
    actuator: ActuatorSpec = Field(default_factory=ActuatorSpec)
    seed: int = Field(0, ge=0, le=2**63 - 1)

    @model_validator(mode="before")
    @classmethod
    def _robot_preset(cls, data):
        """`robot = "turtlebot3_burger"`: the preset's body, and its motor as the `dc_motor` defaults;
        with `as_built = true` also its motor, controller rate and encoders (scenario.as_built)."""
        if isinstance(data, dict) and data.get("control") == {}:
            raise field_error("control", {}, "an empty [control] table: set control.rate [Hz] (and "
                                             "control.delay), or leave the table out for continuous control")
        if (isinstance(data, dict) and data.get("as_built") is True
                and not isinstance(data.get("robot"), str) and data.get("robot_preset") is None):
            raise field_error("as_built", True, f"needs a robot preset beside it: robot = one of "
                                                f"{', '.join(robots.names())}")
        if not isinstance(data, dict) or not isinstance(data.get("robot"), str):
            return data
        name = data["robot"]
        if name not in robots.names():
            raise field_error("robot", name, f"allowed: a table of parameters or one of {', '.join(robots.names())}")
        if data.get("robot_preset") not in (None, name):
            raise field_error("robot_preset", data["robot_preset"], f"must name the same robot as robot = {name!r}")
        preset = robots.get(name)
        data = dict(data, robot=preset.robot.as_dict(), robot_preset=name)
        if data.get("as_built") is True:
            return as_built(data, preset)
        actuator = data.get("actuator")
        if isinstance(actuator, dict) and actuator.get("type") == "dc_motor":
            motor = preset.motor.as_dict()
            motor.update(actuator)
            data["actuator"] = motor
        if isinstance(actuator, dict) and actuator.get("type") == "velocity_servo" and preset.servo is not None:
            data["actuator"] = {**preset.servo.as_dict(), **actuator}  # the preset's servo, then the table's
        return data

    @field_validator("initial_pose", "initial_velocity", mode="before")
    @classmethod
    def _vector_shape(cls, value, info):
        shape = _VECTOR_SHAPES[info.field_name]
        if not isinstance(value, (list, tuple)) or len(value) != shape.count(",") + 1:
            raise ValueError(f"allowed: {shape.count(',') + 1} numbers {shape}")
        return value

    @field_validator("initial_pose", "initial_velocity")
    @classmethod
    def _bounded(cls, value: tuple) -> tuple:
        if any(abs(v) > 1e4 for v in value):
            raise ValueError("every component must lie within ±10000")
        return value

    @model_validator(mode="after")
    def _check(self):
        if self.control.rate is not None and "dt" not in self.model_fields_set:
            self.__dict__["dt"] = step_for(self.control.rate)  # frozen: set once, while validating
        allowed = gain_names(self.controller)
        for name, value in self.gains.items():
            if name not in allowed:
                raise field_error(f"gains.{name}", value,
                                  f"unknown gain for {self.controller}; allowed: {', '.join(allowed)}")
            if not 0 <= value <= MAX_GAIN:
                raise field_error(f"gains.{name}", value, f"allowed: 0 <= gain <= {MAX_GAIN:g}")
        steps = round(self.duration / self.dt)
        if self.duration < self.dt:
            raise field_error("duration", self.duration, f"must be at least one step dt = {self.dt:g} s")
        if steps > MAX_STEPS:
            raise field_error("duration", self.duration,
                              f"duration/dt = {steps} steps exceeds the budget of {MAX_STEPS} steps")
        if self.trajectory.type == "formula":
            # the reference must exist wherever the simulation samples it: checked here on a bounded grid
            try:
                check_reference(self.trajectory.build(), self.dt, steps)
            except SpecError as exc:
                raise field_error("trajectory", exc.value, exc.allowed) from None
        self._check_realism(steps)
        if self.plant is not None:
            try:
                self.plant.over(self.robot)
            except ValidationError as exc:
                first = describe_errors(exc)[0]
                raise field_error(f"plant.{first['field']}", first.get("value"), first["message"]) from None
            try:
                self.plant.engine_setup(self.dt)
            except SpecError as exc:
                raise field_error(exc.field, exc.value, exc.allowed) from None
        return self

    def _check_realism(self, steps: int) -> None:
        """The layers' own rules, named by field: a rate that divides into dt, sensors only with a rate, a dt
        that resolves the motor's L_a/R_a."""
        if self.robot_preset is not None and self.robot_preset not in robots.names():
            raise field_error("robot_preset", self.robot_preset, f"allowed: {', '.join(robots.names())}")
        control, sensors, actuator = self.control.build(), self.sensors.build(), self.actuator.build()
        if control.sampled and not divides(control.rate, self.dt):
            steps = " or ".join(f"{dt:.6g} s ({1 / (control.rate * dt):.0f} steps)"
                                for dt in nearest_steps(control.rate, self.dt))
            raise field_error("dt", self.dt,
                              f"must divide the {control.rate:g} Hz control sample period 1/rate = "
                              f"{control.period * 1e3:.6g} ms into whole steps; nearest: {steps}, or leave dt "
                              f"out to take the largest step <= {DEFAULT_DT * 1e3:g} ms that does")
        try:
            actuator.check_step(self.dt)
        except SpecError as exc:
            raise field_error(exc.field, exc.value, exc.allowed) from None
        if sensors.active and not control.sampled:
            raise field_error("sensors", self.sensors.model_dump(mode="json"),
                              "encoders and pose noise are read by a sampled controller: set control.rate")

    def step_note(self) -> str | None:
        """Which dt a sampled controller runs with and why, in words (None for continuous control)."""
        if self.control.rate is None:
            return None
        steps = round(1.0 / (self.control.rate * self.dt))
        why = ("the largest step <= 1 ms that divides the sample period" if "dt" not in self.model_fields_set
               else "as set")
        return (f"dt = {self.dt * 1e3:.6g} ms = 1/{steps} of the {self.control.rate:g} Hz control sample "
                f"period ({why})")

    def realism_fields(self) -> dict:
        """The realism tables that differ from their defaults (all of them absent for a thesis scenario)."""
        from wmrlab.scenario.realism import DEFAULT_TABLES

        out = {name: getattr(self, name).model_dump(mode="json") for name, default in DEFAULT_TABLES.items()
               if getattr(self, name) != default}
        if self.robot_preset is not None:
            out["robot_preset"] = self.robot_preset
        if self.as_built:
            out["as_built"] = True
        if self.seed != 0:
            out["seed"] = self.seed
        return out

    @classmethod
    def parse(cls, data: dict, prefix: str = "") -> ScenarioSpec:
        """Validate a dict; raise SpecValidationError naming every bad field."""
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            raise SpecValidationError(describe_errors(exc, prefix)) from None

    def full_gains(self) -> dict[str, float]:
        defaults = controllers.get(self.controller).default_gains()
        return {name: float(self.gains.get(name, getattr(defaults, name))) for name in gain_names(self.controller)}

    def normalised(self) -> dict:
        """Every field explicit (gains complete, plant resolved), for storage and hashing."""
        data = self.model_dump(mode="json")
        for name in ("robot_preset", "as_built", "control", "sensors", "actuator", "seed"):
            del data[name]
        data.update(self.realism_fields())  # absent when off: a thesis scenario's hash stays what it was
        data["gains"] = self.full_gains()
        data["plant"] = self.plant.over(self.robot).model_dump(mode="json") if self.plant else None
        if self.plant is not None and self.plant.engine_fields():  # absent for wmrlab's own equations
            data["plant"].update(self.plant.engine_fields())
        return data

    def content_hash(self) -> str:
        """Hash of the normalised scenario and the model version (the name does not count)."""
        data = self.normalised()
        data.pop("name", None)
        blob = json.dumps({"scenario": data, "model": MODEL_VERSION}, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(blob.encode()).hexdigest()

    def with_controller(self, controller: str, gains: dict[str, float] | None = None) -> ScenarioSpec:
        data = self.model_dump()
        data["controller"] = controller
        data["gains"] = gains or {}
        return ScenarioSpec.parse(data)

    def to_setup(self) -> SimulationSetup:
        gains_cls = controllers.get(self.controller).gains_type
        return SimulationSetup(
            controller=self.controller,
            gains=gains_cls(**self.full_gains()),
            trajectory=self.trajectory.build(),
            duration=self.duration,
            dt=self.dt,
            initial_pose=tuple(self.initial_pose),
            initial_velocity=tuple(self.initial_velocity),
            robot=self.robot.build(),
            plant=self.plant.over(self.robot).build() if self.plant else None,
            engine=self.plant.engine_setup(self.dt) if self.plant else None,
            disturbance=Disturbance(self.disturbance.amplitude, self.disturbance.frequency),
            npid_delta=self.npid_delta,
            derivative_filter=self.derivative_filter,
            dynamics=self.dynamics,
            control=self.control.build(),
            sensors=self.sensors.build(),
            actuator=self.actuator.build(),
            seed=self.seed,
        )
