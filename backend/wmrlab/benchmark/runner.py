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


def run_cell(spec: BenchmarkSpec, cell: Cell, should_stop: Callable[[], bool] | None = None) -> CellResult:
    """Tune one cell: the tuning spec of `spec.cell_spec` at the benchmark's budget."""
    tuning = run_tuning(spec.cell_spec(*cell), should_stop=should_stop)
    return CellResult.of(*cell, tuning)


def run_chunk(spec: BenchmarkSpec, cells: list[Cell]) -> list[CellResult]:
    return [run_cell(spec, cell) for cell in cells]


def chunks(cells: list[Cell], size: int) -> Iterable[list[Cell]]:
    """Consecutive runs of at most `size` cells."""
    for i in range(0, len(cells), size):
        yield cells[i:i + size]


def run_benchmark(spec: BenchmarkSpec, on_cell: Callable[[CellResult, int, int], None] | None = None,
                  should_stop: Callable[[], bool] | None = None, done: Iterable[CellResult] = (),
                  chunk_size: int = 1,
                  map_chunk: Callable[[BenchmarkSpec, list[Cell]], list[CellResult]] = run_chunk,
                  ) -> tuple[list[CellResult], bool]:
    """Every cell's result in `spec.cells()` order and whether the run was cancelled; `on_cell(result,
    finished, total)` after each new cell; `should_stop` is polled between chunks."""
    finished = {r.key: r for r in done}
    todo = [cell for cell in spec.cells() if cell_key(*cell) not in finished]
    total = spec.cell_count
    cancelled = False
    for chunk in chunks(todo, chunk_size):
        if should_stop is not None and should_stop():
            cancelled = True
            break
        for result in map_chunk(spec, chunk):
            finished[result.key] = result
            if on_cell is not None:
                on_cell(result, len(finished), total)
    ordered = [finished[cell_key(*cell)] for cell in spec.cells() if cell_key(*cell) in finished]
    return ordered, cancelled
