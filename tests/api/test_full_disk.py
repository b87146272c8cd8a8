"""A real server whose SQLite file sits on a disk that fills up: submissions get their 503 and /api/health says
"degraded", and "ok" again once there is room. (A read-only database: tests/api/test_unwritable_database.py.)
The disk is a small tmpfs, so the test needs the right to mount one (root, as in CI)."""

from __future__ import annotations

import subprocess
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

from tests.api.live import LiveServer
from tests.databases import _migrate

SIMULATION = {"kind": "simulate", "scenario": {"controller": "bsc", "duration": 0.1}}


@contextmanager
def small_disk(mount_point: Path) -> Iterator[Path]:
    mount_point.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=8m", "tmpfs", str(mount_point)],
                             capture_output=True, text=True)
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {mounted.stderr.strip()}")
    try:
        yield mount_point
    finally:
        subprocess.run(["umount", "-l", str(mount_point)], check=True)


@pytest.fixture
def served_from_small_disk(tmp_path) -> Iterator[tuple[LiveServer, Path]]:
    with small_disk(tmp_path / "disk") as disk:
        url = f"sqlite:///{disk / 'wmrlab.sqlite'}"
        _migrate(url)
        server = LiveServer(url, tmp_path / "server.log", workers=0)
        try:
            yield server, disk
        finally:
            server.stop()


def _fill(disk: Path) -> None:
    subprocess.run(["dd", "if=/dev/zero", f"of={disk / 'filler'}", "bs=64k"], capture_output=True)


def test_a_full_disk_makes_health_degraded_while_submissions_get_503(served_from_small_disk):
    server, disk = served_from_small_disk
    with server.client() as client:
        assert client.post("/api/jobs", json=SIMULATION).status_code == 202
        assert client.get("/api/health").json()["status"] == "ok"
        _fill(disk)
        submitted = client.post("/api/jobs", json=SIMULATION)
        assert submitted.status_code == 503 and submitted.json()["detail"][0]["field"] == "database"
        health = client.get("/api/health")
        assert health.status_code == 503 and health.json()["status"] == "degraded"
        assert "full" in health.json()["database_error"]  # this server runs with auth off: the full answer
        (disk / "filler").unlink()
        assert client.get("/api/health").json()["status"] == "ok"
        assert client.post("/api/jobs", json=SIMULATION).status_code == 202

