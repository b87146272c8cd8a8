"""`wmrlab token`: API tokens for the service — create (the secret is printed once), list, revoke."""

from __future__ import annotations

import typer

from wmrlab.cli.db import DB_OPTION, open_database
from wmrlab.cli.groups import command_group

app = command_group("API tokens: who may read, submit, or administer the service.")


@app.command("create")
def create_command(name: str = typer.Option(..., "--name", help="What the token is for (unique)."),
                   scope: str = typer.Option("read", "--scope", help="read (GET), write (also submit, cancel, "
                                                                     "edit) or admin (also delete)."),
                   db: str = DB_OPTION) -> None:
    """Create a token; its secret is the last line printed, shown this once (only its hash is stored)."""
    from wmrlab.db.repositories.tokens import TokenStore

    record, secret = TokenStore(open_database(db, create=True, schema=True)).create(name, scope)
    typer.echo(f"token {record.name!r} ({record.scope}) created; send it as `Authorization: Bearer …` or "
               "paste it into the dashboard's login page. It is shown once:")
    typer.echo(secret)


@app.command("list")
def list_command(db: str = DB_OPTION) -> None:
    """Every token's name, scope, creation and last use (never the secrets)."""
    from wmrlab.db.repositories.tokens import TokenStore

    for record in TokenStore(open_database(db, schema=True)).list():
        used = record.last_used_at.isoformat(timespec="seconds") if record.last_used_at else "never"
        typer.echo(f"{record.name}\t{record.scope}\tcreated {record.created_at.isoformat(timespec='seconds')}"
                   f"\tlast used {used}")


@app.command("revoke")
def revoke_command(name: str = typer.Argument(..., help="The token's name."), db: str = DB_OPTION) -> None:
    """Delete a token: requests carrying it are refused from now on."""
    from wmrlab.db.repositories.tokens import TokenStore

    TokenStore(open_database(db, schema=True)).revoke(name)
    typer.echo(f"token {name!r} revoked")
