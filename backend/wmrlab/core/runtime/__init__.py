"""Controllers outside the simulation loop: the stepping runtime (`SteppingController`) and the reference it
is fed (`reference_at`)."""

from wmrlab.core.runtime.stepping import OUTPUTS, SteppingController, reference_at, wheel_speeds

__all__ = ["OUTPUTS", "SteppingController", "reference_at", "wheel_speeds"]
