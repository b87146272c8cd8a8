"""What one installed plug-in costs every fresh process: the controller registry imported with the example
plug-in `experiments/plugins/pd` installed as an editable install leaves it (its metadata in a site directory,
its code where it is), beside the same process without it; and the first process after the plug-in or the
installed packages changed, which discovers and checks (compiles) it again (`core.controllers.plugin_cache`).
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

from wmrlab.paths import experiments_dir
from wmrlab.perf.fresh_process import Timing, best_of_rounds, run_timed

# the registry, then whether the plug-in is in it as expected (argv[1]), leaving as `wmrlab` does
_REGISTRY = ("import os, sys\nimport wmrlab.core.controllers as c\n"
             "os._exit(0 if ('pd' in c.names()) == (sys.argv[1] == 'with') else 3)\n")
_ENTRY_POINTS = "[wmrlab.controllers]\npd = wmrlab_pd:CONTROLLER\n"


def _site(root: Path) -> Path:
    """A site directory holding the plug-in's metadata as `pip install -e experiments/plugins/pd` would."""
    metadata = root / "site" / "wmrlab_pd-0.1.0.dist-info"
    metadata.mkdir(parents=True)
    (metadata / "METADATA").write_text("Metadata-Version: 2.1\nName: wmrlab-pd\nVersion: 0.1.0\n")
    (metadata / "entry_points.txt").write_text(_ENTRY_POINTS)
    return metadata.parent


def figures(env: dict[str, str], bytecode: str, rounds: int) -> list[dict]:
    from wmrlab.core import controllers

    if "pd" in controllers.names():  # installed here: there is no process without it to compare with
        return []
    root = Path(tempfile.mkdtemp(prefix="wmrlab-bench-plugin-"))
    try:
        source = experiments_dir() / "plugins" / "pd" / "src"
        path = os.pathsep.join(p for p in (str(_site(root)), str(source), env.get("PYTHONPATH")) if p)
        installed = env | {"PYTHONPATH": path}
        command = [sys.executable, "-c", _REGISTRY]

        def first() -> Timing:  # nothing remembered: a cache of its own, empty
            cache = tempfile.mkdtemp(dir=root)
            return run_timed([*command, "with"], installed | {"WMRLAB_KERNEL_DIR": cache})

        best = best_of_rounds({"without": lambda: run_timed([*command, "without"], env),
                               "remembered": lambda: run_timed([*command, "with"], installed),
                               "first": first}, rounds)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    without, remembered, cold = best["without"], best["remembered"], best["first"]
    return [{
        "name": "cli: start-up with one installed plug-in (pd), its discovery and check remembered",
        "value": remembered.wall, "unit": "s", "baseline": without.wall,
        "ratio": remembered.wall / without.wall,
        "note": f"a fresh process importing the controller registry; baseline: the same without the plug-in; "
                f"best of {rounds} interleaved rounds; {bytecode}; CPU {remembered.cpu:.3f} s vs "
                f"{without.cpu:.3f} s; the first process after the plug-in or the installed packages change "
                f"checks it again: {cold.wall:.3f} s, CPU {cold.cpu:.3f} s"}]
