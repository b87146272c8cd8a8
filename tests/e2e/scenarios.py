"""Scenarios the browser tests submit (the thesis's eight shape and linear reference, section 5.1)."""

from __future__ import annotations

import math

CONTROLLERS = ["bsc", "bsc_pid", "bsc_npid"]

# One period of the eight (eq. 5.2) from [0, 0, 0]: the runs of Tables 5.11 and 5.14.
EIGHT = {
    "name": "eight, one period",
    "duration": 20 * math.pi,
    "dt": 0.001,
    "trajectory": {"type": "eight", "ax": 5.0, "ay": 10.0, "tx": 5.0, "ty": 10.0},
}

# The linear reference (eq. 5.1) with the disturbance of section 5.2.3.
LINEAR_DISTURBED = {
    "name": "linear, 4 sin(2t)",
    "duration": 10.0,
    "trajectory": {"type": "linear", "vx": 1.0, "vy": 2.0},
    "disturbance": {"amplitude": 4.0, "frequency": 2.0},
}

SHORT_LINEAR = {"duration": 2.0, "trajectory": {"type": "linear", "vx": 1.0, "vy": 2.0}}
