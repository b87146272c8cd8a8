"""MuJoCo as the plant: speed of a run and how far it agrees with wmrlab's own model, beside this run's
baseline.

- A 10-s TurtleBot3 Burger run in MuJoCo at a 0.98-ms step (34 steps per sample of its 30-Hz controller: the
  step nearest 1 ms that divides the period) against the same run in wmrlab's own model (target ≤ 0.2 s); the
  note gives MuJoCo's own steps alone, without wmrlab's controller, sensors and recording.
- Agreement: the largest distance between the MuJoCo robot and wmrlab's over the run, over the distance
  travelled, on a gentle circle (0.1 m/s) with wheel–ground friction 1 (target < 1 %), and with friction 0.1
  and aggressive gains (all five BSC gains at 100), where the wheels must slip; the median slip of each; and
  with the Burger's DC motors on both plants (BSC with k1 = k2 = 5), with their RMS currents; and with its
  velocity servo on both plants, with their RMS e_pose and peak servo torques.
- Validation of a tuning's 10 best gain sets in MuJoCo (`wmrlab.tuning.validation`, a 10-s Burger scenario
  each; target ≤ 2 s) against the same 10 in wmrlab's own model; the note gives Spearman's rho of the two.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from wmrlab.core import SimulationSetup, controllers, simulate
from wmrlab.core.control_rate import SampledControl, step_for
from wmrlab.core.engines.spec import PlantEngine
from wmrlab.core.gains import gains_dict, gains_for
from wmrlab.core.trajectories import Circle
from wmrlab.scenario import robots
from wmrlab.tuning import TuningSpec
from wmrlab.tuning.objective import PopulationObjective

RATE = 30.0  # Hz, the Burger's OpenCR velocity loop
GENTLE = Circle(radius=0.5, omega=0.2)
BSC = controllers.thesis()[0].name


def figures(quick: bool) -> list[dict]:
    try:
        import mujoco  # noqa: F401
    except ImportError:
        return [{"name": "MuJoCo as the plant", "value": float("nan"), "unit": "s",
                 "note": "not measured: needs the mujoco package, pip install 'wmrlab[mujoco]'"}]
    return [_speed(quick), *_agreement(), _motor_agreement(), _servo_agreement(), _validation(quick)]


def _burger(gains=None) -> SimulationSetup:
    return SimulationSetup(BSC, gains=gains, duration=10.0, dt=step_for(RATE), trajectory=GENTLE,
                           robot=robots.get("turtlebot3_burger").robot, control=SampledControl(RATE))


def _speed(quick: bool) -> dict:
    own = _burger()
    engine = replace(own, engine=PlantEngine(friction=1.0))
    simulate(own), simulate(engine)  # warm: the loops compiled or loaded, the sampled law compiled
    best = {"own": np.inf, "engine": np.inf, "steps": np.inf}
    for _ in range(3 if quick else 7):  # interleaved: both see the same machine load
        for name, setup in (("own", own), ("engine", engine)):
            start = time.perf_counter()
            simulate(setup)
            best[name] = min(best[name], time.perf_counter() - start)
        best["steps"] = min(best["steps"], _bare_steps(own))
    return {"name": "MuJoCo plant: TurtleBot3 Burger, 10 s at 0.98 ms, controller at 30 Hz",
            "value": best["engine"], "unit": "s", "baseline": best["own"],
            "ratio": best["engine"] / best["own"],
            "note": f"target <= 0.2 s; baseline: the same run in wmrlab's own model (realistic loop); "
                    f"MuJoCo's {own.steps} steps alone take {best['steps']:.3f} s"}


def _bare_steps(setup: SimulationSetup) -> float:
    import mujoco

    from wmrlab.core.engines.mjcf import generated_model

    model = mujoco.MjModel.from_xml_string(generated_model(setup.robot, 1.0, setup.dt))
    data = mujoco.MjData(model)
    start = time.perf_counter()
    for _ in range(setup.steps):
        mujoco.mj_step(model, data)
    return time.perf_counter() - start


def _agreement() -> list[dict]:
    out = []
    aggressive = gains_for(BSC, kx=100.0, ky=100.0, kth=100.0, k1=100.0, k2=100.0)
    for label, friction, gains, target in (("gentle circle, friction 1", 1.0, None, "target < 1 %"),
                                           ("friction 0.1, aggressive gains", 0.1, aggressive,
                                            "where the wheels must slip")):
        own = _burger(gains)
        in_engine, in_own = simulate(replace(own, engine=PlantEngine(friction=friction))), simulate(own)
        gap, distance = _gap(in_engine, in_own)
        slip = np.median(0.5 * (in_engine["slip_r"] + in_engine["slip_l"]))
        out.append({"name": f"MuJoCo against wmrlab's model, TurtleBot3 Burger, {label}",
                    "value": 100 * gap / distance, "unit": "% of the distance",
                    "note": f"{target}; the largest gap {1000 * gap:.1f} mm over {distance:.3f} m; median "
                            f"wheel slip {slip:.3f}"})
    return out


def _gap(a, b) -> tuple[float, float]:
    """The largest distance between the two runs' robots and the distance the second travels [m]."""
    n = min(len(a.series), len(b.series))
    gap = np.hypot(a["x"][:n] - b["x"][:n], a["y"][:n] - b["y"][:n]).max()
    return float(gap), float(np.hypot(np.diff(b["x"]), np.diff(b["y"])).sum())


def _motor_agreement() -> dict:
    preset = robots.get("turtlebot3_burger")
    own = replace(_burger(gains_for(BSC, k1=5.0, k2=5.0)), actuator=preset.motor)
    in_engine, in_own = simulate(replace(own, engine=PlantEngine())), simulate(own)
    gap, distance = _gap(in_engine, in_own)
    rms = [float(np.sqrt(np.mean(run["i_r"] ** 2))) for run in (in_engine, in_own)]
    return {"name": "MuJoCo against wmrlab's model, TurtleBot3 Burger with its DC motors, gentle circle",
            "value": 100 * gap / distance, "unit": "% of the distance",
            "note": f"target < 1 %; BSC with k1 = k2 = 5; RMS current {rms[0]:.4f} A in MuJoCo, {rms[1]:.4f} A in "
                    f"wmrlab's model; electrical energy {in_engine.metrics.electrical_energy:.2f} J and "
                    f"{in_own.metrics.electrical_energy:.2f} J"}


def _servo_agreement() -> dict:
    preset = robots.get("turtlebot3_burger")
    own = replace(_burger(), actuator=preset.servo)
    in_engine, in_own = simulate(replace(own, engine=PlantEngine())), simulate(own)
    gap, distance = _gap(in_engine, in_own)
    rms = [run.metrics.rms_epose for run in (in_engine, in_own)]
    peak = [run.metrics.peak_torque for run in (in_engine, in_own)]
    return {"name": "MuJoCo against wmrlab's model, TurtleBot3 Burger with its velocity servo, gentle circle",
            "value": 100 * gap / distance, "unit": "% of the distance",
            "note": f"target < 1 %; RMS e_pose {1000 * rms[0]:.3f} mm in MuJoCo, {1000 * rms[1]:.3f} mm in "
                    f"wmrlab's model; peak servo torque {peak[0]:.3f} and {peak[1]:.3f} N·m (limit "
                    f"{preset.servo.servo_torque_limit:g})"}


VALIDATED = 10


def _validation(quick: bool) -> dict:
    from wmrlab.tuning.validation import validate_gains

    scenario = {"robot": "turtlebot3_burger", "duration": 10.0, "control": {"rate": RATE},
                "trajectory": {"type": "circle", "radius": GENTLE.radius, "omega": GENTLE.omega}}
    spec = TuningSpec.parse({"controller": BSC, "objective": "rms_epose", "scenario": scenario})
    sets = [gains_dict(gains_for(BSC, k1=float(k), k2=float(k))) for k in np.geomspace(2.0, 40.0, VALIDATED)]
    rows = np.array([[g[name] for name in spec.gene_names] for g in sets])
    own = PopulationObjective(spec.controller, spec.scenarios, spec.objective)
    own(rows)  # warm
    best, baseline, out = np.inf, np.inf, None
    for _ in range(1 if quick else 3):
        start = time.perf_counter()
        out = validate_gains(spec, sets)
        best = min(best, time.perf_counter() - start)
        start = time.perf_counter()
        own(rows)
        baseline = min(baseline, time.perf_counter() - start)
    rho = "—" if out["spearman"] is None else f"{out['spearman']:.3f}"
    ratios = [e["ratio"] for e in out["sets"] if e["ratio"] is not None]
    return {"name": f"Validation of {VALIDATED} gain sets in MuJoCo (TurtleBot3 Burger, 10 s each)",
            "value": best, "unit": "s", "baseline": baseline, "ratio": best / baseline,
            "note": f"target <= 2 s; baseline: the same {VALIDATED} sets in wmrlab's own model alone; Spearman's "
                    f"rho {rho}; MuJoCo/wmrlab RMS e_pose ratio {min(ratios):.3f}–{max(ratios):.3f}"}
