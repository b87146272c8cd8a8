"""Processes as the kernel sees them."""

from __future__ import annotations

from pathlib import Path


def alive(pid: int) -> bool:
    """Running, or stopped, but neither gone nor a zombie waiting to be reaped."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return False
    return state not in ("Z", "X")


def children(pid: int) -> list[int]:
    """The direct children of `pid`, from every one of its threads."""
    out = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        out.extend(int(p) for p in (task / "children").read_text().split())
    return out
