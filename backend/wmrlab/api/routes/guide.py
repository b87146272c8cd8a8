"""`/guide`: the documentation site (MkDocs with mkdocs-material), served offline by the service.

The site is built on demand from a checkout's `docs/` the first time `/guide` is asked for, with the `docs`
dependency group's tools, into the user cache directory under a key of the docs' and the package's sources
(so an edit builds afresh, replacing the earlier build, and an unchanged tree is served from the cache).
An installed wheel has no `docs/`:
there `/guide` answers 404 with a page that says where the documentation comes from. The theme's scripts,
styles and search index are files of the site; nothing is fetched from another host.
"""

from __future__ import annotations

import base64
import hashlib
import html
import re
import shutil
import subprocess
import sys
import threading
from pathlib import Path

from fastapi import APIRouter, HTTPException
from fastapi.responses import FileResponse, HTMLResponse, RedirectResponse

from wmrlab import __version__
from wmrlab.api.security_headers import content_security_policy
from wmrlab.paths import checkout_root

PREFIX = "/guide"
# a <script> without src whose content runs (not the theme's JSON configuration)
_INLINE_SCRIPT = re.compile(rb"<script(?![^>]*\bsrc=)(?![^>]*application/json)[^>]*>(.*?)</script>", re.S)
_UNAVAILABLE = ("<!doctype html><title>wmrlab guide</title><h1>No documentation here</h1>"
                "<p>{reason}</p><p>The API's own description is at <a href=\"/docs\">/docs</a>.</p>")

_MISSING = ("<!doctype html><title>Not found – wmrlab guide</title><h1>No such page</h1>"
            "<p>The guide has no page <code>{path}</code>. <a href=\"/guide/\">The guide's home</a>.</p>")

router = APIRouter(include_in_schema=False)
_lock = threading.Lock()
_built: dict[Path, Path] = {}  # checkout root -> its site, found (or built) once per process


def cache_root() -> Path:
    """Where built sites are kept: `guide/` in the user cache directory."""
    from platformdirs import user_cache_path

    return user_cache_path("wmrlab", appauthor=False) / "guide"


def sources_key(docs: Path, package: Path) -> str:
    """A hash of every file under `docs/` (the built site excepted) and every module of the package."""
    digest = hashlib.sha256(__version__.encode())
    files = [p for p in sorted(docs.rglob("*")) if p.is_file() and "site" not in p.relative_to(docs).parts[:1]]
    files += sorted(package.rglob("*.py"))
    for path in files:
        digest.update(str(path.relative_to(path.anchor)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def build_site(docs: Path, target: Path) -> Path:
    """Build the site of `docs/mkdocs.yml` into `target` (through a sibling folder, so a half-built site is
    never served); raise RuntimeError with mkdocs's own message when the build fails."""
    partial = target.with_name(target.name + ".partial")
    shutil.rmtree(partial, ignore_errors=True)
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "-f", str(docs / "mkdocs.yml"),
                           "-d", str(partial)], capture_output=True, text=True, env=_build_env())
    if done.returncode != 0:
        shutil.rmtree(partial, ignore_errors=True)
        raise RuntimeError(done.stderr.strip() or f"mkdocs exited with {done.returncode}")
    partial.rename(target)
    return target


def _build_env() -> dict[str, str]:
    import os

    return {**os.environ, "NO_MKDOCS_2_WARNING": "1"}


def site_dir() -> Path:
    """The built site for this checkout, built now if it is not in the cache; HTTPException 404 without one."""
    root = checkout_root()
    if root is None or not (root / "docs" / "mkdocs.yml").is_file():
        raise HTTPException(404, "the documentation is built from a source checkout's docs/; this wmrlab is "
                                 "installed from a wheel")
    try:
        import mkdocs  # noqa: F401
    except ImportError:
        raise HTTPException(404, "the documentation needs the docs tools: pip install --group docs -e .") \
            from None
    with _lock:
        if root in _built:
            return _built[root]
        docs = root / "docs"
        target = cache_root() / sources_key(docs, root / "backend" / "wmrlab")
        if not target.is_dir():
            target.parent.mkdir(parents=True, exist_ok=True)
            try:
                build_site(docs, target)
            except RuntimeError as exc:
                raise HTTPException(500, f"the documentation did not build: {exc}") from None
            for stale in target.parent.iterdir():  # the builds of earlier sources
                if stale.is_dir() and stale != target and not stale.name.endswith(".partial"):
                    shutil.rmtree(stale, ignore_errors=True)
        _built[root] = target
    return target


def _script_hashes(html: bytes) -> str:
    """The CSP sources of the page's inline scripts (the theme's few lines of start-up), by their SHA-256."""
    return "".join(f" 'sha256-{base64.b64encode(hashlib.sha256(body).digest()).decode()}'"
                   for body in _INLINE_SCRIPT.findall(html))


def _page(path: Path) -> FileResponse:
    headers = {"Cache-Control": "no-cache"}
    if path.suffix == ".html":
        hashes = _script_hashes(path.read_bytes())
        headers["Content-Security-Policy"] = content_security_policy(PREFIX).replace("script-src 'self'",
                                                                                     "script-src 'self'" + hashes)
    return FileResponse(path, headers=headers)


@router.get(PREFIX)
def guide_root() -> RedirectResponse:
    return RedirectResponse(PREFIX + "/", status_code=307)


@router.get(PREFIX + "/{path:path}")
def guide_file(path: str):
    try:
        site = site_dir()
    except HTTPException as exc:
        if exc.status_code == 404:
            return HTMLResponse(_UNAVAILABLE.format(reason=exc.detail), status_code=404)
        raise
    target = (site / path).resolve()
    if not target.is_relative_to(site.resolve()):
        raise HTTPException(404, "not found")
    if target.is_dir():
        if path and not path.endswith("/"):
            return RedirectResponse(f"{PREFIX}/{path}/", status_code=307)
        target = target / "index.html"
    if not target.is_file() or target == site / "404.html":  # the theme's 404 page links its assets from /
        return HTMLResponse(_MISSING.format(path=html.escape(path)), status_code=404)
    return _page(target)
