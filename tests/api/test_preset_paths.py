"""`preset:` names a shipped preset and nothing else: a write token cannot make the service read a file of its
choosing, over HTTP against a real `wmrlab serve`, and the answer says nothing of whether the path exists."""

from __future__ import annotations

import subprocess
import sys
import time
import tomllib

import httpx
import pytest

from tests.api.live import LiveProcess, free_port
from tests.databases import fresh_database
from wmrlab.campaigns import CampaignSpec
from wmrlab.errors import SpecError
from wmrlab.paths import checkout_root, experiments_dir
from wmrlab.scenario.presets import preset_path, presets
from wmrlab.tuning import TuningSpec

MARKER = "SECRET-c0ffee-7b1d"
LEAKS = (MARKER, "[tool", "[project", "root:")  # the secret, a pyproject's tables, /etc/passwd's first line
TUNING = {"controller": "bsc", "population": 4, "generations": 1}
CAMPAIGN = {"controllers": [{"controller": "bsc"}],
            "vary": {"disturbance": {"amplitude": {"linspace": [0.0, 1.0, 2]}}}}


def wmrlab(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", "from wmrlab.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    """A `wmrlab serve --auth required` on a fresh database, a write token's headers, and a directory of
    secrets that the server's user can read: a scenario-shaped TOML whose values are secret, and a file
    without suffix."""
    directory = tmp_path_factory.mktemp("presets")
    secrets = directory / "secrets"
    secrets.mkdir()
    (secrets / "secret.toml").write_text(f'controller = "bsc"\nname = "{MARKER}"\nduration = "{MARKER}"\n')
    (secrets / "secret").write_text(f"{MARKER}\n")
    with fresh_database("sqlite", directory) as url:
        made = wmrlab("token", "create", "--name", "writer", "--scope", "write", "--db", url)
        assert made.returncode == 0, made.stderr
        headers = {"Authorization": f"Bearer {made.stdout.strip().splitlines()[-1]}"}
        port = free_port()
        server = LiveProcess(["serve", "--port", str(port), "--workers", "1", "--auth", "required"], url,
                             directory / "server.log")
        try:
            client = httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=30, headers=headers)
            deadline = time.monotonic() + 60
            while True:
                assert server.process.poll() is None, server.log()
                try:
                    if client.get("/api/health").status_code == 200:
                        break
                except httpx.HTTPError:
                    pass
                assert time.monotonic() < deadline, server.log()
                time.sleep(0.1)
            yield client, secrets
        finally:
            server.stop()


def _attacks(secrets) -> list[str]:
    """References to files outside the preset index: absolute paths with and without suffix, climbs out of
    experiments/, and a file under experiments/ that is no preset (a plug-in's pyproject)."""
    pyproject = (checkout_root() or experiments_dir().parent) / "pyproject"
    return [f"preset:{secrets / 'secret'}", f"preset:{secrets / 'secret.toml'}", f"preset:{pyproject}",
            "preset:../pyproject", "preset:thesis/../../pyproject", "preset://etc/passwd",
            "preset:plugins/pd/pyproject"]


def _scrubbed(response: httpx.Response, reference: str) -> str:
    """The answer with the reference itself taken out, to compare answers for different references."""
    name = reference.removeprefix("preset:")
    return response.text.replace(name, "REF").replace(name.removesuffix(".toml"), "REF")


def test_a_tuning_scenario_cannot_name_a_server_file(served):
    client, secrets = served
    answers = []
    for reference in _attacks(secrets) + [f"preset:{secrets / 'missing'}"]:
        response = client.post("/api/jobs", json={"kind": "tune", "spec": {**TUNING, "scenario": reference}})
        assert response.status_code == 422, (reference, response.text)
        assert not any(leak in response.text for leak in LEAKS)
        (error,) = response.json()["detail"]
        assert error["field"] == "spec.scenario" or error["field"].endswith("scenario"), error
        assert "not a shipped preset name" in error["message"]
        answers.append(_scrubbed(response, reference))
    # an existing file and a missing one get the same answer: it does not tell whether a path exists
    assert answers[0] == answers[-1] and answers[1] == answers[-1]


def test_a_campaign_base_and_tuning_scenarios_cannot_name_a_server_file(served):
    client, secrets = served
    for reference in _attacks(secrets):
        campaign = client.post("/api/campaigns", json={"spec": {**CAMPAIGN, "base": reference}})
        several = client.post("/api/jobs", json={"kind": "tune", "spec": {
            **TUNING, "scenarios": [{"scenario": reference, "weight": 1.0}]}})
        for response in (campaign, several):
            assert response.status_code == 422, (reference, response.text)
            assert not any(leak in response.text for leak in LEAKS)
            assert "not a shipped preset name" in response.text


def test_a_benchmark_and_a_simulation_take_no_reference_at_all(served):
    client, secrets = served
    for reference in _attacks(secrets)[:3]:
        benchmark = client.post("/api/benchmarks", json={"spec": {
            "controllers": ["bsc"], "scenarios": [reference], "optimizers": ["random"], "seeds": 1}})
        simulation = client.post("/api/jobs", json={"kind": "simulate", "scenario": reference})
        for response in (benchmark, simulation):
            assert response.status_code == 422, (reference, response.text)
            assert not any(leak in response.text for leak in LEAKS)


def test_shipped_presets_still_resolve_by_name_and_only_by_name():
    index = {p.name: p.path for p in presets()}
    assert index and all(preset_path(name) == path for name, path in index.items())
    assert preset_path("preset:thesis/linear-origin-bsc.toml") == index["thesis/linear-origin-bsc"]
    shipped = tomllib.loads(index["thesis/linear-origin-bsc"].read_text())
    spec = TuningSpec.parse({**TUNING, "scenario": "preset:thesis/linear-origin-bsc"})
    assert spec.scenarios[0][0].duration == shipped["duration"]
    campaign = CampaignSpec.parse({**CAMPAIGN, "base": "preset:thesis/linear-origin-bsc"})
    assert campaign.base.controller == "bsc"
    shipped_path = index["thesis/linear-origin-bsc"]
    for name in [str(shipped_path), str(shipped_path.with_suffix("")), "thesis/tables", "plugins/pd/pyproject",
                 "x" * 10_000]:
        with pytest.raises(SpecError, match="not a shipped preset name") as raised:
            preset_path(name)
        assert len(str(raised.value)) < 400
