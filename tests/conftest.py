"""Fixtures shared by the test areas: a Dask LocalCluster with real worker processes (one per session), and how a
run is shared out among pytest-xdist workers (`make test` runs `-n auto --dist loadgroup`): the compiled loops
are warmed once before the workers start, and each test file is one unit of work unless its tests name a group.
"""

from __future__ import annotations

import os
import sys

import pytest

# Services the tests build without naming `auth` (Settings(), a subprocess inheriting this environment) run with
# authentication off; the tests of tokens and sessions ask for `auth="required"` (tests/api/test_access.py).
os.environ.setdefault("WMRLAB_AUTH", "off")

from tests.cluster import start_cluster, wait_for_workers
from tests.kernel_cache import warm_in_processes, warmed_controllers


def pytest_sessionstart(session):
    """On the controller of an xdist run, before xdist's own hook (trylast) starts the workers: every
    controller's loops compiled into the shared cache once, in as many processes as there are workers."""
    config = session.config
    workers = getattr(config.option, "numprocesses", None)
    if hasattr(config, "workerinput") or not workers or config.option.collectonly:
        return
    seconds, failures = warm_in_processes(workers)
    for line in failures:
        print(f"tests: {line}", file=sys.stderr)
    reporter = config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None:
        reporter.write_line(f"compiled loops warmed in {seconds:.1f} s before {workers} workers start")


def pytest_collection_modifyitems(config, items):
    """Under `--dist loadgroup`, each test file is one unit (its module fixtures are set up once, on one worker),
    except tests marked `xdist_group(NAME)`, which run on one worker with every other test of that group:
    tests of different files that must not overlap (e.g. both watch the same directory)."""
    if not config.pluginmanager.hasplugin("xdist"):
        return
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::", 1)[0]))


@pytest.fixture(scope="session", autouse=True)
def compiled_loops():
    """Every controller's compiled loop, compiled once into the shared cache (or loaded from it) before any
    pool process starts or a job's timeout runs: each process then loads them in about a second."""
    from wmrlab.core.specialise import warm_kernels

    warm_kernels(warmed_controllers())


@pytest.fixture(scope="session")
def dask_cluster():
    cluster = start_cluster()
    yield cluster
    cluster.close(timeout=30)


@pytest.fixture
def cluster(dask_cluster):
    """The session's cluster with all its workers back (a test may have killed one)."""
    wait_for_workers(dask_cluster)
    return dask_cluster
