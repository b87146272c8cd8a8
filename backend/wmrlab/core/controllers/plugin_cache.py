"""What loading the plug-ins remembers between processes, beside the compiled loops (`plugins/` in
`specialise.kernel_directory()`), so that an installed plug-in does not cost every process a numba compile.

- The discovery: the entry points of the group (name, target, distribution), per environment (interpreter and
  `sys.path`). It is used while the environment's state is the one it was read in: the names of the
  distributions' metadata directories on `sys.path` and the inode, mtime and size of each `entry_points.txt`,
  so installing, removing or upgrading a package, or changing a plug-in's entry point, reads it afresh.
- The check's verdict: a marker per plug-in that passed `plugins.check`, named by a hash of the check's own
  source, numba's version, the controller's gain defaults and the files of its law's module and of the
  compiled helpers it calls (the fingerprint the compiled loop is keyed on). A changed file means a new hash,
  so the check runs again; a refusal is never remembered.

Only those are kept: a plug-in's code is imported afresh by every process, so an edited (editable) plug-in
always runs as it now reads. The cache is an optimisation: when it cannot be read or written, plug-ins are
discovered and checked as without it.
"""

from __future__ import annotations

import hashlib
import inspect
import json
import os
import sys
import tempfile
from collections.abc import Callable
from importlib.metadata import EntryPoint
from pathlib import Path

_METADATA_SUFFIXES = (".dist-info", ".egg-info")
_FORMAT = 1  # bumped when the discovery file changes shape


def directory() -> Path:
    """The cache's directory: `plugins/` in the compiled loops' directory."""
    from wmrlab.core.specialise import kernel_directory

    return kernel_directory() / "plugins"


def environment_state() -> str:
    """A hash of what entry-point discovery reads: every metadata directory on `sys.path`, with the mtime
    and size of its `entry_points.txt` (inode too), in the order of `sys.path`."""
    lines = [str(_FORMAT), sys.version, sys.executable]
    for entry in sys.path:
        folder = entry or os.getcwd()
        lines.append(f"path {folder}")
        try:
            names = sorted(name for name in os.listdir(folder) if name.endswith(_METADATA_SUFFIXES))
        except OSError:  # absent, or a file (a zip archive): its own stamp
            lines.append(f"stamp {_stamp(folder)}")
            continue
        for name in names:
            metadata = os.path.join(folder, name)
            points = _stamp(os.path.join(metadata, "entry_points.txt"))
            lines.append(f"dist {name} {points if points != '/' else _stamp(metadata)}")
    return hashlib.sha256("\n".join(lines).encode()).hexdigest()


def _stamp(path: str) -> str:
    """Inode, mtime and size of a file (a reinstall writes a new one); '-' if absent, '/' if a part of the
    path is a file (an .egg-info file)."""
    try:
        status = os.stat(path)
    except NotADirectoryError:
        return "/"
    except OSError:
        return "-"
    return f"{status.st_ino}:{status.st_mtime_ns}:{status.st_size}"


def discovered(group: str, scan: Callable[[], list[tuple[EntryPoint, str]]]) -> list[tuple[EntryPoint, str]]:
    """The (entry point, distribution) pairs of `group`: this environment's cached discovery while its state
    is unchanged, else `scan()`, then remembered."""
    search_path = [entry or os.getcwd() for entry in sys.path]  # "" is the working directory
    environment = hashlib.sha256("\n".join([sys.executable, *search_path]).encode()).hexdigest()[:16]
    path = directory() / f"discovery-{environment}.json"
    state = environment_state()
    try:
        cached = json.loads(path.read_text(encoding="utf-8"))
        if cached["state"] == state and cached["group"] == group:
            entries = cached["entry_points"]
            return [(EntryPoint(name, value, group), source) for name, value, source in entries]
    except (OSError, ValueError, KeyError, TypeError):
        pass
    found = scan()
    entries = [[point.name, point.value, source] for point, source in found]
    _write(path, json.dumps({"state": state, "group": group, "entry_points": entries}))
    return found


def check_once(controller, check: Callable) -> None:
    """Run `check(controller)` unless a pass of this same code is remembered; remember a pass."""
    fingerprint = _fingerprint(controller, check)
    marker = directory() / "checked" / fingerprint if fingerprint else None
    if marker is not None and marker.exists():
        return
    check(controller)
    if marker is not None:
        _write(marker, f"{controller.name}\n")


def _fingerprint(controller, check: Callable) -> str | None:
    """The hash a verdict is remembered by; None when a source file cannot be read (then never remembered)."""
    import numba

    from wmrlab.core.specialise import _law_fingerprint

    try:
        checker = hashlib.sha256(Path(inspect.getsourcefile(check)).read_bytes()).hexdigest()
        parts = [checker, numba.__version__, controller.name,
                 str(controller.gain_width), repr([gain.default for gain in controller.gains]),
                 repr(_law_fingerprint(controller.law))]
    except (OSError, TypeError):
        return None
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:32]


def _write(path: Path, text: str) -> None:
    """Write `text` to `path` atomically; a cache that cannot be written is left as it is."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
    except OSError:
        return
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
        os.replace(temporary, path)
    except OSError:
        Path(temporary).unlink(missing_ok=True)
