"""The Python API, for notebooks and scripts: `wmrlab.simulate`, `tune`, `campaign`, `presets`, `preset`,
`log`, `connect` and `open` (also reachable as `wmrlab.lab.…`).

    import wmrlab
    run = wmrlab.simulate("thesis/eight-origin-bsc_npid")
    run.metrics["rms_epose"]; run.to_pandas(); run.plot("errors")
    tuning = wmrlab.tune("tuning/bsc_npid", progress=True)
    wmrlab.simulate("thesis/eight-origin-bsc_npid", gains=tuning.best_gains)
    robot = wmrlab.log("robot.mcap"); robot.identify("turtlebot3_burger").robot; wmrlab.plot([run, robot])

The facade at the top of the layering: it uses the core, tuning, campaigns, reports, db and jobs as the command
line does, and nothing imports it. DataFrames need pandas (`pip install 'wmrlab[notebook]'`).
"""

from wmrlab.lab.campaign import Campaign, Summary, campaign
from wmrlab.lab.client import Client, connect
from wmrlab.lab.deploy import controller
from wmrlab.lab.frames import MissingExtraError
from wmrlab.lab.identified import Identified
from wmrlab.lab.inputs import preset, presets
from wmrlab.lab.log import Log, log
from wmrlab.lab.simulation import Simulation, plot, simulate
from wmrlab.lab.store import Store, open
from wmrlab.lab.tuning import History, Tuning, tune

__all__ = ["Campaign", "Client", "History", "Identified", "Log", "MissingExtraError", "Simulation", "Store",
           "Summary", "Tuning", "campaign", "connect", "controller", "log", "open", "plot", "preset",
           "presets", "simulate", "tune"]
