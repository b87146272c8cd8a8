"""A real `wmrlab serve` (or `wmrlab worker`) process on a temporary SQLite file, for reliability tests."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import httpx

from tests.processes import children

FAST_LEASES = {"WMRLAB_LEASE_SECONDS": "3", "WMRLAB_HEARTBEAT_SECONDS": "0.3", "WMRLAB_POLL_SECONDS": "0.1"}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _environment(db_url: str, extra: dict[str, str]) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("WMRLAB_")}
    return {**env, "WMRLAB_DATABASE_URL": db_url, **FAST_LEASES, **extra}


class LiveProcess:
    """A wmrlab sub-command in its own process group (so a hard stop takes its pool processes too)."""

    def __init__(self, args: list[str], db_url: str, log: Path, env: dict[str, str] | None = None):
        self.log_path = log
        self._log = open(log, "ab")
        self.process = subprocess.Popen([sys.executable, "-c", "from wmrlab.cli.main import main; main()", *args],
                                        env=_environment(db_url, env or {}), stdout=self._log,
                                        stderr=subprocess.STDOUT, start_new_session=True)

    def kill_hard(self) -> None:
        """SIGKILL the whole process group: the server and every pool process, no shutdown at all."""
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.process.wait(timeout=10)

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.kill_hard()
        try:  # pool processes left behind by a crash
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self._log.close()

    def log(self) -> str:
        return self.log_path.read_text(errors="replace")

    def pool_pids(self) -> list[int]:
        """The pool's worker processes: children of the forkserver, itself a child of this process."""
        pids = []
        for child in children(self.process.pid):
            if b"forkserver" in Path(f"/proc/{child}/cmdline").read_bytes():
                pids.extend(children(child))
        return pids


class LiveServer(LiveProcess):
    """`wmrlab serve` on a free loopback port; with `auth="off"` (the default here) every request is admin, with
    None it starts as `wmrlab serve` does by default (a token or a session needed: tests of authentication)."""

    def __init__(self, db_url: str, log: Path, workers: int = 2, env: dict[str, str] | None = None,
                 auth: str | None = "off"):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        access = ["--auth", auth] if auth else []
        super().__init__(["serve", "--port", str(self.port), "--workers", str(workers), *access], db_url, log, env)
        self.wait_ready()

    def wait_ready(self, timeout: float = 60.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise AssertionError(f"server exited with {self.process.returncode}:\n{self.log()}")
            try:
                if httpx.get(f"{self.url}/api/health", timeout=1).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            time.sleep(0.1)
        raise AssertionError(f"server not ready after {timeout} s:\n{self.log()}")

    def client(self) -> httpx.Client:
        return httpx.Client(base_url=self.url, timeout=30)


def wait_all(client: httpx.Client, job_ids: list[int], timeout: float = 120.0) -> list[dict]:
    deadline = time.monotonic() + timeout
    pending = set(job_ids)
    jobs: dict[int, dict] = {}
    while pending and time.monotonic() < deadline:
        for job_id in sorted(pending):
            job = client.get(f"/api/jobs/{job_id}").json()
            if job["status"] in ("succeeded", "failed", "cancelled"):
                jobs[job_id] = job
                pending.discard(job_id)
        time.sleep(0.1)
    assert not pending, f"jobs still unfinished after {timeout} s: {sorted(pending)}"
    return [jobs[i] for i in job_ids]


@contextmanager
def serve_in_thread(app) -> Iterator[str]:
    """An ASGI app on a free loopback port in a daemon thread, for clients that speak real HTTP; its URL."""
    import uvicorn

    service = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=free_port(), log_level="warning"))
    thread = threading.Thread(target=service.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not service.started and time.monotonic() < deadline:
        time.sleep(0.05)
    assert service.started
    try:
        yield f"http://127.0.0.1:{service.config.port}"
    finally:
        service.should_exit = True
        thread.join(timeout=30)
