"""A stored benchmark's report: the one its job stored when it ended, else one of the cells finished so far.
`GET /api/benchmarks/{id}` and `wmrlab export benchmark ID` both read it here."""

from __future__ import annotations

from wmrlab.db.repositories.benchmarks import BenchmarkRecord, BenchmarkStore


def stored_report(store: BenchmarkStore, record: BenchmarkRecord) -> dict | None:
    """The report without its cells (stored one row each); None before any cell finished."""
    if record.report is not None:
        return record.report
    if not record.done:
        return None
    from wmrlab.benchmark import BenchmarkSpec, CellResult, benchmark_report

    spec = BenchmarkSpec.parse(record.spec)
    cells = [CellResult.from_dict(c) for c in store.cells(record.id)]
    order = {key: i for i, key in enumerate("|".join(map(str, cell)) for cell in spec.cells())}
    cells.sort(key=lambda c: order.get(c.key, len(order)))
    report = benchmark_report(spec, cells, cancelled=False, elapsed=None)
    report.pop("cells")
    return report
