"""Identifications: a robot's parameters identified from an uploaded log, stored with everything the result
holds (the log's bytes are not stored)."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import JSON, Integer, String, Text
from sqlalchemy.orm import Mapped, mapped_column

from wmrlab.db.models.base import NEVER_REUSED_IDS, Base, UTCDateTime, utcnow


class Identification(Base):
    __tablename__ = "identifications"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    name: Mapped[str | None] = mapped_column(String(200))
    base: Mapped[str] = mapped_column(String(100))  # the base robot preset's name
    source: Mapped[str] = mapped_column(String(200))  # the log file's name as uploaded: a label, never a path
    client: Mapped[str | None] = mapped_column(String(200))  # who uploaded it, as a job records its client
    result: Mapped[dict[str, Any]] = mapped_column(JSON)  # Identification.as_dict() without source and base
    robot_file: Mapped[str] = mapped_column(Text)
    residuals: Mapped[dict[str, Any]] = mapped_column(JSON)  # t, v, omega (at most 2000 samples)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)

    __table_args__ = (NEVER_REUSED_IDS,)
