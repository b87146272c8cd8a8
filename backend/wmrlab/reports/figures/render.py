"""Figures rendered to SVG, PDF and PNG at journal sizes, server-side, by kaleido driving the installed
Chromium (Debian's `/usr/bin/chromium`): no network, plotly.js from the installed plotly package, MathJax off.

Sizes are in millimetres at the printed size (CSS pixels at 96 per inch, so a 88.9 mm single column is 336 px
wide); text is set at 8 pt there. PNG is rasterised at `dpi`; SVG and PDF stay vector (Chromium embeds the
fonts it used in the PDF).
"""

from __future__ import annotations

import asyncio
import copy
import io
import json
import os
import shutil
import threading
import zipfile
from dataclasses import dataclass
from typing import Any

from pydantic_core import to_json

from wmrlab.errors import SpecError, WmrlabError

FIGURE_FORMATS = ("svg", "pdf", "png", "json")
MEDIA_TYPES = {"svg": "image/svg+xml", "pdf": "application/pdf", "png": "image/png", "json": "application/json",
               "zip": "application/zip"}
# Column widths of IEEE Transactions (3.5 in and 7.16 in); Elsevier's 90 and 190 mm are close to them.
WIDTHS_MM = {"single": 88.9, "double": 181.9}
# Height / width of each kind at its printed size (the stacked time panels need height).
ASPECT = {"path": 0.9, "errors": 1.25, "velocities": 0.8, "torques": 0.8, "convergence": 0.62, "pareto": 0.7,
          "sweep": 0.62, "heatmap": 0.5, "box": 0.62, "scatter": 0.8}
PX_PER_MM = 96 / 25.4
TEXT_PT = 8.0  # journal figures: 7–9 pt at the printed size
MAX_MM = 1000.0
MAX_DPI = 1200


class RendererMissing(WmrlabError):
    """No Chromium (or no kaleido) to render figures with; says what to install."""


@dataclass(frozen=True)
class FigureSize:
    """A printed size: `width` ("single", "double" or millimetres), an optional height in mm, PNG dpi."""

    width: str | float = "double"
    height_mm: float | None = None
    dpi: int = 300

    def __post_init__(self) -> None:
        if isinstance(self.width, str) and self.width not in WIDTHS_MM:
            try:
                object.__setattr__(self, "width", float(self.width))
            except ValueError:
                raise SpecError("width", self.width, "allowed: single, double or a width in mm") from None
        if not isinstance(self.width, str) and not 20 <= float(self.width) <= MAX_MM:
            raise SpecError("width", self.width, f"allowed: single, double or 20 to {MAX_MM:g} mm")
        if self.height_mm is not None and not 20 <= self.height_mm <= MAX_MM:
            raise SpecError("height", self.height_mm, f"allowed: 20 to {MAX_MM:g} mm")
        if not 50 <= self.dpi <= MAX_DPI:
            raise SpecError("dpi", self.dpi, f"allowed: 50 to {MAX_DPI}")

    @property
    def width_mm(self) -> float:
        return WIDTHS_MM[self.width] if isinstance(self.width, str) else float(self.width)

    def pixels(self, kind: str) -> tuple[int, int]:
        """(width, height) in CSS pixels at the printed size."""
        height = self.height_mm if self.height_mm is not None else self.width_mm * ASPECT.get(kind, 0.75)
        return round(self.width_mm * PX_PER_MM), round(height * PX_PER_MM)

    @property
    def scale(self) -> float:
        return self.dpi / 96


def check_figure_format(fmt: str) -> str:
    if fmt not in FIGURE_FORMATS:
        raise SpecError("format", fmt, f"allowed: {', '.join(FIGURE_FORMATS)}")
    return fmt


def for_print(figure: dict[str, Any], width_px: int) -> dict[str, Any]:
    """The page's figure at a printed size: text at TEXT_PT, margins and the legend's room to match."""
    out = json.loads(to_json(figure, inf_nan_mode="null"))
    layout = out["layout"]
    size = TEXT_PT * 96 / 72
    ratio = size / layout.get("font", {}).get("size", 12)
    layout["font"] = {**layout.get("font", {}), "size": size}
    if isinstance(layout.get("title"), dict):
        layout["title"] = {**layout["title"], "font": {"size": size * 1.1}}
    layout["margin"] = {k: round(v * ratio * (0.8 if width_px < 500 else 1)) for k, v in layout.get("margin", {}).items()}
    for annotation in layout.get("annotations", []):
        annotation.setdefault("font", {})["size"] = size * 0.9
    layout["legend"] = {**layout.get("legend", {}), "font": {"size": size}}
    return out


def _browser() -> str:
    for candidate in (os.environ.get("WMRLAB_CHROMIUM"), os.environ.get("BROWSER_PATH"), "chromium",
                      "chromium-browser", "google-chrome"):
        if candidate and (found := shutil.which(candidate)):
            return found
    raise RendererMissing("figure export needs Chromium (Debian: apt-get install chromium; "
                          "or set WMRLAB_CHROMIUM to a Chrome/Chromium binary)")


def _plotly_js() -> str:
    import plotly

    return os.path.join(os.path.dirname(plotly.__file__), "package_data", "plotly.min.js")


_one_at_a_time = threading.Lock()  # one Chromium per process at a time (two cores on a lab machine)


def render_images(jobs: list[tuple[dict[str, Any], str, int, int, float]]) -> list[bytes]:
    """(figure, format, width px, height px, scale) → the image bytes, all in one Chromium session."""
    try:
        from kaleido import Kaleido
    except ImportError as exc:
        raise RendererMissing(f"figure export needs kaleido >= 1 (pip install kaleido): {exc}") from None
    browser = _browser()

    async def render() -> list[bytes]:
        async with Kaleido(n=1, mathjax=False, plotlyjs=_plotly_js(), path=browser, timeout=120) as k:
            return [await k.calc_fig(figure, opts={"format": fmt, "width": w, "height": h, "scale": s})
                    for figure, fmt, w, h, s in jobs]

    with _one_at_a_time:
        result: dict[str, Any] = {}

        def run() -> None:  # a thread of its own: the caller may already be inside an event loop
            try:
                result["images"] = asyncio.run(render())
            except Exception as exc:  # noqa: BLE001 - handed to the caller below
                result["error"] = exc

        thread = threading.Thread(target=run, name="wmrlab-figure-render")
        thread.start()
        thread.join()
    if "error" in result:
        raise RendererMissing(f"Chromium could not render the figure: {result['error']}") from result["error"]
    return result["images"]


def render_figures(figures: dict[str, dict[str, Any]], fmt: str, size: FigureSize) -> dict[str, bytes]:
    """kind → bytes of each figure in `fmt` at `size` (json: the figure dict at that size)."""
    check_figure_format(fmt)
    printed = {}
    for kind, figure in figures.items():
        w, h = size.pixels(kind)
        out = for_print(figure, w)
        out["layout"].update(width=w, height=h)
        printed[kind] = (out, w, h)
    if fmt == "json":
        return {k: to_json(f, indent=1) + b"\n" for k, (f, _, _) in printed.items()}
    scale = size.scale if fmt == "png" else 1.0
    images = render_images([(copy.deepcopy(f), fmt, w, h, scale) for f, w, h in printed.values()])
    return dict(zip(printed, images))


def zip_figures(files: dict[str, bytes]) -> bytes:
    """Several rendered figures as one .zip (names as given)."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, data in files.items():
            archive.writestr(name, data)
    return buffer.getvalue()
