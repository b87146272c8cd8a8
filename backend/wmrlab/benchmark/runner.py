"""Running a benchmark: every cell's tuning, skipping cells already done, in chunks that may run elsewhere.

    result = run_benchmark(spec, on_cell=print)

`done` holds cells finished earlier (a resumed job): they are not tuned again. `map_chunk`, given a list of
cells, returns their CellResults — in this process by default; the service hands chunks to its executor.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from wmrlab.benchmark.result import CellResult, cell_key
from wmrlab.benchmark.spec import BenchmarkSpec
from wmrlab.tuning import run_tuning

Cell = tuple[str, str, str, int]


def run_cell(spec: BenchmarkSpec, cell: Cell, should_stop: Callable[[], bool] | None = None) -> CellResult | None:
    """Tune one cell: the tuning spec of `spec.cell_spec` at the benchmark's budget; None when `should_stop`
    stopped it (polled between chunks of its batches: a cell is never stored half tuned)."""
    tuning = run_tuning(spec.cell_spec(*cell), should_stop=should_stop)
    if tuning.stopped_by == "cancelled":
        return None
    return CellResult.of(*cell, tuning)


def run_chunk(spec: BenchmarkSpec, cells: list[Cell],
              should_stop: Callable[[], bool] | None = None) -> list[CellResult]:
    """The cells' results in order, up to the first one `should_stop` stopped."""
    results = []
    for cell in cells:
        result = run_cell(spec, cell, should_stop)
        if result is None:
            break
        results.append(result)
    return results


def chunks(cells: list[Cell], size: int) -> Iterable[list[Cell]]:
    """Consecutive runs of at most `size` cells."""
    for i in range(0, len(cells), size):
        yield cells[i:i + size]


def run_benchmark(spec: BenchmarkSpec, on_cell: Callable[[CellResult, int, int], None] | None = None,
                  should_stop: Callable[[], bool] | None = None, done: Iterable[CellResult] = (),
                  chunk_size: int = 1,
                  map_chunk: Callable[[BenchmarkSpec, list[Cell]], list[CellResult]] | None = None,
                  stop_inside: Callable[[], bool] | None = None) -> tuple[list[CellResult], bool]:
    """Every cell's result in `spec.cells()` order and whether the run was cancelled; `on_cell(result,
    finished, total)` after each new cell; `should_stop` is polled between chunks, `stop_inside` inside each
    cell's tuning too, between chunks of its batches (cells tuned in this process: no `map_chunk`)."""
    if map_chunk is None:
        def map_chunk(spec_, cells):
            return run_chunk(spec_, cells, stop_inside)
    finished = {r.key: r for r in done}
    todo = [cell for cell in spec.cells() if cell_key(*cell) not in finished]
    total = spec.cell_count
    cancelled = False
    for chunk in chunks(todo, chunk_size):
        if should_stop is not None and should_stop():
            cancelled = True
            break
        returned = 0  # map_chunk may yield its results as they finish (CellPool)
        for result in map_chunk(spec, chunk):
            returned += 1
            finished[result.key] = result
            if on_cell is not None:
                on_cell(result, len(finished), total)
        if returned < len(chunk):  # stopped inside a cell
            cancelled = True
            break
    ordered = [finished[cell_key(*cell)] for cell in spec.cells() if cell_key(*cell) in finished]
    return ordered, cancelled
