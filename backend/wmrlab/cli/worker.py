"""`wmrlab worker`: execute queued jobs from the database, beside or instead of the server's own pool."""

from __future__ import annotations

import typer

from wmrlab.cli.serve import configure_logging, exit_after_shutdown

def worker_command(
    workers: int = typer.Option(None, "--workers", help="Pool processes [default: the number of cores]."),
    db: str = typer.Option(None, "--db", help="Database URL [default: WMRLAB_DATABASE_URL or the local file]."),
    executor: str = typer.Option(None, "--executor", help="Where jobs run: local (a process pool of --workers) "
                                                          "or dask://HOST:PORT [default: local, WMRLAB_EXECUTOR]."),
    burst: bool = typer.Option(False, "--burst", help="Exit once the queue is empty."),
    log_level: str = typer.Option(None, "--log-level", help="debug, info, warning, error [default: info]."),
) -> None:
    """Claim and run jobs until stopped (Ctrl-C / SIGTERM hands running jobs back to the queue)."""
    from wmrlab.jobs.worker import run_worker
    from wmrlab.settings import Settings

    settings = Settings().with_overrides(workers=workers, database_url=db, executor=executor, log_level=log_level)
    if settings.workers < 1:
        settings = settings.with_overrides(workers=1)
    configure_logging(settings.log_level)
    executed = run_worker(settings, burst=burst)
    typer.echo(f"worker stopped after {executed} execution(s)", err=True)
    exit_after_shutdown(0)
