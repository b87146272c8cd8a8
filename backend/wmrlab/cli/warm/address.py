"""Where a `wmrlab daemon` listens, and which daemon a command may use.

A daemon serves only commands that would run exactly as it was started: the same interpreter and flags, the
same `sys.path` (and no package installed or removed there since), the same wmrlab sources, and the same
values of the variables read when numba and the compiled loops are loaded (`NUMBA_*`, `PYTHON*`, the kernel
directory's). `environment_key` hashes all of that, and a daemon's socket is named after its key, so a
command finds only a daemon that matches it. This module is imported before every numerical command and
uses the standard library alone.

The sockets live in `WMRLAB_RUNTIME_DIR`, else `$XDG_RUNTIME_DIR/wmrlab`, else `<tmp>/wmrlab-<uid>`: a
directory of the user's own that nobody else may enter (mode 0700), or none is used.
"""

from __future__ import annotations

import hashlib
import os
import stat
import sys
from pathlib import Path

RUNTIME_VARIABLE = "WMRLAB_RUNTIME_DIR"
DISABLE_VARIABLE = "WMRLAB_NO_DAEMON"  # set (non-empty): never hand a command off
_KEYED_PREFIXES = ("NUMBA_", "PYTHON")
_KEYED_NAMES = ("WMRLAB_KERNEL_DIR", "XDG_CACHE_HOME", "HOME", "OMP_NUM_THREADS", "MKL_NUM_THREADS",
                "OPENBLAS_NUM_THREADS")
_SOCKET_PATH_LIMIT = 107  # sun_path holds 108 bytes with its terminating NUL
_PACKAGE = Path(__file__).resolve().parents[2]  # the wmrlab package


class RuntimeDirectoryError(RuntimeError):
    """The runtime directory cannot be used safely."""


def runtime_directory(create: bool = False) -> Path:
    """The directory of the daemons' sockets; with `create`, made (mode 0700) if missing. Raises
    RuntimeDirectoryError if it is not a directory of this user's that only this user may enter."""
    explicit = os.environ.get(RUNTIME_VARIABLE)
    if explicit:
        directory = Path(explicit)
    elif os.environ.get("XDG_RUNTIME_DIR"):
        directory = Path(os.environ["XDG_RUNTIME_DIR"]) / "wmrlab"
    else:
        import tempfile

        directory = Path(tempfile.gettempdir()) / f"wmrlab-{os.getuid()}"
    if create:
        directory.mkdir(mode=0o700, parents=True, exist_ok=True)
    try:
        info = directory.lstat()
    except FileNotFoundError:
        raise RuntimeDirectoryError(f"{directory} does not exist") from None
    if not stat.S_ISDIR(info.st_mode) or info.st_uid != os.getuid() or info.st_mode & 0o077:
        raise RuntimeDirectoryError(f"{directory} must be a directory owned by uid {os.getuid()} that nobody "
                                    f"else may enter (mode 0700); it has uid {info.st_uid}, mode "
                                    f"{stat.filemode(info.st_mode)}")
    return directory


def socket_path(directory: Path, key: str) -> Path:
    """The socket of the daemon of `key`; ValueError if the path is too long for a Unix socket."""
    path = directory / f"daemon-{key[:24]}.sock"
    if len(os.fsencode(path)) > _SOCKET_PATH_LIMIT:
        raise ValueError(f"{RUNTIME_VARIABLE}: the socket path {path} is longer than {_SOCKET_PATH_LIMIT} bytes; "
                         f"choose a shorter directory")
    return path


def this_environment(create: bool = False) -> tuple[Path, str, Path]:
    """(runtime directory, key, socket path) of this process's environment; the errors of `runtime_directory`
    and `socket_path`."""
    directory = runtime_directory(create)
    key = environment_key()
    return directory, key, socket_path(directory, key)


def environment_key(environ: dict[str, str] | None = None) -> str:
    """The hex digest of everything a daemon's warm state depends on, as this process sees it."""
    environ = os.environ if environ is None else environ
    digest = hashlib.sha256()

    def add(*parts: object) -> None:
        for part in parts:
            digest.update(str(part).encode("utf-8", "surrogateescape") + b"\0")

    add(sys.executable, sys.version, sys.flags, os.getuid(), _PACKAGE)
    for entry in sys.path[1:]:  # [0] is the script's own directory, or the working directory
        add(entry, _mtime(entry))
    for name in sorted(environ):
        if name.startswith(_KEYED_PREFIXES) or name in _KEYED_NAMES:
            add(name, environ[name])
    add(source_fingerprint(_PACKAGE))
    return digest.hexdigest()


def source_fingerprint(package: Path) -> str:
    """A digest of the path, size and modification time of every source file under `package`."""
    digest = hashlib.sha256()
    for root, directories, files in os.walk(package):
        directories[:] = sorted(d for d in directories if d != "__pycache__")
        for name in sorted(files):
            if name.endswith((".py", ".pyi")):
                info = os.stat(os.path.join(root, name))
                digest.update(f"{os.path.relpath(os.path.join(root, name), package)}\0{info.st_size}\0"
                              f"{info.st_mtime_ns}\0".encode("utf-8", "surrogateescape"))
    return digest.hexdigest()


def _mtime(entry: str) -> int | None:
    try:
        return os.stat(entry or ".").st_mtime_ns
    except OSError:
        return None
