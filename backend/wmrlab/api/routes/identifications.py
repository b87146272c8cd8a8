"""/api/identifications: a torque-driven robot identified from a log uploaded as the request's body (CSV,
MCAP, rosbag2 SQLite or ROS 1 bag; at most the service's body limit, WMRLAB_MAX_BODY_BYTES) against a robot
preset, answered at once (a second or so) and stored once it succeeded: the estimates, the figures, the
robot file and the residuals (to draw the residual plot again), never the log's bytes. No path is ever taken
from the request: the file's name is a label."""

from __future__ import annotations

import dataclasses
import re
import tempfile
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from fastapi import APIRouter, Query, Request, Response
from starlette.concurrency import run_in_threadpool

from wmrlab.api.admission import ClientDep
from wmrlab.api.deps import ServicesDep
from wmrlab.api.routes.deletions import ANSWERS, Id
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.deletions import DeletionPublic
from wmrlab.api.schemas.identifications import IdentificationBrief, IdentificationPage, IdentificationPublic
from wmrlab.db.repositories.identifications import IdentificationStore
from wmrlab.errors import SpecError, UsageError
from wmrlab.records.identifications import IdentificationRecord

router = APIRouter(prefix="/api/identifications", tags=["identifications"])

LogFormat = Literal["csv", "mcap", "db3", "bag"]
_TOPIC = Query(min_length=2, max_length=200, pattern=r"^/[A-Za-z0-9_/~]+$")
_BINARY = {"schema": {"type": "string", "format": "binary"}}
_BODY = {"requestBody": {"required": True, "description": "The log file's bytes",
                         "content": {"application/octet-stream": _BINARY}}}
_TOML = {200: {"content": {"application/toml": {"schema": {"type": "string"}}},
               "description": "The robot file"}, 404: ERRORS[404]}
_LABEL = 200  # characters of a name or a file name kept
_CONTROL = re.compile(r"[\x00-\x1f\x7f]+")


def label(text: str | None) -> str:
    """A user's name or file name as a label: its last path part only, control characters as one space,
    stripped and at most `_LABEL` characters."""
    last = re.split(r"[/\\]", text or "")[-1]
    return _CONTROL.sub(" ", last).strip()[:_LABEL]


def _identify(data: bytes, log_format: str, robot: str, holdout: float, wheels: str, topics: tuple[str, ...],
              rigid_body: bool, source: str):
    """The Identification of the log's bytes, named `source`; with the motors' constants when the log has
    their currents (the preset's motor kept for the gear ratio and the limits)."""
    from wmrlab.identification import identify
    from wmrlab.logs import LogTopics, read_log
    from wmrlab.scenario import robots

    preset = robots.get(robot)
    joint_states, odom, cmd_vel, motor_states = topics
    read = LogTopics(joint_states, odom, cmd_vel, tuple(w.strip() for w in wheels.split(",")), motor_states)
    with tempfile.TemporaryDirectory(prefix="wmrlab-log-") as directory:
        path = Path(directory) / f"log.{log_format}"
        path.write_bytes(data)
        try:
            series = read_log(path, read)
        except SpecError:
            raise
        except UsageError as exc:
            reason = str(exc).replace(str(path), "the log")
            raise SpecError("body", f"{len(data)} bytes",
                            f"a {log_format} log wmrlab can read: {reason}") from None
    result = identify(series, preset.robot, robot, holdout, rigid_body, preset.motor)
    return dataclasses.replace(result, source=source)


def _residuals(residuals: dict[str, np.ndarray]) -> dict[str, list[float]]:
    """t, v and ω at the samples the residual plot draws (at most its MAX_POINTS, every extremum kept)."""
    from wmrlab.reports.figures.downsample import minmax_indices
    from wmrlab.reports.figures.identification import CHANNELS, MAX_POINTS

    columns = np.column_stack([np.asarray(residuals[name], dtype=float) for name, _, _ in CHANNELS])
    keep = minmax_indices(np.nan_to_num(columns), MAX_POINTS)
    return {name: np.asarray(residuals[name], dtype=float)[keep].tolist() for name in ("t", "v", "omega")}


def _store_result(store: IdentificationStore, result, name: str | None, client: str) -> int:
    from wmrlab.identification import preset_text

    data = {k: v for k, v in result.as_dict().items() if k not in ("source", "base")}  # stored as columns
    return store.create(name=name, base=result.base_name, source=result.source, client=client, result=data,
                        robot_file=preset_text(result), residuals=_residuals(result.residuals))


def _public(record: IdentificationRecord) -> IdentificationPublic:
    from wmrlab.reports.figures.identification import residual_figure

    series = {k: np.array([np.nan if x is None else x for x in v], dtype=float)
              for k, v in record.residuals.items()}
    figure = residual_figure(series["t"], series, record.result["heldout"]["from"], record.source)
    return IdentificationPublic.of(record, figure)


def _store(services) -> IdentificationStore:
    return IdentificationStore(services.db)


@router.post("", response_model=IdentificationPublic, status_code=201, openapi_extra=_BODY,
             responses={k: ERRORS[k] for k in (413, 422)})
async def create_identification(
        request: Request, services: ServicesDep, client: ClientDep,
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
        motor_states: Annotated[str, _TOPIC] = "/dynamic_joint_states",
        rigid_body: Annotated[bool, Query(description="The rigid body's equations, with the terms m d ω² and "
                                          "m d ω v wmrlab's model leaves out (a log of MuJoCo's plant)")
                              ] = False,
        name: Annotated[str | None, Query(max_length=_LABEL, description="A name to list it by")] = None,
        source: Annotated[str | None, Query(max_length=1000, description="The log file's name, a label only "
                                            "(never opened); by default upload.FORMAT")] = None
) -> IdentificationPublic:
    """Identify the effective mass, effective yaw inertia and wheel friction from the uploaded log, with
    confidence intervals, the held-out prediction against the base robot and the identified [robot] table;
    stored (201) once it succeeded, never when the log is refused."""
    data = await request.body()
    if not data:
        raise SpecError("body", 0, "allowed: the log file's bytes (Content-Type: application/octet-stream)")
    shown = label(source) or f"upload.{log_format}"
    topics = (joint_states, odom, cmd_vel, motor_states)
    result = await run_in_threadpool(_identify, data, log_format, robot, holdout, wheels, topics, rigid_body,
                                     shown)
    store = _store(services)
    identification_id = await run_in_threadpool(_store_result, store, result, label(name) or None, client)
    return await run_in_threadpool(lambda: _public(store.get(identification_id)))


@router.get("", response_model=IdentificationPage, responses={422: ERRORS[422]})
def list_identifications(services: ServicesDep, limit: Annotated[int, Query(ge=1, le=200)] = 20,
                         offset: Annotated[int, Query(ge=0, le=10**9)] = 0) -> IdentificationPage:
    """Newest first, with their estimates and held-out prediction (GET …/{id} has the rest)."""
    items, total = _store(services).list(limit=limit, offset=offset)
    return IdentificationPage(items=[IdentificationBrief.of(i) for i in items], total=total, limit=limit,
                              offset=offset)


@router.get("/{identification_id}", response_model=IdentificationPublic, responses={404: ERRORS[404]})
def get_identification(services: ServicesDep, identification_id: Id) -> IdentificationPublic:
    return _public(_store(services).get(identification_id))


@router.get("/{identification_id}/robot.toml", response_class=Response, responses=_TOML)
def robot_file(services: ServicesDep, identification_id: Id) -> Response:
    """The identified robot file (`wmrlab identify -o`): a scenario names it as `robot = "FILE"`."""
    text = _store(services).get(identification_id).robot_file
    return Response(text, media_type="application/toml", headers={
        "Content-Disposition": f'attachment; filename="identification-{identification_id}.toml"'})


@router.get("/{identification_id}/deletion", response_model=DeletionPublic, responses=ANSWERS)
def identification_deletion(services: ServicesDep, identification_id: Id) -> DeletionPublic:
    """What DELETE /api/identifications/{id} would remove: the identification alone."""
    return DeletionPublic.of(_store(services).plan_delete(identification_id))


@router.delete("/{identification_id}", response_model=DeletionPublic, responses=ANSWERS)
def delete_identification(services: ServicesDep, identification_id: Id) -> DeletionPublic:
    """The stored identification (its robot file and residuals with it)."""
    return DeletionPublic.of(_store(services).delete(identification_id))
