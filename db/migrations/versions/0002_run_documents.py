"""Scenario and provenance of a run move to run_documents, so that listing runs scans narrow rows.

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-13 20:10:00
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "run_documents",
        sa.Column("run_id", sa.Integer(), nullable=False),
        sa.Column("scenario", sa.JSON(), nullable=False),
        sa.Column("provenance", sa.JSON(), nullable=False),
        sa.ForeignKeyConstraint(["run_id"], ["runs.id"], name=op.f("fk_run_documents_run_id_runs"),
                                ondelete="CASCADE"),
        sa.PrimaryKeyConstraint("run_id", name=op.f("pk_run_documents")),
    )
    op.execute("INSERT INTO run_documents (run_id, scenario, provenance) SELECT id, scenario, provenance FROM runs")
    with op.batch_alter_table("runs", schema=None) as batch_op:
        batch_op.drop_column("scenario")
        batch_op.drop_column("provenance")


def downgrade() -> None:
    with op.batch_alter_table("runs", schema=None) as batch_op:
        batch_op.add_column(sa.Column("scenario", sa.JSON(), nullable=True))
        batch_op.add_column(sa.Column("provenance", sa.JSON(), nullable=True))
    op.execute("UPDATE runs SET scenario = (SELECT d.scenario FROM run_documents d WHERE d.run_id = runs.id), "
               "provenance = (SELECT d.provenance FROM run_documents d WHERE d.run_id = runs.id)")
    with op.batch_alter_table("runs", schema=None) as batch_op:
        batch_op.alter_column("scenario", existing_type=sa.JSON(), nullable=False)
        batch_op.alter_column("provenance", existing_type=sa.JSON(), nullable=False)
    op.drop_table("run_documents")
