"""A status line on stderr: redrawn in place on a terminal, one line per update otherwise."""

from __future__ import annotations

import sys


def bar(fraction: float, width: int) -> str:
    filled = round(min(max(fraction, 0.0), 1.0) * width)
    return f"[{'#' * filled}{'.' * (width - filled)}]"


class StatusLine:
    def __init__(self, stream=None, enabled: bool = True):
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.tty = self.stream.isatty()
        self._drawn = False

    def draw(self, line: str) -> None:
        if self.tty:
            self.stream.write("\r\x1b[2K" + line)
            self._drawn = True
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def close(self) -> None:
        """End the redrawn line (once)."""
        if self._drawn:
            self.stream.write("\n")
            self.stream.flush()
            self._drawn = False
