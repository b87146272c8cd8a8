"""Browser tests of the dashboard against a live `wmrlab serve` with a temporary SQLite database.

The server runs as a subprocess on a free loopback port for the whole session, with authentication required as
`wmrlab serve` starts by default: the test's own requests carry an admin token, and each browser page logs in
through a one-time login address (the one `wmrlab serve` printed, then new ones, as `wmrlab token login-url`
issues). Debian's Chromium (installed by `.ci/run`) is driven by Playwright. Screenshots go to
`test-artifacts/e2e/`.
"""

from __future__ import annotations

import os
import re
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import httpx
import pytest

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
ARTIFACTS = Path(__file__).resolve().parents[2] / "test-artifacts" / "e2e"
VIEWPORT = {"width": 1440, "height": 1000}
START_TIMEOUT = 90.0  # s: the first start compiles the numba kernels unless their cache is warm


_LOGIN_URL = re.compile(r"http://\S+/login\?code=\S+")


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wmrlab() -> list[str]:
    exe = Path(sys.executable).with_name("wmrlab")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "wmrlab.cli.main"]


class Server:
    def __init__(self, base_url: str, log: Path, db_url: str, token: str):
        self.base_url = base_url
        self.log = log
        self.db_url = db_url
        self.http = httpx.Client(base_url=base_url, timeout=30.0, headers={"Authorization": f"Bearer {token}"})
        self._printed_login: str | None = _LOGIN_URL.search(log.read_text()).group(0)

    def login_url(self) -> str:
        """A one-time login address: first the one `wmrlab serve` printed, then a new one each time."""
        if self._printed_login is not None:
            url, self._printed_login = self._printed_login, None
            return url
        from wmrlab.db import Database
        from wmrlab.db.repositories.login_codes import LoginCodes

        database = Database(self.db_url)
        try:
            return f"{self.base_url}/login?code={LoginCodes(database).issue()}"
        finally:
            database.dispose()

    def log_in(self, page) -> None:
        """The browser opens a one-time login address and lands on the dashboard with a session cookie."""
        page.goto(self.login_url())
        page.wait_for_url(self.url("/runs"))

    def url(self, path: str) -> str:
        return self.base_url + path

    def submit(self, body: dict) -> dict:
        response = self.http.post("/api/jobs", json=body)
        assert response.status_code == 202, response.text
        return response.json()

    def wait(self, job_id: int, timeout: float = 120.0) -> dict:
        """The job once it has finished (bounded wait)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            job = self.http.get(f"/api/jobs/{job_id}").json()
            if job["status"] in ("succeeded", "failed", "cancelled"):
                return job
            time.sleep(0.2)
        raise AssertionError(f"job {job_id} did not finish within {timeout} s")

    def succeeded(self, job_id: int, timeout: float = 120.0) -> dict:
        """The job once it has finished, which it must have done successfully."""
        job = self.wait(job_id, timeout)
        assert job["status"] == "succeeded", job
        return job

    def simulate_job(self, scenario: dict, controllers: list[str], *, timeout: float = 120.0,
                     **extra) -> dict:
        """A simulate job of `scenario` with `controllers` (and `extra` fields), submitted and succeeded."""
        body = {"kind": "simulate", "scenario": scenario, "controllers": controllers, **extra}
        return self.succeeded(self.submit(body)["id"], timeout)

    def simulate(self, scenario: dict, controllers: list[str], *, timeout: float = 120.0,
                 **extra) -> list[int]:
        """The ids of the runs a succeeded simulate job stored."""
        return list(self.simulate_job(scenario, controllers, timeout=timeout, **extra)["run_ids"])

    def tune(self, spec: dict) -> dict:
        """A tune job of `spec`, submitted and succeeded."""
        return self.succeeded(self.submit({"kind": "tune", "spec": spec})["id"])

    def submit_campaign(self, spec: dict) -> dict:
        """POST /api/campaigns: the accepted campaign's id and its job."""
        response = self.http.post("/api/campaigns", json={"spec": spec})
        assert response.status_code == 202, response.text
        return response.json()

    def finished_campaign(self, spec: dict) -> dict:
        """A campaign of `spec` once its job has succeeded, as stored (without its samples)."""
        body = self.submit_campaign(spec)
        self.succeeded(body["job"]["id"])
        return self.campaign(body["campaign_id"])

    def campaign(self, campaign_id: int, **params) -> dict:
        """A campaign as stored, without its samples."""
        return self.read(f"/api/campaigns/{campaign_id}", samples="false", **params)

    def read(self, path: str, **params) -> dict:
        """GET `path` of the API, which must answer 200: its JSON."""
        response = self.http.get(path, params=params)
        assert response.status_code == 200, response.text
        return response.json()

    def run(self, run_id: int | str) -> dict:
        """A run as stored."""
        return self.read(f"/api/runs/{run_id}")

    def runs_of(self, job: dict) -> list[dict]:
        """The runs a finished job stored, in its order."""
        return [self.run(r) for r in job["run_ids"]]

    def tuning(self, tuning_id: int) -> dict:
        """A tuning as stored."""
        return self.read(f"/api/tunings/{tuning_id}")

    def open_job(self, page, job_id: int) -> None:
        """The browser opens a job's page and waits until it shows the job's runs."""
        page.goto(self.url(f"/jobs/{job_id}"))
        page.wait_for_selector("[data-table=job-runs]", timeout=60_000)

    def submit_from(self, page, button: str = "button[data-action=submit]",
                    timeout: float = 60_000) -> tuple[int, dict]:
        """Click the page's `button` that submits a job; once the job page it opens lists a run: the job's id
        and its first run as stored."""
        page.click(button)
        page.wait_for_url(re.compile(r".*/jobs/\d+$"))
        page.wait_for_selector(".run-links li", timeout=timeout)
        return int(page.url.rsplit("/", 1)[1]), self.run(page.get_attribute(".run-links li", "data-run"))


@contextmanager
def running_server(workdir: Path) -> Iterator[Server]:
    """`wmrlab serve` on a fresh SQLite database in `workdir`, until the block ends."""
    db_url = f"sqlite:///{workdir / 'e2e.sqlite'}"
    # every page logs in once, faster than the ten login attempts a minute an address is allowed by default
    env = {**os.environ, "WMRLAB_DATABASE_URL": db_url, "WMRLAB_AUTH": "required",
           "WMRLAB_LOGIN_ATTEMPTS_PER_MINUTE": "100000", "PYTHONUNBUFFERED": "1"}
    upgrade = subprocess.run([*_wmrlab(), "db", "upgrade"], env=env, capture_output=True, text=True, timeout=120)
    assert upgrade.returncode == 0, upgrade.stderr
    token = subprocess.run([*_wmrlab(), "token", "create", "--name", "e2e", "--scope", "admin"], env=env,
                           capture_output=True, text=True, timeout=120)
    assert token.returncode == 0, token.stderr
    port = _free_port()
    log = workdir / "server.log"
    with log.open("w") as out:
        process = subprocess.Popen([*_wmrlab(), "serve", "--host", "127.0.0.1", "--port", str(port), "--workers", "2"],
                                   env=env, stdout=out, stderr=subprocess.STDOUT, cwd=workdir)
    base_url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + START_TIMEOUT
        while True:
            if process.poll() is not None:
                raise AssertionError(f"wmrlab serve exited with {process.returncode}:\n{log.read_text()}")
            try:
                if httpx.get(base_url + "/api/health", timeout=2.0).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            if time.monotonic() > deadline:
                raise AssertionError(f"wmrlab serve did not answer within {START_TIMEOUT} s:\n{log.read_text()}")
            time.sleep(0.25)
        yield Server(base_url, log, db_url, token.stdout.split()[-1])
    finally:
        process.terminate()
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=10)


@pytest.fixture(scope="session")
def server(tmp_path_factory) -> Iterator[Server]:
    with running_server(tmp_path_factory.mktemp("wmrlab-e2e")) as running:
        yield running


@pytest.fixture(scope="session")
def monte_carlo(server) -> dict:
    """test_campaign.py's finished Monte Carlo campaign, run once for every test of the session that reads it."""
    from tests.e2e.test_campaign import MONTE_CARLO

    return server.finished_campaign(MONTE_CARLO)


@pytest.fixture(scope="session")
def browser():
    from playwright.sync_api import sync_playwright

    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} is missing: `apt-get install chromium` (.ci/run does it)")
    with sync_playwright() as playwright:
        instance = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        yield instance
        instance.close()


SERVER_FIXTURES = ("server", "empty_server")  # the servers a test may browse; its page is logged in to each


@pytest.fixture()
def page(browser, request):
    """A fresh page, logged in to the test's servers; any uncaught script error fails the test."""
    context = browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    for name in SERVER_FIXTURES:
        if name in request.fixturenames:
            request.getfixturevalue(name).log_in(page)
    errors: list[str] = []
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    # A failed request (an expected 404) is logged by the browser too; only script errors count.
    page.on("console", lambda msg: errors.append(msg.text)
            if msg.type == "error" and not msg.text.startswith("Failed to load resource") else None)
    page.set_default_timeout(30_000)
    yield page
    context.close()
    assert not errors, f"script errors in the page: {errors}"


LOG_TAIL = 60  # lines of a server's log a failed test's report carries


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """A failed test's report carries what its servers logged last and the text its page showed."""
    report = (yield).get_result()
    if not report.failed:
        return
    for name in SERVER_FIXTURES:
        running = item.funcargs.get(name)
        if running is not None:
            lines = running.log.read_text(errors="replace").splitlines()[-LOG_TAIL:]
            report.sections.append((f"{name}: the last {len(lines)} lines of {running.log}", "\n".join(lines)))
    page = item.funcargs.get("page")
    if page is not None and not page.is_closed():
        try:
            report.sections.append((f"the page at {page.url}", page.inner_text("body", timeout=2_000)))
        except Exception as exc:  # a page that cannot be read still leaves its failure reported
            report.sections.append(("the page", f"could not be read: {exc}"))


@pytest.fixture(scope="session")
def artifacts_dir() -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS


@pytest.fixture(scope="session")
def screenshot():
    """screenshot(page, name): save test-artifacts/e2e/<name>.png (the whole page) and return its path."""
    ARTIFACTS.mkdir(parents=True, exist_ok=True)

    def take(page, name: str, full_page: bool = True) -> Path:
        path = ARTIFACTS / f"{name}.png"
        page.screenshot(path=str(path), full_page=full_page)
        return path

    return take
