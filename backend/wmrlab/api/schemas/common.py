"""Shapes shared by every resource: error bodies and pages."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict


class Strict(BaseModel):
    """Request bodies: unknown fields rejected, no NaN or infinity."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class FieldError(BaseModel):
    field: str
    value: Any = None
    message: str


class ErrorBody(BaseModel):
    """Every error answer: what was wrong with which field, the value given and what is allowed."""

    detail: list[FieldError]


ERRORS = {
    404: {"model": ErrorBody, "description": "No such id"},
    409: {"model": ErrorBody, "description": "Not allowed in the current state"},
    413: {"model": ErrorBody, "description": "Request body too large"},
    422: {"model": ErrorBody, "description": "Invalid input; each entry names the field"},
}
