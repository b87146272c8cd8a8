"""Robustness campaigns: one base scenario, several controllers, and what varies — disturbance, initial pose,
plant parameters, torque limit — over a grid or random draws, summarised as distributions and worst cases.

    from wmrlab.campaigns import load_campaign, run_campaign
    spec = load_campaign("experiments/campaigns/disturbance-linear.toml")
    result = run_campaign(spec, on_progress=lambda done, total, elapsed: ...)
    result.summary()["band"]

Depends on the core, the specs and the tuning package; no SQL or HTTP.
"""

from __future__ import annotations

from pathlib import Path

from wmrlab.campaigns.result import CampaignResult
from wmrlab.campaigns.runner import run_campaign
from wmrlab.campaigns.spec import CampaignSpec
from wmrlab.scenario.loading import load_document


def load_campaign(path: str | Path) -> CampaignSpec:
    """A campaign file; paths inside it are relative to the file."""
    path = Path(path)
    return CampaignSpec.parse(load_document(path), base_dir=path.parent)


__all__ = ["CampaignResult", "CampaignSpec", "load_campaign", "run_campaign"]
