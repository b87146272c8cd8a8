"""SIGTERM or Ctrl-C stops `wmrlab serve` and `wmrlab worker` within seconds in every state (idle, warming the
loops, a job compiling its loop, jobs running, an event stream open): running jobs go back to the queue with
no attempt charged, and no process of theirs is left behind."""

from __future__ import annotations

import os
import signal
import threading
import time
from pathlib import Path

import httpx
import pytest

from tests.api.live import LiveProcess, LiveServer
from tests.databases import fresh_database
from wmrlab.db import Database
from wmrlab.db.repositories import JobStore

# a tuning that runs for minutes: it is still running when the signal comes
LONG_TUNING = {"controller": "bsc", "population": 20, "generations": 5000, "seed": 3, "scenario": {"duration": 2.0}}
SIMULATION = {"kind": "simulate", "scenario": {"controller": "bsc_npid", "duration": 2.0}}
STOP_BOUND = 10.0  # seconds: the target is 5; today's failure (joining pool processes that compile) was minutes


def session_members(sid: int) -> list[int]:
    """Every live process of session `sid` (LiveProcess starts its command as a session leader)."""
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except (FileNotFoundError, ProcessLookupError):
            continue
        if fields[0] not in ("Z", "X") and int(fields[3]) == sid:
            out.append(int(entry.name))
    return out


def has_warmer(process: LiveProcess) -> bool:
    """Whether the background warmer (a spawned interpreter) runs beside the pool."""
    for pid in session_members(process.process.pid):
        try:
            if b"spawn_main" in Path(f"/proc/{pid}/cmdline").read_bytes():
                return True
        except FileNotFoundError:
            pass
    return False


def wait_for(condition, what: str, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, f"never {what}"
        time.sleep(0.05)


class EventStream(threading.Thread):
    """A job's event stream held open in a thread; the names of the events it received."""

    def __init__(self, url: str):
        super().__init__(daemon=True)
        self.url, self.events = url, []

    def run(self) -> None:
        try:
            with httpx.stream("GET", self.url, timeout=httpx.Timeout(30, read=None)) as answer:
                for line in answer.iter_lines():
                    if line.startswith("event:"):
                        self.events.append(line.partition(":")[2].strip())
        except httpx.HTTPError:
            pass  # the server went away


CASES = [  # (the command stopped, its state, the signal)
    ("serve", "idle", "SIGINT"),
    ("serve", "warming", "SIGTERM"),
    ("serve", "compiling", "SIGINT"),
    ("serve", "running", "SIGTERM"),
    ("worker", "warming", "SIGINT"),
    ("worker", "compiling", "SIGTERM"),
    ("worker", "running", "SIGINT"),
]


@pytest.mark.parametrize(("command", "state", "signal_name"), CASES, ids=["-".join(c) for c in CASES])
def test_a_signal_stops_it_within_seconds_and_hands_running_jobs_back(tmp_path, command, state, signal_name):
    cold = state in ("warming", "compiling")
    env = {"WMRLAB_KERNEL_DIR": str(tmp_path / "kernels"), "NUMBA_CACHE_DIR": str(tmp_path / "numba")} if cold else {}
    with fresh_database("sqlite", tmp_path) as db_url:
        api = LiveServer(db_url, tmp_path / "server.log", workers=1 if command == "serve" else 0, env=env)
        stopped = api
        if command == "worker":
            stopped = LiveProcess(["worker", "--workers", "1"], db_url, tmp_path / "worker.log", env)
            wait_for(lambda: "worker " in stopped.log(), "ready")
        try:
            if command == "serve":  # the first serve on a machine says that its first run compiles
                assert ("first run on this machine" in api.log()) == cold
            job_id, stream = _bring_into(state, api, stopped)
            sid = stopped.process.pid
            started = time.monotonic()
            if signal_name == "SIGINT":  # Ctrl-C: the terminal signals the whole foreground process group
                os.killpg(sid, signal.SIGINT)
            else:
                stopped.process.send_signal(signal.SIGTERM)
            stopped.process.wait(timeout=60)
            took = time.monotonic() - started
            print(f"{command} stopped by {signal_name} when {state} in {took:.2f} s")
            assert took < STOP_BOUND, f"{command} took {took:.1f} s to stop when {state}:\n{stopped.log()}"
            left = []
            for _ in range(60):  # the pool's processes go with their parent; allow for the kernel's reaping
                left = session_members(sid)
                if not left:
                    break
                time.sleep(0.05)
            assert left == [], f"left behind: {[Path(f'/proc/{p}/cmdline').read_bytes() for p in left]}"
            if job_id is not None:
                job = JobStore(Database(db_url)).get(job_id)
                assert (job.status, job.attempts) == ("queued", 0), (job.status, job.attempts, job.error)
            if stream is not None and command == "serve":
                stream.join(timeout=5)
                assert not stream.is_alive(), "the event stream is still open"
            if state == "compiling":
                assert "compiling" in stream.events
        finally:
            stopped.stop()
            api.stop()


def _bring_into(state: str, api: LiveServer, stopped: LiveProcess) -> tuple[int | None, EventStream | None]:
    """Put the stopped process in `state`; (the job it runs, an event stream open on it) when it runs one."""
    if state == "idle":
        wait_for(lambda: not has_warmer(stopped), "done warming (the cache is warm)")
        return None, None
    if state == "warming":
        wait_for(lambda: has_warmer(stopped), "warming")
        return None, None
    with api.client() as client:
        body = SIMULATION if state == "compiling" else {"kind": "tune", "spec": LONG_TUNING}
        job_id = client.post("/api/jobs", json=body).json()["id"]
        stream = EventStream(f"{api.url}/api/jobs/{job_id}/events")
        stream.start()
        if state == "compiling":
            def compiling() -> bool:
                job = client.get(f"/api/jobs/{job_id}").json()
                return job["compiling"] is not None and "BSC+NPID loop" in job["compiling"]["message"]
            wait_for(compiling, "said that it compiles")
            wait_for(lambda: "compiling" in stream.events, "streamed that it compiles", timeout=10)
        else:
            wait_for(lambda: client.get(f"/api/jobs/{job_id}").json()["progress"] > 0, "running")
    return job_id, stream
