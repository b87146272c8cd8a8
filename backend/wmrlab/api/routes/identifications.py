"""POST /api/identifications: identify a torque-driven robot from a log uploaded as the request's body (CSV,
MCAP, rosbag2 SQLite or ROS 1 bag; at most the service's body limit, WMRLAB_MAX_BODY_BYTES) against a robot
preset. Answered at once (a second or so) with the residual plot as Plotly figure JSON; nothing is stored
and no path is ever taken from the request."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request
from starlette.concurrency import run_in_threadpool

from wmrlab.api.admission import ClientDep
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.identifications import IdentificationPublic
from wmrlab.errors import SpecError, UsageError

router = APIRouter(prefix="/api/identifications", tags=["identifications"])

LogFormat = Literal["csv", "mcap", "db3", "bag"]
_TOPIC = Query(min_length=2, max_length=200, pattern=r"^/[A-Za-z0-9_/~]+$")
_BINARY = {"schema": {"type": "string", "format": "binary"}}
_BODY = {"requestBody": {"required": True, "description": "The log file's bytes",
                         "content": {"application/octet-stream": _BINARY}}}


def _identify(data: bytes, log_format: str, robot: str, holdout: float, wheels: str, joint_states: str,
              odom: str, cmd_vel: str, rigid_body: bool = False) -> IdentificationPublic:
    from wmrlab.identification import identify
    from wmrlab.logs import LogTopics, read_log
    from wmrlab.reports.figures.identification import residual_figure
    from wmrlab.scenario import robots

    base = robots.get(robot).robot
    topics = LogTopics(joint_states, odom, cmd_vel, tuple(w.strip() for w in wheels.split(",")))
    with tempfile.TemporaryDirectory(prefix="wmrlab-log-") as directory:
        path = Path(directory) / f"log.{log_format}"
        path.write_bytes(data)
        try:
            series = read_log(path, topics)
        except SpecError:
            raise
        except UsageError as exc:
            reason = str(exc).replace(str(path), "the log")
            raise SpecError("body", f"{len(data)} bytes",
                            f"a {log_format} log wmrlab can read: {reason}") from None
    result = identify(series, base, robot, holdout, rigid_body)
    figure = residual_figure(result.residuals["t"], result.residuals, result.heldout["from"])
    return IdentificationPublic.of(result).model_copy(update={"residual_figure": figure})


@router.post("", response_model=IdentificationPublic, openapi_extra=_BODY,
             responses={k: ERRORS[k] for k in (413, 422)})
async def create_identification(
        request: Request, client: ClientDep,
        log_format: Annotated[LogFormat, Query(alias="format", description="The log's file type")],
        robot: Annotated[str, Query(min_length=1, max_length=100,
                                    description="The base robot preset")] = "thesis",
        holdout: Annotated[float, Query(gt=0, lt=1,
                                        description="The end of the log kept out and predicted")] = 0.3,
        wheels: Annotated[str, Query(min_length=3, max_length=401,
                                     description="The right and left wheel joints' names, comma-separated")
                          ] = "wheel_right_joint,wheel_left_joint",
        joint_states: Annotated[str, _TOPIC] = "/joint_states", odom: Annotated[str, _TOPIC] = "/odom",
        cmd_vel: Annotated[str, _TOPIC] = "/cmd_vel",
        rigid_body: Annotated[bool, Query(description="The rigid body's equations, with the terms m d ω² and "
                                          "m d ω v wmrlab's model leaves out (a log of MuJoCo's plant)")
                              ] = False) -> IdentificationPublic:
    """Identify the effective mass, effective yaw inertia and wheel friction from the uploaded log, with
    confidence intervals, the held-out prediction against the base robot and the identified [robot] table."""
    data = await request.body()
    if not data:
        raise SpecError("body", 0, "allowed: the log file's bytes (Content-Type: application/octet-stream)")
    return await run_in_threadpool(_identify, data, log_format, robot, holdout, wheels, joint_states, odom,
                                   cmd_vel, rigid_body)
