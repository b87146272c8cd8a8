"""The bytes of `wmrlab export benchmark`: a benchmark report's tables, from the database or from a result
file of `wmrlab benchmark -o FILE`, rendered as `GET /api/benchmarks/{id}/export` renders them."""

from __future__ import annotations

import json
from pathlib import Path

from wmrlab.db.errors import ConflictError
from wmrlab.errors import SpecError
from wmrlab.reports.exports import Export, download_name
from wmrlab.reports.render import MEDIA_TYPES, SUFFIXES, check_table_format

FORMAT_ALIASES = {"md": "markdown", "tex": "latex"}
REPORT_KEYS = ("spec", "summaries", "optimizer_tests", "controller_tests")


def table_format(fmt: str) -> str:
    """`md` and `tex` as `markdown` and `latex`; anything else must be a table format."""
    return check_table_format(FORMAT_ALIASES.get(fmt, fmt))


def _check_table(table: str) -> None:
    from wmrlab.benchmark.tables import BENCHMARK_TABLES

    if table not in BENCHMARK_TABLES:
        raise SpecError("--table", table, f"allowed: {', '.join(BENCHMARK_TABLES)}")


def _render(report: dict, table: str, fmt: str, precision: int, stem: str) -> Export:
    from wmrlab.benchmark.tables import render_benchmark

    text = render_benchmark(report, table, fmt, precision)
    return Export(text.encode("utf-8"), MEDIA_TYPES[fmt], download_name(f"{stem}-{table}", SUFFIXES[fmt]))


def export_benchmark_file(path: Path, table: str, fmt: str, precision: int) -> Export:
    _check_table(table)
    try:
        report = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise SpecError("ID|FILE", str(path), f"a JSON result of `wmrlab benchmark -o FILE` ({exc})") from None
    missing = [key for key in REPORT_KEYS if not isinstance(report, dict) or key not in report]
    if missing:
        raise SpecError("ID|FILE", str(path), f"a result of `wmrlab benchmark -o FILE`; it lacks "
                                              f"{', '.join(missing)}")
    if not report["summaries"]:
        raise ConflictError(f"{path}: the benchmark finished no cell")
    return _render(report, table, fmt, precision, path.stem)


def export_stored_benchmark(db, benchmark_id: int, table: str, fmt: str, precision: int) -> Export:
    from wmrlab.db.repositories.benchmarks import BenchmarkStore
    from wmrlab.jobs.benchmark_results import stored_report

    _check_table(table)
    store = BenchmarkStore(db)
    record = store.get(benchmark_id)
    report = stored_report(store, record)
    if report is None:
        raise ConflictError(f"benchmark {benchmark_id} has no finished cell yet")
    return _render(report, table, fmt, precision, f"benchmark {benchmark_id}")
