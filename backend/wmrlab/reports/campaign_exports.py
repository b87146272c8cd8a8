"""A stored campaign's tables (summary, band, grid points, samples) as downloads, from the campaign's record and,
where a table or another metric needs them, its result rows (read by the reader the storage layer's
`selection.campaign_records` hands with the record, called only then).
`wmrlab export campaign --db` and `GET /api/campaigns/{id}/export` both call `export_campaign`, so both give the
same bytes."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from wmrlab.campaigns.band import BandSpec
from wmrlab.campaigns.result_arrays import ResultArrays
from wmrlab.campaigns.statistics import summarise
from wmrlab.errors import ConflictError
from wmrlab.records.campaigns import CampaignRecord
from wmrlab.reports.campaign_tables import render_campaign
from wmrlab.reports.exports import Export


def needs_rows(record: CampaignRecord, metric: str | None = None, table: str = "summary") -> bool:
    """Whether the export needs the stored result rows: the samples table, or a summary of another metric."""
    stored_metric = (record.summary or {}).get("metric")
    return table == "samples" or (record.summary is not None and metric is not None and metric != stored_metric)


ReadRows = Callable[[], ResultArrays]  # a campaign's stored result rows, read when called


def campaign_summary(record: CampaignRecord, read_rows: ReadRows | None, metric: str | None = None
                     ) -> dict[str, Any]:
    """The stored summary, or one of `metric` computed from the rows (`read_rows()`); ConflictError before
    results."""
    if record.summary is None:
        raise ConflictError(f"campaign {record.id} has no results yet ({record.status})")
    if metric is None or metric == record.summary.get("metric"):
        return record.summary
    if read_rows is None:
        raise ValueError("a summary of another metric needs the campaign's rows (see needs_rows)")
    band = record.spec.get("band")
    return summarise(read_rows(), metric, BandSpec.model_validate(band) if band else None)


def export_campaign(record: CampaignRecord, read_rows: ReadRows | None, *, table: str = "summary",
                    fmt: str = "csv", precision: int = 4, metric: str | None = None,
                    statistic: str = "mean") -> Export:
    """One table of the campaign; `read_rows` is called for its rows only when `needs_rows` says so."""
    arrays = read_rows() if read_rows is not None and needs_rows(record, metric, table) else None
    summary = campaign_summary(record, (lambda: arrays) if arrays is not None else None, metric)
    rows = list(arrays.rows()) if table == "samples" and arrays is not None else None
    content, media_type, filename = render_campaign(table, summary, rows, fmt=fmt, precision=precision,
                                                    name=record.name or f"campaign {record.id}",
                                                    statistic=statistic)
    return Export(content, media_type, filename)
