"""`wmrlab.tune(…)`: GA tuning of a controller's gains, with its best gains and history as DataFrames."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from wmrlab.lab.frames import records_frame
from wmrlab.lab.inputs import Source, tuning_spec
from wmrlab.lab.progress import Bar, Progress, reporting

if TYPE_CHECKING:
    import pandas as pd

    from wmrlab.tuning import GenerationReport, TuningResult, TuningSpec


@dataclass(frozen=True)
class History(Sequence):
    """A tuning's per-generation reports, a sequence indexed by generation (0: the initial population).

    Each report holds the generation's best, mean and worst objective, its evaluations, the elapsed time, the
    count of diverged candidates and the best gains so far.
    """

    reports: tuple[GenerationReport, ...]

    def __getitem__(self, index):  # type: ignore[override]
        return self.reports[index]

    def __len__(self) -> int:
        return len(self.reports)

    def __iter__(self) -> Iterator[GenerationReport]:
        return iter(self.reports)

    def to_pandas(self) -> pd.DataFrame:
        """A DataFrame indexed by generation: best, mean, worst, evaluations, elapsed [s], diverged and the best
        gains so far, one column per gain."""
        return records_frame([{"generation": r.generation, "best": r.best, "mean": r.mean, "worst": r.worst,
                               "evaluations": r.evaluations, "elapsed": r.elapsed, "diverged": r.diverged,
                               **r.best_gains} for r in self.reports], index="generation")


@dataclass(frozen=True)
class Tuning:
    """A finished tuning, as `tune` returns it.

    Attributes
    ----------
    result : TuningResult
        The tuning package's result: the spec, the seed, what stopped it, the best gains and objective and
        the history.
    """

    result: TuningResult

    @property
    def spec(self) -> TuningSpec:
        """The tuning spec that ran (with its seed)."""
        return self.result.spec

    @property
    def controller(self) -> str:
        """The tuned controller's registry name."""
        return self.result.spec.controller

    @property
    def best_gains(self) -> dict[str, float]:
        """The best gains found, by name: what `simulate(…, gains=…)` takes."""
        return dict(self.result.best_gains)

    @property
    def best_objective(self) -> float:
        """The objective (the spec's `objective`, weighted over its scenarios) of the best gains."""
        return self.result.best_objective

    @property
    def history(self) -> History:
        """The per-generation reports."""
        return History(tuple(self.result.history))

    def default_objective(self) -> float:
        """The same objective with the controller's default gains (for the thesis's three controllers, the
        thesis's gains), on the same scenarios: what the tuning improved on."""
        from wmrlab.core import controllers
        from wmrlab.core.gains import gains_dict
        from wmrlab.tuning.runner import objective_of

        return objective_of(self.spec, gains_dict(controllers.get(self.controller).default_gains()))

    def thesis_objective(self) -> float:
        """`default_objective`, by its earlier name (the defaults are the thesis's gains only for BSC, BSC+PID
        and BSC+NPID)."""
        return self.default_objective()

    def as_dict(self) -> dict:
        """The document of `wmrlab tune --output FILE`."""
        return self.result.as_dict()

    def __repr__(self) -> str:
        return (f"Tuning({self.controller}, {self.spec.objective} {self.best_objective:.6g}, "
                f"{len(self.result.history) - 1} generations, stopped by {self.result.stopped_by})")


def tune(spec: Source, *, seed: int | None = None, progress: Progress = None) -> Tuning:
    """Tune a controller's gains.

    Parameters
    ----------
    spec : Source
        A tuning spec: a preset name (``"tuning/bsc_npid"``), a path to a TOML or JSON file, a dict in the
        tuning schema, or a TuningSpec. Its scenarios are read relative to its file.
    seed : int, optional
        The seed in place of the spec's; the same spec and seed give the same gains.
    progress : bool or callable, optional
        True for a progress bar (redrawn in place in a notebook, on stderr elsewhere); a callable, called with
        each generation's report; None or False for none.

    Returns
    -------
    Tuning
        The best gains, their objective and the history.

    Examples
    --------
    >>> import wmrlab
    >>> tuning = wmrlab.tune({"controller": "bsc", "population": 6, "generations": 2, "seed": 1,
    ...                       "scenario": {"controller": "bsc", "duration": 1.0}})
    >>> len(tuning.history), sorted(tuning.best_gains) == sorted(tuning.spec.scenarios[0][0].full_gains())
    (3, True)
    """
    from wmrlab.tuning import TuningSpec, run_tuning

    spec = tuning_spec(spec)
    if seed is not None:
        spec = TuningSpec.parse({**spec.normalised(), "seed": seed})
    total = spec.total_generations

    def step(bar: Bar):
        return lambda report: bar.update(report.generation, f"generations, best {report.best:.6g}")

    with reporting(progress, lambda: Bar(total, f"tuning {spec.controller}"), step) as on_generation:
        result = run_tuning(spec, on_generation=on_generation)
    return Tuning(result)
