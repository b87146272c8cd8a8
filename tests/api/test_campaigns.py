"""/api/campaigns: submit, follow, read summary and samples, open a sample as a run, download tables."""

from __future__ import annotations

import csv
import io
import json

import pytest

from tests.api.conftest import wait_job
from wmrlab.campaigns import CampaignSpec, run_campaign

SWEEP = {
    "name": "API sweep", "base": {"duration": 1.0}, "samples": 4, "seed": 8,
    "vary": {"disturbance": {"amplitude": {"linspace": [0, 12, 3]}}, "plant": {"mass": {"within_percent": 10}}},
    "band": {"relative": 1.02},
}


@pytest.fixture(scope="module")
def finished(client):
    response = client.post("/api/campaigns", json={"spec": SWEEP, "tags": ["api"]})
    assert response.status_code == 202, response.text
    body = response.json()
    assert response.headers["location"] == f"/api/campaigns/{body['campaign_id']}"
    job = wait_job(client, body["job"]["id"])
    assert job["status"] == "succeeded", job
    return body["campaign_id"], job


def test_the_stored_campaign_is_the_campaign_run_directly(client, finished):
    campaign_id, job = finished
    body = client.get(f"/api/campaigns/{campaign_id}").json()
    assert (body["status"], body["done"], body["total"], body["job_id"]) == ("succeeded", 36, 36, job["id"])
    assert body["labels"] == ["BSC", "BSC+PID", "BSC+NPID"]
    direct = run_campaign(CampaignSpec.parse(SWEEP))
    assert body["summary"] == json.loads(json.dumps(direct.summary()))
    assert len(body["samples"]) == 12
    row = body["samples"][5]
    assert row["parameters"] == direct.arrays.sample_parameters(5)
    assert [m["itae"] for m in row["metrics"]] == [direct.arrays.sample_metrics(s, 5)["itae"] for s in range(3)]
    assert client.get(f"/api/campaigns/{campaign_id}", params={"samples": "false"}).json()["samples"] is None


def test_another_metric_is_summarised_from_the_stored_rows(client, finished):
    campaign_id, _ = finished
    body = client.get(f"/api/campaigns/{campaign_id}", params={"metric": "peak_torque", "samples": "false"}).json()
    direct = run_campaign(CampaignSpec.parse(SWEEP)).summary("peak_torque")
    assert body["summary"] == json.loads(json.dumps(direct))
    bad = client.get(f"/api/campaigns/{campaign_id}", params={"metric": "speed"})
    assert bad.status_code == 422 and bad.json()["detail"][0]["field"] == "metric"


def test_samples_page_and_the_job_lists_its_campaign(client, finished):
    campaign_id, job = finished
    page = client.get(f"/api/campaigns/{campaign_id}/samples", params={"limit": 5, "offset": 10}).json()
    assert page["total"] == 12 and [r["sample"] for r in page["items"]] == [10, 11]
    listed = client.get("/api/campaigns", params={"job": job["id"]}).json()
    assert [c["id"] for c in listed["items"]] == [campaign_id]
    assert campaign_id in [c["id"] for c in client.get("/api/campaigns").json()["items"]]


def test_a_worst_case_opens_as_a_full_run_with_the_same_metrics(client, finished):
    campaign_id, _ = finished
    summary = client.get(f"/api/campaigns/{campaign_id}", params={"samples": "false"}).json()["summary"]
    worst = summary["controllers"][2]["worst"][0]
    response = client.post(f"/api/campaigns/{campaign_id}/samples/{worst['sample']}/runs", json={"slots": [2]})
    assert response.status_code == 202, response.text
    job = wait_job(client, response.json()["id"])
    (run_id,) = job["run_ids"]
    run = client.get(f"/api/runs/{run_id}").json()
    assert run["metrics"]["rms_epose"] == pytest.approx(worst["value"], rel=1e-12)
    assert run["controller"] == "bsc_npid" and f"campaign-{campaign_id}" in run["tags"]
    again = client.post(f"/api/campaigns/{campaign_id}/samples/{worst['sample']}/runs", json={"slots": [2]}).json()
    assert again["status"] == "succeeded" and again["run_ids"] == [run_id]  # stored already
    scenario = client.get(f"/api/campaigns/{campaign_id}/samples/{worst['sample']}/scenario",
                          params={"slot": 2}).json()
    assert scenario["plant"]["mass"] == worst["parameters"]["plant.mass"]
    bad = client.post(f"/api/campaigns/{campaign_id}/samples/{worst['sample']}/runs", json={"slots": [7]})
    assert bad.status_code == 422 and bad.json()["detail"][0]["field"] == "slots"
    assert client.post(f"/api/campaigns/{campaign_id}/samples/99/runs", json={}).status_code == 404


def test_tables_download_as_csv_and_latex(client, finished):
    campaign_id, _ = finished
    response = client.get(f"/api/campaigns/{campaign_id}/export", params={"table": "summary", "precision": 6})
    assert response.status_code == 200 and response.headers["content-type"].startswith("text/csv")
    assert "attachment" in response.headers["content-disposition"]
    rows = list(csv.DictReader(io.StringIO(response.text)))
    summary = client.get(f"/api/campaigns/{campaign_id}", params={"samples": "false"}).json()["summary"]
    assert float(rows[1]["mean e_pose (m)"]) == pytest.approx(
        summary["controllers"][1]["statistics"]["rms_epose"]["mean"], abs=5e-7)
    latex = client.get(f"/api/campaigns/{campaign_id}/export", params={"table": "band", "format": "latex"})
    assert latex.status_code == 200 and r"\begin{tabular}" in latex.text
    samples = client.get(f"/api/campaigns/{campaign_id}/export", params={"table": "samples"})
    assert len(list(csv.DictReader(io.StringIO(samples.text)))) == 36


def test_bad_specs_are_422_naming_the_field_and_queue_nothing(client):
    before = client.get("/api/jobs").json()["total"]
    response = client.post("/api/campaigns", json={"spec": {**SWEEP, "vary": {"plant": {"mass": {"uniform": [-1, 5]}}}}})
    assert response.status_code == 422
    (error,) = response.json()["detail"]
    assert error["field"] == "spec.vary.plant.mass.uniform" and "0 < plant.mass" in error["message"]
    response = client.post("/api/campaigns", json={"spec": {**SWEEP, "base": "../etc/passwd"}})
    assert response.status_code == 422 and response.json()["detail"][0]["field"] == "spec.base"
    response = client.post("/api/campaigns", json={"spec": SWEEP, "extra": 1})
    assert response.status_code == 422 and response.json()["detail"][0]["field"] == "extra"
    assert client.get("/api/jobs").json()["total"] == before
    assert client.get("/api/campaigns/999999").status_code == 404


def test_an_idempotency_key_returns_the_same_campaign(client):
    body = {"spec": {**SWEEP, "name": "idem"}}
    first = client.post("/api/campaigns", json=body, headers={"Idempotency-Key": "camp-1"})
    second = client.post("/api/campaigns", json=body, headers={"Idempotency-Key": "camp-1"})
    assert first.json()["campaign_id"] == second.json()["campaign_id"]
    assert second.headers.get("idempotent-replayed") == "true"
    wait_job(client, first.json()["job"]["id"])


def test_a_running_campaign_reports_progress_events_and_can_be_cancelled(client):
    spec = {**SWEEP, "base": {"duration": 20.0}, "samples": 300, "band": None}
    body = client.post("/api/campaigns", json={"spec": {k: v for k, v in spec.items() if v is not None}}).json()
    job_id = body["job"]["id"]
    wait_job(client, job_id, until=lambda job: job["progress"] > 0)
    early = client.get(f"/api/campaigns/{body['campaign_id']}/export")
    assert early.status_code == 409
    assert client.post(f"/api/jobs/{job_id}/cancel").status_code == 202
    job = wait_job(client, job_id)
    assert job["status"] == "cancelled"
    with client.stream("GET", f"/api/jobs/{job_id}/events") as stream:
        text = "".join(stream.iter_text())
    assert "event: progress" in text and '"campaign_id"' in text and "event: end" in text
    campaign = client.get(f"/api/campaigns/{body['campaign_id']}").json()
    assert campaign["status"] == "cancelled" and campaign["samples"] == []


def test_campaign_jobs_list_by_kind_with_their_controllers(client, finished):
    _, job = finished
    listed = client.get("/api/jobs", params={"kind": "campaign", "limit": 500}).json()["items"]
    mine = next(j for j in listed if j["id"] == job["id"])
    assert mine["kind"] == "campaign" and mine["controllers"] == ["bsc", "bsc_pid", "bsc_npid"]


def test_the_presets_are_served_resolved_and_submit_as_they_are(client):
    presets = {p["key"]: p for p in client.get("/api/campaigns/presets").json()}
    assert {"disturbance-linear", "disturbance-eight", "monte-carlo-linear"} <= set(presets)
    mc = presets["monte-carlo-linear"]
    assert (mc["samples"], mc["simulations"], mc["tunable"]) == (1000, 3000, False)
    assert presets["robust-npid-linear"]["tunable"]
    sweep = presets["disturbance-linear"]
    assert sweep["spec"]["base"]["trajectory"]["type"] == "linear" and sweep["simulations"] == 75
    response = client.post("/api/campaigns", json={"spec": {**sweep["spec"], "base": {**sweep["spec"]["base"],
                                                                                      "duration": 0.5}}})
    assert response.status_code == 202, response.text
    wait_job(client, response.json()["job"]["id"])


def test_campaign_csv_downloads_neutralise_labels_a_spreadsheet_would_evaluate(client):
    labels = ["=1+2", "@SUM(A1)", "-cmd"]
    spec = {"base": {"duration": 0.2}, "samples": 2, "seed": 3, "name": "+name",
            "vary": {"disturbance": {"amplitude": {"uniform": [-4, -1]}}},
            "controllers": [{"controller": "bsc", "label": label} for label in labels]}
    response = client.post("/api/campaigns", json={"spec": spec})
    assert response.status_code == 202, response.text
    assert wait_job(client, response.json()["job"]["id"])["status"] == "succeeded"
    campaign_id = response.json()["campaign_id"]
    for table in ("summary", "samples"):
        text = client.get(f"/api/campaigns/{campaign_id}/export", params={"table": table}).text
        rows = list(csv.reader(io.StringIO(text, newline="")))
        cells = [cell for row in rows[1:] for cell in row if cell]
        assert {"'" + label for label in labels} <= set(cells)
        for cell in cells:
            try:
                float(cell)  # numbers stay numbers: the sampled amplitudes are negative
            except ValueError:
                assert cell[0] not in "=+-@\t\r", cell
        if table == "samples":
            assert any(cell.startswith("-") and float(cell) < 0 for cell in cells if cell[1:2].isdigit())


def test_a_campaign_on_the_machine_summarises_its_realism_metrics(client, finished):
    machine = {"name": "API machine", "base": {"duration": 0.5, "robot": "thesis", "actuator": {"type": "dc_motor"},
                                               "control": {"rate": 100.0},
                                               "trajectory": {"type": "linear", "vx": 0.3, "vy": 0.4}},
               "controllers": [{"controller": "bsc_npid"}], "vary": {"control": {"rate": {"values": [50.0, 200.0]}}}}
    body = client.post("/api/campaigns", json={"spec": machine}).json()
    assert wait_job(client, body["job"]["id"])["status"] == "succeeded"
    direct = run_campaign(CampaignSpec.parse(machine))
    read = client.get(f"/api/campaigns/{body['campaign_id']}", params={"metric": "peak_current"}).json()
    assert read["summary"] == direct.summary("peak_current")
    assert read["summary"]["controllers"][0]["statistics"]["electrical_energy"] is not None
    thesis_only = client.get(f"/api/campaigns/{finished[0]}", params={"metric": "peak_current"})
    assert thesis_only.status_code == 422 and "rms_epose" in thesis_only.json()["detail"][0]["message"]
