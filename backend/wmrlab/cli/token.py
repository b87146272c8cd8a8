"""`wmrlab token`: API tokens for the service — create (the secret is printed once), list, revoke — and the
dashboard's sessions (list, revoke) and one-time login addresses."""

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


def _moment(when) -> str:
    """A stored time to the second, or "never" for one that has not happened."""
    return when.isoformat(timespec="seconds") if when else "never"


@app.command("list")
def list_command(db: str = DB_OPTION) -> None:
    """Every token's name, scope, creation and last use (never the secrets)."""
    from wmrlab.db.repositories.tokens import TokenStore

    for record in TokenStore(open_database(db, schema=True)).list():
        typer.echo(f"{record.name}\t{record.scope}\tcreated {_moment(record.created_at)}"
                   f"\tlast used {_moment(record.last_used_at)}")


@app.command("revoke")
def revoke_command(name: str = typer.Argument(..., help="The token's name."), db: str = DB_OPTION) -> None:
    """Delete a token: requests carrying it, and the dashboard sessions opened with it, are refused from now on."""
    from wmrlab.db.repositories.tokens import TokenStore

    TokenStore(open_database(db, schema=True)).revoke(name)
    typer.echo(f"token {name!r} revoked")


@app.command("sessions")
def sessions_command(db: str = DB_OPTION) -> None:
    """The dashboard's open sessions: id, whose (the token's name, or operator), scope, opened, expiry, last use."""
    from wmrlab.db.repositories.sessions import SessionStore

    for s in SessionStore(open_database(db, schema=True)).list():
        typer.echo(f"{s.id}\t{s.name}\t{s.scope}\topened {_moment(s.created_at)}"
                   f"\texpires {_moment(s.expires_at)}\tlast used {_moment(s.last_used_at)}")


@app.command("revoke-session")
def revoke_session_command(session_id: int = typer.Argument(None, help="The session's id (`wmrlab token sessions`)."),
                           all_sessions: bool = typer.Option(False, "--all", help="Every session."),
                           db: str = DB_OPTION) -> None:
    """End a dashboard session (or all): its browser is logged out at its next request, its event streams close."""
    from wmrlab.db.repositories.sessions import SessionStore
    from wmrlab.errors import UsageError

    store = SessionStore(open_database(db, schema=True))
    if all_sessions == (session_id is not None):
        raise UsageError("give a session id or --all (not both)")
    if all_sessions:
        typer.echo(f"{store.revoke_all()} session(s) revoked")
        return
    store.revoke(session_id)
    typer.echo(f"session {session_id} revoked")


@app.command("login-url")
def login_url_command(db: str = DB_OPTION,
                      host: str = typer.Option(None, "--host", help="The server's address [default: WMRLAB_HOST]."),
                      port: int = typer.Option(None, "--port", help="The server's port [default: WMRLAB_PORT].")) -> None:
    """A new one-time address that logs a browser into the running server as the operator (admin); it works
    once, within minutes."""
    from wmrlab.db.repositories.login_codes import LoginCodes
    from wmrlab.settings import Settings

    settings = Settings().with_overrides(host=host, port=port)
    typer.echo(login_url(settings, LoginCodes(open_database(db, schema=True)).issue()))


def login_url(settings, code: str) -> str:
    """The one-time login address of a server with these settings (the machine's name when it listens on
    every address)."""
    import socket

    shown = socket.gethostname() if settings.host in ("0.0.0.0", "::") else settings.host
    shown = f"[{shown}]" if ":" in shown else shown
    return f"http://{shown}:{settings.port}/login?code={code}"
