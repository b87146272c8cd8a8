"""A benchmark's tables for export: the leaderboard and the significance tests, through `reports.render`
(CSV, Markdown, LaTeX in the thesis's booktabs style, JSON)."""

from __future__ import annotations

from wmrlab.core.gains import CONTROLLER_LABELS
from wmrlab.reports.describe import label_key
from wmrlab.reports.render import render
from wmrlab.reports.table_model import Column, Row, Table

BENCHMARK_TABLES = ("leaderboard", "optimizers", "controllers", "all")
OPTIMIZER_LABELS = {"ga": "GA", "de": "DE", "cmaes": "CMA-ES", "tpe": "TPE", "random": "random"}


def controller_label(name: str) -> str:
    return CONTROLLER_LABELS.get(name, name)


def optimizer_label(name: str) -> str:
    return OPTIMIZER_LABELS.get(name, name)


def _objective_title(report: dict) -> str:
    objective = report["spec"]["objective"]
    return objective.upper() if objective.isalpha() else objective


def leaderboard_table(report: dict) -> Table:
    """Per scenario and controller, each optimizer's median, IQR, best and worst over the seeds."""
    title = _objective_title(report)
    columns = (Column("scenario", "scenario", kind="text"), Column("controller", "controller", kind="text"),
               Column("optimizer", "optimizer", kind="text"), Column("median", f"median {title}"),
               Column("iqr", "IQR"), Column("best", "best"), Column("worst", "worst"),
               Column("seeds", "seeds", kind="integer"), Column("diverged", "diverged", kind="integer"))
    order = {name: i for i, name in enumerate(report["spec"]["scenarios"])}
    controllers = {name: i for i, name in enumerate(report["spec"]["controllers"])}
    rows = [Row((s["scenario"], controller_label(s["controller"]), optimizer_label(s["optimizer"]), s["median"],
                 s["iqr"], s["best"], s["worst"], s["n"], s["diverged"]),
                meta={"controller": s["controller"], "optimizer": s["optimizer"], "best_seed": s["best_seed"]})
            for s in sorted(report["summaries"], key=lambda s: (order.get(s["scenario"], 0),
                                                                 controllers.get(s["controller"], 0), s["median"]))]
    spec = report["spec"]
    caption = (f"Benchmark leaderboard: {title} of the tuned gains over {spec['seeds']} seeds at "
               f"{spec['budget']} simulations per tuning")
    return Table(key="leaderboard", caption=caption, columns=columns, rows=tuple(rows),
                 label=label_key("benchmark-leaderboard"))


def _pair_columns(kind: str) -> tuple[Column, ...]:
    return (Column("scope", "scope", kind="text"), Column("a", kind, kind="text"), Column("b", kind, kind="text"),
            Column("median_a", "median a"), Column("median_b", "median b"), Column("p", "p (Wilcoxon)"),
            Column("p_holm", "p (Holm)"), Column("better", "better", kind="text"),
            Column("significant", "significant", kind="text"))


def _pair_rows(scope: str, tests: dict, label) -> list[Row]:
    return [Row((scope, label(p["a"]), label(p["b"]), p["median_a"], p["median_b"], p["p"], p["p_holm"],
                 label(p["better"]) if p["better"] else "tie", "yes" if p["significant"] else "no"))
            for p in tests["pairs"]]


def _friedman_note(scope: str, tests: dict) -> str:
    f = tests["friedman"]
    if f is None:
        return f"{scope}: Friedman's test needs 3 or more groups and 2 or more blocks"
    ranks = ", ".join(f"{k} {v:.2f}" for k, v in (tests.get("mean_ranks") or {}).items())
    return (f"{scope}: Friedman χ² = {f['statistic']:.3f}, p = {f['p']:.4g} over {f['blocks']} blocks; "
            f"mean ranks {ranks}")


def optimizer_tests_table(report: dict) -> Table:
    tests = report["optimizer_tests"]
    rows = _pair_rows("all problems", tests, optimizer_label)
    return Table(key="optimizer-tests", caption="Optimizers compared: pairwise Wilcoxon signed-rank tests over "
                 "the problems (controller × scenario, median over seeds), Holm-corrected",
                 columns=_pair_columns("optimizer"), rows=tuple(rows), label=label_key("benchmark-optimizers"),
                 notes=(_friedman_note("optimizers", tests),))


def controller_tests_table(report: dict) -> Table:
    rows, notes = [], []
    for tests in report["controller_tests"]:
        rows += _pair_rows(tests["scenario"], tests, controller_label)
        notes.append(_friedman_note(tests["scenario"], tests))
    return Table(key="controller-tests", caption="Controllers compared per scenario at equal tuning effort: "
                 "pairwise Wilcoxon signed-rank tests over (optimizer, seed) blocks, Holm-corrected",
                 columns=_pair_columns("controller"), rows=tuple(rows), label=label_key("benchmark-controllers"),
                 notes=tuple(notes))


def benchmark_tables(report: dict, which: str = "all") -> list[Table]:
    builders = {"leaderboard": leaderboard_table, "optimizers": optimizer_tests_table,
                "controllers": controller_tests_table}
    names = list(builders) if which == "all" else [which]
    return [builders[name](report) for name in names]


def render_benchmark(report: dict, which: str = "all", fmt: str = "markdown", precision: int = 4) -> str:
    return render(benchmark_tables(report, which), fmt, precision)
