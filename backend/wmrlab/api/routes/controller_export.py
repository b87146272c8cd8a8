"""GET /api/export/controller: a stored run's or tuning's controller for the robot — its C99 export (a .zip of
wmr_controller.h and wmr_controller.c), its ROS 2 parameter file (YAML) or its parameters as JSON; the same
files as `wmrlab export controller --run ID | --tuning ID`."""

from __future__ import annotations

import io
import zipfile
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Response

from wmrlab.api.deps import ServicesDep
from wmrlab.api.schemas.common import ERRORS
from wmrlab.deploy import stored_runtime
from wmrlab.deploy.parameters import DEFAULT_NODE, json_parameters, ros2_parameters

router = APIRouter(prefix="/api/export", tags=["exports"])

Id = Annotated[int | None, Query(ge=1, le=2**62)]
_RESPONSES = {404: ERRORS[404], 422: ERRORS[422], 200: {"content": {
    "application/zip": {}, "application/yaml": {}, "application/json": {}}}}


@router.get("/controller", responses=_RESPONSES)
def controller_export(
    services: ServicesDep, run: Id = None, tuning: Id = None,
    format: Literal["c", "ros2-params", "json"] = "c",  # noqa: A002 - the query parameter's name
    output: Literal["torque", "wheel_speed"] = "torque",
    node: Annotated[str, Query(min_length=1, max_length=64, pattern="^[A-Za-z][A-Za-z0-9_]*$")] = DEFAULT_NODE,
) -> Response:
    """The controller of stored run `run` (its scenario and gains) or tuning `tuning` (its first scenario with
    the best gains), exactly one of them."""
    runtime = stored_runtime(services.db, run=run, tuning=tuning, output=output)
    stem = f"run-{run}" if run is not None else f"tuning-{tuning}"
    if format == "c":
        from wmrlab.deploy.c_export import export_c

        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
            for name, text in export_c(runtime).files().items():
                archive.writestr(name, text)
        return _download(buffer.getvalue(), "application/zip", f"wmr_controller-{stem}.zip")
    if format == "ros2-params":
        return _download(ros2_parameters(runtime, node).encode(), "application/yaml", f"{node}-{stem}.yaml")
    return _download(json_parameters(runtime).encode(), "application/json", f"controller-{stem}.json")


def _download(content: bytes, media_type: str, filename: str) -> Response:
    return Response(content, media_type=media_type,
                    headers={"Content-Disposition": f'attachment; filename="{filename}"'})
