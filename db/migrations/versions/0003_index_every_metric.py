"""Every metric column indexed, so that a listing sorted by any metric reads the index, not the table.

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-13 19:49:36.458401
"""

from __future__ import annotations

from alembic import op

revision = '0003'
down_revision = '0002'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('runs', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_runs_control_energy'), ['control_energy'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_iae'), ['iae'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_ise'), ['ise'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_peak_epose'), ['peak_epose'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_peak_epose_time'), ['peak_epose_time'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_peak_torque'), ['peak_torque'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_rms_eth'), ['rms_eth'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_rms_ex'), ['rms_ex'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_rms_ey'), ['rms_ey'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_settling_time'), ['settling_time'], unique=False)



def downgrade() -> None:
    with op.batch_alter_table('runs', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_runs_settling_time'))
        batch_op.drop_index(batch_op.f('ix_runs_rms_ey'))
        batch_op.drop_index(batch_op.f('ix_runs_rms_ex'))
        batch_op.drop_index(batch_op.f('ix_runs_rms_eth'))
        batch_op.drop_index(batch_op.f('ix_runs_peak_torque'))
        batch_op.drop_index(batch_op.f('ix_runs_peak_epose_time'))
        batch_op.drop_index(batch_op.f('ix_runs_peak_epose'))
        batch_op.drop_index(batch_op.f('ix_runs_ise'))
        batch_op.drop_index(batch_op.f('ix_runs_iae'))
        batch_op.drop_index(batch_op.f('ix_runs_control_energy'))

