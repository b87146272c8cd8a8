"""A controller's gains, rate and limits as a ROS 2 parameter file (YAML) or as JSON.

The ROS 2 file is the one a node loads with ``--ros-args --params-file gains.yaml``: under the node's name,
``ros__parameters`` holds the controller's name, the output, the rate [Hz] and period [s], the delay
[samples], the gains, the nominal model and the limits (nested maps: ROS 2 reads them as dotted names,
``gains.kx``). An unlimited torque is ``.inf`` in YAML and null in JSON. The provenance is a comment of the
YAML and a field of the JSON.
"""

from __future__ import annotations

import json
import math
import re

from wmrlab.core.controllers import get
from wmrlab.core.runtime import SteppingController
from wmrlab.errors import SpecError

FORMATS = ("c", "ros2-params", "json")
DEFAULT_NODE = "wmr_controller"
_NODE_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")


def parameters(runtime: SteppingController) -> dict:
    """Everything the deployed law needs besides its code, in SI units."""
    setup = runtime.setup
    robot = setup.robot
    controller = get(setup.controller)
    return {
        "controller": controller.name,
        "output": runtime.output,
        "rate": 1.0 / runtime.period,
        "period": runtime.period,
        "delay": setup.control.delay,
        "gains": {g.name: float(getattr(setup.gains, g.name)) for g in controller.gains},
        "nominal": {"mass": robot.mass, "inertia": robot.inertia, "wheel_radius": robot.wheel_radius,
                    "half_track": robot.half_track, "com_offset": robot.com_offset,
                    "wheel_inertia": robot.wheel_inertia, "dynamics": setup.dynamics},
        "options": {"derivative_filter": setup.derivative_filter, "npid_delta": setup.npid_delta},
        "limits": {"torque": runtime.torque_limit},
    }


def ros2_parameters(runtime: SteppingController, node: str = DEFAULT_NODE) -> str:
    """The ROS 2 parameter file (YAML) of `runtime` for the node called `node`."""
    if not isinstance(node, str) or _NODE_NAME.fullmatch(node) is None:
        raise SpecError("node", node, "a ROS 2 node name: a letter, then letters, digits or underscores")
    lines = [f"# {get(runtime.setup.controller).label} from {runtime.provenance}",
             f"{node}:", "  ros__parameters:"]
    lines += _yaml(parameters(runtime), depth=2)
    return "\n".join(lines) + "\n"


def json_parameters(runtime: SteppingController) -> str:
    """The same parameters as JSON, with the provenance as a field; an unlimited torque is null."""
    data = {**parameters(runtime), "provenance": runtime.provenance}
    data["limits"] = {k: (v if math.isfinite(v) else None) for k, v in data["limits"].items()}
    return json.dumps(data, indent=2) + "\n"


def _yaml(data: dict, depth: int) -> list[str]:
    lines = []
    for key, value in data.items():
        if isinstance(value, dict):
            lines.append("  " * depth + f"{key}:")
            lines += _yaml(value, depth + 1)
        else:
            lines.append("  " * depth + f"{key}: {_scalar(value)}")
    return lines


def _scalar(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    return json.dumps(str(value))  # a JSON string is a YAML string
