"""The realism layers' metrics as columns of campaign metrics (None for a sample without the layers), as the
runs have them since 0009: a campaign on the machine keeps each sample's peak current, voltage, electrical
energy and limit-active fractions.

Revision ID: 0013
Revises: 0012
Create Date: 2026-12-20 13:50:00
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0013"
down_revision = "0012"
branch_labels = None
depends_on = None

_COLUMNS = ("peak_current", "peak_voltage", "electrical_energy", "torque_limit_time", "current_limit_time",
            "voltage_limit_time")


def upgrade() -> None:
    with op.batch_alter_table("campaign_metrics", schema=None) as batch_op:
        for name in _COLUMNS:
            batch_op.add_column(sa.Column(name, sa.Float(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("campaign_metrics", schema=None) as batch_op:
        for name in _COLUMNS:
            batch_op.drop_column(name)
