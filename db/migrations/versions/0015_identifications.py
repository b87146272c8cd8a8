"""Identifications stored like the other results: a robot's parameters identified from an uploaded log, with
the estimates, the fit's and the held-out prediction's figures, the identified robot and its file's text, the
residuals to draw again, and who uploaded it. The log's bytes are not stored.

Revision ID: 0015
Revises: 0014
Create Date: 2026-12-24 11:00:00
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0015"
down_revision = "0014"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "identifications",
        sa.Column("id", sa.Integer(), nullable=False),
        sa.Column("name", sa.String(length=200), nullable=True),
        sa.Column("base", sa.String(length=100), nullable=False),
        sa.Column("source", sa.String(length=200), nullable=False),
        sa.Column("client", sa.String(length=200), nullable=True),
        sa.Column("result", sa.JSON(), nullable=False),
        sa.Column("robot_file", sa.Text(), nullable=False),
        sa.Column("residuals", sa.JSON(), nullable=False),
        sa.Column("created_at", sa.DateTime(), nullable=False),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_identifications")),
        sqlite_autoincrement=True,
    )


def downgrade() -> None:
    op.drop_table("identifications")
