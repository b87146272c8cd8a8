"""The API's job, run, tuning and campaign models take their stored fields from the record types (one
declaration per field, `api.schemas.records.record_fields`), and no class name of the API's schemas, the
reports or the records names a second class of the storage layer or of each other."""

from __future__ import annotations

import ast
import dataclasses
from datetime import datetime
from pathlib import Path
from typing import get_type_hints

import pytest

import wmrlab
from wmrlab.api.schemas.benchmarks import BenchmarkBrief, BenchmarkPublic
from wmrlab.api.schemas.campaigns import CampaignBrief, CampaignPublic
from wmrlab.api.schemas.jobs import JobDetail, JobPublic
from wmrlab.api.schemas.records import record_fields
from wmrlab.api.schemas.runs import RunSummary
from wmrlab.api.schemas.tunings import TuningPublic
from wmrlab.db.job_states import JobKind, JobStatus
from wmrlab.db.records import JobRecord, RunRecord, TuningRecord
from wmrlab.db.repositories.benchmarks import BenchmarkRecord
from wmrlab.records.campaigns import CampaignRecord

PACKAGE = Path(wmrlab.__file__).resolve().parent


@pytest.mark.parametrize("model, record, served_otherwise", [
    (JobPublic, JobRecord, {"kind", "status"}),  # the enums as their text
    (RunSummary, RunRecord, set()),
    (TuningPublic, TuningRecord, set()),
    (CampaignPublic, CampaignRecord, {"status"}), (CampaignBrief, CampaignRecord, {"status"}),
    (BenchmarkPublic, BenchmarkRecord, {"status"}), (BenchmarkBrief, BenchmarkRecord, {"status"})])
def test_a_model_s_stored_fields_have_the_record_s_types(model, record, served_otherwise):
    hints = get_type_hints(record)
    shared = [f.name for f in dataclasses.fields(record) if f.name in model.model_fields]
    assert len(shared) >= 5
    for name in shared:
        if name not in served_otherwise:
            assert model.model_fields[name].annotation == hints[name], name


def test_record_fields_follows_the_record_and_leaves_out_what_it_is_told():
    @dataclasses.dataclass(frozen=True)
    class Toy:
        id: int
        secret: str
        tags: list[str] = dataclasses.field(default_factory=list)

    model = record_fields(Toy, exclude=("secret",), descriptions={"id": "the id"})
    assert list(model.model_fields) == ["id", "tags"]
    assert model.model_fields["id"].description == "the id" and model(id=3).tags == []


def test_a_job_is_served_with_its_record_s_values_and_without_its_lease():
    at = datetime(2026, 1, 2, 3, 4, 5)
    payload = {"spec": {"controller": "bsc"}, "name": "n", "tags": ["a"]}
    job = JobRecord(id=7, kind=JobKind.TUNE, status=JobStatus.RUNNING, payload=payload, progress=0.5,
                    attempts=1, max_attempts=3, cancel_requested=False, error=None, result={"tuning_id": 4}, lease_owner="host:1", lease_expires_at=at,
                    idempotency_key="k", created_at=at, started_at=at, finished_at=None, updated_at=at)
    served = JobDetail.of(job).model_dump(mode="json")
    shown = ("id", "kind", "status", "progress", "attempts", "tuning_id", "controllers")
    assert {k: served[k] for k in shown} == \
        {"id": 7, "kind": "tune", "status": "running", "progress": 0.5, "attempts": 1, "tuning_id": 4,
         "controllers": ["bsc"]}
    assert served["payload"] == job.payload and served["name"] == "n" and served["tags"] == ["a"]
    assert not {"lease_owner", "lease_expires_at", "idempotency_key", "result"} & set(served)


def _class_names(folder: Path) -> dict[str, str]:
    names = {}
    for path in folder.rglob("*.py"):
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            if isinstance(node, ast.ClassDef):
                names[node.name] = str(path.relative_to(PACKAGE))
    return names


def test_no_class_of_the_api_s_schemas_the_reports_or_the_records_shares_its_name_with_another():
    folders = {name: _class_names(PACKAGE / name) for name in ("api/schemas", "db", "reports", "records")}
    assert len(folders["api/schemas"]) > 20 and len(folders["reports"]) > 20
    shared = {}
    for a, b in (("api/schemas", "db"), ("api/schemas", "reports"), ("reports", "db"), ("records", "reports"),
                 ("records", "api/schemas")):
        shared.update({n: (folders[a][n], folders[b][n]) for n in set(folders[a]) & set(folders[b])})
    assert shared == {}
