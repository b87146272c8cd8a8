"""The "what differs" table lists exactly the fields that differ, and labels are made of them."""

from __future__ import annotations

from wmrlab.core.gains import gains_dict, thesis_gains
from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.differences import differences, gain_source, run_labels
from wmrlab.scenario import ScenarioSpec


def run(i, controller="bsc_npid", tuning=None, gains=None, **scenario):
    normalised = ScenarioSpec.parse({"controller": controller, **scenario}).normalised()
    return ComparedRun(id=i, controller=controller, scenario=normalised,
                       gains=gains or gains_dict(thesis_gains(controller)), tuning_id=tuning)


def test_only_the_differing_fields_are_listed():
    runs = [run(1, duration=5.0), run(2, duration=5.0, robot={"torque_limit": 20.45}),
            run(3, duration=5.0, plant={"mass": 132.0})]
    found = {d.field: d.values for d in differences(runs)}
    # The plant is the robot unless given: its torque limit follows the robot's and is no row of its own.
    assert set(found) == {"robot.torque_limit", "plant.mass"}
    assert found["robot.torque_limit"] == {1: "—", 2: "20.45 N·m", 3: "—"}
    assert found["plant.mass"] == {1: "120 kg", 2: "120 kg", 3: "132 kg"}
    # Each label names what sets its run apart, not what most runs share.
    assert run_labels(runs) == {1: "BSC+NPID", 2: "BSC+NPID · τ_max 20.45 N·m", 3: "BSC+NPID · plant mass 132 kg"}


def test_tuned_and_thesis_gains_are_named_as_such():
    tuned = {**gains_dict(thesis_gains("bsc")), "kx": 12.5}
    runs = [run(1, "bsc"), run(2, "bsc", tuning=3, gains=tuned)]
    found = {d.field: d.values for d in differences(runs)}
    assert set(found) == {"gains", "gains.kx"}
    assert found["gains"] == {1: "thesis gains", 2: "tuned, tuning 3"}
    assert run_labels(runs) == {1: "BSC · thesis gains", 2: "BSC · tuned, tuning 3"}
    assert gain_source(run(4, "bsc", gains=tuned)) == "custom gains"


def test_controllers_differ_without_gain_rows_and_identical_runs_are_told_apart_by_id():
    runs = [run(1, "bsc"), run(2, "bsc_pid")]
    assert [d.field for d in differences(runs)] == ["controller"]
    assert run_labels(runs) == {1: "BSC", 2: "BSC+PID"}
    assert run_labels([run(1), run(2)]) == {1: "BSC+NPID #1", 2: "BSC+NPID #2"}
    assert differences([run(1), run(2)]) == []
