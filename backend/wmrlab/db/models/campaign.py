"""Campaigns: a robustness campaign's spec and summary, its samples, and every controller's metrics on each."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import JSON, BigInteger, Boolean, Float, ForeignKey, Index, Integer, String
from sqlalchemy.orm import Mapped, mapped_column

from wmrlab.db.models.base import NEVER_REUSED_IDS, Base, UTCDateTime, utcnow


class Campaign(Base):
    __tablename__ = "campaigns"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    job_id: Mapped[int | None] = mapped_column(ForeignKey("jobs.id", ondelete="SET NULL"))
    name: Mapped[str | None] = mapped_column(String(200))
    spec: Mapped[dict[str, Any]] = mapped_column(JSON)  # normalised CampaignSpec
    content_hash: Mapped[str] = mapped_column(String(64), index=True)
    seed: Mapped[int | None] = mapped_column(BigInteger)
    # a JobStatus: queued, running, then succeeded or cancelled as the task ends it; a job that fails
    # leaves it running, and readers take the job's status (GET /api/campaigns)
    status: Mapped[str] = mapped_column(String(16), default="queued")
    total: Mapped[int] = mapped_column(Integer)  # simulations: samples × controllers
    done: Mapped[int] = mapped_column(Integer, default=0)
    # labels, controllers, varied quantities and grid axes: how to read the rows below
    layout: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    summary: Mapped[dict[str, Any] | None] = mapped_column(JSON)  # wmrlab.campaigns.statistics.summarise
    tuning_id: Mapped[int | None] = mapped_column(ForeignKey("tunings.id", ondelete="SET NULL"))
    elapsed: Mapped[float | None] = mapped_column(Float)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    finished_at: Mapped[datetime | None] = mapped_column(UTCDateTime)

    __table_args__ = (Index("uq_campaigns_job_id", "job_id", unique=True), NEVER_REUSED_IDS)


class CampaignSample(Base):
    """One sample: the values of the varied quantities, its grid point and random draw."""

    __tablename__ = "campaign_samples"

    campaign_id: Mapped[int] = mapped_column(ForeignKey("campaigns.id", ondelete="CASCADE"), primary_key=True)
    sample: Mapped[int] = mapped_column(Integer, primary_key=True)
    parameters: Mapped[dict[str, float]] = mapped_column(JSON)
    grid_index: Mapped[list[int]] = mapped_column(JSON)
    draw: Mapped[int] = mapped_column(Integer)


class CampaignMetrics(Base):
    """One controller (its slot in the spec's list) on one sample, every metric a column."""

    __tablename__ = "campaign_metrics"

    campaign_id: Mapped[int] = mapped_column(ForeignKey("campaigns.id", ondelete="CASCADE"), primary_key=True)
    sample: Mapped[int] = mapped_column(Integer, primary_key=True)
    slot: Mapped[int] = mapped_column(Integer, primary_key=True)
    rms_ex: Mapped[float | None] = mapped_column(Float)
    rms_ey: Mapped[float | None] = mapped_column(Float)
    rms_eth: Mapped[float | None] = mapped_column(Float)
    rms_epose: Mapped[float | None] = mapped_column(Float)
    itae: Mapped[float | None] = mapped_column(Float)
    iae: Mapped[float | None] = mapped_column(Float)
    ise: Mapped[float | None] = mapped_column(Float)
    peak_epose: Mapped[float | None] = mapped_column(Float)
    peak_epose_time: Mapped[float | None] = mapped_column(Float)
    settling_time: Mapped[float | None] = mapped_column(Float)
    peak_torque: Mapped[float | None] = mapped_column(Float)
    control_energy: Mapped[float | None] = mapped_column(Float)
    final_epose: Mapped[float | None] = mapped_column(Float)
    # metrics of the realism layers (wmrlab.core.metrics.REALISM_METRIC_NAMES), None without them (0013)
    peak_current: Mapped[float | None] = mapped_column(Float)
    peak_voltage: Mapped[float | None] = mapped_column(Float)
    electrical_energy: Mapped[float | None] = mapped_column(Float)
    torque_limit_time: Mapped[float | None] = mapped_column(Float)
    current_limit_time: Mapped[float | None] = mapped_column(Float)
    voltage_limit_time: Mapped[float | None] = mapped_column(Float)
    diverged: Mapped[bool] = mapped_column(Boolean, default=False)
    diverged_at: Mapped[float | None] = mapped_column(Float)
    samples: Mapped[int] = mapped_column(Integer)
