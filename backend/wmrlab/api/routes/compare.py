"""/api/compare: runs side by side, metric by metric, with the best marked as in Tables 5.10–5.15."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Query

from wmrlab.api.deps import ServicesDep
from wmrlab.api.routes import exports
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.runs import ComparisonPublic, ComparisonRow, DifferencePublic
from wmrlab.core.gains import CONTROLLER_LABELS
from wmrlab.core.physical_bound import PhysicalBound, physical_bound
from wmrlab.reports.best_run import compare
from wmrlab.db.records import RUN_METRICS, RUN_REALISM_METRICS
from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.differences import differences, run_labels
from wmrlab.scenario import ScenarioSpec, SpecValidationError

router = APIRouter(prefix="/api/compare", tags=["runs"])

MAX_RUNS = 50


def parse_ids(text: str, field: str = "runs", most: int = MAX_RUNS) -> list[int]:
    parts = [p.strip() for p in text.split(",") if p.strip()]
    # 19 digits at most before int(): 2**62 has 19, and Python refuses to convert more than 4300
    valid = all(p.isascii() and p.isdigit() and len(p) <= 19 and 0 < int(p) < 2**62 for p in parts)
    if not parts or not valid or len(parts) > most:
        raise SpecValidationError([{"field": field, "value": text,
                                    "message": f"allowed: 1 to {most} run ids separated by commas"}])
    return list(dict.fromkeys(int(p) for p in parts))


@router.get("", response_model=ComparisonPublic, responses={404: ERRORS[404], 422: ERRORS[422]})
def compare_runs(
    services: ServicesDep,
    runs: Annotated[str, Query(max_length=2000, description="Run ids, e.g. 1,2,3")],
    metrics: Annotated[str | None, Query(max_length=1000, description="Comma-separated; default all")] = None,
    format: Annotated[Literal["csv", "markdown", "latex", "json"] | None,
                      Query(description="A download in this format (default metrics: the RMS errors)")] = None,
    precision: Annotated[int, Query(ge=0, le=12, description="Decimals of a download")] = 4,
) -> ComparisonPublic:
    if format is not None:
        return exports.compare_download(services, runs=runs, metrics=metrics, fmt=format, precision=precision)
    ids = parse_ids(runs)
    allowed = RUN_METRICS + RUN_REALISM_METRICS
    names = None if not metrics else [m.strip() for m in metrics.split(",") if m.strip()]
    if names is not None and (not names or any(m not in allowed for m in names)):
        raise SpecValidationError([{"field": "metrics", "value": metrics,
                                    "message": f"allowed: {', '.join(allowed)}"}])
    records = services.runs.get_many(ids, full=True)
    if names is None:  # every metric, the realism ones when a compared run has them
        realistic = any(r.metrics.get("peak_current") is not None for r in records)
        names = list(allowed if realistic else RUN_METRICS)
    table = compare(records, list(dict.fromkeys(names)))
    compared = [ComparedRun.of(r) for r in records]
    found = differences(compared)
    return ComparisonPublic(
        differences=[DifferencePublic(field=d.field, values={str(k): v for k, v in d.values.items()}) for d in found],
        labels={str(k): v for k, v in run_labels(compared, found).items()},
        metrics=table.metrics,
        runs=[ComparisonRow(id=r.id, name=r.name, label=CONTROLLER_LABELS.get(r.controller, r.controller),
                          controller=r.controller, trajectory=r.trajectory, initial_pose=r.initial_pose,
                          gains=r.gains, values={m: r.metrics.get(m) for m in table.metrics})
              for r in table.runs],
        best=table.best,
        improvement={m: {str(i): v for i, v in per.items()} for m, per in table.improvement.items()},
    )


@router.get("/bound", responses={404: ERRORS[404], 422: ERRORS[422]})
def compare_bound(
    services: ServicesDep,
    runs: Annotated[str, Query(max_length=2000, description="Run ids, e.g. 1,2,3")],
) -> dict:
    """Each run's physical bound (`wmrlab.core.physical_bound`) from its stored scenario, beside its RMS e_pose:
    {"runs": [{"id", "rms_epose", "bound": {...}, "ratio", "text"}]}; the bound's rms_epose is null, with the
    reason, where it does not apply (no torque limit, the text dynamics, another engine)."""
    rows = []
    for record in services.runs.get_many(parse_ids(runs), full=True):
        try:
            bound = physical_bound(ScenarioSpec.parse(dict(record.scenario)).to_setup())
        except (SpecValidationError, ValueError) as error:  # a scenario this version no longer reads
            bound = PhysicalBound(None, reason=f"its stored scenario does not load: {error}")
        rms = record.metrics.get("rms_epose")
        ratio = None if rms is None else bound.ratio(rms)
        rows.append({"id": record.id, "rms_epose": rms, "bound": bound.as_dict(), "ratio": ratio,
                     "text": bound.describe(rms)})
    return {"runs": rows}
