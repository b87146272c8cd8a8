"""The body and answer of POST /api/runs/tags: tags added to and removed from many runs at once."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, Field, model_validator

from wmrlab.api.schemas.common import Strict
from wmrlab.api.schemas.jobs import Tag
from wmrlab.db.repositories.deletions import MAX_BULK_RUNS

RunIdValue = Annotated[int, Field(ge=1, le=2**62)]


class RunTagsUpdate(Strict):
    ids: list[RunIdValue] = Field(min_length=1, max_length=MAX_BULK_RUNS, description="The runs to tag")
    add: list[Tag] = Field(default_factory=list, max_length=20, description="Tags each run gets (after its own)")
    remove: list[Tag] = Field(default_factory=list, max_length=20, description="Tags taken from each run")

    @model_validator(mode="after")
    def _something_to_do(self) -> RunTagsUpdate:
        if not self.add and not self.remove:
            raise ValueError("give at least one tag in add or remove")
        return self


class RunTagsChanged(BaseModel):
    runs: int = Field(description="How many runs were named")
    changed: int = Field(description="How many of them gained or lost a tag")
