"""A fair benchmark: every controller tuned by every optimizer at the same budget in simulations, over
seeds, on a shipped scenario suite, with per-cell statistics and significance tests.

    from wmrlab.benchmark import BenchmarkSpec, run_benchmark, benchmark_report
    spec = BenchmarkSpec.parse(load_document(path))
    results, cancelled = run_benchmark(spec)
    report = benchmark_report(spec, results, cancelled)
"""

from wmrlab.benchmark.report import benchmark_report
from wmrlab.benchmark.result import CellResult
from wmrlab.benchmark.runner import run_benchmark
from wmrlab.benchmark.spec import BenchmarkSpec

__all__ = ["BenchmarkSpec", "CellResult", "benchmark_report", "run_benchmark"]
