"""The motors' constants from logs of known truth: a 10 s run of the thesis robot whose DC motors have
R_a +15 %, L_a +20 %, k_m −10 % and k_b +25 % off Table 3.1's (gear ratio the thesis preset's), logged with
currents and voltages at 1 kHz as CSV (noise-free, and with measurement noise) and at 100 Hz as an MCAP bag
with ros2_control's /dynamic_joint_states; identified against the thesis preset and its motor."""

from __future__ import annotations

import tomllib

import pytest

import wmrlab
from tests.cli_runner import cli_runner
from tests.logs.bags import run_channels, write_bag2, write_csv
from wmrlab.cli.main import app
from wmrlab.identification import identify, preset_text
from wmrlab.logs import inspect_log, read_log
from wmrlab.scenario import robots
from wmrlab.scenario.loading import load_scenario

THESIS = robots.get("thesis")
BASE, BASE_MOTOR = THESIS.robot, THESIS.motor
GEAR = BASE_MOTOR.gear_ratio
MOTOR = {"type": "dc_motor", "resistance": 1.15 * BASE_MOTOR.resistance,
         "inductance": 1.2 * BASE_MOTOR.inductance, "torque_constant": 0.9 * BASE_MOTOR.torque_constant,
         "back_emf_constant": 1.25 * BASE_MOTOR.back_emf_constant}
TRUTH = {"torque_per_amp": GEAR * MOTOR["torque_constant"], "resistance": MOTOR["resistance"],
         "inductance": MOTOR["inductance"], "back_emf_per_speed": GEAR * MOTOR["back_emf_constant"]}
NOISE = {"i_r": 0.02, "i_l": 0.02, "u_r": 0.05, "u_l": 0.05, "tau_r": 0.3, "tau_l": 0.3,
         "phi_dot_r": 0.02, "phi_dot_l": 0.02}


@pytest.fixture(scope="module")
def motor_run():
    return wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0},
                            "trajectory": {"type": "eight"}, "duration": 10.0, "dt": 0.001,
                            "actuator": MOTOR})


def _found(motors) -> str:
    return "; ".join(f"{e.name} {e.value:.6g} [{e.low}, {e.high}] (truth {TRUTH[e.name]:.6g})"
                     for e in motors.estimates)


def test_a_noise_free_log_gives_the_motor_constants_within_3_percent(motor_run, tmp_path):
    log = read_log(write_csv(tmp_path / "motors.csv", run_channels(motor_run, every=1)))
    motors = identify(log, BASE, "thesis", motor=BASE_MOTOR).motors
    for name, truth in TRUTH.items():
        estimate = motors.estimate(name)
        assert estimate.identified and estimate.value == pytest.approx(truth, rel=0.03), _found(motors)
    motor = motors.motor
    assert motor.torque_constant == pytest.approx(MOTOR["torque_constant"], rel=0.03), motor
    assert motor.back_emf_constant == pytest.approx(MOTOR["back_emf_constant"], rel=0.03), motor
    assert motor.gear_ratio == GEAR and motor.current_limit == BASE_MOTOR.current_limit
    assert any("gear_ratio" in note for note in motors.notes)


def test_a_noisy_log_gives_the_motor_constants_within_their_own_intervals(motor_run, tmp_path):
    channels = run_channels(motor_run, every=1, noise=NOISE, seed=1)
    result = identify(read_log(write_csv(tmp_path / "noisy.csv", channels)), BASE, "thesis", motor=BASE_MOTOR)
    for name, truth in TRUTH.items():
        estimate = result.motors.estimate(name)
        assert estimate.identified and estimate.contains(truth), _found(result.motors)
    assert result.as_dict()["motors"]["estimates"][0]["name"] == "torque_per_amp"


def test_a_bag_at_100_hz_keeps_the_inductance_and_its_actuator_table_loads(motor_run, tmp_path):
    bag = write_bag2(tmp_path / "log", run_channels(motor_run, every=10), "mcap")
    summary = inspect_log(bag)
    assert {summary.channels[c] for c in ("i_r", "i_l", "u_r", "u_l")} == {"/dynamic_joint_states"}
    assert any("back-EMF" in use for use in summary.uses), summary.uses
    done = cli_runner().invoke(app, ["identify", str(bag), "--robot", "thesis",
                                     "-o", str(tmp_path / "mine.toml")])
    assert done.exit_code == 0, done.output
    assert "wheel motors" in done.output and "back_emf_per_speed" in done.output
    text = (tmp_path / "mine.toml").read_text()
    table = tomllib.loads(text)["actuator"]
    # 10 ms samples do not resolve L_a/R_a ≈ 1.7 ms: L_a stays the base's, R_a and k_b N_g come without it
    assert table["inductance"] == BASE_MOTOR.inductance and "does not resolve" in text
    assert table["resistance"] == pytest.approx(TRUTH["resistance"], rel=0.03), text
    assert table["back_emf_constant"] == pytest.approx(MOTOR["back_emf_constant"], rel=0.03), text
    assert table["torque_constant"] == pytest.approx(MOTOR["torque_constant"], rel=0.03), text
    scenario = tmp_path / "scenario.toml"
    scenario.write_text('controller = "bsc"\nrobot = "mine.toml"\nduration = 1.0\n'
                        '[trajectory]\ntype = "eight"\n')
    actuator = load_scenario(scenario).actuator.build()  # robot = FILE takes the file's [actuator] table
    assert actuator.is_motor and actuator.resistance == table["resistance"] and actuator.gear_ratio == GEAR


def test_a_log_without_currents_gives_no_motors(motor_run, tmp_path):
    channels = {k: v for k, v in run_channels(motor_run, every=10).items() if k[:2] not in ("i_", "u_")}
    result = identify(read_log(write_csv(tmp_path / "no-currents.csv", channels)), BASE, "thesis")
    assert result.motors is None and result.as_dict()["motors"] is None
    assert any("motor constants: not identified" in note for note in result.notes)
    assert "[actuator]" not in preset_text(result)
