"""`wmrlab.connect(url)`: a small client of a running wmrlab service (its REST API, see /docs)."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from wmrlab.errors import UsageError, WmrlabError
from wmrlab.lab.inputs import Source, scenario_spec, tuning_spec
from wmrlab.lab.tables import comparison_frame, runs_frame

if TYPE_CHECKING:
    import httpx
    import pandas as pd

FINISHED = ("succeeded", "failed", "cancelled")
EXPORTS = ("tables", "gains", "history", "timeseries")


class Client:
    """A client of a running wmrlab service: jobs submitted and awaited, stored runs read and exported.

    Make one with `connect`; it is a context manager that closes its connections.

    Parameters
    ----------
    url : str
        The service's address, e.g. ``"http://127.0.0.1:8000"``.
    token : str, optional
        An API token (`wmrlab token create`), sent as ``Authorization: Bearer TOKEN``.
    timeout : float
        Seconds to wait for each answer.
    """

    def __init__(self, url: str, token: str | None = None, timeout: float = 60.0):
        import httpx

        self.url = url.rstrip("/")
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        self._http = httpx.Client(base_url=self.url, headers=headers, timeout=timeout)

    def _request(self, method: str, path: str, **kwargs) -> httpx.Response:
        import httpx

        try:
            response = self._http.request(method, path, **kwargs)
        except httpx.HTTPError as exc:
            raise WmrlabError(f"server {self.url}: {exc}") from None
        if response.status_code >= 400:
            error = UsageError if response.status_code < 500 else WmrlabError
            raise error(f"server {self.url}: {_detail(response)}")
        return response

    def submit(self, scenario: Source | None = None, *, controllers: Sequence[str] | None = None,
               gains: Mapping[str, Mapping[str, float]] | None = None, tune: Source | None = None,
               name: str | None = None, tags: Sequence[str] = (), force: bool = False) -> int:
        """Queue a simulation or a tuning on the service (`POST /api/jobs`).

        Parameters
        ----------
        scenario : Source, optional
            The scenario to simulate (a preset name, a path, a dict or a ScenarioSpec); give it or `tune`.
        controllers : Sequence[str], optional
            Simulate the scenario with each of these controllers (default: the scenario's own).
        gains : Mapping[str, Mapping[str, float]], optional
            Gains per controller name, over each controller's defaults.
        tune : Source, optional
            A tuning spec to run instead of a simulation.
        name : str, optional
            The runs' name.
        tags : Sequence[str]
            Tags of the runs, to find them again (`runs(tag=…)`).
        force : bool
            Simulate again even when the same scenario's run is stored already.

        Returns
        -------
        int
            The job's id, for `job` and `wait`.
        """
        if (scenario is None) == (tune is None):
            raise UsageError("submit: give a scenario to simulate or tune=SPEC, not both")
        labels = {"name": name, "tags": list(tags)}
        if tune is not None:
            body = {"kind": "tune", "spec": tuning_spec(tune).normalised(), **labels}
        else:
            body = {"kind": "simulate", "scenario": scenario_spec(scenario).model_dump(mode="json"),
                    "controllers": list(controllers) if controllers else None,
                    "gains": {c: dict(g) for c, g in gains.items()} if gains else None, "force": force, **labels}
        return self._request("POST", "/api/jobs", json=body).json()["id"]

    def job(self, job_id: int) -> dict:
        """The job's status, progress, error and run ids.

        Parameters
        ----------
        job_id : int
            The id `submit` returned.

        Returns
        -------
        dict
            The job as `GET /api/jobs/{id}` answers it.
        """
        return self._request("GET", f"/api/jobs/{job_id}").json()

    def wait(self, job_id: int, timeout: float = 600.0, poll: float = 0.25) -> dict:
        """Wait until the job has finished.

        Parameters
        ----------
        job_id : int
            The id `submit` returned.
        timeout : float
            Seconds to wait at most.
        poll : float
            Seconds between two looks at the job.

        Returns
        -------
        dict
            The succeeded job, with its ``run_ids``.

        Raises
        ------
        WmrlabError
            When the job failed or was cancelled (with its error), or is still running after `timeout`.
        """
        return wait_for(self.job, job_id, timeout, poll)

    def runs(self, *, tag: str | None = None, controller: str | None = None, job: int | None = None,
             trajectory: str | None = None, sort: str = "id", limit: int = 500) -> pd.DataFrame:
        """The stored runs that match every filter given.

        Parameters
        ----------
        tag, controller, trajectory : str, optional
            Runs with this tag, of this controller, on this trajectory type.
        job : int, optional
            The runs of this job.
        sort : str
            The column to sort by: ``"id"`` or a metric such as ``"rms_epose"``.
        limit : int
            At most this many runs.

        Returns
        -------
        pandas.DataFrame
            Indexed by run id, a column per metric and per gain.
        """
        params = {"tag": tag, "controller": controller, "job": job, "trajectory": trajectory, "sort": sort,
                  "limit": min(limit, 500)}
        items: list[dict] = []
        while len(items) < limit:
            page = self._request("GET", "/api/runs", params={k: v for k, v in params.items() if v is not None}
                                 | {"offset": len(items)}).json()
            items += page["items"]
            if not page["items"] or len(items) >= page["total"]:
                break
        return runs_frame(items[:limit])

    def compare(self, ids: Sequence[int]) -> pd.DataFrame:
        """The runs' metrics side by side, as the compare view shows them (`GET /api/compare`).

        Parameters
        ----------
        ids : Sequence[int]
            The runs' ids.

        Returns
        -------
        pandas.DataFrame
            A row per run; the best run per metric in ``.attrs["best"]``.
        """
        return comparison_frame(self._request("GET", "/api/compare",
                                              params={"runs": ",".join(map(str, ids))}).json())

    def export(self, what: str = "tables", *, run: int | None = None, path: str | Path | None = None,
               **params: str | int | float | None) -> bytes:
        """What `wmrlab export WHAT --server …` writes.

        Parameters
        ----------
        what : {"tables", "gains", "history", "timeseries"}
            The export.
        run : int, optional
            The run whose time series to export (``what="timeseries"``).
        path : str or PathLike, optional
            Also write the bytes to this file.
        **params
            The command's options by name: ``runs="1,2"``, ``format="latex"``, ``precision=3``, …

        Returns
        -------
        bytes
            The exported file's content.
        """
        if what not in EXPORTS:
            raise UsageError(f"export: got {what!r}; allowed: {', '.join(EXPORTS)}")
        route = f"/api/export/timeseries/{run}" if what == "timeseries" else f"/api/export/{what}"
        content = self._request("GET", route, params={k: v for k, v in params.items() if v is not None}).content
        if path is not None:
            Path(path).write_bytes(content)
        return content

    def close(self) -> None:
        """Close the client's connections."""
        self._http.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *_exc) -> None:
        self.close()


def wait_for(job: Callable[[int], dict], job_id: int, timeout: float, poll: float, hint: str = "") -> dict:
    """Poll `job(job_id)` until it has finished: the succeeded job, else WmrlabError naming its state."""
    deadline = time.monotonic() + timeout
    while True:
        state = job(job_id)
        if state["status"] in FINISHED:
            if state["status"] != "succeeded":
                raise WmrlabError(f"job {job_id} {state['status']}: {state.get('error') or 'no error given'}")
            return state
        if time.monotonic() > deadline:
            raise WmrlabError(f"job {job_id}: still {state['status']} after {timeout:g} s{hint}")
        time.sleep(poll)


def _detail(response) -> str:
    try:
        detail = response.json()["detail"]
        return "; ".join(f"{e['field']}: {e['message']}" for e in detail)
    except (ValueError, KeyError, TypeError):
        return f"HTTP {response.status_code} {response.reason_phrase}"


def connect(url: str, token: str | None = None, timeout: float = 60.0) -> Client:
    """Connect to a running wmrlab service (`wmrlab serve`).

    Parameters
    ----------
    url : str
        The service's address, e.g. ``"http://127.0.0.1:8000"``.
    token : str, optional
        An API token (`wmrlab token create`) for a service that asks for one.
    timeout : float
        Seconds to wait for each answer.

    Returns
    -------
    Client
        Its `submit`, `wait`, `runs`, `compare` and `export` talk to the service's REST API.

    Examples
    --------
    >>> import wmrlab
    >>> service = wmrlab.connect("http://127.0.0.1:8000", token="wmr_…")  # doctest: +SKIP
    >>> service.wait(service.submit("thesis/eight-origin-bsc", tags=["eight"]))["run_ids"]  # doctest: +SKIP
    [1]
    """
    return Client(url, token=token, timeout=timeout)
