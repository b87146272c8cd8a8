"""A stored run's full-resolution series as a streamed answer: chunks read from the database and written as
they go (wmrlab.reports.stored_series), so a long run is never whole in the server's memory."""

from __future__ import annotations

import json
from collections.abc import Iterator

import numpy as np
from fastapi.responses import StreamingResponse

from wmrlab.reports.stored_series import StoredRunSeries, StreamedExport
from wmrlab.reports.timeseries import CHUNK_SAMPLES
from wmrlab.spec import SpecValidationError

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


def streamed_download(export: StreamedExport) -> StreamingResponse:
    return StreamingResponse(export.chunks, media_type=export.media_type,
                             headers={"Content-Disposition": f'attachment; filename="{export.filename}"'})


def full_series(series: StoredRunSeries) -> StreamingResponse:
    """`{"t": [...], "<channel>": [...], ...}` of every sample, channel after channel (non-finite: null)."""
    return StreamingResponse(_columns_json(series), media_type="application/json")


def _columns_json(series: StoredRunSeries) -> Iterator[bytes]:
    for i, channel in enumerate(series.channels):
        yield (("{" if i == 0 else ",") + json.dumps(channel) + ":[").encode()
        first = True
        for block in series.blocks(channel):
            for start in range(0, len(block), CHUNK_SAMPLES):
                part = block[start:start + CHUNK_SAMPLES]
                values = part.tolist() if np.isfinite(part).all() else [
                    v if np.isfinite(v) else None for v in part.tolist()]
                yield (("" if first else ",") + json.dumps(values, separators=(",", ":"))[1:-1]).encode()
                first = False
        yield b"]"
    yield b"}"
