"""Turning a benchmark request into a validated job payload and the benchmark row that follows it."""

from __future__ import annotations

from typing import Any

from wmrlab.db.records import JobRecord
from wmrlab.db.repositories import JobStore, RunStore
from wmrlab.db.repositories.benchmarks import BenchmarkStore
from wmrlab.db.job_states import JobKind
from wmrlab.jobs.submission import Labels, submit
from wmrlab.scenario import SpecValidationError


def benchmark_spec(data: Any, max_work: float, max_total: float | None = None):
    """A BenchmarkSpec from a request body's `spec`; errors name `spec.…`, the service's work budgets too: each
    cell's tuning within `max_work` simulated steps, all of them within `max_total`."""
    from wmrlab.benchmark import BenchmarkSpec

    try:
        spec = BenchmarkSpec.parse(data)
    except SpecValidationError as exc:
        raise SpecValidationError([{**e, "field": f"spec.{e['field']}"} for e in exc.errors]) from None
    for i, scenario in enumerate(spec.scenarios):  # every cell is one tuning within the service's budget
        work = spec.cell_spec(spec.controllers[0], scenario, spec.optimizer_names[0], spec.first_seed).work()
        if work > max_work:
            raise SpecValidationError([{
                "field": f"spec.scenarios.{i}", "value": scenario,
                "message": f"a tuning of {spec.budget} simulations here is {work:,} simulated steps, beyond this "
                           f"service's budget of {int(max_work):,} per tuning; use a smaller budget"}])
    if max_total is not None:
        check_total_work(spec, max_total)
    return spec


def check_total_work(spec, max_total: float) -> None:
    """Refuse a benchmark whose cells' tunings add up to more than `max_total` simulated steps, with the figure."""
    per_scenario: dict[str, int] = {}
    total = 0
    for cell in spec.cells():
        if cell[1] not in per_scenario:
            per_scenario[cell[1]] = spec.cell_spec(*cell).work()
        total += per_scenario[cell[1]]
    if total > max_total:
        raise SpecValidationError([{
            "field": "spec.seeds", "value": spec.seeds,
            "message": f"{spec.cell_count:,} tunings of {spec.budget:,} simulations are {total:,} simulated steps "
                       f"in all, beyond this service's budget of {int(max_total):,} per benchmark "
                       "(WMRLAB_MAX_BENCHMARK_WORK); use fewer seeds, controllers, scenarios or optimizers, or a "
                       "smaller budget"}])


def benchmark_payload(spec, labels: Labels) -> dict[str, Any]:
    return {"spec": spec.normalised(), **labels.as_dict()}


def submit_benchmark(jobs: JobStore, runs: RunStore, benchmarks: BenchmarkStore, spec, payload: dict[str, Any], *,
                     max_attempts: int, idempotency_key: str | None = None,
                     body_hash: str | None = None, client: str | None = None) -> tuple[JobRecord, int, bool]:
    """Queue the job and create its benchmark row; returns (job, benchmark id, created)."""
    job, created = submit(jobs, runs, JobKind.BENCHMARK, payload, max_attempts=max_attempts,
                          idempotency_key=idempotency_key, body_hash=body_hash, client=client)
    with benchmarks.db.write() as session:
        benchmark_id = benchmarks.create(session, job_id=job.id, name=payload.get("name") or spec.name,
                                         spec=payload["spec"], total=spec.cell_count)
    return job, benchmark_id, created
