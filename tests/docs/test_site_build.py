"""The documentation builds with warnings as errors, loads nothing from another host, and its generated
references say what the code declares."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys

import pytest
import yaml

from tests.docs.conftest import DOCS
from wmrlab.core import controllers, trajectories

# one worker builds the site once for both files (pytest-xdist --dist loadgroup)
pytestmark = pytest.mark.xdist_group("docs-site")

LOADED = re.compile(r"""<(?:script|img|link|source|iframe)\b[^>]*?\b(?:src|href)=["']?([^"' >]+)""")


def test_the_configuration_builds_strictly_from_its_pages_folder():
    config = yaml.safe_load((DOCS / "mkdocs.yml").read_text())
    assert config["strict"] is True and config["theme"]["font"] is False
    assert config["docs_dir"] == "pages"


def test_a_warning_fails_the_build(tmp_path):
    broken = tmp_path / "docs"
    shutil.copytree(DOCS, broken, ignore=shutil.ignore_patterns("site", "__pycache__"))
    (broken / "pages" / "index.md").write_text("# Home\n\n[a page that is not there](missing.md)\n")
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "-f", str(broken / "mkdocs.yml"),
                           "-d", str(tmp_path / "out")], capture_output=True, text=True)
    assert done.returncode != 0 and "missing.md" in done.stderr


def test_every_page_loads_its_scripts_styles_and_images_from_the_site_itself(built_site):
    pages = sorted(p for p in built_site.rglob("*.html") if p.name != "404.html")  # /guide answers its own 404
    assert len(pages) > 20
    for page in pages:
        html = page.read_text()
        assert "fonts.googleapis" not in html and "fonts.gstatic" not in html, page
        for url in LOADED.findall(html):
            assert not re.match(r"(?:[a-z]+:)?//", url), (page, url)
            if not url.startswith(("data:", "#")):
                target = (page.parent / url.split("#")[0].split("?")[0]).resolve()
                assert target.exists(), (page, url)


def test_the_reference_names_every_registered_controller_and_trajectory(built_site):
    controllers_page = (built_site / "reference" / "controllers" / "index.html").read_text()
    for controller in controllers.built_in():
        assert f"<code>{controller.name}</code>" in controllers_page
        for gain in controller.gains:
            assert f"<code>{gain.name}</code>" in controllers_page
    trajectories_page = (built_site / "reference" / "trajectories" / "index.html").read_text()
    for trajectory in trajectories.all():
        assert f"<code>{trajectory.name}</code>" in trajectories_page


def test_the_rest_reference_has_every_operation_of_the_openapi_description(built_site):
    from wmrlab.api.app import create_app

    page = (built_site / "reference" / "rest" / "index.html").read_text()
    for path, item in create_app().openapi()["paths"].items():
        for method in item:
            assert f"<code>{method.upper()} {path}</code>" in page, (method, path)


def test_the_scenario_reference_has_every_field_of_the_schema(built_site):
    from wmrlab.scenario.schema import ScenarioSpec

    page = (built_site / "reference" / "scenario" / "index.html").read_text()
    for name in ScenarioSpec.model_fields:
        if name != "robot_preset":
            assert f"<code>{name}</code>" in page, name


def test_the_python_reference_documents_the_notebook_api(built_site):
    import wmrlab

    page = (built_site / "reference" / "python" / "index.html").read_text()
    for name in ("simulate", "tune", "campaign", "presets", "preset", "plot", "log", "connect", "open"):
        function = getattr(wmrlab, name)
        assert f'id="{function.__module__}.{name}"' in page, name


def test_the_layout_names_every_top_level_package(built_site):
    import pkgutil

    import wmrlab

    page = (built_site / "reference" / "layout" / "index.html").read_text()
    for module in pkgutil.iter_modules(wmrlab.__path__):
        if module.ispkg:
            assert f"<code>backend/wmrlab/{module.name}/</code>" in page, module.name
