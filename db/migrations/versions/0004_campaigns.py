"""Robustness campaigns: their spec and summary, their samples, and every controller's metrics on each sample.

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-13 19:55:50.093822
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op


revision = '0004'
down_revision = '0003'
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table('campaigns',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('job_id', sa.Integer(), nullable=True),
    sa.Column('name', sa.String(length=200), nullable=True),
    sa.Column('spec', sa.JSON(), nullable=False),
    sa.Column('content_hash', sa.String(length=64), nullable=False),
    sa.Column('seed', sa.BigInteger(), nullable=True),
    sa.Column('status', sa.String(length=16), nullable=False),
    sa.Column('total', sa.Integer(), nullable=False),
    sa.Column('done', sa.Integer(), nullable=False),
    sa.Column('layout', sa.JSON(), nullable=True),
    sa.Column('summary', sa.JSON(), nullable=True),
    sa.Column('tuning_id', sa.Integer(), nullable=True),
    sa.Column('elapsed', sa.Float(), nullable=True),
    sa.Column('created_at', sa.DateTime(), nullable=False),
    sa.Column('finished_at', sa.DateTime(), nullable=True),
    sa.ForeignKeyConstraint(['job_id'], ['jobs.id'], name=op.f('fk_campaigns_job_id_jobs'), ondelete='SET NULL'),
    sa.ForeignKeyConstraint(['tuning_id'], ['tunings.id'], name=op.f('fk_campaigns_tuning_id_tunings'), ondelete='SET NULL'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_campaigns'))
    )
    with op.batch_alter_table('campaigns', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_campaigns_content_hash'), ['content_hash'], unique=False)
        batch_op.create_index('uq_campaigns_job_id', ['job_id'], unique=True)

    op.create_table('campaign_metrics',
    sa.Column('campaign_id', sa.Integer(), nullable=False),
    sa.Column('sample', sa.Integer(), nullable=False),
    sa.Column('slot', sa.Integer(), nullable=False),
    sa.Column('rms_ex', sa.Float(), nullable=True),
    sa.Column('rms_ey', sa.Float(), nullable=True),
    sa.Column('rms_eth', sa.Float(), nullable=True),
    sa.Column('rms_epose', sa.Float(), nullable=True),
    sa.Column('itae', sa.Float(), nullable=True),
    sa.Column('iae', sa.Float(), nullable=True),
    sa.Column('ise', sa.Float(), nullable=True),
    sa.Column('peak_epose', sa.Float(), nullable=True),
    sa.Column('peak_epose_time', sa.Float(), nullable=True),
    sa.Column('settling_time', sa.Float(), nullable=True),
    sa.Column('peak_torque', sa.Float(), nullable=True),
    sa.Column('control_energy', sa.Float(), nullable=True),
    sa.Column('diverged', sa.Boolean(), nullable=False),
    sa.Column('diverged_at', sa.Float(), nullable=True),
    sa.Column('samples', sa.Integer(), nullable=False),
    sa.ForeignKeyConstraint(['campaign_id'], ['campaigns.id'], name=op.f('fk_campaign_metrics_campaign_id_campaigns'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('campaign_id', 'sample', 'slot', name=op.f('pk_campaign_metrics'))
    )
    op.create_table('campaign_samples',
    sa.Column('campaign_id', sa.Integer(), nullable=False),
    sa.Column('sample', sa.Integer(), nullable=False),
    sa.Column('parameters', sa.JSON(), nullable=False),
    sa.Column('grid_index', sa.JSON(), nullable=False),
    sa.Column('draw', sa.Integer(), nullable=False),
    sa.ForeignKeyConstraint(['campaign_id'], ['campaigns.id'], name=op.f('fk_campaign_samples_campaign_id_campaigns'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('campaign_id', 'sample', name=op.f('pk_campaign_samples'))
    )


def downgrade() -> None:
    op.drop_table('campaign_samples')
    op.drop_table('campaign_metrics')
    with op.batch_alter_table('campaigns', schema=None) as batch_op:
        batch_op.drop_index('uq_campaigns_job_id')
        batch_op.drop_index(batch_op.f('ix_campaigns_content_hash'))

    op.drop_table('campaigns')
