"""A stored campaign's figures as its page draws them: its record and sample rows read here, the summary of
the metric asked for (computed once per server, as `/api/campaigns/{id}?metric=` does) and the figures by the
reports (`reports.figures.campaign_catalog`)."""

from __future__ import annotations

from typing import Any

from wmrlab.db.selection import campaign_arrays
from wmrlab.reports.campaign_exports import campaign_summary, needs_rows
from wmrlab.reports.figures.campaign_catalog import CampaignLook, figures_reading_rows


def campaign_figures_of(services, campaign_id: int, kinds: str, metric: str | None,
                        look: CampaignLook) -> tuple[dict[str, dict[str, Any]], int]:
    """(figures by kind, sample rows the scatter panels draw)."""
    store = services.campaigns
    record = store.get(campaign_id)
    if needs_rows(record, metric):
        summary = services.cached(
            f"campaign-summary:{record.id}:{metric}",
            lambda: campaign_summary(record, lambda: campaign_arrays(store, record), metric))
    else:
        summary = campaign_summary(record, None, metric)
    return figures_reading_rows(record.layout, summary, lambda limit: store.sample_rows(record, limit),
                                kinds, look)
