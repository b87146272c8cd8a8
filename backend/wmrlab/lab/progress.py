"""Progress of a tuning or a campaign for the Python API: a callback of the caller's, or a bar that a notebook
redraws in place (an HTML <progress> element updated through IPython's display) and a terminal on stderr."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
# What `tune` and `campaign` take as `progress`: True for a bar, a callback of the caller's, None/False for none
Progress = bool | Callable[..., object] | None


def _notebook_display():
    """IPython's display function when running inside a Jupyter kernel, else None."""
    shell = sys.modules.get("IPython")
    if shell is None:
        return None
    ipython = shell.get_ipython()
    if ipython is None or type(ipython).__name__ != "ZMQInteractiveShell":
        return None
    from IPython.display import HTML, display

    return lambda html, handle=None: (handle.update(HTML(html)) if handle else display(HTML(html), display_id=True))


class Bar:
    """A bar of `total` steps with a text after it; `update(done, text)` redraws it, `close()` ends the line."""

    def __init__(self, total: int, label: str):
        self.total = max(total, 1)
        self.label = label
        self._display = _notebook_display()
        self._handle = None

    def update(self, done: int, text: str) -> None:
        fraction = min(max(done / self.total, 0.0), 1.0)
        if self._display is not None:
            html = (f"<div><span>{self.label}</span> <progress value='{done}' max='{self.total}' "
                    f"style='width: 40%'></progress> <span>{done}/{self.total} {text}</span></div>")
            handle = self._display(html, self._handle)
            self._handle = self._handle or handle
            return
        filled = round(fraction * 24)
        sys.stderr.write(f"\r{self.label} [{'#' * filled}{'.' * (24 - filled)}] {done}/{self.total} {text}")
        sys.stderr.flush()

    def close(self) -> None:
        if self._display is None:
            sys.stderr.write("\n")
            sys.stderr.flush()


@contextmanager
def reporting(progress: Progress, bar: Callable[[], Bar], step: Callable[[Bar], Callable[..., None]]
              ) -> Iterator[Callable[..., None] | None]:
    """`progress` as the runner's callback — the caller's own, a bar made by `bar()` and fed by `step(bar)`
    (True), or none (False/None) — and the bar's line ended afterwards."""
    if progress is None or progress is False:
        yield None
    elif progress is True:
        made = bar()
        try:
            yield step(made)
        finally:
            made.close()
    elif callable(progress):
        yield progress
    else:
        raise TypeError(f"progress: expected True, False, None or a callable, got {type(progress).__name__}")
