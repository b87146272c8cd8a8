"""Seeds span 0 … 2**32 − 1 (TuningSpec, CampaignSpec): stored and read back unchanged on every backend."""

from __future__ import annotations

import pytest

from wmrlab.db.repositories import JobStore, TuningStore


@pytest.mark.parametrize("seed", [0, 2**31, 2**32 - 1])
def test_a_tuning_keeps_any_seed_a_spec_allows(db, seed):
    job, _ = JobStore(db).submit("tune", {})
    tunings = TuningStore(db)
    with db.write() as session:
        tuning_id = tunings.start(session, job.id, "bsc", {"seed": seed}, seed)
    assert tunings.get(tuning_id).seed == seed
    with db.write() as session:
        tunings.finish(session, tuning_id, best_gains=None, best_objective=None, stopped_by="generations",
                       result=None, seed=seed)
    assert tunings.get(tuning_id).seed == seed
