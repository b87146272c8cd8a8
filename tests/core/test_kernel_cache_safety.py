"""Planted kernels do not run: the compiled loops' directory, numba's cache and every file in them must be the
current user's and writable by no one else, and a generated module runs only if it holds the generated source.

The attack: another user creates the kernel directory first (or a world-writable one is shared) and plants
`kernel_<name>_<digest>.py`, or a numba index pickle; the next user's `wmrlab` would execute it."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from numba.core import config

from wmrlab.core import controllers, specialise
from wmrlab.core.private_files import UnsafeCacheError

OTHER_UID = 65534  # nobody
as_root = pytest.mark.skipif(os.getuid() != 0, reason="handing a file to another user needs root")


def _planted_name(controller: str = "bsc") -> tuple[str, str]:
    """The file name and source wmrlab generates for `controller`."""
    source = specialise.generated_source(controllers.get(controller))
    return f"kernel_{controller}_{specialise._digest(source)}.py", source


def _payload(marker: Path) -> str:
    return f"open({str(marker)!r}, 'w').write('planted code ran')\n"


def _load_in_fresh_process(directory: Path) -> subprocess.CompletedProcess:
    """A later `wmrlab` process of the victim compiling the BSC loop from `directory`."""
    env = {**os.environ, "WMRLAB_KERNEL_DIR": str(directory)}
    code = "from wmrlab.core.specialise import kernel_for; kernel_for('bsc')"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env)


@as_root
def test_a_directory_created_first_by_another_user_is_refused_and_its_planted_kernel_never_runs(tmp_path):
    directory, marker = tmp_path / "kernels", tmp_path / "marker"
    directory.mkdir(mode=0o755)
    name, source = _planted_name()
    (directory / name).write_text(_payload(marker) + source)
    os.chown(directory, OTHER_UID, OTHER_UID)
    os.chown(directory / name, OTHER_UID, OTHER_UID)
    loaded = _load_in_fresh_process(directory)
    assert loaded.returncode != 0 and not marker.exists()
    assert f"{directory}: owned by uid {OTHER_UID}" in loaded.stderr and "WMRLAB_KERNEL_DIR" in loaded.stderr


@as_root
def test_a_file_of_another_user_in_the_users_own_directory_is_refused(tmp_path):
    marker = tmp_path / "marker"
    name, source = _planted_name()
    planted = tmp_path / name
    planted.write_text(_payload(marker) + source)
    os.chown(planted, OTHER_UID, OTHER_UID)
    loaded = _load_in_fresh_process(tmp_path)
    assert loaded.returncode != 0 and not marker.exists()
    assert f"{planted}: owned by uid {OTHER_UID}" in loaded.stderr and "Remove it" in loaded.stderr


def test_a_directory_others_may_write_is_refused_with_how_to_fix_it(tmp_path):
    marker = tmp_path / "marker"
    directory = tmp_path / "shared"
    directory.mkdir()
    directory.chmod(0o777)
    name, source = _planted_name()
    (directory / name).write_text(_payload(marker) + source)
    loaded = _load_in_fresh_process(directory)
    assert loaded.returncode != 0 and not marker.exists()
    assert f"{directory}: writable by group or others (mode drwxrwxrwx)" in loaded.stderr
    assert f"chmod go-w {directory}" in loaded.stderr


def test_a_parent_others_may_swap_the_directory_in_is_refused(tmp_path, monkeypatch):
    parent = tmp_path / "open"
    parent.mkdir()
    parent.chmod(0o777)  # no sticky bit: anyone may rename the kernel directory and put their own there
    monkeypatch.setenv("WMRLAB_KERNEL_DIR", str(parent / "kernels"))
    name, source = _planted_name()
    with pytest.raises(UnsafeCacheError, match=f"{parent}: a parent of .* writable by others without"):
        specialise._load("bsc", name.split("_")[-1].removesuffix(".py"), source)


def test_a_generated_file_that_does_not_hold_the_generated_source_is_refused(tmp_path, monkeypatch):
    monkeypatch.setenv("WMRLAB_KERNEL_DIR", str(tmp_path))
    marker = tmp_path / "marker"
    name, source = _planted_name()
    planted = tmp_path / name
    planted.write_text(_payload(marker) + source)
    planted.chmod(0o600)  # the user's own file, mode as wmrlab makes it: only its content gives it away
    digest = name.removeprefix("kernel_bsc_").removesuffix(".py")
    with pytest.raises(UnsafeCacheError, match=f"{planted}: not the source wmrlab generates for bsc"):
        specialise._load("bsc", digest, source)
    assert not marker.exists()


def test_a_planted_numba_index_in_the_kernel_cache_is_refused(tmp_path, monkeypatch):
    monkeypatch.setenv("WMRLAB_KERNEL_DIR", str(tmp_path / "kernels"))
    monkeypatch.setattr(config, "CACHE_DIR", "")
    cache = tmp_path / "kernels" / "__pycache__"
    cache.mkdir(parents=True, mode=0o700)
    index = cache / "kernel_bsc_0123456789abcdef.run-100.py311.nbi"
    index.write_bytes(b"\x80\x04planted pickle")
    index.chmod(0o666)
    name, source = _planted_name()
    with pytest.raises(UnsafeCacheError, match=f"{index}: writable by group or others"):
        specialise._load("bsc", "0123456789abcdef", source)


def test_a_numba_cache_dir_others_may_write_is_refused(tmp_path, monkeypatch):
    shared = tmp_path / "numba-cache"
    shared.mkdir()
    shared.chmod(0o777)
    monkeypatch.setattr(config, "CACHE_DIR", str(shared))
    monkeypatch.setenv("WMRLAB_KERNEL_DIR", str(tmp_path / "kernels"))
    name, source = _planted_name()
    with pytest.raises(UnsafeCacheError, match=f"{shared}: writable by group or others"):
        specialise._load("bsc", "0123456789abcdef", source)


def test_fresh_directories_are_0700_files_0600_and_the_generated_module_loads(tmp_path, monkeypatch):
    numba_cache = tmp_path / "numba"
    monkeypatch.setattr(config, "CACHE_DIR", str(numba_cache))
    monkeypatch.setenv("WMRLAB_KERNEL_DIR", str(tmp_path / "a" / "kernels"))
    name, source = _planted_name()
    module = specialise._load("bsc", "fedcba9876543210", source)
    path = tmp_path / "a" / "kernels" / "kernel_bsc_fedcba9876543210.py"
    assert module.__file__ == str(path) and path.read_text() == source and callable(module.run)
    for directory in (tmp_path / "a", tmp_path / "a" / "kernels", numba_cache, *numba_cache.iterdir()):
        assert stat.S_IMODE(directory.stat().st_mode) == 0o700, directory
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    stamp = path.stat().st_mtime_ns
    specialise._load("bsc", "fedcba9876543210", source)
    assert path.stat().st_mtime_ns == stamp  # read back and checked, never rewritten


def _import_core(numba_cache: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(numba_cache)}
    return subprocess.run([sys.executable, "-c", "import wmrlab.core"], capture_output=True, text=True,
                          timeout=300, env=env)


def test_a_planted_index_anywhere_in_numba_cache_dir_stops_wmrlab_before_any_cached_function_loads(tmp_path):
    # numba keeps the caches of wmrlab's own compiled functions there too (trajectories, reference table)
    numba_cache = tmp_path / "numba"
    planted_dir = numba_cache / "trajectories_0123abcd"
    planted_dir.mkdir(parents=True, mode=0o700)
    numba_cache.chmod(0o700)
    index = planted_dir / "linear.fill_linear-37.py311.nbi"
    index.write_bytes(b"\x80\x04planted pickle")
    index.chmod(0o646)
    imported = _import_core(numba_cache)
    assert imported.returncode != 0 and f"{index}: writable by group or others" in imported.stderr
    index.chmod(0o644)
    assert _import_core(numba_cache).returncode == 0


@as_root
def test_a_numba_cache_entry_of_another_user_stops_wmrlab(tmp_path):
    numba_cache = tmp_path / "numba"
    numba_cache.mkdir(mode=0o700)
    index = numba_cache / "planted.nbi"
    index.write_bytes(b"\x80\x04planted pickle")
    os.chown(index, OTHER_UID, OTHER_UID)
    imported = _import_core(numba_cache)
    assert imported.returncode != 0 and f"{index}: owned by uid {OTHER_UID}" in imported.stderr
