"""The dashboard: `frontend/index.html` for every view URL, static files under /static, Plotly from the
installed plotly package (nothing from a CDN)."""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, FastAPI
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

from wmrlab.paths import frontend_dir

VIEWS = ("/", "/runs", "/new", "/compare", "/thesis", "/thesis/realistic", "/jobs", "/jobs/{job_id}", "/tunings",
         "/tunings/{tuning_id}", "/campaigns", "/campaigns/{campaign_id}", "/benchmarks",
         "/benchmarks/{benchmark_id}", "/identifications", "/identifications/{identification_id}")

router = APIRouter(include_in_schema=False)


def plotly_js() -> Path:
    import plotly

    return Path(plotly.__file__).resolve().parent / "package_data" / "plotly.min.js"


def _index() -> FileResponse:
    return FileResponse(frontend_dir() / "index.html", media_type="text/html",
                        headers={"Cache-Control": "no-cache"})


for _view in VIEWS:
    router.add_api_route(_view, _index, methods=["GET"], include_in_schema=False)


@router.get("/static/vendor/plotly.min.js")
def plotly_script() -> FileResponse:
    return FileResponse(plotly_js(), media_type="text/javascript", headers={"Cache-Control": "max-age=86400"})


def mount_frontend(app: FastAPI) -> None:
    app.include_router(router)
    app.mount("/static", StaticFiles(directory=frontend_dir(), check_dir=False), name="static")
