"""A stored campaign's sample as scenarios again: the scenario of one sample with one controller, whose
simulation gives that sample's stored metrics exactly (`POST /api/campaigns/{id}/samples/{n}/runs`)."""

from __future__ import annotations

from typing import Any

from wmrlab.db.errors import NotFoundError
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.scenario import SpecValidationError


def sample_scenarios(store: CampaignStore, campaign_id: int, sample: int,
                     slots: list[int] | None = None) -> list[dict[str, Any]]:
    """The normalised scenario of `sample` for each controller slot (default all); NotFoundError (field
    `sample`) for a sample that is not stored, SpecValidationError (field `slots`) for a slot out of range."""
    from wmrlab.campaigns import CampaignSpec
    from wmrlab.campaigns.result import sample_scenario

    record = store.get(campaign_id)
    rows = store.samples(campaign_id, limit=1, offset=sample)
    if not rows or rows[0]["sample"] != sample:
        raise NotFoundError("sample", sample, field="sample",
                            message=f"campaign {campaign_id} has no stored sample {sample}")
    spec = CampaignSpec.parse(record.spec)
    slots = list(range(len(spec.controllers))) if slots is None else slots
    for slot in slots:
        if not 0 <= slot < len(spec.controllers):
            raise SpecValidationError([{"field": "slots", "value": slot,
                                        "message": f"allowed: 0 … {len(spec.controllers) - 1}, one per controller "
                                                   f"({', '.join(c.label for c in spec.controllers)})"}])
    return [sample_scenario(spec, slot, sample, rows[0]["parameters"]) for slot in slots]
