"""Fixtures shared by the test areas: a Dask LocalCluster with real worker processes (one per session)."""

from __future__ import annotations

import os

import pytest

# Services the tests build without naming `auth` (Settings(), a subprocess inheriting this environment) run with
# authentication off; the tests of tokens and sessions ask for `auth="required"` (tests/api/test_access.py).
os.environ.setdefault("WMRLAB_AUTH", "off")

from tests.cluster import start_cluster, wait_for_workers


@pytest.fixture(scope="session", autouse=True)
def compiled_loops():
    """Every controller's compiled loop, compiled once into the shared cache (or loaded from it) before any
    pool process starts or a job's timeout runs: each process then loads them in about a second."""
    from wmrlab.core.specialise import warm_kernels

    warm_kernels()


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
