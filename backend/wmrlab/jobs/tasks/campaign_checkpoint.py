"""A yielded campaign's checkpoint, as JSON, for either phase it yields in.

In its robust tuning (`phase` "tuning"): the campaign's seed (drawn once, kept by every attempt), the tuning's
id and the generations it stored, and the tuning run's own checkpoint (`TuningResult.checkpoint`). In its
samples (`phase` "samples", also a checkpoint without `phase`): the spec it runs (with the robust tuning's
controller, if it ran one), the tuning's id, and how far it got (`CampaignProgress`); the metrics travel as
the base64 of their float64 bytes: exact, NaN included (JSON has no NaN, and PostgreSQL's JSON refuses it)."""

from __future__ import annotations

import base64
from typing import Any

import numpy as np

from wmrlab.campaigns.runner import CampaignProgress

TUNING_PHASE = "tuning"
SAMPLES_PHASE = "samples"


def tuning_checkpoint(seed: int, tuning_id: int, generations: int, tuning: dict[str, Any]) -> dict[str, Any]:
    """The checkpoint of a campaign stopped in its robust tuning after `generations` stored generations."""
    return {"phase": TUNING_PHASE, "seed": seed, "tuning_id": tuning_id, "generations": generations,
            "tuning": tuning}


def in_tuning(checkpoint: dict[str, Any] | None) -> bool:
    """Whether the checkpoint is one of a campaign stopped in its robust tuning."""
    return checkpoint is not None and checkpoint.get("phase") == TUNING_PHASE


def campaign_checkpoint(spec: dict[str, Any], tuning_id: int | None,
                        progress: CampaignProgress) -> dict[str, Any]:
    """The checkpoint of a campaign stopped at `progress`, running the normalised `spec`."""
    metrics = np.ascontiguousarray(progress.metrics, dtype="<f8")
    return {"phase": SAMPLES_PHASE, "spec": spec, "tuning_id": tuning_id, "seed": progress.seed,
            "samples": progress.samples, "elapsed": progress.elapsed, "shape": list(metrics.shape),
            "metrics": base64.b64encode(metrics.tobytes()).decode("ascii")}


def resumed_progress(checkpoint: dict[str, Any]) -> CampaignProgress:
    """The progress a checkpoint saved (`campaign_checkpoint`)."""
    metrics = np.frombuffer(base64.b64decode(checkpoint["metrics"]), dtype="<f8").reshape(checkpoint["shape"])
    return CampaignProgress(seed=int(checkpoint["seed"]), samples=int(checkpoint["samples"]),
                            elapsed=float(checkpoint["elapsed"]), metrics=metrics.copy())
