"""Running a tuning spec: any optimizer's batches through the core's parallel batch path, one report per
generation, the stop rules and the budget in simulations — the same for every optimizer.

The optimizer (`wmrlab.tuning.optimizers`, `spec.optimizer`) only proposes batches of gains and learns
their objectives; the history, the best so far, the stop rules, progress and the budget live here. A
`budget` of N simulations is spent exactly: a batch that would exceed it is cut to the simulations left,
and the run stops with "budget". Without a budget the GA stops at its generation limit as it always has.

Reproducible: every optimizer draws from its seed, and each batch row is simulated independently of the
others, so one spec and one seed give bit-identical gains and history on one machine. Only the time budget
depends on the clock.

Bounded work between checks: a batch is simulated in row chunks of at most STEPS_PER_CHECK simulated steps,
`should_stop` polled between them, so a cancel is seen within one chunk, not one generation. A run that
stops records the batches it evaluated (`TuningResult.checkpoint`); `resume=` that checkpoint replays them
without simulating (the optimizer asks the same genes again from the same seed) and goes on from there,
with the same gains and history as a run never stopped.
"""

from __future__ import annotations

import base64
import hashlib
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from wmrlab.core import simulate
from wmrlab.core.physical_bound import physical_bound
from wmrlab.errors import SpecError
from wmrlab.tuning.objective import PopulationObjective, PopulationScore, divergence_penalty
from wmrlab.tuning.optimizer_spec import MULTI_OBJECTIVE
from wmrlab.tuning.optimizers import Optimizer, Population, SearchSpace, make_optimizer
from wmrlab.tuning.pareto import front_entries
from wmrlab.tuning.result import GenerationReport, TuningResult
from wmrlab.tuning.spec import TuningSpec

STEPS_PER_CHECK = 1_000_000  # simulated steps between two polls of `should_stop` (well under a second)
CHECK_SECONDS = 0.25  # ... and at most about this long, whatever one row costs


class _Stopped(Exception):
    """`should_stop` answered True between two chunks of a batch."""


def _packed(values: np.ndarray | None) -> str | None:
    return None if values is None else base64.b64encode(np.ascontiguousarray(values, "<f8").tobytes()).decode()


def _unpacked(text: str | None) -> np.ndarray | None:
    return None if text is None else np.frombuffer(base64.b64decode(text), "<f8").copy()


def _digest(genes: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(genes, "<f8").tobytes()).hexdigest()[:32]


class _Run:
    """The state of one run: evaluations, the best individual so far, history and stop criteria."""

    def __init__(self, spec: TuningSpec, on_generation, should_stop, start: float, objective=None,
                 replay: list[dict[str, Any]] | None = None, chunked: bool = True):
        self.spec = spec
        self.names = spec.gene_names
        self.pareto = spec.optimizer.type in MULTI_OBJECTIVE
        second = spec.optimizer.against if self.pareto else None
        self.objective = objective if objective is not None else PopulationObjective.for_spec(spec, second)
        self.archive: list[tuple[np.ndarray, PopulationScore]] = []  # every evaluation, for a Pareto front
        self.on_generation = on_generation
        self.should_stop = should_stop
        self.start = start
        self.budget = spec.simulation_budget
        self.evaluations = 0
        self.best_objective = np.inf
        self.best_genes: np.ndarray | None = None
        self.history: list[GenerationReport] = []
        self.stopped_by: str | None = None
        self._stall = 0
        self._first_report: tuple[float, int] | None = None  # (time, evaluations) of the first report
        self.batches: list[dict[str, Any]] = []  # every batch evaluated: the checkpoint of a stopped run
        self._replay = list(replay or [])
        steps = sum(round(s.duration / s.dt) + 1 for s, _ in spec.scenarios)
        self._chunk_rows = max(1, STEPS_PER_CHECK // max(1, steps)) if chunked else 2**62

    def drive(self, optimizer: Optimizer) -> None:
        """Ask, evaluate, tell and report until a stop rule, the budget or the optimizer ends the run."""
        while self.stopped_by is None:
            genes = optimizer.ask()
            if genes is None:
                return
            left = None if self.budget is None else self.budget - self.evaluations
            if left is not None and len(genes) > left:  # the budget's last simulations: part of a batch
                genes = np.asarray(genes, dtype=float)[:left]
                self.report(Population(genes=genes, objective=self.evaluate(genes).objective))
                return
            score = self.evaluate(genes)
            told = score.objective if not self.pareto else np.column_stack([score.objective, score.second])
            for population in optimizer.tell(genes, told):
                if self.report(population):
                    return

    def evaluate(self, genes: np.ndarray) -> PopulationScore:
        """J of each row, counted against the budget; the best individual so far is kept."""
        genes = np.asarray(genes, dtype=float)
        score = self._replayed(genes)
        if score is None:
            score = self._simulated(genes)
        self.batches.append({"genes": _digest(genes), "objective": _packed(score.objective),
                             "diverged": _packed(score.diverged.astype(float)), "second": _packed(score.second)})
        if self.pareto:
            if score.second is None:
                raise SpecError("optimizer", "nsga2", "a Pareto front needs the spec's own scenario objective")
            self.archive.append((genes, score))
        self.evaluations += len(genes)
        i = int(np.argmin(score.objective))
        if score.objective[i] < self.best_objective:
            self.best_objective = float(score.objective[i])
            self.best_genes = genes[i].copy()
        return score

    def _replayed(self, genes: np.ndarray) -> PopulationScore | None:
        """The recorded score of this batch when resuming and the optimizer asked the recorded genes."""
        if not self._replay:
            return None
        entry = self._replay.pop(0)
        if entry.get("genes") != _digest(genes):  # not the run that was stopped: evaluate from here on
            self._replay.clear()
            return None
        return PopulationScore(objective=_unpacked(entry["objective"]), diverged=_unpacked(entry["diverged"]) > 0,
                               second=_unpacked(entry.get("second")))

    def _simulated(self, genes: np.ndarray) -> PopulationScore:
        """The objective of the batch, a chunk of rows at a time with `should_stop` polled between them; a
        chunk slower than CHECK_SECONDS (an objective over many samples) makes the next ones smaller."""
        if len(genes) <= self._chunk_rows and self.should_stop is None:
            return self.objective(genes)
        scores, i = [], 0
        while i < len(genes):
            if i and self.should_stop is not None and self.should_stop():
                raise _Stopped
            rows = self._chunk_rows
            began = time.monotonic()
            scores.append(self.objective(genes[i:i + rows]))
            took = time.monotonic() - began
            if took > CHECK_SECONDS:
                self._chunk_rows = max(1, int(rows * CHECK_SECONDS / took))
            i += rows
        if len(scores) == 1:
            return scores[0]
        second = None if scores[0].second is None else np.concatenate([s.second for s in scores])
        return PopulationScore(objective=np.concatenate([s.objective for s in scores]),
                               diverged=np.concatenate([s.diverged for s in scores]), second=second)

    @property
    def replaying(self) -> bool:
        """Whether recorded batches are still being replayed (their generations were reported before)."""
        return bool(self._replay)

    def front(self) -> list[dict] | None:
        """The non-dominated converged evaluations of a Pareto run (None for a single objective)."""
        if not self.pareto:
            return None
        genes = np.vstack([g for g, _ in self.archive])
        first = np.concatenate([s.objective for _, s in self.archive])
        second = np.concatenate([s.second for _, s in self.archive])
        usable = ~np.concatenate([s.diverged for _, s in self.archive])
        return front_entries(genes, first, second, self.names, self.spec.objective, self.spec.optimizer.against,
                             usable)

    def gains(self, genes: np.ndarray) -> dict[str, float]:
        return {name: float(v) for name, v in zip(self.names, genes)}

    def report(self, population: Population) -> bool:
        """Record the population as the next generation; True when the run must stop."""
        generation = len(self.history)
        objective = np.asarray(population.objective, dtype=float)
        now = time.monotonic()
        elapsed = now - self.start
        best = int(np.argmin(objective))
        report = GenerationReport(
            generation=generation, best=float(objective[best]), mean=float(objective.mean()),
            worst=float(objective.max()), best_gains=self.gains(np.asarray(population.genes[best], dtype=float)),
            evaluations=self.evaluations, elapsed=elapsed, eta=self._eta(generation, now, elapsed),
            diverged=int((objective >= divergence_penalty(self.spec)).sum()),
        )
        previous_best = min((r.best for r in self.history), default=np.inf)
        self._stall = 0 if report.best < previous_best else self._stall + 1
        self.history.append(report)
        if self._first_report is None:
            self._first_report = (now, self.evaluations)
        if self.on_generation is not None:
            self.on_generation(report)
        self.stopped_by = self._stop_reason(report)
        return self.stopped_by is not None

    def _eta(self, generation: int, now: float, elapsed: float) -> float | None:
        if self._first_report is None or generation == 0:
            return None
        first_at, first_evaluations = self._first_report
        if self.budget is None:
            eta = (now - first_at) / generation * max(self.spec.total_generations - generation, 0)
        elif self.evaluations > first_evaluations:
            eta = (now - first_at) / (self.evaluations - first_evaluations) * max(self.budget - self.evaluations, 0)
        else:
            return None
        budget = self.spec.stop.time_budget
        return eta if budget is None else min(eta, max(budget - elapsed, 0.0))

    def _stop_reason(self, report: GenerationReport) -> str | None:
        stop = self.spec.stop
        if self.should_stop is not None and self.should_stop():
            return "cancelled"
        if stop.target is not None and self.best_objective <= stop.target:
            return "target"
        if stop.stall_generations is not None and self._stall >= stop.stall_generations:
            return "stall"
        if stop.time_budget is not None and report.elapsed >= stop.time_budget:
            return "time"
        if self.budget is not None and self.evaluations >= self.budget:
            return "budget"
        return None


def run_tuning(spec: TuningSpec, on_generation: Callable[[GenerationReport], None] | None = None,
               should_stop: Callable[[], bool] | None = None,
               objective: Callable[[np.ndarray], PopulationScore] | None = None,
               resume: dict[str, Any] | None = None, chunked: bool = True) -> TuningResult:
    """Tune `spec.controller`'s gains with `spec.optimizer`; `on_generation` receives every generation's report
    (0 first), `should_stop` is polled after each generation and cancels the run when it returns True.
    `objective`, a callable from a (P, n_gains) array of gains to their PopulationScore, replaces the spec's
    weighted scenario objective (a robust campaign objective); the tuned gains' metrics are still those of
    the spec's scenarios. `resume`, the `checkpoint` of a stopped run of this spec, goes on where it stopped
    (its seed, its batches replayed without simulating, its elapsed time counted). `chunked=False` hands
    each batch to `objective` whole (one that fans it out to a cluster) and polls only between batches."""
    start = time.monotonic() - float((resume or {}).get("elapsed", 0.0))
    seed = spec.seed if spec.seed is not None else int(np.random.SeedSequence().entropy % 2**32)
    if resume is not None and resume.get("seed") is not None:
        seed = int(resume["seed"])
    bounds = spec.full_bounds()
    space = SearchSpace(np.array([bounds[n][0] for n in spec.gene_names]),
                        np.array([bounds[n][1] for n in spec.gene_names]))
    run = _Run(spec, on_generation, should_stop, start, objective, (resume or {}).get("batches"), chunked)
    optimizer = make_optimizer(spec, space, seed)
    try:
        run.drive(optimizer)
    except _Stopped:
        run.stopped_by = "cancelled"
    finally:
        optimizer.close()
    checkpoint = {"seed": seed, "elapsed": time.monotonic() - start, "batches": run.batches}
    if run.best_genes is None:  # stopped inside the first batch: nothing evaluated
        return TuningResult(spec=spec, best_gains={}, best_objective=float("inf"), history=[],
                            stopped_by=run.stopped_by or "generations", evaluations=0,
                            elapsed=time.monotonic() - start, metrics=[], seed=seed, diverged_best=False,
                            front=None, checkpoint=checkpoint)
    best_gains = run.gains(run.best_genes)
    return TuningResult(
        spec=spec, best_gains=best_gains, best_objective=run.best_objective, history=run.history,
        stopped_by=run.stopped_by or "generations", evaluations=run.evaluations,
        elapsed=time.monotonic() - start, metrics=scenario_metrics(spec, best_gains), seed=seed,
        diverged_best=run.best_objective >= divergence_penalty(spec), front=run.front(),
        checkpoint=checkpoint if run.stopped_by == "cancelled" else None,
    )


def objective_of(spec: TuningSpec, gains: dict[str, float]) -> float:
    """The spec's objective J (penalised if it diverges) of one gain set, e.g. the thesis's."""
    return PopulationObjective.for_spec(spec).of(gains)


def scenario_metrics(spec: TuningSpec, gains: dict[str, float]) -> list[dict]:
    """Each scenario simulated with `gains`: name, weight, content_hash, objective and all metrics."""
    out = []
    for i, (scenario, weight) in enumerate(spec.scenarios):
        tuned = scenario.with_controller(spec.controller, gains)
        setup = tuned.to_setup()
        metrics = simulate(setup).metrics.as_dict()
        out.append({
            "name": scenario.name or f"scenario {i + 1}",
            "weight": weight,
            "content_hash": tuned.content_hash(),
            "objective": metrics[spec.objective],
            "metrics": metrics,
            "physical_bound": physical_bound(setup).as_dict(),  # what no controller beats under the limits
        })
    return out
