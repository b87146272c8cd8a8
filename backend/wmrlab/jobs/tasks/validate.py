"""The `validate` task: a stored tuning's best distinct gain sets re-simulated in another physics engine and
in wmrlab's model (`wmrlab.tuning.validation`), the outcome stored in the tuning's result as `validation`."""

from __future__ import annotations

from typing import Any

from wmrlab.jobs.context import TaskContext


def validate_task(payload: dict[str, Any], ctx: TaskContext) -> str:
    from wmrlab.tuning import TuningSpec
    from wmrlab.tuning.validate_spec import ValidateSpec
    from wmrlab.tuning.validation import validate_tuning

    record = ctx.tunings.get(int(payload["tuning_id"]))
    spec = TuningSpec.parse(record.spec, max_work=None)  # admitted when the tuning was
    validate = ValidateSpec.model_validate(payload.get("validate") or {})
    ctx.report(0.0)
    result = record.result or {}
    validation = validate_tuning(spec, [report.as_dict() for report in record.history],
                                 (result.get("front") or []) + (result.get("leaders") or []), validate)
    ctx.complete([], {}, extra={"tuning_id": record.id, "validation": validation},
                 before=lambda session: ctx.tunings.set_validation(session, record.id, validation))
    return "succeeded"
