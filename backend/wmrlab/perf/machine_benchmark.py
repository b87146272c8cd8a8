"""Figures of the machine benchmark (experiments/benchmarks/machine.toml): what the robots as built cost beside
the default suite's thesis loop, and the whole machine benchmark's time, estimated from a measured slice.

A slice of the machine benchmark runs as `wmrlab benchmark` runs it (one process per core): every controller
× optimizer at its budget with one seed on one shape per robot (MACHINE_SHAPE on each, the TurtleBot3 Burger
alone with `--quick`). The baseline is the same cells on the default suite's same shape, in the same run (the
thesis loop, 5 s at 5 ms). Every machine scenario of a robot has the same horizon and step, so the whole
benchmark's CPU time is the slice's times the ratio of their cells per robot; the cost estimate the start
form shows (`wmrlab.benchmark.cost`) is printed beside it, and the slice's own estimate beside its measure.
"""

from __future__ import annotations

import os

from wmrlab.benchmark import BenchmarkSpec
from wmrlab.benchmark.cost import benchmark_cost
from wmrlab.benchmark.machine_suite import ROBOTS, SEPARATOR
from wmrlab.paths import experiments_dir
from wmrlab.perf.benchmark import _timed_run
from wmrlab.scenario import load_document

MACHINE_SHAPE = "eight-p1_2_90"  # an offset start and both bends of the eight within the 5 s


def figures(workers: int, quick: bool = False) -> list[dict]:
    machine = BenchmarkSpec.parse(load_document(experiments_dir() / "benchmarks" / "machine.toml"))
    robots = list(ROBOTS)[:1] if quick else list(ROBOTS)
    sliced = machine.model_copy(update={"scenarios": [f"{r}{SEPARATOR}{MACHINE_SHAPE}" for r in robots],
                                        "seeds": 1})
    baseline = sliced.model_copy(update={"scenarios": [MACHINE_SHAPE]})
    load = os.getloadavg()[0]
    base_wall, base_cpu, base_sims = _timed_run(baseline, workers)
    estimate = benchmark_cost(sliced, measure=True)["cpu_seconds"]
    wall, cpu, simulations = _timed_run(sliced, workers)
    per_tuning, base_per_tuning = cpu / sliced.cell_count, base_cpu / baseline.cell_count
    shape = (f"{len(machine.controllers)} controllers × {len(machine.optimizers)} optimizers × "
             f"{machine.budget} simulations")
    out = [
        {"name": f"benchmark: machine slice, CPU s per tuning ({', '.join(robots)} as built on {MACHINE_SHAPE})",
         "value": per_tuning, "unit": "s", "baseline": base_per_tuning, "ratio": per_tuning / base_per_tuning,
         "note": f"{sliced.cell_count} tunings ({shape}, seed {machine.first_seed}) on {workers} processes in "
                 f"{wall:.1f} s wall, {simulations:,} simulations, {simulations / cpu:,.0f} per CPU second; "
                 f"baseline: the same {baseline.cell_count} cells on the default suite's {MACHINE_SHAPE} "
                 f"({base_sims:,} simulations in {base_wall:.1f} s wall); load average {load:.1f}"},
        {"name": "benchmark: machine slice, the start form's estimate against the measured CPU time",
         "value": estimate, "unit": "s", "baseline": cpu, "ratio": estimate / cpu,
         "note": "wmrlab.benchmark.cost (a batch of each scenario and a short tuning of each optimizer timed "
                 "just before); baseline: the slice's measured CPU seconds"},
    ]
    scale = machine.cell_count / (len(ROBOTS) * len(machine.controllers) * len(machine.optimizers))
    whole_cpu = cpu / len(robots) * len(ROBOTS) * scale
    out.append({"name": f"benchmark: machine benchmark on {workers} idle cores (estimated from the slice)",
                "value": whole_cpu / workers / 60, "unit": "min",
                "note": f"{machine.cell_count:,} tunings, {machine.cell_count * machine.budget:,} simulations: the "
                        f"slice's {cpu / len(robots):,.1f} CPU s per robot × {len(ROBOTS)} robots × {scale:g} = "
                        f"{whole_cpu:,.0f} CPU s over {workers} cores"
                        + (" (the Burger's slice standing for every robot: --quick)" if quick else "")})
    return out
