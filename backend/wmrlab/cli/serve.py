"""`wmrlab serve`: the REST API, the dashboard and (unless --workers 0) a dispatcher on a local process pool."""

from __future__ import annotations

import atexit
import logging
import os
import signal
import sys
from typing import NoReturn

import typer

from wmrlab.errors import UsageError, WmrlabError


def serve_command(
    host: str = typer.Option(None, "--host", help="Address to listen on [default: 127.0.0.1, WMRLAB_HOST]."),
    port: int = typer.Option(None, "--port", help="Port [default: 8000, WMRLAB_PORT]."),
    workers: int = typer.Option(None, "--workers", help="Pool processes running jobs here; 0: API only "
                                                        "[default: the number of cores, WMRLAB_WORKERS]."),
    db: str = typer.Option(None, "--db", help="Database URL [default: sqlite:///db/wmrlab.sqlite, "
                                              "WMRLAB_DATABASE_URL]."),
    executor: str = typer.Option(None, "--executor", help="Where jobs run: local (a process pool of --workers) "
                                                          "or dask://HOST:PORT, a Dask scheduler "
                                                          "[default: local, WMRLAB_EXECUTOR]."),
    log_level: str = typer.Option(None, "--log-level", help="debug, info, warning, error [default: info]."),
    auth: str = typer.Option(None, "--auth", help="required (a token or a login session for every request, "
                                                  "loopback included) or off (everyone who reaches the port is "
                                                  "admin: for tests) [default: required, WMRLAB_AUTH]."),
    insecure: bool = typer.Option(False, "--insecure", help="Allow --auth off on an address beyond loopback."),
    trusted_proxy: list[str] = typer.Option(None, "--trusted-proxy", metavar="ADDR",
                                            help="A reverse proxy whose X-Forwarded-For names the client "
                                                 "(repeatable) [default: none, WMRLAB_TRUSTED_PROXIES]."),
) -> None:
    """Serve the API and dashboard; a new database is created, an outdated one must be upgraded first."""
    import uvicorn

    from wmrlab.api import create_app
    from wmrlab.db.engine import connect
    from wmrlab.db.migrate import ensure_schema
    from wmrlab.settings import Settings

    settings = Settings().with_overrides(host=host, port=port, workers=workers, database_url=db,
                                         executor=executor, log_level=log_level, auth=auth,
                                         trusted_proxies=",".join(trusted_proxy) if trusted_proxy else None)
    configure_logging(settings.log_level)
    database = connect(settings.database_url, settings.sqlite_busy_timeout)
    revision = ensure_schema(database)
    from wmrlab.db.schema_objects import require_migrations_schema

    require_migrations_schema(database, revision, "serving it")  # a planted trigger runs on every write
    from wmrlab.db.repositories.tokens import TokenStore

    check_access(settings, TokenStore(database).count(), insecure)
    if settings.workers and settings.executor != "local":  # a cluster that does not answer: one error line
        from wmrlab.jobs.executor import make_executor

        probe = make_executor(settings.executor, settings.workers, settings.numba_threads())
        probe.warm()
        probe.shutdown()
    runs = (f"{settings.workers} worker process(es)" if settings.executor == "local" or not settings.workers
            else f"jobs on {settings.executor.partition('?')[0]}")
    typer.echo(f"wmrlab on http://{settings.host}:{settings.port}  database {database.describe()} "
               f"(schema {revision}), {runs}", err=True)
    if settings.workers and not compiled_before():
        typer.echo("first run on this machine: each controller's loop compiles on its first job (about 5 s "
                   "each, the job page says so) and is cached for every later run", err=True)
    app = create_app(settings)
    if settings.auth_required():
        from wmrlab.cli.token import login_url
        from wmrlab.db.repositories.login_codes import CODE_LIFETIME

        typer.echo(f"open the dashboard (this address logs a browser in once, within "
                   f"{int(CODE_LIFETIME.total_seconds() // 60)} minutes; `wmrlab token login-url` prints a new one):"
                   f"\n  {login_url(settings, app.state.login_codes.issue())}", err=True)
    proxies = [a.strip() for a in settings.trusted_proxies.split(",") if a.strip()]
    # without a trusted proxy the peer's address is the client's: X-Forwarded-For from anyone else is ignored
    # uvicorn hands a Ctrl-C back to this handler once the service has shut down: the process ends then
    signal.signal(signal.SIGINT, lambda *_: exit_after_shutdown(130))
    uvicorn.run(app, host=settings.host, port=settings.port, log_level=settings.log_level,
                timeout_graceful_shutdown=5, proxy_headers=bool(proxies), forwarded_allow_ips=proxies or None)


def check_access(settings, tokens: int, insecure: bool) -> None:
    """Refuse to serve beyond loopback without a token to authenticate with, or with auth off unless told; say
    what auth off opens."""
    from wmrlab.settings import is_loopback

    if settings.auth_required() and tokens == 0 and not is_loopback(settings.host):  # loopback: the login address
        raise WmrlabError(f"serving on {settings.host} requires API tokens and there is none yet; create one "
                          "with `wmrlab token create --name NAME --scope admin` (it prints the token), then "
                          "start again")
    if settings.auth == "off":
        typer.echo(f"warning: authentication is off (--auth off): anyone who can connect to "
                   f"{settings.host}:{settings.port}, every user of this machine included, may read, submit, "
                   "cancel and delete runs, tunings, campaigns and benchmarks", err=True)
    if settings.auth == "off" and not is_loopback(settings.host):
        if not insecure:
            raise UsageError(f"--auth off on {settings.host} lets anyone who reaches it submit, cancel and "
                              "delete; add --insecure if that is really meant")
        typer.echo(f"warning: serving on {settings.host} without authentication (--auth off --insecure): "
                   "anyone who reaches this address may submit, cancel and delete", err=True)


def compiled_before() -> bool:
    """Whether any controller's loop was compiled on this machine (its generated module is in the cache)."""
    from wmrlab.core.specialise import kernel_directory

    try:
        return any(kernel_directory().glob("kernel_*.py"))
    except OSError:
        return False


def exit_after_shutdown(code: int) -> NoReturn:
    """End the process once the service or worker has shut down (its jobs handed back, its processes stopped):
    the atexit handlers run (logging's flush, multiprocessing's joins), then `os._exit` skips the interpreter's
    teardown of numba's registries, which takes seconds on a loaded machine and is of no use to anyone."""
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    os._exit(code)


def configure_logging(level: str) -> None:
    logging.basicConfig(level=level.upper(), format="%(asctime)s %(levelname)s %(name)s: %(message)s")
