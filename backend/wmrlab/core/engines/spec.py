"""What a run in another physics engine needs beyond the robot's parameters: `[plant] engine = "mujoco"`."""

from __future__ import annotations

from dataclasses import asdict, dataclass

from wmrlab.errors import SpecError

ENGINES = ("wmrlab", "mujoco")
# the channels a run in that engine records beyond the realistic loop's: wheel slip and vertical wheel loads
ENGINE_CHANNELS = {"mujoco": ("slip_r", "slip_l", "load_r", "load_l")}
DEFAULT_FRICTION = 1.0  # wheel–ground sliding friction of a generated model


@dataclass(frozen=True)
class PlantEngine:
    """A plant simulated by `name`'s engine instead of wmrlab's equations.

    model: self-contained MJCF text (None: generated from the plant's parameters, `mjcf.generated_model`);
    base: the chassis body (None: the wheels' parent body); wheels: the driven hinge joints, right then left;
    wheel_signs: +1 or -1 per wheel, the joint direction that drives forward (None: found from the model);
    timestep [s]: the engine's step (None: the scenario's dt); friction: wheel–ground sliding friction of a
    generated model.
    """

    name: str = "mujoco"
    model: str | None = None
    base: str | None = None
    wheels: tuple[str, str] = ("wheel_right", "wheel_left")
    wheel_signs: tuple[int, int] | None = None
    timestep: float | None = None
    friction: float = DEFAULT_FRICTION

    def __post_init__(self):
        if self.name not in ENGINES or self.name == "wmrlab":
            others = ", ".join(e for e in ENGINES if e != "wmrlab")
            raise SpecError("plant.engine", self.name, f"allowed: {others}")
        if self.timestep is not None and not 0 < self.timestep <= 0.1:
            raise SpecError("plant.timestep", self.timestep, "allowed: 0 < timestep <= 0.1 s")
        if not 0 <= self.friction <= 10:
            raise SpecError("plant.friction", self.friction, "allowed: 0 <= friction <= 10")
        if len(self.wheels) != 2 or self.wheels[0] == self.wheels[1]:
            raise SpecError("plant.wheels", list(self.wheels),
                            "allowed: two different hinge joints, right then left")
        if self.wheel_signs is not None and (len(self.wheel_signs) != 2
                                             or any(s not in (1, -1) for s in self.wheel_signs)):
            raise SpecError("plant.wheel_signs", self.wheel_signs, "allowed: [±1, ±1], right then left")

    def steps_per_sample(self, dt: float) -> int:
        """Engine steps per sample dt: dt/timestep, a whole number ≥ 1 (SpecError otherwise)."""
        if self.timestep is None:
            return 1
        ratio = dt / self.timestep
        n = round(ratio)
        if n < 1 or abs(ratio - n) > 1e-9 * ratio:
            raise SpecError("plant.timestep", self.timestep,
                            f"allowed: dt = {dt:g} s divided by a whole number")
        return n

    def as_dict(self) -> dict:
        return asdict(self)
