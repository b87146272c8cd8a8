"""Taking turns on the workers: a long job polls whether to stop (a cancel, a lost lease) or to yield its worker
to another client's waiting job (`JobStore.should_yield`), at most every `YIELD_CHECK_SECONDS` for the latter."""

from __future__ import annotations

import time

from wmrlab.jobs.context import TaskContext

YIELD_CHECK_SECONDS = 0.5
YIELD_REASON = "yielded its worker to another client's waiting job; resumes where it stopped"


class Turns:
    """`should_stop` for a runner: True on a cancel, or once the job should yield (then `yielded` is True)."""

    def __init__(self, ctx: TaskContext):
        self.ctx = ctx
        self.yielded = False
        self._next_check = time.monotonic() + YIELD_CHECK_SECONDS

    def __call__(self) -> bool:
        if self.yielded or self.ctx.should_stop():
            return True
        now = time.monotonic()
        if now >= self._next_check:
            self._next_check = now + YIELD_CHECK_SECONDS
            self.yielded = self.ctx.jobs.should_yield(self.ctx.lease)
        return self.yielded

    def hand_back(self, checkpoint: dict) -> str:
        """Save the checkpoint and requeue the job (the attempt not counted); the task's return value."""
        return "yielded" if self.ctx.jobs.save_checkpoint(self.ctx.lease, checkpoint, YIELD_REASON) else "fenced"
