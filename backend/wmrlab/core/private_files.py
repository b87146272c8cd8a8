"""Directories and files that only the current user may have written: the compiled loops' cache and numba's.

Code is loaded from these places (generated kernel modules, numba's index pickles), so a directory or file
that another user owns, or that others may write, could hold planted code. Each such place is refused with an
error that names it and says how to fix it. Directories wmrlab creates are 0700, files 0600.

Group write is tolerated only for the user's own private group (the user-private-group convention, umask
002), whose only member is the user. Without POSIX owners (Windows), only the content check of the generated
modules applies.
"""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path

from wmrlab.errors import WmrlabError

_POSIX = hasattr(os, "getuid")


class UnsafeCacheError(WmrlabError):
    """A cache directory or file that someone other than the current user owns or may write."""


def _private_group(gid: int) -> bool:
    """Whether `gid` is the current user's private group (named after the user, no other members)."""
    try:
        import grp
        import pwd

        group, user = grp.getgrgid(gid), pwd.getpwuid(os.getuid())
    except (ImportError, KeyError):
        return False
    return gid == user.pw_gid and group.gr_name == user.pw_name and not group.gr_mem


def _writable_by_others(info: os.stat_result) -> bool:
    if info.st_mode & stat.S_IWOTH:
        return True
    return bool(info.st_mode & stat.S_IWGRP) and not _private_group(info.st_gid)


def _refuse(path: Path, problem: str, fix: str) -> UnsafeCacheError:
    return UnsafeCacheError(f"{path}: {problem}; wmrlab loads compiled code from there and refuses it. {fix}")


def check_owned(path: Path, info: os.stat_result) -> None:
    """Refuse `path` (its stat `info`) unless the current user owns it and no one else may write it."""
    if not _POSIX:
        return
    uid = os.getuid()
    if info.st_uid != uid:
        raise _refuse(path, f"owned by uid {info.st_uid}, not by the current user (uid {uid})",
                      "Remove it (another user may have planted it), or set WMRLAB_KERNEL_DIR and "
                      "NUMBA_CACHE_DIR to directories of your own.")
    if _writable_by_others(info):
        raise _refuse(path, f"writable by group or others (mode {stat.filemode(info.st_mode)})",
                      f"Run `chmod go-w {path}` if you trust what it holds, else remove it.")


def check_ancestors(directory: Path) -> None:
    """Refuse a parent of `directory` through which another user could swap it: one owned by someone other
    than the user or root, or writable by others without the sticky bit (as /tmp has)."""
    if not _POSIX:
        return
    uid = os.getuid()
    for parent in directory.resolve().parents:
        info = parent.stat()
        if info.st_uid not in (uid, 0):
            raise _refuse(parent, f"a parent of {directory} owned by uid {info.st_uid}",
                          "Set WMRLAB_KERNEL_DIR and NUMBA_CACHE_DIR to directories under your own.")
        if _writable_by_others(info) and not info.st_mode & stat.S_ISVTX:
            raise _refuse(parent, f"a parent of {directory} writable by others without the sticky bit",
                          "Set WMRLAB_KERNEL_DIR and NUMBA_CACHE_DIR to directories under your own.")


def private_directory(directory: Path) -> Path:
    """`directory`, created 0700 (with any missing parents) if it is missing, checked: the current user's,
    written by no one else, under parents no one else can swap it in."""
    missing = [p for p in (directory, *directory.parents) if not p.exists()]
    for path in reversed(missing):
        try:
            path.mkdir(mode=0o700)
        except FileExistsError:
            pass  # made by a racing process: checked below like any other
        except OSError as exc:
            raise UnsafeCacheError(f"{path}: cannot be created ({exc.strerror}); set WMRLAB_KERNEL_DIR to a "
                                   "directory you can write") from None
    info = directory.lstat()
    if stat.S_ISLNK(info.st_mode):
        info = directory.stat()
    if not stat.S_ISDIR(info.st_mode):
        raise _refuse(directory, "not a directory", "Remove it or set WMRLAB_KERNEL_DIR elsewhere.")
    check_owned(directory, info)
    check_ancestors(directory)
    return directory


def check_tree(directory: Path) -> None:
    """Refuse `directory` if any directory or file under it is not the user's own or is writable by others
    (symbolic links included: only the user makes them in a private directory)."""
    for root, dirs, files in os.walk(directory):
        for name in (*dirs, *files):
            path = Path(root) / name
            try:
                check_owned(path, path.lstat())
            except FileNotFoundError:
                continue  # removed meanwhile by the user's own process


def read_private(path: Path) -> bytes:
    """The bytes of `path`, a regular file of the current user that no one else may write (not followed
    through a symbolic link)."""
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise _refuse(path, "a symbolic link", "Remove it.") from None
        raise
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise _refuse(path, "not a regular file", "Remove it.")
        check_owned(path, info)
        with os.fdopen(fd, "rb", closefd=False) as handle:
            return handle.read()
    finally:
        os.close(fd)
