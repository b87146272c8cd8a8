"""`wmrlab daemon`: a numerical command handed to the warm process prints, writes and ends exactly as it does in
its own process (stdout, stderr, exit status, the signal that ends it), in its own working directory and umask;
a command from another environment, or any command while the runtime directory is not private, runs in its own
process; a daemon stops when asked, when idle, and takes down the child of a command that was killed."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from tests.processes import alive, children

LAUNCH = "from wmrlab.cli.launch import run; run()"
SCENARIO = "preset:thesis/eight-origin-bsc_npid"
LONG_TUNING = """controller = "bsc_npid"
objective = "itae"
population = 30
generations = 10000
seed = 1

[scenario]
duration = 5.0
dt = 0.001

[scenario.trajectory]
type = "linear"
vx = 1.0
vy = 2.0
"""


def wmrlab(*args: str, env: dict, **options) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", LAUNCH, *args], env=env, capture_output=True, text=True,
                          check=False, timeout=300, **options)


def start(*args: str, env: dict) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-c", LAUNCH, *args], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def status(env: dict) -> dict:
    done = wmrlab("daemon", "status", "--json", env=env)
    return json.loads(done.stdout)


def served(env: dict) -> int:
    return status(env)["daemon"]["served"]


def until(condition, seconds: float = 20.0) -> bool:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.1)
    return False


def runtime_environment() -> dict:
    directory = tempfile.mkdtemp(prefix="wmrlab-d-", dir="/tmp")  # short: a socket path holds 107 bytes
    env = {k: v for k, v in os.environ.items() if k != "WMRLAB_NO_DAEMON"}
    return env | {"WMRLAB_RUNTIME_DIR": directory}


@pytest.fixture(scope="module")
def daemon():
    env = runtime_environment()
    started = wmrlab("daemon", "start", "--controller", "bsc_npid", "--idle-timeout", "900", env=env)
    assert started.returncode == 0, started.stderr
    pid = status(env)["daemon"]["pid"]
    yield env
    stopped = wmrlab("daemon", "stop", env=env)
    assert stopped.returncode == 0, stopped.stderr
    assert not alive(pid)
    assert not list(Path(env["WMRLAB_RUNTIME_DIR"]).glob("*.sock"))
    shutil.rmtree(env["WMRLAB_RUNTIME_DIR"])


def test_a_handed_off_command_prints_what_it_prints_in_its_own_process(daemon):
    before = served(daemon)
    here = wmrlab("simulate", SCENARIO, "--json", env=daemon | {"WMRLAB_NO_DAEMON": "1"})
    assert served(daemon) == before  # the variable keeps the command in its own process
    there = wmrlab("simulate", SCENARIO, "--json", env=daemon)
    assert served(daemon) == before + 1
    assert there.returncode == here.returncode == 0
    assert there.stdout == here.stdout
    assert json.loads(there.stdout)["metrics"]["itae"] > 0
    assert there.stderr == here.stderr


def test_a_usage_error_keeps_its_message_and_exit_status(daemon, tmp_path):
    before = served(daemon)
    missing = str(tmp_path / "missing.toml")
    here = wmrlab("tune", missing, env=daemon | {"WMRLAB_NO_DAEMON": "1"})
    there = wmrlab("tune", missing, env=daemon)
    assert served(daemon) == before + 1
    assert there.returncode == here.returncode == 2
    assert there.stderr == here.stderr and "missing.toml" in there.stderr
    assert there.stdout == here.stdout == ""


def test_files_are_written_in_the_commands_directory_with_its_umask(daemon, tmp_path):
    before = served(daemon)
    done = wmrlab("simulate", SCENARIO, "-o", "series.csv", env=daemon, cwd=tmp_path,
                  preexec_fn=lambda: os.umask(0o077))
    assert done.returncode == 0, done.stderr
    assert served(daemon) == before + 1
    written = tmp_path / "series.csv"
    assert written.stat().st_mode & 0o777 == 0o600
    assert written.read_text().splitlines()[0].startswith("t")


def _wait_for_progress(process: subprocess.Popen) -> None:
    line = process.stderr.readline()
    assert "generation" in line, line


def test_an_interrupted_command_ends_as_it_would_in_its_own_process(daemon, tmp_path):
    spec = tmp_path / "long.toml"
    spec.write_text(LONG_TUNING)
    endings = []
    for env in (daemon | {"WMRLAB_NO_DAEMON": "1"}, daemon):
        process = start("tune", str(spec), env=env)
        _wait_for_progress(process)
        process.send_signal(signal.SIGINT)
        _, stderr = process.communicate(timeout=60)
        endings.append((process.returncode, stderr))
    assert endings[0] == endings[1]
    assert endings[0][0] == 128 + signal.SIGINT  # as a shell reports an interrupted command
    assert until(lambda: status(daemon)["daemon"]["running"] == 0)


def test_a_child_that_dumps_core_is_reported_without_dumping_the_commands(daemon, tmp_path):
    spec = tmp_path / "long.toml"
    spec.write_text(LONG_TUNING)
    process = start("tune", str(spec), env=daemon)
    _wait_for_progress(process)
    process.send_signal(signal.SIGQUIT)  # forwarded; its default action dumps core
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 128 + signal.SIGQUIT
    assert stderr.rstrip().endswith("wmrlab: the command's process died of SIGQUIT")


def test_the_child_of_a_killed_command_is_ended(daemon, tmp_path):
    spec = tmp_path / "long.toml"
    spec.write_text(LONG_TUNING)
    process = start("tune", str(spec), env=daemon)
    _wait_for_progress(process)
    assert status(daemon)["daemon"]["running"] == 1
    process.kill()
    process.wait(timeout=30)
    assert until(lambda: status(daemon)["daemon"]["running"] == 0)


def test_the_child_of_a_killed_command_that_ignores_hangups_is_killed(daemon, tmp_path):
    spec = tmp_path / "long.toml"
    spec.write_text(LONG_TUNING)
    ignore_hangups = lambda: signal.signal(signal.SIGHUP, signal.SIG_IGN)  # noqa: E731  (as nohup starts it)
    process = subprocess.Popen([sys.executable, "-c", LAUNCH, "tune", str(spec)], env=daemon,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=ignore_hangups)
    _wait_for_progress(process)
    process.kill()
    process.wait(timeout=30)
    assert status(daemon)["daemon"]["running"] == 1  # SIGHUP is ignored: the grace period runs
    assert until(lambda: status(daemon)["daemon"]["running"] == 0, 30)


def test_a_daemon_killed_outright_takes_its_children_with_it(tmp_path):
    env = runtime_environment()
    assert wmrlab("daemon", "start", "--controller", "bsc_npid", env=env).returncode == 0
    pid = status(env)["daemon"]["pid"]
    spec = tmp_path / "long.toml"
    spec.write_text(LONG_TUNING)
    process = start("tune", str(spec), env=env)
    _wait_for_progress(process)
    [child] = children(pid)
    os.kill(pid, signal.SIGKILL)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 1
    assert "the wmrlab daemon went away while it ran this command" in stderr
    assert until(lambda: not alive(child))
    shutil.rmtree(env["WMRLAB_RUNTIME_DIR"])


def test_a_command_of_another_environment_runs_in_its_own_process(daemon):
    before = served(daemon)
    other = daemon | {"NUMBA_OPT": "2"}  # numba reads it at import: the daemon's state is not this environment's
    assert not status(other)["running"]
    assert status(other)["other_environments"][0]["pid"] == status(daemon)["daemon"]["pid"]
    done = wmrlab("simulate", SCENARIO, "--json", env=other)
    assert done.returncode == 0, done.stderr
    assert served(daemon) == before


def test_a_runtime_directory_others_may_enter_is_not_used(daemon):
    directory = Path(daemon["WMRLAB_RUNTIME_DIR"])
    before = served(daemon)
    directory.chmod(0o755)
    try:
        done = wmrlab("simulate", SCENARIO, "--json", env=daemon)
        refused = wmrlab("daemon", "status", env=daemon)
    finally:
        directory.chmod(0o700)
    assert done.returncode == 0, done.stderr
    assert served(daemon) == before
    assert refused.returncode == 2
    assert "WMRLAB_RUNTIME_DIR" in refused.stderr and "0700" in refused.stderr


def test_an_idle_daemon_stops_by_itself():
    env = runtime_environment()
    started = wmrlab("daemon", "start", "--controller", "bsc", "--idle-timeout", "1", env=env)
    assert started.returncode == 0, started.stderr
    pid = status(env)["daemon"]["pid"]
    assert until(lambda: not alive(pid), 30)
    assert not list(Path(env["WMRLAB_RUNTIME_DIR"]).glob("*.sock"))
    assert wmrlab("daemon", "status", env=env).returncode == 1
    shutil.rmtree(env["WMRLAB_RUNTIME_DIR"])


def test_a_daemon_in_the_foreground_serves_until_terminated():
    env = runtime_environment()
    process = subprocess.Popen([sys.executable, "-c", LAUNCH, "daemon", "run", "--controller", "bsc"], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert until(lambda: status(env)["running"], 120)
    before = served(env)
    done = wmrlab("simulate", "preset:thesis/linear-origin-bsc", "--json", env=env)
    assert done.returncode == 0, done.stderr
    assert served(env) == before + 1
    process.terminate()
    _, log = process.communicate(timeout=30)
    assert process.returncode == 0
    assert "serving on" in log and "stopped" in log
    assert not list(Path(env["WMRLAB_RUNTIME_DIR"]).iterdir())
    shutil.rmtree(env["WMRLAB_RUNTIME_DIR"])


@pytest.mark.parametrize("args, field", [(["--controller", "nope"], "--controller"),
                                         (["--idle-timeout", "-1"], "--idle-timeout")])
def test_start_refuses_bad_options_naming_them(args, field):
    env = runtime_environment()
    done = wmrlab("daemon", "start", *args, env=env)
    assert done.returncode == 2
    assert field in done.stderr
    assert not list(Path(env["WMRLAB_RUNTIME_DIR"]).iterdir())
    shutil.rmtree(env["WMRLAB_RUNTIME_DIR"])
