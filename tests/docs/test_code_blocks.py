"""Every command and code block of the documentation runs (or, marked as a server or long run, is checked
against the command's --help or the service's OpenAPI description)."""

from __future__ import annotations

import functools
import os
import re
import shlex
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from tests.docs.code_blocks import DOCUMENTS, blocks, blocks_in, command_lines
from tests.docs.conftest import DOCS

BLOCKS = blocks(DOCS / "pages") + blocks_in(DOCS.parent / "README.md", "README.md")
BIN = Path(sys.executable).parent
TIMEOUT = 900  # seconds: the first run of a controller compiles its loop


def _environment(tmp_path: Path) -> dict[str, str]:
    return {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ['PATH']}",
            "WMRLAB_DATABASE_URL": f"sqlite:///{tmp_path / 'docs.sqlite'}", "NO_COLOR": "1"}


def test_blocks_are_found_and_every_skip_names_its_reason():
    assert len([b for b in BLOCKS if b.mode == "run"]) >= 5  # the extraction finds the pages' blocks
    for block in BLOCKS:
        assert block.mode != "skip" or block.reason.strip(), block.id


@pytest.mark.parametrize("block", [b for b in BLOCKS if b.mode == "run"], ids=lambda b: b.id)
def test_the_block_runs(block, tmp_path):
    command = ["bash", "-euo", "pipefail", "-c", block.code] if block.language == "sh" else \
        [sys.executable, "-c", block.code]
    done = subprocess.run(command, cwd=tmp_path, env=_environment(tmp_path), capture_output=True, text=True,
                          timeout=TIMEOUT)
    assert done.returncode == 0, f"{block.id}\n{block.code}\n--- stdout\n{done.stdout[-3000:]}\n--- stderr\n" \
                                 f"{done.stderr[-3000:]}"


@functools.cache
def _help(*command: str) -> str:
    done = subprocess.run([str(BIN / "wmrlab"), *command, "--help"], capture_output=True, text=True,
                          env={**os.environ, "COLUMNS": "200", "NO_COLOR": "1"})
    assert done.returncode == 0, (command, done.stderr)
    return done.stdout


def _subcommands(help_text: str) -> set[str]:
    section = help_text.split("Commands", 1)[1] if "Commands" in help_text else ""
    return set(re.findall(r"^[│\s]+([a-z][\w-]*)\s", section, re.M))


@pytest.mark.parametrize("block", [b for b in BLOCKS if b.mode == "help"], ids=lambda b: b.id)
def test_the_commands_exist_with_their_options(block):
    checked = 0
    for line in command_lines(block.code):
        words = shlex.split(line)
        while words and "=" in words[0] and not words[0].startswith("-"):
            words.pop(0)  # VARIABLE=value before the command
        if not words or Path(words[0]).name != "wmrlab":
            continue
        command: list[str] = []
        for word in words[1:]:
            if word in _subcommands(_help(*command)):
                command.append(word)
            else:
                break
        text = _help(*command)
        for word in words[1:]:
            if word.startswith("--"):
                assert word.split("=")[0] in text, f"{block.id}: {' '.join(command)} has no {word}"
        checked += 1
    assert checked, f"{block.id}: no wmrlab command to check"


@functools.cache
def _operations() -> list[tuple[str, re.Pattern]]:
    from wmrlab.api.app import create_app

    spec = create_app().openapi()
    return [(method.upper(), re.compile("^" + re.sub(r"\{[^}]+\}", r"[^/]+", path) + "$"))
            for path, item in spec["paths"].items() for method in item]


@pytest.mark.parametrize("block", [b for b in BLOCKS if b.mode == "api"], ids=lambda b: b.id)
def test_the_requests_name_operations_of_the_service(block):
    checked = 0
    for request in re.split(r"\n(?=curl )", re.sub(r"\\\n\s*", " ", block.code)):  # a body may span lines
        words = shlex.split(request, comments=True)
        if not words or words[0] != "curl":
            continue
        url = next(w for w in words if re.match(r"(?:https?://)?[\w.-]+:\d+/", w))
        path = "/" + re.sub(r"^(?:https?://)?[^/]+/", "", url).split("?")[0]
        method = words[words.index("-X") + 1] if "-X" in words else ("POST" if "-d" in words else "GET")
        assert any(m == method and pattern.match(path) for m, pattern in _operations()), \
            f"{block.id}: {method} {path} is no operation of the API"
        checked += 1
    assert checked, f"{block.id}: no request to check"


def _parse(kind: str, data: dict, base_dir: Path):
    if kind == "scenario":
        from wmrlab.scenario.schema import ScenarioSpec

        return ScenarioSpec.parse(data)
    if kind == "tuning":
        from wmrlab.tuning.spec import TuningSpec

        return TuningSpec.parse(data, base_dir)
    if kind == "campaign":
        from wmrlab.campaigns.spec import CampaignSpec

        return CampaignSpec.parse(data, base_dir)
    from wmrlab.benchmark.spec import BenchmarkSpec

    return BenchmarkSpec.parse(data)


@pytest.mark.parametrize("block", [b for b in BLOCKS if b.mode in DOCUMENTS], ids=lambda b: b.id)
def test_the_document_is_valid(block, tmp_path):
    assert _parse(block.mode, tomllib.loads(block.code), tmp_path) is not None
