"""Reliability figures of a real `wmrlab serve` on loopback (bounded counts; run only when named).

- A flood: one client queues N short simulations, then another client submits one; the second client's wait
  until its job succeeded, against the same job on the idle server (the round-robin claim's effect).
- Jobs lost (submitted but not succeeded) and runs duplicated (stored runs beyond one per job) after the flood.
- /api/health latency with S open `/events` streams of a running tuning, against none open, in turns.
- /api/health latency while one `?full=true` download of a 1,000,001-sample run streams, against idle, and the
  server's resident memory during it (the series is never whole in memory).
- Cancelling a running simulation: the time until its worker has taken the next queued job, and until that job
  succeeded (its pool process is stopped and replaced).
- Peak resident memory of the server and its pool processes.
- Fair share and bounded work (`wmrlab.perf.fair_share`): a victim's short job behind two long tunings of
  another client, cancel latency per job kind, forged-client floods.

The two clients are two loopback addresses (127.0.0.1 and 127.0.0.2): without tokens, a client is its address.
"""

from __future__ import annotations

import statistics
import tempfile
import threading
import time
from pathlib import Path

import httpx

from wmrlab.perf import fair_share
from wmrlab.perf.service import _Server

FINISHED = ("succeeded", "failed", "cancelled")


def _controller() -> str:
    """The controller every job of the benchmark runs: the registry's first."""
    from wmrlab.core import controllers

    return controllers.names()[0]


def _long_tuning() -> dict:
    return {"controller": _controller(), "population": 30, "generations": 2000, "scenario": {"duration": 3.0}}


def _client(server: _Server, address: str) -> httpx.Client:
    return httpx.Client(base_url=server.url, timeout=60,
                        transport=httpx.HTTPTransport(local_address=address))


def _simulation(i: int, duration: float = 1.0) -> dict:
    return {"kind": "simulate", "scenario": {"controller": _controller(), "duration": duration,
                                             "initial_pose": [round(1e-3 * i, 6), 0.0, 0.0]}}


def _wait(client: httpx.Client, job_id: int, timeout: float = 600) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(f"/api/jobs/{job_id}").json()
        if job["status"] in FINISHED:
            return job
        time.sleep(0.01)
    raise RuntimeError(f"job {job_id} did not finish in {timeout} s")


def _victim_wait(victim: httpx.Client, i: int) -> float:
    start = time.perf_counter()
    job = _wait(victim, victim.post("/api/jobs", json=_simulation(i)).json()["id"])
    assert job["status"] == "succeeded", job
    return time.perf_counter() - start


def _health_median(client: httpx.Client, count: int = 40) -> float:
    times = []
    for _ in range(count):
        start = time.perf_counter()
        client.get("/api/health").raise_for_status()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _open_streams(server: _Server, job_id: int, count: int):
    """`count` open `/events` streams of `job_id`, read by a process of their own (one asyncio loop), so that
    reading them does not slow this process's own requests; stopped with `.terminate()`."""
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    opened = context.Event()
    process = context.Process(target=_follow_streams, args=(server.url, job_id, count, opened), daemon=True)
    process.start()
    if not opened.wait(120):
        process.terminate()
        raise RuntimeError(f"{count} /events streams did not open")
    return process


def _health_with_streams(server: _Server, client: httpx.Client, job_id: int, count: int,
                         rounds: int = 3) -> tuple[float, float]:
    """/api/health's median latency without and with `count` open streams of a running job, the two measured
    in turns (`rounds` times 20 requests each) so that the machine's other load weighs on both alike."""
    idle, busy = [], []
    for _ in range(rounds):
        idle.append(_health_median(client, 20))
        streams = _open_streams(server, job_id, count)
        try:
            busy.append(_health_median(client, 20))
        finally:
            streams.terminate()
            streams.join(timeout=30)
    return statistics.median(idle), statistics.median(busy)


def _follow_streams(url: str, job_id: int, count: int, opened) -> None:
    import asyncio

    async def follow(client: httpx.AsyncClient, started: asyncio.Queue) -> None:
        async with client.stream("GET", f"/api/jobs/{job_id}/events") as response:
            started.put_nowait(response.status_code)
            async for _ in response.aiter_raw():
                pass

    async def main() -> None:
        limits = httpx.Limits(max_connections=count + 10, max_keepalive_connections=count + 10)
        async with httpx.AsyncClient(base_url=url, timeout=None, limits=limits) as client:
            started: asyncio.Queue = asyncio.Queue()
            tasks = [asyncio.create_task(follow(client, started)) for _ in range(count)]
            for _ in range(count):
                await started.get()
            opened.set()
            await asyncio.gather(*tasks)

    asyncio.run(main())


def _rss_mb(pid: int) -> float:
    """VmRSS of one process."""
    status = Path(f"/proc/{pid}/status").read_text()
    return next(int(line.split()[1]) for line in status.splitlines() if line.startswith("VmRSS")) / 1024


def _download(server: _Server, run_id: int, received: list[int], finished: threading.Event,
              stop: threading.Event | None = None) -> threading.Thread:
    """A `?full=true` download of `run_id` (as a browser asks for it: compressed) in a thread of its own,
    counting the bytes received; cut short when `stop` is set."""
    def download() -> None:
        with httpx.Client(base_url=server.url, timeout=600) as own:
            with own.stream("GET", f"/api/runs/{run_id}/timeseries", params={"full": "true"}) as response:
                response.raise_for_status()
                for chunk in response.iter_raw():
                    received[0] += len(chunk)
                    if stop is not None and stop.is_set():
                        break
        finished.set()

    thread = threading.Thread(target=download, daemon=True)
    thread.start()
    while received[0] == 0 and not finished.is_set():
        time.sleep(0.01)
    return thread


def _health_with_download(server: _Server, client: httpx.Client, run_id: int, rounds: int = 3) -> tuple[float, float]:
    """/api/health's median latency without and while a download streams, in turns (`rounds` times 20
    requests each, each download cut after its 20)."""
    idle, busy = [], []
    for _ in range(rounds):
        idle.append(_health_median(client, 20))
        stop, finished = threading.Event(), threading.Event()
        thread = _download(server, run_id, [0], finished, stop)
        busy.append(_health_median(client, 20))
        stop.set()
        thread.join(timeout=60)
    return statistics.median(idle), statistics.median(busy)


def _whole_download(server: _Server, run_id: int) -> dict:
    """One whole `?full=true` download: its size and time, and the server's resident memory before it and at
    most during it."""
    received, finished = [0], threading.Event()

    before = peak = _rss_mb(server.process.pid)
    start = time.perf_counter()
    thread = _download(server, run_id, received, finished)
    while not finished.wait(0.2):
        peak = max(peak, _rss_mb(server.process.pid))
    thread.join()
    return {"seconds": time.perf_counter() - start, "bytes": received[0], "rss_before": before, "rss_peak": peak}


def _cancel_frees_worker(client: httpx.Client) -> tuple[float, float]:
    """(seconds from the cancel of a running long simulation until the next queued job runs, until it
    succeeded), on a server whose every pool process is busy with long simulations."""
    from wmrlab.core import controllers

    long = {"kind": "simulate", "controllers": list(controllers.names()[:3]),
            "scenario": {"controller": _controller(), "duration": 1000.0, "initial_pose": [0.25, 0.0, 0.0]}}
    busy = [client.post("/api/jobs", json={**long, "scenario": {**long["scenario"], "initial_pose": [0.25, i, 0.0]}})
            .json()["id"] for i in range(2)]
    following = client.post("/api/jobs", json=_simulation(10**6 + 3)).json()["id"]
    deadline = time.monotonic() + 120
    while any(client.get(f"/api/jobs/{j}").json()["status"] != "running" for j in busy):
        if time.monotonic() > deadline:
            raise RuntimeError("the long simulations did not start")
        time.sleep(0.01)
    start = time.perf_counter()
    client.post(f"/api/jobs/{busy[0]}/cancel").raise_for_status()
    while client.get(f"/api/jobs/{following}").json()["status"] == "queued":
        time.sleep(0.01)
    taken = time.perf_counter() - start
    job = _wait(client, following)
    assert job["status"] == "succeeded", job
    done = time.perf_counter() - start
    client.post(f"/api/jobs/{busy[1]}/cancel")
    _wait(client, busy[1])
    return taken, done


def _peak_rss_mb(pid: int) -> float:
    """VmHWM of the process and every descendant still alive, summed."""
    total, stack = 0, [pid]
    while stack:
        current = stack.pop()
        try:
            status = Path(f"/proc/{current}/status").read_text()
            children = []
            for task in Path(f"/proc/{current}/task").iterdir():
                children += (task / "children").read_text().split()
        except OSError:
            continue
        # a zombie (a stopped pool process not reaped yet) has no VmHWM line
        total += next((int(line.split()[1]) for line in status.splitlines() if line.startswith("VmHWM")), 0)
        stack.extend(int(c) for c in children)
    return total / 1024


def figures(quick: bool = False) -> list[dict]:
    flood_size, stream_count = (100, 100) if quick else (600, 100)
    with tempfile.TemporaryDirectory(prefix="wmrlab-bench-reliability-") as directory:
        server = _Server(f"sqlite:///{Path(directory) / 'bench.sqlite'}", Path(directory), workers=2)
        try:
            with _client(server, "127.0.0.1") as flooder, _client(server, "127.0.0.2") as victim:
                _victim_wait(victim, 10**6)  # warm
                idle_wait = _victim_wait(victim, 10**6 + 1)
                flood = [flooder.post("/api/jobs", json=_simulation(i)).json()["id"] for i in range(flood_size)]
                flood_wait = _victim_wait(victim, 10**6 + 2)
                jobs = [_wait(flooder, job_id) for job_id in flood]
                runs = flooder.get("/api/runs", params={"limit": 1}).json()["total"]
                lost = sum(job["status"] != "succeeded" for job in jobs)
                duplicated = runs - (flood_size + 3)
                long_job = victim.post("/api/jobs", json={"kind": "tune", "spec": _long_tuning()}).json()["id"]
                idle_health, busy_health = _health_with_streams(server, victim, long_job, stream_count)
                victim.post(f"/api/jobs/{long_job}/cancel")
                long_run = _wait(victim, victim.post("/api/jobs", json={"kind": "simulate", "scenario": {
                    "controller": _controller(), "duration": 1000.0, "initial_pose": [0.25, 0.5, 0.0]}})
                                 .json()["id"])["run_ids"][0]
                idle_before_download, during_download = _health_with_download(server, victim, long_run)
                download = _whole_download(server, long_run)
                cancel_taken, cancel_done = _cancel_frees_worker(victim)
            peak = _peak_rss_mb(server.process.pid)
        finally:
            server.stop()
    return [
        {"name": f"victim's 1-s job behind a flood of {flood_size} jobs", "value": round(flood_wait, 3), "unit": "s",
         "baseline": round(idle_wait, 3), "ratio": round(flood_wait / idle_wait, 1),
         "note": "baseline: the same job on the idle server; two clients = two loopback addresses"},
        {"name": "jobs lost in the flood", "value": lost, "unit": "jobs"},
        {"name": "runs duplicated in the flood", "value": duplicated, "unit": "runs"},
        {"name": f"/api/health latency with {stream_count} open /events streams", "unit": "ms",
         "value": round(busy_health * 1e3, 2), "baseline": round(idle_health * 1e3, 2),
         "ratio": round(busy_health / idle_health, 1),
         "note": "median of 3 turns of 20 with and 20 without the streams; the streams read by a process of "
                 "their own"},
        {"name": "/api/health latency while a ?full=true download of 1,000,001 samples streams", "unit": "ms",
         "value": round(during_download * 1e3, 2), "baseline": round(idle_before_download * 1e3, 2),
         "ratio": round(during_download / idle_before_download, 1),
         "note": f"median of 3 turns of 20 with and 20 without a download; the whole download: "
                 f"{download['bytes'] / 1e6:.1f} MB sent (compressed) in {download['seconds']:.1f} s"},
        {"name": "server RSS during that download", "value": round(download["rss_peak"]), "unit": "MB",
         "baseline": round(download["rss_before"]), "note": "baseline: before it; the series is read a block at a time"},
        {"name": "cancel of a running simulation: next queued job running after", "value": round(cancel_taken, 2),
         "unit": "s", "note": f"succeeded {cancel_done:.2f} s after the cancel (its pool process replaced); "
                              "every pool process busy with 3 × 1000-s simulations"},
        {"name": "peak RSS of the server and its pool", "value": round(peak), "unit": "MB"},
        *fair_share.figures(),
    ]
