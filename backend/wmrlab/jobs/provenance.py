"""Where a result came from: versions of wmrlab, the model and the numerical packages, host and attempt."""

from __future__ import annotations

import platform
import socket
from functools import lru_cache
from importlib import metadata

from wmrlab import MODEL_VERSION, __version__

_PACKAGES = ("numpy", "scipy", "numba", "pydantic", "pygad")


@lru_cache(maxsize=1)
def _versions() -> dict[str, str]:
    versions = {"wmrlab": __version__, "model_version": MODEL_VERSION, "python": platform.python_version()}
    for name in _PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "absent"
    return versions


def provenance(*, content_hash: str, job_id: int | None, attempt: int | None, seed: int | None = None,
               tuning_id: int | None = None) -> dict:
    return {**_versions(), "content_hash": content_hash, "seed": seed, "job_id": job_id, "attempt": attempt,
            "tuning_id": tuning_id, "host": socket.gethostname()}
