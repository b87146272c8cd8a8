"""`/guide` serves the built documentation site from this service, with only its own scripts allowed."""

from __future__ import annotations

import base64
import hashlib
import re

import pytest
from fastapi.testclient import TestClient

from tests.api.conftest import api_settings
from wmrlab.api import create_app
from wmrlab.api.routes import guide
from wmrlab.paths import checkout_root

# one worker builds the site once for both files (pytest-xdist --dist loadgroup)
pytestmark = pytest.mark.xdist_group("docs-site")


@pytest.fixture
def guide_client(built_site, tmp_path, monkeypatch):
    """A service whose /guide answers from the session's built site (as if it had built it itself)."""
    monkeypatch.setitem(guide._built, checkout_root(), built_site)
    with TestClient(create_app(api_settings(tmp_path / "guide.sqlite", workers=0))) as client:
        yield client


def test_the_guide_is_served_with_its_pages_and_assets(guide_client, built_site):
    assert guide_client.get("/guide", follow_redirects=False).headers["location"] == "/guide/"
    home = guide_client.get("/guide/")
    assert home.status_code == 200 and home.headers["content-type"].startswith("text/html")
    assert home.text == (built_site / "index.html").read_text()
    for asset in re.findall(r'<(?:script|link)[^>]+(?:src|href)="([^"]+\.(?:js|css))"', home.text):
        assert guide_client.get("/guide/" + asset).status_code == 200, asset
    page = guide_client.get("/guide/reference/scenario/")
    assert page.status_code == 200 and "initial_pose" in page.text
    assert guide_client.get("/guide/reference/scenario", follow_redirects=False).status_code == 307


def test_the_page_policy_allows_exactly_its_inline_scripts(guide_client):
    home = guide_client.get("/guide/")
    policy = home.headers["content-security-policy"]
    inline = re.findall(r"<script(?![^>]*\bsrc=)(?![^>]*application/json)[^>]*>(.*?)</script>", home.text, re.S)
    assert inline  # the theme's start-up lines
    for body in inline:
        digest = base64.b64encode(hashlib.sha256(body.encode()).digest()).decode()
        assert f"'sha256-{digest}'" in policy
    assert "'unsafe-inline'" not in policy.split("script-src", 1)[1].split(";", 1)[0]
    assert "frame-ancestors 'none'" in policy


def test_a_missing_page_is_the_sites_404_and_nothing_outside_the_site_is_served(guide_client):
    missing = guide_client.get("/guide/no/such/page/")
    assert missing.status_code == 404 and "text/html" in missing.headers["content-type"]
    outside = ("/guide/../pyproject.toml", "/guide/%2e%2e/%2e%2e/pyproject.toml", "/guide/..%2F..%2Fpyproject.toml")
    for path in outside:
        assert guide_client.get(path).status_code == 404, path


def test_without_a_checkout_the_guide_says_where_documentation_comes_from(tmp_path, monkeypatch):
    monkeypatch.setattr(guide, "checkout_root", lambda: None)
    with TestClient(create_app(api_settings(tmp_path / "none.sqlite", workers=0))) as client:
        answer = client.get("/guide/")
    assert answer.status_code == 404 and "source checkout" in answer.text


def test_the_cache_key_follows_the_sources(tmp_path):
    docs, package = tmp_path / "docs", tmp_path / "package"
    (docs / "pages").mkdir(parents=True)
    package.mkdir()
    (docs / "pages" / "index.md").write_text("# one\n")
    (package / "module.py").write_text("x = 1\n")
    first = guide.sources_key(docs, package)
    (docs / "site").mkdir()
    (docs / "site" / "index.html").write_text("built")
    assert guide.sources_key(docs, package) == first  # the built site is no source
    (package / "module.py").write_text("x = 2\n")
    assert guide.sources_key(docs, package) != first


def test_the_site_is_built_once_per_sources_and_replaces_the_earlier_build(tmp_path, monkeypatch):
    built = []

    def fake_build(docs, target):
        built.append(target.name)
        target.mkdir()
        (target / "index.html").write_text("<h1>built</h1>")
        return target

    monkeypatch.setattr(guide, "cache_root", lambda: tmp_path / "guide")
    monkeypatch.setattr(guide, "build_site", fake_build)
    monkeypatch.setattr(guide, "_built", {})
    (tmp_path / "guide" / "0123456789abcdef").mkdir(parents=True)  # a build of earlier sources
    site = guide.site_dir()
    assert guide.site_dir() == site and len(built) == 1
    assert [p.name for p in (tmp_path / "guide").iterdir()] == [site.name]
    monkeypatch.setattr(guide, "_built", {})  # a new process: the key is computed again, the build reused
    assert guide.site_dir() == site and len(built) == 1
