"""?full=true and the CSV/JSON downloads of a run's series are streamed: the same content as the answers
built whole (the dashboard's JSON, `wmrlab export timeseries`), for a run longer than one streamed block."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from fastapi.testclient import TestClient

from tests.api.conftest import api_settings
from wmrlab.api import create_app
from wmrlab.core import simulate
from wmrlab.db import Database
from wmrlab.db import series as codec
from wmrlab.db.repositories import RunStore
from wmrlab.jobs.tasks.runs import new_run
from wmrlab.reports.exports import export_timeseries
from wmrlab.db.selection import stored_run
from wmrlab.reports.run_series import run_series
from wmrlab.reports.timeseries import BLOCK_SAMPLES
from wmrlab.scenario import ScenarioSpec


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    """A run of 70 s (70,001 samples: two blocks) with a non-finite value in it, and the service over it."""
    url = f"sqlite:///{tmp_path_factory.mktemp('streaming') / 'wmrlab.sqlite'}"
    spec = ScenarioSpec.parse({"controller": "bsc", "duration": 70.0,
                               "disturbance": {"amplitude": 0.5, "frequency": 2.0}})
    result = simulate(spec.to_setup())
    values = result.series.copy()
    values[BLOCK_SAMPLES + 3, 4] = np.nan
    with TestClient(create_app(api_settings(url, workers=0))) as client:
        run = dataclasses.replace(new_run(0, spec, result, job_id=None, attempt=None, labels={}),
                                  series=codec.pack(values))
        db = Database(url)
        store = RunStore(db)
        with db.write() as session:
            run_id = store.add(session, None, run)
        yield client, db, run_id, values
        db.dispose()


def test_full_series_streams_the_same_values_as_the_answer_built_whole(stored):
    client, _, run_id, values = stored
    assert values.shape[0] > BLOCK_SAMPLES
    streamed = client.get(f"/api/runs/{run_id}/timeseries", params={"full": "true"})
    whole = client.get(f"/api/runs/{run_id}/timeseries", params={"max_points": 1_000_000})
    assert streamed.status_code == whole.status_code == 200
    assert "content-length" not in streamed.headers  # streamed, not built first
    assert streamed.content == whole.content
    assert len(json.loads(streamed.content)["t"]) == values.shape[0]
    some = client.get(f"/api/runs/{run_id}/timeseries", params={"full": "true", "channels": "tau_d,x,e_pose"})
    assert list(some.json()) == ["t", "tau_d", "x", "e_pose"]
    assert some.json() == {k: whole.json()[k] for k in ("t", "tau_d", "x", "e_pose")}


@pytest.mark.parametrize("params", [{"format": "csv"}, {"format": "json", "channels": "e_theta,tau_d"},
                                    {"format": "csv", "channels": "x,e_pose,tau_d", "precision": 3}])
def test_downloads_stream_the_bytes_of_wmrlab_export(stored, params):
    client, db, run_id, _ = stored
    expected = export_timeseries(run_series(stored_run(db, run_id)), fmt=params["format"], channels=params.get("channels"),
                                 precision=params.get("precision"))
    for url in (f"/api/runs/{run_id}/timeseries", f"/api/export/timeseries/{run_id}"):
        response = client.get(url, params=params)
        assert response.status_code == 200, response.text
        assert response.content == expected.content
        assert response.headers["content-type"] == expected.media_type
        assert response.headers["content-disposition"] == f'attachment; filename="{expected.filename}"'


def test_bad_channels_are_refused_before_the_stream_starts(stored):
    client, _, run_id, _ = stored
    for params in ({"full": "true", "channels": "x,nope"}, {"format": "csv", "channels": "nope"}):
        response = client.get(f"/api/runs/{run_id}/timeseries", params=params)
        assert response.status_code == 422
        assert response.json()["detail"][0]["field"] == "channels"
    assert client.get("/api/runs/999/timeseries", params={"full": "true"}).status_code == 404
