"""`wmrlab db`: the database schema — upgrade it, show its revision, check it — and SQLite backups."""

from __future__ import annotations

from pathlib import Path

import typer

from wmrlab.cli.groups import command_group

app = command_group("Create or upgrade the database schema; back a SQLite database up and restore it.")

DB_OPTION = typer.Option(None, "--db", help="Database URL [default: WMRLAB_DATABASE_URL or db/wmrlab.sqlite].")


def open_database(url: str | None, *, create: bool = False, schema: bool = False):
    """The database named by --db or the settings. Only commands that write (`create`) may create it; with
    `schema`, its schema is created in an empty one and checked current."""
    from wmrlab.db.engine import connect, connect_existing
    from wmrlab.settings import Settings

    settings = Settings().with_overrides(database_url=url)
    if create:
        database = connect(settings.database_url, settings.sqlite_busy_timeout)
    else:
        database = connect_existing(settings.database_url, settings.sqlite_busy_timeout,
                                    create_with=upgrade_hint(url))
    if schema:
        from wmrlab.db.migrate import ensure_schema

        ensure_schema(database)
    return database


def upgrade_hint(url: str | None) -> str:
    """The command that creates the database named by --db (or the default one)."""
    return "wmrlab db upgrade" if url is None else f"wmrlab db upgrade --db {url}"


@app.command("upgrade")
def upgrade_command(db: str = DB_OPTION,
                    revision: str = typer.Option("head", "--revision", help="Target revision.")) -> None:
    """Create the schema in a new database or migrate an existing one."""
    from wmrlab.db.migrate import upgrade

    database = open_database(db, create=True)
    before, after = upgrade(database, revision)
    change = "already at" if before == after else f"upgraded from {before or 'empty'} to"
    typer.echo(f"{database.describe()}: {change} schema revision {after}")


@app.command("current")
def current_command(db: str = DB_OPTION) -> None:
    """Print the schema revision of the database and the one this wmrlab needs."""
    from wmrlab.db.migrate import current_revision, head_revision

    database = open_database(db)
    typer.echo(f"{database.describe()}: revision {current_revision(database) or 'none'} (needed: {head_revision()})")


@app.command("check")
def check_command(db: str = DB_OPTION) -> None:
    """Exit 0 when the schema is current and holds exactly the objects its migrations create; otherwise say
    which command upgrades it, or which triggers, views or other objects no migration made it holds."""
    from wmrlab.db.errors import SchemaError
    from wmrlab.db.migrate import check_schema
    from wmrlab.db.schema_objects import schema_difference

    database = open_database(db)
    revision = check_schema(database)
    difference = schema_difference(database, revision)
    if difference:
        raise SchemaError(f"{database.describe()}: schema revision {revision}, but {difference.describe()}; "
                          "restore a trusted backup or remove them")
    typer.echo(f"{database.describe()}: schema revision {revision} is current")
    from wmrlab.db.repositories.usage import UsageStore

    for used in UsageStore(database).by_client():
        typer.echo(f"  {used.client or '(no client)'}: {used.runs:,} runs, {used.series_bytes:,} bytes of series")


FORCE_OPTION = typer.Option(False, "--force", help="Replace what is there.")


@app.command("backup")
def backup_command(file: Path = typer.Argument(..., help="The copy to write (a SQLite file)."),
                   db: str = DB_OPTION, force: bool = FORCE_OPTION) -> None:
    """A consistent copy of a SQLite database, also while the service runs (PostgreSQL: use pg_dump)."""
    from wmrlab.db.backup import backup

    database = open_database(db)
    copy = backup(database, file, overwrite=force)
    typer.echo(f"{database.describe()}: backed up to {copy.path} (schema revision {copy.revision}, "
               f"{copy.jobs} jobs, {copy.runs} runs)")


@app.command("restore")
def restore_command(file: Path = typer.Argument(..., help="A copy made by `wmrlab db backup`."),
                    db: str = DB_OPTION, force: bool = FORCE_OPTION) -> None:
    """Put a backup in place of a SQLite database (a new or empty one; one with jobs or runs only with
    --force), with every server and worker on it stopped. The copy is refused unless its schema is exactly
    the one wmrlab's migrations create (no triggers or views of its own). Jobs that were running when the
    copy was made run again."""
    from wmrlab.db.backup import restore
    from wmrlab.db.migrate import head_revision

    database = open_database(db, create=True)
    copy = restore(database, file, overwrite=force)
    typer.echo(f"{database.describe()}: restored from {copy.path} (schema revision {copy.revision}, "
               f"{copy.jobs} jobs, {copy.runs} runs)")
    if copy.revision != head_revision():
        typer.echo(f"the copy's schema is older than this wmrlab's ({head_revision()}); "
                   f"run `wmrlab db upgrade --db {database.describe()}`")
