"""A stored run's full-resolution series as a streamed answer: chunks read from the database and written as
they go (wmrlab.reports.stored_series), so a long run is never whole in the server's memory."""

from __future__ import annotations

import time
from collections.abc import Iterator

from fastapi.responses import StreamingResponse
from pydantic_core import to_json

from wmrlab.reports.stored_series import StoredRunSeries, StreamedExport
from wmrlab.reports.timeseries import CHUNK_SAMPLES
from wmrlab.scenario import SpecValidationError

DERIVED = ("e_pose", "tau_d")  # √(e_x² + e_y²) [m]; the disturbance torque τ_d on each wheel [N·m]


def wanted_channels(channels: str | None, available: list[str]) -> list[str]:
    """The comma-separated `channels` (default all `available`), each once; a SpecValidationError naming the
    field and the channels allowed otherwise."""
    wanted = available if not channels else [c.strip() for c in channels.split(",") if c.strip()]
    unknown = [c for c in wanted if c not in available]
    if unknown or not wanted:
        raise SpecValidationError([{"field": "channels", "value": channels,
                                    "message": f"allowed: {', '.join(available)}"}])
    return list(dict.fromkeys(wanted))


PAUSE_SECONDS = 0.001  # between two chunks: the server's other requests take the GIL meanwhile


def streamed_download(export: StreamedExport) -> StreamingResponse:
    return StreamingResponse(_paced(export.chunks), media_type=export.media_type,
                             headers={"Content-Disposition": f'attachment; filename="{export.filename}"'})


def full_series(series: StoredRunSeries) -> StreamingResponse:
    """`{"t": [...], "<channel>": [...], ...}` of every sample, channel after channel (non-finite: null): the
    bytes of the same answer built whole (`to_json` writes both)."""
    return StreamingResponse(_paced(_columns_json(series)), media_type="application/json")


def _paced(chunks: Iterator[bytes]) -> Iterator[bytes]:
    """The chunks, with a short pause after each: a chunk is written holding the GIL, and a long download
    would otherwise keep the other requests (a health check, the dashboard) waiting for it at every turn."""
    for chunk in chunks:
        yield chunk
        time.sleep(PAUSE_SECONDS)


def _columns_json(series: StoredRunSeries) -> Iterator[bytes]:
    for i, channel in enumerate(series.channels):
        yield (b"{" if i == 0 else b",") + to_json(channel) + b":["
        first = True
        for block in series.blocks(channel):
            for start in range(0, len(block), CHUNK_SAMPLES):
                values = to_json(block[start:start + CHUNK_SAMPLES].tolist(), inf_nan_mode="null")
                yield (b"" if first else b",") + values[1:-1]
                first = False
        yield b"]"
    yield b"}"
