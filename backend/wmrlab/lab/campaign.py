"""`wmrlab.campaign(…)`: a robustness campaign, its summary per controller and its samples as DataFrames."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from wmrlab.lab.frames import records_frame
from wmrlab.lab.inputs import Source, campaign_spec
from wmrlab.lab.progress import Bar, Progress, reporting

if TYPE_CHECKING:
    import pandas as pd

    from wmrlab.campaigns import CampaignResult


@dataclass(frozen=True)
class Summary:
    """A campaign's statistics of one metric, per controller.

    Attributes
    ----------
    document : dict
        The summary as `wmrlab campaign --json` prints it: the metric, and per controller its label, the
        fraction diverged and the statistics.
    """

    document: dict

    @property
    def metric(self) -> str:
        """The summarised metric's name."""
        return self.document["metric"]

    def to_pandas(self) -> pd.DataFrame:
        """A DataFrame indexed by controller label: the fraction diverged and mean, std, percentiles, min and
        max of the metric over the runs that did not diverge."""
        rows = []
        for entry in self.document["controllers"]:
            stats = entry["statistics"][self.metric] or {}
            rows.append({"controller": entry["label"], "diverged": entry["diverged"], **stats})
        return records_frame(rows, index="controller")


@dataclass(frozen=True)
class Campaign:
    """A finished campaign, as `campaign` returns it.

    Attributes
    ----------
    result : CampaignResult
        The campaigns package's result: the spec, the seed, every sample's parameters and metrics.
    """

    result: CampaignResult

    @property
    def summary(self) -> Summary:
        """The statistics of the spec's `metric`."""
        return Summary(self.result.summary())

    def summary_of(self, metric: str) -> Summary:
        """The statistics of another metric.

        Parameters
        ----------
        metric : str
            A metric's name: ``"rms_epose"``, ``"itae"``, ``"peak_torque"``, …

        Returns
        -------
        Summary
            Its statistics per controller.
        """
        return Summary(self.result.summary(metric))

    @property
    def samples(self) -> pd.DataFrame:
        """Every sample and controller as a DataFrame row: its varied parameters and its metrics."""
        rows = []
        for row in self.result.arrays.rows():
            flat = {k: v for k, v in row.items() if not isinstance(v, dict)}
            for group in ("parameters", "metrics"):
                flat.update(row.get(group) or {})
            rows.append(flat)
        return records_frame(rows)

    def __repr__(self) -> str:
        return (f"Campaign({self.result.spec.name or 'campaign'}, {self.result.evaluations} simulations, "
                f"seed {self.result.seed}, {self.result.stopped_by})")


def campaign(spec: Source, *, seed: int | None = None, progress: Progress = None) -> Campaign:
    """Run a robustness campaign: every controller on every sample of a grid or of random draws.

    Parameters
    ----------
    spec : Source
        A campaign spec: a preset name (``"campaigns/disturbance-linear"``), a path to a TOML or JSON file, a
        dict in the campaign schema, or a CampaignSpec. Its base scenario is read relative to its file.
    seed : int, optional
        The seed of the random draws in place of the spec's; a spec without one draws a seed and reports it.
    progress : bool or callable, optional
        True for a progress bar; a callable, called as ``progress(done, total, elapsed)``; None or False for
        none.

    Returns
    -------
    Campaign
        The summary per controller and every sample.

    Examples
    --------
    >>> import wmrlab
    >>> result = wmrlab.campaign({"base": {"controller": "bsc", "duration": 1.0},
    ...                           "vary": {"disturbance": {"amplitude": {"values": [0.0, 4.0]}}}})
    >>> result.summary.metric
    'rms_epose'
    """
    from wmrlab.campaigns import run_campaign
    from wmrlab.campaigns.runner import fresh_seed

    spec = campaign_spec(spec)
    if seed is not None or spec.seed is None:
        spec = spec.with_seed(fresh_seed() if seed is None else seed)

    def step(bar: Bar):
        return lambda done, total, elapsed: bar.update(done, f"simulations in {elapsed:.1f} s")

    with reporting(progress, lambda: Bar(spec.evaluations, "campaign"), step) as on_progress:
        result = run_campaign(spec, on_progress=on_progress)
    return Campaign(result)
