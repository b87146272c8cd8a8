"""The system C compiler for the tests of the C export: `cc` (or gcc, clang), a shared library of an export
loaded with ctypes. Missing, the tests skip, except under CI (`CI=true`), where the test environment installs
it (scripts/test-environment.sh) and they fail."""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

FLAGS = ("-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O2")


def compiler() -> str:
    found = next((shutil.which(name) for name in ("cc", "gcc", "clang") if shutil.which(name)), None)
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("no C compiler (cc, gcc or clang) on PATH")
        pytest.skip("no C compiler (cc, gcc or clang) on PATH")
    return found


def compile_library(directory: Path, sources: tuple[str, ...] = ("wmr_controller.c",)) -> Path:
    """`directory`'s sources compiled strictly into a shared library, linked with libm only."""
    library = directory / "libwmr_controller.so"
    subprocess.run([compiler(), *FLAGS, "-fPIC", "-shared", "-o", str(library),
                    *(str(directory / s) for s in sources), "-lm"], check=True, capture_output=True, text=True)
    return library


def undefined_symbols(directory: Path) -> set[str]:
    """The symbols the compiled object of wmr_controller.c needs from elsewhere (`nm -u`)."""
    obj = directory / "wmr_controller.o"
    subprocess.run([compiler(), *FLAGS, "-c", "-o", str(obj), str(directory / "wmr_controller.c")], check=True,
                   capture_output=True, text=True)
    nm = shutil.which("nm")
    if nm is None:
        pytest.skip("nm is not on PATH")
    listing = subprocess.run([nm, "-u", str(obj)], check=True, capture_output=True, text=True).stdout
    return {line.split()[-1] for line in listing.splitlines() if line.strip()}


class CController:
    """An export's wmr_controller_* functions called through ctypes, with its own state buffer."""

    def __init__(self, library: Path):
        self.lib = ctypes.CDLL(str(library))
        self.lib.wmr_controller_size.restype = ctypes.c_size_t
        self.lib.wmr_controller_step.argtypes = [ctypes.c_void_p, ctypes.c_double] + [ctypes.c_void_p] * 4
        self.state = ctypes.create_string_buffer(self.lib.wmr_controller_size())
        self.reset()

    def reset(self) -> None:
        self.lib.wmr_controller_init(self.state)

    def step(self, t, pose, velocity, reference) -> tuple[float, float]:
        arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in (pose, velocity, reference)]
        out = np.zeros(2)
        self.lib.wmr_controller_step(self.state, float(t), *(a.ctypes.data for a in arrays), out.ctypes.data)
        return float(out[0]), float(out[1])
