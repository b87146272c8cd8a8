"""What the API's routes work with: the settings, the stores, the dispatcher and a few caches."""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from typing import Any

from wmrlab.api.event_notifier import EventNotifier
from wmrlab.db.engine import Database
from wmrlab.db.repositories import CampaignStore, JobStore, RunStore, TuningStore
from wmrlab.jobs.dispatcher import Dispatcher
from wmrlab.settings import Settings


@dataclass
class Services:
    settings: Settings
    db: Database
    jobs: JobStore
    runs: RunStore
    tunings: TuningStore
    campaigns: CampaignStore
    dispatcher: Dispatcher | None = None
    notifier: EventNotifier | None = None  # feeds every /events stream (started with the app)
    schema_revision: str | None = None
    _cache: dict[str, Any] = field(default_factory=dict)
    _cache_lock: threading.Lock = field(default_factory=threading.Lock)

    @classmethod
    def open(cls, settings: Settings, db: Database) -> Services:
        return cls(settings=settings, db=db, jobs=JobStore(db, settings.max_queued_per_client), runs=RunStore(db),
                   tunings=TuningStore(db), campaigns=CampaignStore(db))

    def cached(self, key: str, compute):
        """`compute()` once per server (thesis reproduction, presets)."""
        with self._cache_lock:
            if key not in self._cache:
                self._cache[key] = compute()
            return self._cache[key]

    def close_cached(self) -> None:
        """When the server stops: close what the cache holds that has a `close()` (background workers)."""
        with self._cache_lock:
            for value in self._cache.values():
                close = getattr(value, "close", None)
                if callable(close):
                    close()

    def job_queued(self) -> None:
        if self.dispatcher is not None:
            self.dispatcher.wake()

    def cancel_requested(self) -> None:
        if self.dispatcher is not None:
            self.dispatcher.cancel_requested()
