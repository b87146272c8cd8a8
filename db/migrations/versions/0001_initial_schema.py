"""Initial schema: jobs and their events, scenarios, runs with tags and series, tunings with history.

Revision ID: 0001
Revises:
Create Date: 2026-12-13 19:23:37.069716
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op


revision = '0001'
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table('jobs',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('kind', sa.String(length=32), nullable=False),
    sa.Column('payload', sa.JSON(), nullable=False),
    sa.Column('status', sa.String(length=16), nullable=False),
    sa.Column('progress', sa.Float(), nullable=False),
    sa.Column('attempts', sa.Integer(), nullable=False),
    sa.Column('max_attempts', sa.Integer(), nullable=False),
    sa.Column('lease_owner', sa.String(length=128), nullable=True),
    sa.Column('lease_expires_at', sa.DateTime(), nullable=True),
    sa.Column('cancel_requested', sa.Boolean(), nullable=False),
    sa.Column('error', sa.Text(), nullable=True),
    sa.Column('result', sa.JSON(), nullable=True),
    sa.Column('idempotency_key', sa.String(length=200), nullable=True),
    sa.Column('request_hash', sa.String(length=64), nullable=True),
    sa.Column('created_at', sa.DateTime(), nullable=False),
    sa.Column('started_at', sa.DateTime(), nullable=True),
    sa.Column('finished_at', sa.DateTime(), nullable=True),
    sa.Column('updated_at', sa.DateTime(), nullable=False),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_jobs')),
    sa.UniqueConstraint('idempotency_key', name=op.f('uq_jobs_idempotency_key'))
    )
    with op.batch_alter_table('jobs', schema=None) as batch_op:
        batch_op.create_index('ix_jobs_status_id', ['status', 'id'], unique=False)
        batch_op.create_index('ix_jobs_status_lease', ['status', 'lease_expires_at'], unique=False)

    op.create_table('scenarios',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('hash', sa.String(length=64), nullable=False),
    sa.Column('trajectory', sa.String(length=32), nullable=False),
    sa.Column('body', sa.JSON(), nullable=False),
    sa.Column('created_at', sa.DateTime(), nullable=False),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_scenarios')),
    sa.UniqueConstraint('hash', name=op.f('uq_scenarios_hash'))
    )
    op.create_table('job_events',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('job_id', sa.Integer(), nullable=False),
    sa.Column('event', sa.String(length=32), nullable=False),
    sa.Column('data', sa.JSON(), nullable=False),
    sa.Column('created_at', sa.DateTime(), nullable=False),
    sa.ForeignKeyConstraint(['job_id'], ['jobs.id'], name=op.f('fk_job_events_job_id_jobs'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_job_events'))
    )
    with op.batch_alter_table('job_events', schema=None) as batch_op:
        batch_op.create_index('ix_job_events_job_id_id', ['job_id', 'id'], unique=False)

    op.create_table('tunings',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('job_id', sa.Integer(), nullable=True),
    sa.Column('controller', sa.String(length=16), nullable=False),
    sa.Column('spec', sa.JSON(), nullable=False),
    sa.Column('seed', sa.Integer(), nullable=True),
    sa.Column('best_gains', sa.JSON(), nullable=True),
    sa.Column('best_objective', sa.Float(), nullable=True),
    sa.Column('stopped_by', sa.String(length=32), nullable=True),
    sa.Column('result', sa.JSON(), nullable=True),
    sa.Column('created_at', sa.DateTime(), nullable=False),
    sa.Column('finished_at', sa.DateTime(), nullable=True),
    sa.ForeignKeyConstraint(['job_id'], ['jobs.id'], name=op.f('fk_tunings_job_id_jobs'), ondelete='SET NULL'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_tunings'))
    )
    with op.batch_alter_table('tunings', schema=None) as batch_op:
        batch_op.create_index('uq_tunings_job_id', ['job_id'], unique=True)

    op.create_table('runs',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('job_id', sa.Integer(), nullable=True),
    sa.Column('job_slot', sa.Integer(), nullable=True),
    sa.Column('scenario_id', sa.Integer(), nullable=False),
    sa.Column('tuning_id', sa.Integer(), nullable=True),
    sa.Column('content_hash', sa.String(length=64), nullable=False),
    sa.Column('scenario_hash', sa.String(length=64), nullable=False),
    sa.Column('name', sa.String(length=200), nullable=True),
    sa.Column('notes', sa.Text(), nullable=True),
    sa.Column('controller', sa.String(length=16), nullable=False),
    sa.Column('trajectory', sa.String(length=32), nullable=False),
    sa.Column('initial_pose', sa.JSON(), nullable=False),
    sa.Column('disturbance_amplitude', sa.Float(), nullable=False),
    sa.Column('duration', sa.Float(), nullable=False),
    sa.Column('dt', sa.Float(), nullable=False),
    sa.Column('gains', sa.JSON(), nullable=False),
    sa.Column('scenario', sa.JSON(), nullable=False),
    sa.Column('provenance', sa.JSON(), nullable=False),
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
    sa.Column('created_at', sa.DateTime(), nullable=False),
    sa.ForeignKeyConstraint(['job_id'], ['jobs.id'], name=op.f('fk_runs_job_id_jobs'), ondelete='SET NULL'),
    sa.ForeignKeyConstraint(['scenario_id'], ['scenarios.id'], name=op.f('fk_runs_scenario_id_scenarios')),
    sa.ForeignKeyConstraint(['tuning_id'], ['tunings.id'], name=op.f('fk_runs_tuning_id_tunings'), ondelete='SET NULL'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_runs'))
    )
    with op.batch_alter_table('runs', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_runs_content_hash'), ['content_hash'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_controller'), ['controller'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_itae'), ['itae'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_rms_epose'), ['rms_epose'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_scenario_hash'), ['scenario_hash'], unique=False)
        batch_op.create_index('ix_runs_scenario_id', ['scenario_id'], unique=False)
        batch_op.create_index(batch_op.f('ix_runs_trajectory'), ['trajectory'], unique=False)
        batch_op.create_index('uq_runs_job_slot', ['job_id', 'job_slot'], unique=True)

    op.create_table('tuning_generations',
    sa.Column('tuning_id', sa.Integer(), nullable=False),
    sa.Column('generation', sa.Integer(), nullable=False),
    sa.Column('best', sa.Float(), nullable=False),
    sa.Column('mean', sa.Float(), nullable=False),
    sa.Column('worst', sa.Float(), nullable=False),
    sa.Column('best_gains', sa.JSON(), nullable=False),
    sa.Column('evaluations', sa.Integer(), nullable=False),
    sa.Column('elapsed', sa.Float(), nullable=False),
    sa.Column('eta', sa.Float(), nullable=True),
    sa.ForeignKeyConstraint(['tuning_id'], ['tunings.id'], name=op.f('fk_tuning_generations_tuning_id_tunings'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('tuning_id', 'generation', name=op.f('pk_tuning_generations'))
    )
    op.create_table('run_series',
    sa.Column('run_id', sa.Integer(), nullable=False),
    sa.Column('channels', sa.JSON(), nullable=False),
    sa.Column('samples', sa.Integer(), nullable=False),
    sa.Column('encoding', sa.String(length=32), nullable=False),
    sa.Column('data', sa.LargeBinary(), nullable=False),
    sa.ForeignKeyConstraint(['run_id'], ['runs.id'], name=op.f('fk_run_series_run_id_runs'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('run_id', name=op.f('pk_run_series'))
    )
    op.create_table('run_tags',
    sa.Column('run_id', sa.Integer(), nullable=False),
    sa.Column('tag', sa.String(length=64), nullable=False),
    sa.Column('position', sa.Integer(), nullable=False),
    sa.ForeignKeyConstraint(['run_id'], ['runs.id'], name=op.f('fk_run_tags_run_id_runs'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('run_id', 'tag', name=op.f('pk_run_tags'))
    )
    with op.batch_alter_table('run_tags', schema=None) as batch_op:
        batch_op.create_index('ix_run_tags_tag', ['tag'], unique=False)



def downgrade() -> None:
    with op.batch_alter_table('run_tags', schema=None) as batch_op:
        batch_op.drop_index('ix_run_tags_tag')

    op.drop_table('run_tags')
    op.drop_table('run_series')
    op.drop_table('tuning_generations')
    with op.batch_alter_table('runs', schema=None) as batch_op:
        batch_op.drop_index('uq_runs_job_slot')
        batch_op.drop_index(batch_op.f('ix_runs_trajectory'))
        batch_op.drop_index('ix_runs_scenario_id')
        batch_op.drop_index(batch_op.f('ix_runs_scenario_hash'))
        batch_op.drop_index(batch_op.f('ix_runs_rms_epose'))
        batch_op.drop_index(batch_op.f('ix_runs_itae'))
        batch_op.drop_index(batch_op.f('ix_runs_controller'))
        batch_op.drop_index(batch_op.f('ix_runs_content_hash'))

    op.drop_table('runs')
    with op.batch_alter_table('tunings', schema=None) as batch_op:
        batch_op.drop_index('uq_tunings_job_id')

    op.drop_table('tunings')
    with op.batch_alter_table('job_events', schema=None) as batch_op:
        batch_op.drop_index('ix_job_events_job_id_id')

    op.drop_table('job_events')
    op.drop_table('scenarios')
    with op.batch_alter_table('jobs', schema=None) as batch_op:
        batch_op.drop_index('ix_jobs_status_lease')
        batch_op.drop_index('ix_jobs_status_id')

    op.drop_table('jobs')
