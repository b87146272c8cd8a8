"""`wmrlab.controller(…)` and `Store.controller(run=…, tuning=…)`: the runtime of a scenario, a preset or a
stored run, replayed through the run's stored measured samples, gives the commands the run held."""

from __future__ import annotations

import numpy as np
import pytest

import wmrlab
from wmrlab.core import simulate
from wmrlab.core.simulate import reference_table
from wmrlab.db import Database
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import RunStore
from wmrlab.errors import SpecError
from wmrlab.jobs.tasks.runs import new_run
from wmrlab.scenario import ScenarioSpec

SCENARIO = {"controller": "bsc_npid", "duration": 0.5, "initial_pose": [0.02, -0.01, 2.4],
            "trajectory": {"type": "eight"}, "robot": {"torque_limit": 1000.0},
            "control": {"rate": 250.0, "delay": 1}, "sensors": {"encoder_ticks": 4096},
            "gains": {"kx": 20.0}}


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    url = f"sqlite:///{tmp_path_factory.mktemp('deploy') / 'wmrlab.sqlite'}"
    db = Database(url)
    upgrade(db)
    spec = ScenarioSpec.parse(SCENARIO)
    with db.write() as session:
        run_id = RunStore(db).add(session, None, new_run(0, spec, simulate(spec.to_setup()), job_id=None,
                                                         attempt=None, labels={}))
    db.dispose()
    return url, run_id, spec


def test_a_stored_run_replays_to_its_held_commands(stored):
    url, run_id, spec = stored
    law = wmrlab.open(url).controller(run=run_id)
    assert law.provenance.startswith(f"run {run_id}") and law.setup.gains.kx == 20.0
    channels, values = RunStore(Database(url)).series(run_id)
    col = {name: values[:, i] for i, name in enumerate(channels)}
    setup = spec.to_setup()
    per_sample, delay = setup.control.steps_per_sample(setup.dt), setup.control.delay
    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    rows = np.arange(0, len(values), per_sample)
    law.reset()
    out = np.array([law.step(col["t"][k], (col["x"][k], col["y"][k], col["theta"][k]),
                             (col["v_m"][k], col["omega_m"][k]), ref[2 * k]) for k in rows])
    held = np.column_stack([col["tau_c_r"][rows[delay:]], col["tau_c_l"][rows[delay:]]])
    assert len(held) >= 120
    np.testing.assert_allclose(out[:len(held)], held, rtol=1e-12, atol=1e-12)


def test_preset_and_gains_over_it():
    law = wmrlab.controller("thesis/linear-origin-bsc", gains={"kx": 12.0})
    assert law.setup.controller == "bsc" and law.setup.gains.kx == 12.0 and law.period == 0.001
    assert law.provenance == "scenario thesis/linear-origin-bsc"
    assert len(law.reference_at(0.5)) == 7
    with pytest.raises(SpecError, match="gains.k9"):
        wmrlab.controller("thesis/linear-origin-bsc", gains={"k9": 1.0})


def test_a_simulation_gives_the_scenario_it_ran():
    run = wmrlab.simulate({**SCENARIO, "duration": 0.02})
    law = wmrlab.controller(run, output="wheel_speed")
    assert law.output == "wheel_speed" and law.setup == run.spec.to_setup()


def test_exactly_one_stored_source(stored):
    with pytest.raises(SpecError, match="exactly one of run or tuning"):
        wmrlab.open(stored[0]).controller()


def test_a_stored_tuning_gives_its_best_gains_on_its_first_scenario(stored):
    from wmrlab.db.repositories import JobStore, TuningStore
    from wmrlab.lab.inputs import tuning_spec

    url = stored[0]
    spec = tuning_spec("tuning/bsc")
    db = Database(url)
    job, _ = JobStore(db).submit("tune", {})
    tunings = TuningStore(db)
    best = {**spec.scenarios[0][0].full_gains(), "kx": 4.25}
    with db.write() as session:
        tuning_id = tunings.start(session, job.id, spec.controller, spec.normalised(), spec.seed)
    with pytest.raises(SpecError, match="no best gains yet"):
        wmrlab.open(url).controller(tuning=tuning_id)
    with db.write() as session:
        tunings.finish(session, tuning_id, best_gains=best, best_objective=0.0123, stopped_by="generations",
                       result=None)
    db.dispose()
    law = wmrlab.open(url).controller(tuning=tuning_id)
    assert law.setup.controller == spec.controller and law.setup.gains.kx == 4.25
    assert law.setup.trajectory == spec.scenarios[0][0].to_setup().trajectory
    assert law.provenance == f"tuning {tuning_id} (best objective 0.0123)"
