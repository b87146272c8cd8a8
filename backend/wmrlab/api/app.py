"""The FastAPI application: wires the routers, the error shape, the body limit and the embedded dispatcher."""

from __future__ import annotations

import logging
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.middleware.gzip import GZipMiddleware

from wmrlab import __version__
from wmrlab.api.admission import SubmissionRate
from wmrlab.api import access_log
from wmrlab.api.auth import Authenticator, AuthMiddleware
from wmrlab.api.body_limit import BodyLimitMiddleware
from wmrlab.api.errors import install_error_handlers
from wmrlab.api.event_notifier import EventNotifier
from wmrlab.api.login_attempts import LoginAttempts
from wmrlab.api.lone_surrogates import LoneSurrogateMiddleware
from wmrlab.api.request_guard import RequestGuardMiddleware
from wmrlab.api.routes import sessions
from wmrlab.api.routes import (benchmarks, campaigns, compare, controllers, deletions, docs, exports, figures, frontend,
                               guide, home, jobs, login, run_tags, runs, service, thesis_exports, thesis_realistic,
                               trajectories, tunings)
from wmrlab.api.routes import identifications, robots, tuning_validation, usage
from wmrlab.api.routes import controller_export, defaults
from wmrlab.api.security_headers import SecurityHeadersMiddleware
from wmrlab.api.services import Services
from wmrlab.db.engine import connect
from wmrlab.db.migrate import ensure_schema
from wmrlab.db.repositories.login_codes import LoginCodes
from wmrlab.db.repositories.sessions import SessionStore
from wmrlab.db.repositories.tokens import TokenStore
from wmrlab.settings import Settings

log = logging.getLogger("wmrlab.api")


def create_app(settings: Settings | None = None, *, dispatch: bool = True) -> FastAPI:
    """The service. With `dispatch` and `settings.workers` > 0 it runs jobs itself on a local process pool;
    otherwise it only queues them for `wmrlab worker` processes."""
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        db = connect(settings.database_url, settings.sqlite_busy_timeout)
        access_log.install()  # login codes never in a log line
        services = Services.open(settings, db)
        services.schema_revision = ensure_schema(db)
        if dispatch and settings.workers > 0:
            from wmrlab.jobs.dispatcher import Dispatcher
            from wmrlab.jobs.executor import make_executor

            executor = make_executor(settings.executor, settings.workers, settings.numba_threads())
            services.dispatcher = Dispatcher(db, executor, settings).start()
            log.info("dispatcher %s: %s", services.dispatcher.owner, executor.describe())
        services.notifier = await EventNotifier(services.jobs, encode=jobs.server_sent_event).start()
        app.state.services = services
        try:
            yield
        finally:
            await services.notifier.stop()
            if services.dispatcher is not None:
                # a second for jobs about to end; the rest go back to the queue as after a crash and their pool
                # processes are killed, compiling or not: the server stops within seconds in every state
                services.dispatcher.stop(grace=1.0)
            services.close_cached()

    app = FastAPI(
        title="wmrlab",
        version=__version__,
        summary="Simulate, GA-tune and compare trajectory-tracking controllers for two-wheeled mobile robots",
        lifespan=lifespan,
        docs_url=None,  # served from local assets by routes.docs
        redoc_url=None,
    )
    install_error_handlers(app)
    # deletions first: its /api/runs/deletion would otherwise be taken for a run id by /api/runs/{run_id}
    for module in (deletions, run_tags, jobs, runs, compare, tunings, campaigns, benchmarks, service, thesis_realistic,
                   controllers, trajectories, exports, figures, home, thesis_exports):
        app.include_router(module.router)
    app.include_router(robots.router)
    app.include_router(defaults.router)
    app.include_router(identifications.router)
    app.include_router(tuning_validation.router)
    app.include_router(controller_export.router)
    app.include_router(usage.router)
    app.include_router(login.router)
    app.include_router(login.api)
    app.include_router(sessions.router)
    app.include_router(guide.router)
    docs.mount_docs(app)
    frontend.mount_frontend(app)
    app.state.settings = settings
    app.state.submission_rate = SubmissionRate(settings.submissions_per_minute)
    app.state.login_attempts = LoginAttempts(settings.login_attempts_per_minute)
    auth_db = connect(settings.database_url, settings.sqlite_busy_timeout)
    app.state.authenticator = Authenticator(TokenStore(auth_db), SessionStore(auth_db))
    app.state.login_codes = LoginCodes(auth_db)
    # outermost last: headers on every answer, then Host and Origin, the body limit, the token, the body's text
    # Plotly's bundle and full-resolution series compress several-fold; SSE streams are left alone.
    app.add_middleware(GZipMiddleware, minimum_size=1024, compresslevel=5)
    app.add_middleware(LoneSurrogateMiddleware)
    app.add_middleware(AuthMiddleware, authenticator=app.state.authenticator, required=settings.auth_required())
    app.add_middleware(BodyLimitMiddleware, max_bytes=settings.max_body_bytes)
    app.add_middleware(RequestGuardMiddleware, settings=settings)
    app.add_middleware(SecurityHeadersMiddleware)
    return app
