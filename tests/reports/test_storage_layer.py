"""The reports compute from the records they are handed: no module of `wmrlab.reports` imports the storage
layer (`wmrlab.db`), in a function body included; the records they read are declared below both
(`wmrlab.records`)."""

from __future__ import annotations

from pathlib import Path

import wmrlab
from tests.test_layering import _module_name, imports
from wmrlab.db import records as db_records
from wmrlab.db.repositories import campaigns
from wmrlab.records.campaigns import CampaignRecord
from wmrlab.records.runs import RunRecord
from wmrlab.records.tunings import TuningRecord

REPORTS = Path(wmrlab.__file__).resolve().parent / "reports"


def test_no_module_of_the_reports_imports_the_storage_layer():
    modules = sorted(REPORTS.rglob("*.py"))
    assert len(modules) > 30
    found = []
    for path in modules:
        name, is_package = _module_name(path)
        named = imports(path.read_text(encoding="utf-8"), name, is_package)
        found += [f"{name}:{line} imports {what}" for line, what in named
                  if what == "wmrlab.db" or what.startswith("wmrlab.db.")]
    assert found == []


def test_the_repositories_hand_out_the_one_record_type_of_each_concept():
    assert db_records.RunRecord is RunRecord and db_records.TuningRecord is TuningRecord
    assert campaigns.CampaignRecord is CampaignRecord
