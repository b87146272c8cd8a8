"""The wheel, built from this checkout and installed in a fresh virtualenv outside it, works as a new user finds
it: presets by name, the default database in the user data directory (created only by `db upgrade`), the
migrations, the Python API and the documentation assets, all from inside the package.

The wheel is installed without its dependencies; they come from the test environment's own site directories,
appended after the new venv's (scripts/test-lowest-versions.sh installs the dependencies from the index)."""

from __future__ import annotations

import json
import os
import site
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

from wmrlab import __version__

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(python, environment, working directory) of a venv holding only the wheel."""
    base = tmp_path_factory.mktemp("wheel")
    dist = base / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", str(dist), str(ROOT)],
                   check=True, timeout=600)
    wheel = next(dist.glob("wmrlab-*.whl"))
    venv = base / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)
    python = venv / "bin" / "python"
    subprocess.run([str(python), "-m", "pip", "install", "--no-deps", "--quiet", str(wheel)], check=True,
                   timeout=600)
    purelib = Path(subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                  capture_output=True, text=True, check=True).stdout.strip())
    ours = [sysconfig.get_paths()["purelib"], *site.getsitepackages()]
    (purelib / "zz_test_dependencies.pth").write_text("\n".join(dict.fromkeys(ours)) + "\n")
    home = base / "home"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "WMRLAB_DATABASE_URL")}
    env |= {"HOME": str(home), "XDG_DATA_HOME": str(home / "data")}
    work = base / "elsewhere"
    work.mkdir()
    return python, env, work, wheel


def run(installed, *args: str) -> subprocess.CompletedProcess:
    python, env, work, _ = installed
    return subprocess.run([str(python.parent / "wmrlab"), *args], capture_output=True, text=True, env=env,
                          cwd=work, timeout=300)


def test_the_wheel_carries_its_licence_types_and_data(installed):
    names = zipfile.ZipFile(installed[3]).namelist()
    assert "wmrlab/py.typed" in names
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    assert "wmrlab/_experiments/tuning/bsc_npid.toml" in names and "wmrlab/_frontend/index.html" in names
    assert "wmrlab/_migrations/env.py" in names and not any(".wmrlab-checkout" in n for n in names)
    # the wheel holds what users run: the test oracles (tests/oracles) stay in the checkout
    assert not [n for n in names if n.startswith(("tests/", "wmrlab/tests/")) or "_ode" in n
                or "monolithic" in n]
    metadata = zipfile.ZipFile(installed[3]).read(next(n for n in names if n.endswith("METADATA"))).decode()
    assert f"Version: {__version__}" in metadata and "License-Expression: MIT" in metadata
    requirements = [line for line in metadata.splitlines() if line.startswith("Requires-Dist:")]
    assert "Requires-Dist: typer>=0.15.4" in requirements
    assert not [r for r in requirements if "pytest" in r]  # the test tools are a dependency group, no requirement
    assert "Project-URL" not in metadata and "Home-page" not in metadata  # no public home is claimed


def test_the_installed_package_is_not_the_checkout(installed):
    python, env, work, _ = installed
    probe = "import wmrlab, wmrlab.paths as p; print(wmrlab.__file__); print(p.checkout_root())"
    done = subprocess.run([str(python), "-c", probe], capture_output=True, text=True, env=env, cwd=work,
                          timeout=120)
    location, root = done.stdout.split()
    assert not Path(location).is_relative_to(ROOT) and root == "None"
    assert run(installed, "--version").stdout == f"wmrlab {__version__}\n"


def test_presets_and_simulation_work_outside_the_checkout(installed):
    listed = run(installed, "presets", "list", "--json")
    assert listed.returncode == 0, listed.stderr
    assert "tuning/bsc_npid" in {p["name"] for p in json.loads(listed.stdout)}
    done = run(installed, "simulate", "preset:thesis/linear-origin-bsc", "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["metrics"]["rms_epose"] == pytest.approx(0.0039, abs=0.0006)  # Table 5.10
    reproduced = run(installed, "reproduce", "--json")
    assert reproduced.returncode == 0 and len(json.loads(reproduced.stdout)) > 10


def test_the_default_database_lives_in_the_user_data_directory(installed):
    database = Path(installed[1]["XDG_DATA_HOME"]) / "wmrlab" / "wmrlab.sqlite"
    missing = run(installed, "db", "current")
    assert missing.returncode == 1
    assert missing.stderr == f"error: no database at sqlite:///{database}; `wmrlab db upgrade` creates it\n"
    assert not database.exists() and not database.parent.exists()
    assert run(installed, "db", "upgrade").returncode == 0 and database.is_file()
    assert run(installed, "db", "check").returncode == 0
    assert not (installed[2] / "db").exists()  # nothing in the working directory


def test_the_python_api_and_the_docs_assets(installed):
    python, env, work, _ = installed
    probe = ("import wmrlab\n"
             "run = wmrlab.simulate('thesis/eight-origin-bsc_npid', controller='bsc')\n"
             "from fastapi.testclient import TestClient\n"
             "from wmrlab.api import create_app\n"
             "from wmrlab.settings import Settings\n"
             "client = TestClient(create_app(Settings(database_url='sqlite://', workers=0,\n"
             "                                        allowed_hosts='testserver')))\n"
             "print(run.controller, client.get('/static/docs/swagger-ui-bundle.js').status_code,\n"
             "      client.get('/static/vendor/plotly.min.js').status_code, client.get('/').status_code)\n")
    done = subprocess.run([str(python), "-c", probe], capture_output=True, text=True, env=env, cwd=work,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["bsc", "200", "200", "200"]
