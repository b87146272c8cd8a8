"""Stored identifications: written once, when an uploaded log was identified; then read, listed, deleted."""

from __future__ import annotations

import math
from typing import Any

from sqlalchemy import delete, func, select

from wmrlab.db.engine import Database
from wmrlab.db.errors import NotFoundError
from wmrlab.db.models import Identification, utcnow
from wmrlab.db.repositories.deletions import DeletionPlan, Part
from wmrlab.records.identifications import IdentificationRecord


def finite_json(value: Any) -> Any:
    """`value` with every non-finite float as None (JSON, and PostgreSQL's json, have no NaN)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_json(v) for v in value]
    return value


class IdentificationStore:
    def __init__(self, db: Database):
        self.db = db

    def create(self, *, name: str | None, base: str, source: str, client: str | None, result: dict[str, Any],
               robot_file: str, residuals: dict[str, Any]) -> int:
        with self.db.write() as session:
            row = Identification(name=name, base=base, source=source, client=client,
                                 result=finite_json(result), robot_file=robot_file,
                                 residuals=finite_json(residuals), created_at=utcnow())
            session.add(row)
            session.flush()
            return row.id

    def get(self, identification_id: int) -> IdentificationRecord:
        with self.db.read() as session:
            row = session.get(Identification, identification_id)
            if row is None:
                raise NotFoundError("identification", identification_id)
            return IdentificationRecord(id=row.id, name=row.name, base=row.base, source=row.source,
                                        client=row.client, result=row.result, created_at=row.created_at,
                                        robot_file=row.robot_file, residuals=row.residuals)

    def list(self, limit: int = 50, offset: int = 0) -> tuple[list[IdentificationRecord], int]:
        """A page of identifications, newest first, without their robot files and residuals, and how many are
        stored."""
        columns = (Identification.id, Identification.name, Identification.base, Identification.source,
                   Identification.client, Identification.result, Identification.created_at)
        with self.db.read() as session:
            total = int(session.scalar(select(func.count(Identification.id))) or 0)
            rows = session.execute(select(*columns).order_by(Identification.id.desc())
                                   .limit(limit).offset(offset)).all()
        return [IdentificationRecord(**row._asdict()) for row in rows], total

    def plan_delete(self, identification_id: int) -> DeletionPlan:
        """What `delete` removes: the identification alone (no run, job or tuning refers to one)."""
        with self.db.read() as session:
            return self._plan(session, identification_id)

    def delete(self, identification_id: int) -> DeletionPlan:
        with self.db.write() as session:
            plan = self._plan(session, identification_id)
            session.execute(delete(Identification).where(Identification.id == identification_id))
            return plan

    @staticmethod
    def _plan(session, identification_id: int) -> DeletionPlan:
        if session.get(Identification, identification_id) is None:
            raise NotFoundError("identification", identification_id)
        return DeletionPlan(f"identification {identification_id}",
                            (Part("identifications", 1, (identification_id,)),))
