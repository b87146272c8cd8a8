"""A yielded campaign's checkpoint: the spec it runs (with the robust tuning's controller, if it ran one), the
tuning's id, and how far it got (`CampaignProgress`), as JSON. The metrics travel as the base64 of their float64
bytes: exact, NaN included (JSON has no NaN, and PostgreSQL's JSON refuses it)."""

from __future__ import annotations

import base64
from typing import Any

import numpy as np

from wmrlab.campaigns.runner import CampaignProgress


def campaign_checkpoint(spec: dict[str, Any], tuning_id: int | None,
                        progress: CampaignProgress) -> dict[str, Any]:
    """The checkpoint of a campaign stopped at `progress`, running the normalised `spec`."""
    metrics = np.ascontiguousarray(progress.metrics, dtype="<f8")
    return {"spec": spec, "tuning_id": tuning_id, "seed": progress.seed, "samples": progress.samples,
            "elapsed": progress.elapsed, "shape": list(metrics.shape),
            "metrics": base64.b64encode(metrics.tobytes()).decode("ascii")}


def resumed_progress(checkpoint: dict[str, Any]) -> CampaignProgress:
    """The progress a checkpoint saved (`campaign_checkpoint`)."""
    metrics = np.frombuffer(base64.b64decode(checkpoint["metrics"]), dtype="<f8").reshape(checkpoint["shape"])
    return CampaignProgress(seed=int(checkpoint["seed"]), samples=int(checkpoint["samples"]),
                            elapsed=float(checkpoint["elapsed"]), metrics=metrics.copy())
