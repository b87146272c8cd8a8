"""The REST API (FastAPI): jobs, runs, tunings, comparisons, presets, and the dashboard's files."""

from wmrlab.api.app import create_app

__all__ = ["create_app"]
