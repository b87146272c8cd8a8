"""/api/health, /api/metrics (definitions), /api/presets (the files in experiments/) and /api/thesis (the reproduction of the tables)."""

from __future__ import annotations

from dataclasses import asdict

from fastapi import APIRouter, Request, Response

from wmrlab import MODEL_VERSION, __version__
from wmrlab.api.auth import granted_scope
from wmrlab.api.deps import ServicesDep
from wmrlab.api.schemas.service import HealthBrief, HealthPublic, MetricsPublic, PluginPublic, PluginsPublic, PresetPublic, ThesisPublic
from wmrlab.core import controllers
from wmrlab.errors import WmrlabError
from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec, load_document

router = APIRouter(prefix="/api", tags=["service"])


@router.get("/health", response_model=HealthPublic | HealthBrief, responses={503: {"model": HealthPublic}})
def health(services: ServicesDep, request: Request, response: Response) -> HealthPublic | HealthBrief:
    """200 and "ok" while the database takes writes; 503 and "degraded", with the database's reason, if not.
    Without a credential only the status; the details (database, executor, jobs, plug-ins) need a read token."""
    dispatcher = services.dispatcher
    problem = services.db.write_problem()
    if problem is not None:
        response.status_code = 503
    if granted_scope(request) is None:
        return HealthBrief(status="ok" if problem is None else "degraded")
    return HealthPublic(
        status="ok" if problem is None else "degraded", database_writable=problem is None,
        database_error=problem, version=__version__, model_version=MODEL_VERSION, database=services.db.describe(),
        schema_revision=services.schema_revision,
        executor=dispatcher.executor.describe() if dispatcher else None,
        dispatcher=dispatcher.owner if dispatcher else None, jobs=services.jobs.counts(), plugins=plugins(),
    )


def plugins() -> PluginsPublic:
    """The plug-in controllers loaded at start, and those refused with the reason."""
    return PluginsPublic(
        loaded=[PluginPublic(name=c.name, source=c.source) for c in controllers.plugins_loaded()],
        refused=[PluginPublic(**r.as_dict()) for r in controllers.refused_plugins()],
    )


@router.get("/metrics", response_model=MetricsPublic)
def metrics() -> MetricsPublic:
    """Every metric's definition (formula, unit, whether lower is better ranks it) and the judgement rules."""
    from wmrlab.core.limits import LOST_TRACKING_RULE, THESIS_TORQUE_MAX
    from wmrlab.core.metric_definitions import METRIC_DEFINITIONS

    return MetricsPublic(metrics=[asdict(d) for d in METRIC_DEFINITIONS.values()],
                         lost_tracking_rule=LOST_TRACKING_RULE, thesis_torque_max=THESIS_TORQUE_MAX)


@router.get("/presets", response_model=list[PresetPublic])
def presets(services: ServicesDep) -> list[PresetPublic]:
    """Every scenario and tuning file under experiments/, as written and normalised (ready to submit)."""
    return services.cached("presets", load_presets)


def load_presets() -> list[PresetPublic]:
    from wmrlab.tuning import TuningSpec

    root = experiments_dir()
    out = []
    for path in sorted(p for p in root.rglob("*") if p.suffix in (".toml", ".json") and p.is_file()):
        try:
            document = load_document(path)
            if "population" in document or "generations" in document:
                spec = TuningSpec.parse(document, base_dir=path.parent)
                kind, controller = "tuning", spec.controller
            elif "controller" in document:
                spec = ScenarioSpec.parse(document)
                kind, controller = "scenario", spec.controller
            else:
                continue
        except WmrlabError:
            continue  # not a scenario or tuning file (e.g. tables.toml)
        out.append(PresetPublic(path=path.relative_to(root).as_posix(), kind=kind, name=document.get("name"),
                                controller=controller, document=document, normalised=spec.normalised()))
    return out


@router.get("/thesis", response_model=ThesisPublic)
def thesis(services: ServicesDep) -> ThesisPublic:
    """The thesis's RMS tables reproduced with its GA gains, beside the printed values (computed once)."""
    return services.cached("thesis", reproduction)


def reproduction() -> ThesisPublic:
    from wmrlab.thesis import reproduce

    result = reproduce()
    return ThesisPublic(rows=result.rows, headlines=result.headlines)
