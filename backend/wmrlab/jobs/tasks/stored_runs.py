"""Store-or-reuse: the runs a task stores, each simulated only when no run with its content hash is stored
already (that run is then reused in its slot)."""

from __future__ import annotations

from typing import Any

from wmrlab.core import simulate
from wmrlab.db.records import NewRun
from wmrlab.jobs.context import TaskContext
from wmrlab.jobs.tasks.runs import new_run
from wmrlab.scenario import ScenarioSpec


class StoredRuns:
    """One job's runs by slot: `computed` (to store), `reused` (slot -> id of the stored run) and, when each
    is written as soon as it is simulated (`write_each`: its series is not kept), `stored` (slot -> id)."""

    def __init__(self, ctx: TaskContext, write_each: bool = False):
        self.ctx = ctx
        self.write_each = write_each
        self.computed: list[NewRun] = []
        self.reused: dict[int, int] = {}
        self.stored: dict[int, int] = {}
        self.forced = False  # a run simulated again although one with its hash is stored (`force`)
        self.tunings: dict[int, int] = {}  # reused run id -> the tuning whose gains this job ran with it

    def add(self, slot: int, spec: ScenarioSpec, *, reuse: bool = True, **run: Any) -> bool:
        """Simulate `spec` as run `slot`, or (with `reuse`) take the stored run with its hash; True when it
        was simulated. `run`: the keywords of `new_run` besides the job and the attempt (labels, tags, …)."""
        self.forced |= not reuse
        if reuse:
            existing = self.ctx.runs.find_by_hash(spec.content_hash())
            if existing is not None:
                self.reused[slot] = existing
                if run.get("tuning_id") is not None:
                    self.tunings[existing] = run["tuning_id"]
                return False
        new = new_run(slot, spec, simulate(spec.to_setup()), job_id=self.ctx.job_id,
                      attempt=self.ctx.lease.attempt, **run)
        if not self.write_each:
            self.computed.append(new)
            return True
        run_id, same_hash = self.ctx.store_run(new, dedupe=reuse)
        (self.reused if same_hash else self.stored)[slot] = run_id
        return True

    def complete(self, **finish: Any) -> list[int]:
        """Store them and finish the job in one fenced transaction (`TaskContext.complete`'s keywords); a run
        another job stored meanwhile is reused, unless the job forces its runs. A reused run without a tuning
        is labelled with the tuning whose gains this job ran, in the same transaction."""
        before = finish.pop("before", None)

        def link_then(session) -> None:
            for run_id, tuning_id in self.tunings.items():
                self.ctx.runs.link_tuning(session, run_id, tuning_id)
            if before is not None:
                before(session)

        return self.ctx.complete(self.computed, self.reused, stored=self.stored,
                                 **{"dedupe": not self.forced, **finish, "before": link_then})
