"""Controllers that leave the lab: the stepping runtime of a scenario, a stored run or tuning (`sources`), and
its exports — C99 (`c_export`), ROS 2 parameters and JSON (`parameters`).

It sits beside the service and the command line: it reads the core, the scenario and tuning schemas and the
database, and `wmrlab.lab` and `wmrlab.cli` use it.
"""

from wmrlab.deploy.sources import runtime_of, scenario_runtime, stored_runtime

__all__ = ["runtime_of", "scenario_runtime", "stored_runtime"]
