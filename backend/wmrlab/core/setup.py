"""The complete, validated description of one simulation, as the core consumes it."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from wmrlab.core import controllers
from wmrlab.core.control_rate import CONTINUOUS, SampledControl
from wmrlab.core.engines.spec import PlantEngine
from wmrlab.core.gains import Gains
from wmrlab.core.motor import IDEAL, Actuator
from wmrlab.core.robot import DYNAMICS_VARIANTS, RobotParams
from wmrlab.core.sensors import NO_SENSORS, Sensors
from wmrlab.core.trajectories import Linear, Trajectory
from wmrlab.errors import SpecError

# Settling band of e_pose: max(SETTLING_FRACTION · peak e_pose, SETTLING_FLOOR).
SETTLING_FRACTION = 0.02
SETTLING_FLOOR = 1e-3  # m
DIVERGENCE_BOUND = 1e3  # m of position error beyond the initial one


@dataclass(frozen=True)
class Disturbance:
    """τ_d = amplitude · sin(frequency · t) added to both wheel torques (section 5.2.3)."""

    amplitude: float = 0.0  # N·m
    frequency: float = 2.0  # rad/s


@dataclass(frozen=True)
class SimulationSetup:
    """One scenario with one controller.

    `robot` is the controller's nominal model and, unless `plant` is given, also the simulated robot.
    The actuator limit is the plant's `torque_limit`. `control`, `sensors` and `actuator` are the realism
    layers (sampled control, encoders and pose noise, DC motors), each off by default; `seed` draws the pose
    noise. `engine` simulates the plant in another physics engine (None: wmrlab's equations).
    """

    controller: str
    gains: Gains | None = None
    trajectory: Trajectory = field(default_factory=Linear)
    duration: float = 10.0  # s
    dt: float = 0.001  # s
    initial_pose: tuple[float, float, float] = (0.0, 0.0, 0.0)  # x [m], y [m], θ [rad]
    initial_velocity: tuple[float, float] = (0.0, 0.0)  # v [m/s], ω [rad/s]
    robot: RobotParams = field(default_factory=RobotParams)
    plant: RobotParams | None = None
    disturbance: Disturbance = field(default_factory=Disturbance)
    npid_delta: float = 1.0  # Δ of eq. 4.68
    derivative_filter: float = 100.0  # N [rad/s]
    dynamics: str = "appendix"
    divergence_bound: float = DIVERGENCE_BOUND
    control: SampledControl = CONTINUOUS
    sensors: Sensors = NO_SENSORS
    actuator: Actuator = IDEAL
    seed: int = 0
    engine: PlantEngine | None = None

    def __post_init__(self):
        controller = controllers.get(self.controller)
        if self.dynamics not in DYNAMICS_VARIANTS:
            raise ValueError(f"dynamics: got {self.dynamics!r}; allowed: {', '.join(DYNAMICS_VARIANTS)}")
        if self.gains is None:
            object.__setattr__(self, "gains", controller.default_gains())
        elif not isinstance(self.gains, controller.gains_type):
            raise ValueError(f"gains: {type(self.gains).__name__} does not belong to {self.controller!r}")
        if self.control.sampled:
            self.control.steps_per_sample(self.dt)
        if self.sensors.active and not self.control.sampled:
            raise SpecError("sensors", self.sensors.as_dict(), "sensors need a sampled controller (control.rate)")
        self.actuator.check_step(self.dt)
        self.plant_params.check_step(self.dt)
        if self.engine is not None:
            self.engine.steps_per_sample(self.dt)
        if controller.validate is not None:
            controller.validate(self)

    @property
    def steps(self) -> int:
        return int(round(self.duration / self.dt))

    @property
    def realistic(self) -> bool:
        """Whether any realism layer is on (then the realistic loop runs instead of the thesis's)."""
        return self.control.sampled or self.sensors.active or self.actuator.type != "ideal"

    @property
    def plant_params(self) -> RobotParams:
        return self.plant if self.plant is not None else self.robot

    def with_gains(self, gains: Gains) -> SimulationSetup:
        return replace(self, gains=gains)
