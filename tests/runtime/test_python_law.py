"""A controller whose law runs in Python: registered like the others, marked as outside the compiled loop, and
simulated by the realistic loop's plant with its `step` called at the control rate — BSC stepped from Python
gives the compiled BSC's run, on torque and DC-motor drives and on a velocity servo through its velocity
command; a law without one is refused a servo."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.core import controllers
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.ensemble import simulate_ensemble
from wmrlab.core.gains import gains_vector
from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.core.sensors import Sensors
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import simulate, simulate_batch
from wmrlab.core.trajectories import Eight, Linear
from wmrlab.errors import SpecError
from tests.runtime import python_bsc


@pytest.fixture(scope="module", autouse=True)
def registered():
    controllers.register(python_bsc.CONTROLLER)
    yield
    controllers.unregister(python_bsc.CONTROLLER.name)


def pair(**layers):
    """The same sampled scenario with the compiled BSC and with BSC stepped from Python."""
    common = dict(trajectory=Eight(), duration=0.4, initial_pose=(0.02, -0.01, 2.4),
                  robot=RobotParams(torque_limit=1000.0), **layers)
    return SimulationSetup("bsc", **common), SimulationSetup("python_bsc", **common)  # the same default gains


def assert_same_run(a, b):
    """b (stepped from Python) is a (compiled): the same channels, series and metrics."""
    assert b.channel_names == a.channel_names and b.series.shape == a.series.shape
    np.testing.assert_allclose(b.series, a.series, rtol=1e-12, atol=1e-12)
    for name, value in a.metrics.as_dict().items():
        expected = value if value is None or isinstance(value, bool) else pytest.approx(value, rel=1e-9, abs=1e-12)
        assert b.metrics.as_dict()[name] == expected, name
    assert b.notes and "slower" in b.notes[0] and not a.notes


def test_it_is_marked_as_running_outside_the_compiled_loop():
    assert controllers.get("python_bsc").compiled is False
    assert [c.name for c in controllers.built_in() if not c.compiled] == ["nmpc"]  # NMPC runs in Python
    assert "slower" in controllers.get("python_bsc").description


@pytest.mark.parametrize("layers", [
    dict(control=SampledControl(250.0, delay=1), sensors=Sensors(encoder_ticks=4096)),
    dict(control=SampledControl(250.0), actuator=Actuator("dc_motor")),
], ids=["encoders-delay", "dc-motor"])
def test_bsc_stepped_from_python_runs_as_the_compiled_bsc(layers):
    compiled, stepped = pair(**layers)
    assert_same_run(simulate(compiled), simulate(stepped))


def test_on_a_velocity_servo_its_velocity_command_drives_the_servo_as_the_compiled_bscs():
    """The law's (v_c, ω_c) become the servo's setpoints; the torques recorded are the servo's, its own limit
    binding for part of the turn."""
    servo = Actuator("velocity_servo", servo_torque_limit=5.0)
    compiled, stepped = pair(control=SampledControl(250.0, delay=1), sensors=Sensors(encoder_ticks=4096),
                             actuator=servo)
    a, b = simulate(compiled), simulate(stepped)
    assert_same_run(a, b)
    assert 0.0 < b.metrics.torque_limit_time < 1.0
    np.testing.assert_array_equal(b["tau_c_r"], b["tau_r"])
    assert np.abs(b["tau_r"]).max() == pytest.approx(servo.servo_torque_limit)


def test_a_law_without_a_velocity_command_is_refused_a_velocity_servo(monkeypatch):
    monkeypatch.setattr(python_bsc.SteppedBSC, "step", lambda self, *args: self.runtime.step(*args))  # torques only
    common = dict(duration=0.1, control=SampledControl(50.0), trajectory=Linear(3.0, 4.0))  # v_r = 5, ω_r = 0
    with pytest.raises(SpecError, match="actuator.type: got 'velocity_servo'; python_bsc .*no velocity command"):
        simulate(SimulationSetup("python_bsc", actuator=Actuator("velocity_servo"), **common))
    run = simulate(SimulationSetup("python_bsc", **common))  # on torques v_c, ω_c are the reference's
    assert np.all(run["v_c"] == 5.0) and np.all(run["omega_c"] == 0.0)


def test_continuous_setup_steps_it_every_dt():
    law_calls = []
    original = python_bsc.SteppedBSC.step

    def counting(self, *args):
        law_calls.append(args[0])
        return original(self, *args)

    python_bsc.SteppedBSC.step = counting
    try:
        run = simulate(SimulationSetup("python_bsc", duration=0.01))
    finally:
        python_bsc.SteppedBSC.step = original
    assert len(law_calls) == 11 and run.channel_names == simulate(SimulationSetup("bsc", duration=0.01)).channel_names


def test_batch_and_ensemble_run_it_row_by_row():
    compiled, stepped = pair(control=SampledControl(250.0))
    rows = np.stack([gains_vector(stepped.gains), gains_vector(stepped.gains) * 0.5])
    batch = simulate_batch(stepped, rows)
    reference = simulate_batch(compiled, rows)
    assert batch.names == reference.names
    np.testing.assert_allclose(batch.values, reference.values, rtol=1e-9, atol=1e-12)
    ensemble = simulate_ensemble([stepped, compiled])
    np.testing.assert_allclose(ensemble.values[0], ensemble.values[1], rtol=1e-9, atol=1e-12)


def test_the_listings_say_it_runs_outside_the_compiled_loop():
    import json

    from tests.cli_runner import cli_runner
    from wmrlab.api.schemas.controllers import ControllerPublic
    from wmrlab.cli.main import app

    listed = json.loads(cli_runner().invoke(app, ["controllers", "--json"]).stdout)["controllers"]
    compiled = {c["name"]: c["compiled"] for c in listed}
    assert compiled["python_bsc"] is False and compiled["bsc"] is True
    assert "python_bsc: runs in Python outside the compiled loop" in cli_runner().invoke(app, ["controllers"]).stdout
    assert ControllerPublic.of(controllers.get("python_bsc")).compiled is False


def test_the_stepping_runtime_reports_its_velocity_command_and_wheel_speeds_as_the_compiled_bscs(monkeypatch):
    from wmrlab.core.runtime import SteppingController

    compiled_setup, stepped_setup = pair(control=SampledControl(50.0))
    row = (0.1, 0.2, 0.3, 0.5, 0.4, 0.05, -0.02)  # x_r, y_r, θ_r, v_r, ω_r, v̇_r, ω̇_r
    measured = ((0.08, 0.21, 0.25), (0.45, 0.3))
    for output in ("torque", "wheel_speed"):
        compiled = SteppingController(compiled_setup, output=output)
        stepped = SteppingController(stepped_setup, output=output)
        for k in range(3):
            expected = compiled.step(0.02 * k, *measured, row)
            assert stepped.step(0.02 * k, *measured, row) == pytest.approx(expected, rel=1e-12)
            assert stepped.command == pytest.approx(compiled.command, rel=1e-12)
            assert stepped.command != (row[3], row[4])  # BSC's own (v_c, ω_c), not the reference's
    monkeypatch.setattr(python_bsc.SteppedBSC, "step", lambda self, *args: self.runtime.step(*args))  # torques only
    torques_only = SteppingController(stepped_setup)
    torques_only.step(0.0, *measured, row)
    assert torques_only.command == (row[3], row[4])
    with pytest.raises(SpecError, match="output: got 'wheel_speed'; python_bsc .*no velocity command.*allowed: torque"):
        SteppingController(stepped_setup, output="wheel_speed").step(0.0, *measured, row)
