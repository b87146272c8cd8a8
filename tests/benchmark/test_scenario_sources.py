"""A benchmark on any scenario: suite names, `suite:machine`, `preset:NAME`, inline tables with a name (robot
presets and realism layers included) and, on the command line, scenario files; errors name the entry."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.cli_runner import cli_runner
from wmrlab.benchmark import BenchmarkSpec
from wmrlab.benchmark.machine_suite import machine_names
from wmrlab.benchmark.scenario_sources import inline_scenario_files
from wmrlab.benchmark.suite import SHAPES
from wmrlab.cli.main import app
from wmrlab.scenario import SpecValidationError, load_document

MINE = {"name": "my burger", "robot": "turtlebot3_burger", "as_built": True, "duration": 2.0,
        "control": {"rate": 50}, "sensors": {"pose_noise": [0.001, 0.001, 0.002]}, "seed": 3,
        "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.3}}


def _scenario(spec: BenchmarkSpec, name: str):
    return spec.cell_spec("bsc_npid", name, spec.optimizer_names[0], spec.first_seed).scenarios[0][0]


def test_an_inline_table_is_a_scenario_of_its_own_name_and_the_normalised_spec_runs_again():
    spec = BenchmarkSpec.parse({"controllers": ["bsc_npid"], "scenarios": ["circle", MINE], "seeds": 1})
    assert spec.scenarios == ["circle", "my burger"]
    scenario = _scenario(spec, "my burger")
    assert scenario.robot_preset == "turtlebot3_burger" and scenario.control.rate == 50
    assert scenario.actuator.type == "dc_motor" and scenario.sensors.encoder_ticks is not None  # as built
    assert 1.0 / (50 * scenario.dt) == pytest.approx(round(1.0 / (50 * scenario.dt)))  # dt divides 20 ms
    again = BenchmarkSpec.parse(spec.normalised())
    assert again == spec and "scenario_tables" not in BenchmarkSpec.parse({}).normalised()


def test_a_scenario_preset_is_tuned_as_the_cells_controller():
    preset = load_document("preset:thesis/eight-p3_2_90-bsc_pid")
    spec = BenchmarkSpec.parse({"controllers": ["bsc"], "scenarios": ["preset:thesis/eight-p3_2_90-bsc_pid"]})
    tuning = spec.cell_spec("bsc", spec.scenarios[0], "ga", 1)
    scenario = tuning.scenarios[0][0]
    assert scenario.controller == "bsc" and list(scenario.initial_pose) == preset["initial_pose"]


def test_the_machine_suite_is_three_robots_as_built_on_references_scaled_to_their_top_speed():
    spec = BenchmarkSpec.parse({"scenarios": ["suite:machine"], "seeds": 1})
    assert spec.scenarios == list(machine_names()) and len(spec.scenarios) == 3 * len(SHAPES)
    tops = {"turtlebot3_burger": (0.22, 30.0), "turtlebot3_waffle_pi": (0.26, 30.0)}
    for robot, (top, rate) in tops.items():
        scenario = _scenario(spec, f"{robot}/linear-p3_0_120")
        assert scenario.robot_preset == robot and scenario.control.rate == rate
        assert scenario.dt == pytest.approx(1 / 30 / 34) and scenario.actuator.type == "dc_motor"
        # the reference's speed by differences of its positions: 80 % of the top speed, the start offset
        # shrunk alike (|[3, 0]| = 3 m on the thesis's scale of √5 m/s)
        t = np.linspace(0, scenario.duration, 501)
        position = scenario.trajectory.build().derivatives(t)[0]
        speed = np.hypot(*np.diff(position, axis=1)) / np.diff(t)
        assert speed.max() == pytest.approx(0.8 * top, rel=1e-6)
        assert scenario.initial_pose[0] == pytest.approx(3.0 * 0.8 * top / np.sqrt(5), rel=1e-6)
    thesis = _scenario(spec, "thesis/linear-p3_0_120")
    assert thesis.control.rate == 100 and thesis.dt == 0.001 and thesis.initial_pose[0] == 3.0  # not scaled
    assert thesis.actuator.type == "dc_motor" and thesis.robot_preset == "thesis"


@pytest.mark.parametrize("scenarios, field", [
    ([{"robot": "thesis"}], "scenarios.0.name"),
    ([{"name": "circle", "robot": "thesis"}], "scenarios.0.name"),
    (["circle", {"name": "x", "control": {"rate": 30}, "dt": 0.004}], "scenarios.1.dt"),
    ([{"name": "x", "robot": "no_such_robot"}], "scenarios.0.robot"),
    (["suite:nothing"], "scenarios.0"),
    (["preset:no/such"], "scenarios.0"),
    (["my-robot.toml"], "scenarios.0"),  # no paths through the service
    (["spiral"], "scenarios.0"),
])
def test_bad_scenarios_are_named_by_their_entry(scenarios, field):
    with pytest.raises(SpecValidationError) as exc:
        BenchmarkSpec.parse({"scenarios": scenarios})
    assert field in [e["field"] for e in exc.value.errors], exc.value.errors


def test_scenario_files_are_read_relative_to_the_spec(tmp_path):
    (tmp_path / "robots").mkdir()
    (tmp_path / "robots" / "slow.toml").write_text('robot = "turtlebot3_waffle_pi"\nas_built = true\n'
                                                   'duration = 2.0\n', encoding="utf-8")
    document = inline_scenario_files({"scenarios": ["circle", "robots/slow.toml"]}, tmp_path)
    spec = BenchmarkSpec.parse(document)
    assert spec.scenarios == ["circle", "slow"]
    assert _scenario(spec, "slow").robot_preset == "turtlebot3_waffle_pi"


def test_wmrlab_benchmark_reads_a_specs_scenario_files_and_prints_its_findings(tmp_path):
    (tmp_path / "slow.toml").write_text('name = "slow waffle"\nrobot = "turtlebot3_waffle_pi"\nas_built = true\n'
                                        'duration = 0.5\n', encoding="utf-8")
    (tmp_path / "spec.toml").write_text('controllers = ["bsc", "bsc_npid"]\nscenarios = ["slow.toml"]\n'
                                        'optimizers = ["random"]\nbudget = 5\npopulation = 5\nseeds = 2\n',
                                        encoding="utf-8")
    runner = cli_runner()
    result = runner.invoke(app, ["benchmark", str(tmp_path / "spec.toml"), "--workers", "1", "-q", "--json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["spec"]["scenarios"] == ["slow waffle"] and len(report["cells"]) == 4
    assert report["spec"]["scenario_tables"]["slow waffle"]["robot"] == "turtlebot3_waffle_pi"
    tables = runner.invoke(app, ["benchmark", str(tmp_path / "spec.toml"), "--workers", "1", "-q"])
    assert [f"- {f['text']}" for f in report["findings"]] == \
        [line for line in tables.stdout.splitlines() if line.startswith("- ")]
