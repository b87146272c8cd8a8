"""Figures of the command line's start-up: `wmrlab --help` and every `wmrlab COMMAND --help` (every command and
sub-command the app has) beside `python -c "import typer"` (target ≤ 3×), and the thesis's GA through
`wmrlab tune` run as a user runs it (the console script in a fresh process) beside the same tuning in this
process (target ≤ 2.5×), with the floor of any fresh process that simulates (importing numba and loading the
tuned controller's compiled loop from the cache); and what one installed plug-in adds to a fresh process
(`plugin_startup`).

Each time is the best of several fresh interpreters, measured in interleaved rounds (`fresh_process`) so that
the machine's other load counts as little as it can; CPU times (user + system) are in the notes, being less
sensitive to that load. Every ratio here is value / baseline (<= the target is met).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

from wmrlab.perf.fresh_process import Timing, best_of_rounds, child_environment, run_timed
from wmrlab.paths import experiments_dir

THESIS_TUNING = ("tuning", "bsc_npid.toml")  # the thesis's GA run (Table 5.1)

# The least a fresh process that simulates does: import the core, load the loop of the controller in argv[1]
# from the compiled cache and run it once, on a two-step batch; then it leaves without the interpreter's
# teardown, as `wmrlab` does (`cli.process_exit`).
_FLOOR = ("import os, sys\n"
          "from wmrlab.core.gains import gains_vector\n"
          "from wmrlab.core.setup import SimulationSetup\n"
          "from wmrlab.core.simulate import simulate_batch\n"
          "setup = SimulationSetup(sys.argv[1], duration=2e-3)\n"
          "simulate_batch(setup, gains_vector(setup.gains)[None, :])\n"
          "os._exit(0)\n")
_LIST_COMMANDS = "import json\nfrom wmrlab.cli.main import command_paths\nprint(json.dumps(command_paths()))\n"


def command_paths(env: dict[str, str] | None = None) -> list[tuple[str, ...]]:
    """Every command of `wmrlab` (`wmrlab.cli.main.command_paths`), as the installed command lists them."""
    listing = subprocess.run([sys.executable, "-c", _LIST_COMMANDS], capture_output=True, text=True, check=True,
                             env=env)
    return [tuple(path) for path in json.loads(listing.stdout)]


def _wmrlab(*args: str) -> list[str]:
    """The `wmrlab` console script of this environment (beside its interpreter), else the same entry point
    through the interpreter (`python -m wmrlab.cli.main`)."""
    script = Path(sys.executable).with_name("wmrlab")
    if script.is_file() and os.access(script, os.X_OK):
        return [str(script), *args]
    return [sys.executable, "-m", "wmrlab.cli.main", *args]


def _help_figures(env: dict[str, str], bytecode: str, rounds: int) -> list[dict]:
    commands = {path: _wmrlab(*path, "--help") for path in command_paths(env)}
    work = {"typer": lambda: run_timed([sys.executable, "-c", "import typer"], env)}
    work |= {path: (lambda command=command: run_timed(command, env)) for path, command in commands.items()}
    best = best_of_rounds(work, rounds)
    typer = best.pop("typer")
    out = []
    for path, timing in best.items():
        note = f"CPU {timing.cpu:.3f} s vs {typer.cpu:.3f} s"
        if not path:
            note = (f"baseline: python -c 'import typer'; target ≤ 3x; best of {rounds} interleaved rounds; "
                    f"{bytecode}; {note}")
        out.append({"name": f"cli: wmrlab {' '.join((*path, '--help'))}", "value": timing.wall, "unit": "s",
                    "baseline": typer.wall, "ratio": timing.wall / typer.wall, "note": note})
    return out


def _in_process(spec) -> Timing:
    from wmrlab.tuning import run_tuning

    start, cpu = time.perf_counter(), time.process_time()
    run_tuning(spec)
    return Timing(time.perf_counter() - start, time.process_time() - cpu)


def _tuning_figures(env: dict[str, str], bytecode: str, rounds: int) -> list[dict]:
    from wmrlab.core.specialise import kernel_directory
    from wmrlab.tuning.loading import load_tuning_spec

    path = experiments_dir().joinpath(*THESIS_TUNING)
    spec = load_tuning_spec(path)
    tune = _wmrlab("tune", str(path), "--json", "-q")
    # the same spec and seed in both; the in-process runs are warm (kernels loaded, reference table built)
    best = best_of_rounds({
        "in process": lambda: _in_process(spec),
        "command": lambda: run_timed(tune, env),
        "floor": lambda: run_timed([sys.executable, "-c", _FLOOR, spec.controller], env),
    }, rounds)
    base, cli, floor = best["in process"], best["command"], best["floor"]
    where = f"{os.path.relpath(path, experiments_dir().parent)}, seed {spec.seed}"
    baseline = f"baseline: run_tuning of the same spec in this process, warm; best of {rounds} interleaved rounds"
    return [
        {"name": "cli: thesis GA via wmrlab tune, end to end", "value": cli.wall, "unit": "s",
         "baseline": base.wall, "ratio": cli.wall / base.wall,
         "note": f"{where}: `wmrlab {' '.join(tune[-4:])}` through {os.path.basename(tune[0])} in a fresh "
                 f"process (the floor below plus the tuning); {baseline}; target ≤ 2.5x; {bytecode}; "
                 f"CPU {cli.cpu:.2f} s vs {base.cpu:.2f} s in process"},
        {"name": f"cli: fresh-process floor (core, {spec.controller}'s cached loop, one 2-step batch)",
         "value": floor.wall, "unit": "s", "baseline": base.wall, "ratio": floor.wall / base.wall,
         "note": f"what any process that simulates pays before its first batch; compiled loops from "
                 f"{kernel_directory()}; end to end cannot be below floor + baseline "
                 f"(ratio 1 + this one); CPU {floor.cpu:.2f} s"},
    ]


def figures(quick: bool = False) -> list[dict]:
    from wmrlab.core.specialise import kernel_directory

    from wmrlab.perf import plugin_startup

    env, bytecode = child_environment(kernel_directory().parent)
    rounds = 2 if quick else 5
    return (_help_figures(env, bytecode, rounds) + plugin_startup.figures(env, bytecode, rounds)
            + _tuning_figures(env, bytecode, rounds if not quick else 1))
