"""The simulation core: plant, reference, controllers, RK4 integration and metrics.

Imports numpy, scipy and numba only; knows nothing of files, HTTP or SQL.
"""

from wmrlab.core.gains import CONTROLLERS, BSCGains, NPIDGains, PIDGains, gains_for, thesis_gains
from wmrlab.core.metrics import METRIC_NAMES, Metrics
from wmrlab.core.robot import RobotParams
from wmrlab.core.setup import Disturbance, SimulationSetup
from wmrlab.core.simulate import SimulationResult, simulate, simulate_batch
from wmrlab.core.trajectories import Circle, Eight, Formula, Linear, Trajectory

__all__ = [
    "CONTROLLERS",
    "BSCGains",
    "PIDGains",
    "NPIDGains",
    "gains_for",
    "thesis_gains",
    "METRIC_NAMES",
    "Metrics",
    "RobotParams",
    "Disturbance",
    "SimulationSetup",
    "SimulationResult",
    "simulate",
    "simulate_batch",
    "Trajectory",
    "Linear",
    "Eight",
    "Circle",
    "Formula",
]
