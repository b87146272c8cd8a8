"""Many runs at once: POST /api/runs/tags and DELETE /api/runs, all or nothing, with GET /api/runs/deletion
saying beforehand what goes and what stays."""

from __future__ import annotations

from tests.api.conftest import run_job

SCENARIO = {"duration": 0.5, "trajectory": {"type": "linear"}}


def simulate(client, name: str, controllers=("bsc", "bsc_pid", "bsc_npid"), tags=()) -> dict:
    return run_job(client, {"kind": "simulate", "scenario": {**SCENARIO, "name": name}, "controllers": list(controllers),
                            "tags": list(tags), "force": True})


def tags_of(client, run_id: int) -> list[str]:
    return client.get(f"/api/runs/{run_id}").json()["tags"]


def test_bulk_tags_add_after_each_runs_own_and_remove(client):
    first, second, third = simulate(client, "bulk tags", tags=["own"])["run_ids"]
    answer = client.post("/api/runs/tags", json={"ids": [first, second], "add": ["paper", "own", "fig-3"]})
    assert answer.status_code == 200 and answer.json() == {"runs": 2, "changed": 2}
    assert tags_of(client, first) == tags_of(client, second) == ["own", "paper", "fig-3"]
    assert tags_of(client, third) == ["own"]
    again = client.post("/api/runs/tags", json={"ids": [first, second], "add": ["paper"]}).json()
    assert again == {"runs": 2, "changed": 0}
    removed = client.post("/api/runs/tags", json={"ids": [first, third], "remove": ["own"], "add": ["late"]}).json()
    assert removed == {"runs": 2, "changed": 2}
    assert tags_of(client, first) == ["paper", "fig-3", "late"] and tags_of(client, third) == ["late"]
    listed = client.get("/api/runs", params={"tag": "paper"}).json()
    assert sorted(r["id"] for r in listed["items"]) == [first, second]


def test_bulk_tags_change_nothing_when_one_run_is_missing_or_the_body_is_wrong(client):
    (run,) = simulate(client, "bulk tags refused", ["bsc"], tags=["before"])["run_ids"]
    missing = client.post("/api/runs/tags", json={"ids": [run, 999999], "add": ["after"]})
    assert missing.status_code == 404
    assert missing.json()["detail"][0]["field"] == "ids" and "999999" in missing.json()["detail"][0]["message"]
    assert tags_of(client, run) == ["before"]
    nothing = client.post("/api/runs/tags", json={"ids": [run]})
    assert nothing.status_code == 422 and "add or remove" in nothing.json()["detail"][0]["message"]
    too_long = client.post("/api/runs/tags", json={"ids": [run], "add": ["x" * 65]})
    assert too_long.status_code == 422 and too_long.json()["detail"][0]["field"].startswith("add")
    many = [f"t{i}" for i in range(20)]
    crowded = client.post("/api/runs/tags", json={"ids": [run], "add": many})
    assert crowded.status_code == 409 and "21 tags" in crowded.json()["detail"][0]["message"]
    assert tags_of(client, run) == ["before"]


def test_bulk_delete_says_what_it_removes_then_removes_it_from_every_listing(client):
    job = simulate(client, "bulk delete")
    doomed, kept = job["run_ids"][:2], job["run_ids"][2]
    ids = ",".join(map(str, doomed))
    plan = client.get("/api/runs/deletion", params={"ids": ids})
    assert plan.status_code == 200, plan.text
    body = plan.json()
    assert {p["what"]: (p["count"], p["ids"]) for p in body["removes"]} == {
        "runs": (2, doomed), "time series": (2, [])}
    assert {p["what"]: p["ids"] for p in body["keeps"]} == {"jobs": [job["id"]]}
    assert body["summary"].startswith(f"Deletes runs {doomed[0]}, {doomed[1]}: 2 runs, 2 time series. Keeps 1 job.")
    assert client.get(f"/api/runs/{doomed[0]}").status_code == 200  # the preview deleted nothing

    deleted = client.delete("/api/runs", params={"ids": ids})
    assert deleted.status_code == 200 and deleted.json()["removes"] == body["removes"]
    for run_id in doomed:
        assert client.get(f"/api/runs/{run_id}").status_code == 404
        assert client.get(f"/api/runs/{run_id}/timeseries").status_code == 404
    assert [r["id"] for r in client.get("/api/runs", params={"job": job["id"]}).json()["items"]] == [kept]
    assert client.get("/api/compare", params={"runs": f"{doomed[0]},{kept}"}).status_code == 404
    assert client.get(f"/api/jobs/{job['id']}").status_code == 200  # the job is kept


def test_bulk_delete_is_all_or_nothing(client):
    runs = simulate(client, "bulk delete refused", ["bsc", "bsc_pid"])["run_ids"]
    refused = client.delete("/api/runs", params={"ids": f"{runs[0]},999999,{runs[1]}"})
    assert refused.status_code == 404 and refused.json()["detail"][0]["field"] == "ids"
    assert all(client.get(f"/api/runs/{r}").status_code == 200 for r in runs)
    huge = client.get("/api/runs/deletion", params={"ids": "9" * 5000})  # more digits than int() converts
    assert huge.status_code == 422 and huge.json()["detail"][0]["field"] == "ids"
    bad = client.delete("/api/runs", params={"ids": "1,x"})
    assert bad.status_code == 422 and bad.json()["detail"][0] == {
        "field": "ids", "value": "1,x", "message": "allowed: 1 to 1000 run ids separated by commas"}
