"""The service's settings: one pydantic Settings object, read from `WMRLAB_*` variables and CLI flags."""

from __future__ import annotations

import os
from typing import Literal

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from wmrlab.paths import default_database_path
from wmrlab.settings.cluster_address import parse_executor
from wmrlab.tuning.spec import MAX_WORK


def default_database_url() -> str:
    """`sqlite:///…/db/wmrlab.sqlite` in a checkout, else the platform's user data directory (wmrlab.paths)."""
    return f"sqlite:///{default_database_path()}"


def is_loopback(host: str) -> bool:
    """localhost, 127.0.0.0/8 or ::1 (with or without brackets)."""
    import ipaddress

    name = host.strip("[]").lower()
    if name == "localhost":
        return True
    try:
        return ipaddress.ip_address(name).is_loopback
    except ValueError:
        return False


class Settings(BaseSettings):
    """Every knob of `wmrlab serve` and `wmrlab worker`; validated once at start-up."""

    model_config = SettingsConfigDict(env_prefix="WMRLAB_", extra="ignore", frozen=True)

    database_url: str = Field(default_factory=default_database_url)
    host: str = "127.0.0.1"
    port: int = Field(8000, ge=0, le=65535)
    # Pool processes of the embedded dispatcher; 0 runs the API only (jobs wait for `wmrlab worker`).
    workers: int = Field(default_factory=lambda: os.cpu_count() or 1, ge=0, le=256)
    # "local" (process pool on this machine) or "dask://HOST:PORT[?options]" (wmrlab.settings.cluster_address)
    executor: str = "local"
    lease_seconds: float = Field(30.0, gt=1, le=3600)
    heartbeat_seconds: float = Field(1.0, gt=0, le=600)
    poll_seconds: float = Field(0.5, gt=0, le=60)
    # a cancelled tuning, campaign or benchmark stops by itself between chunks of steps, recording how far it got;
    # one still running this long after its cancel was seen is ended by the dispatcher, storing nothing more
    cancel_grace_seconds: float = Field(1.0, gt=0, le=600)
    max_attempts: int = Field(3, ge=1, le=100)
    max_body_bytes: int = Field(1_048_576, ge=1024)
    # simulated steps one tuning job may cost, population × (generations + 1) × steps (wmrlab.tuning.spec)
    max_tuning_work: float = Field(MAX_WORK, gt=0)
    # simulated steps of all a benchmark's tunings together (the thesis's default study is 5.4e9)
    max_benchmark_work: float = Field(20_000_000_000, gt=0)
    sqlite_busy_timeout: float = Field(60.0, gt=0)
    log_level: str = "info"
    # fair use: queued jobs per client (token, or address without auth), submissions per client and minute
    # (a bucket of that size refilled at that rate), one job's wall time, samples of a stored run's series
    max_queued_per_client: int = Field(2000, ge=1)
    submissions_per_minute: int = Field(1200, ge=1)
    max_job_seconds: float = Field(6 * 3600.0, gt=0)
    max_series_samples: int = Field(1_000_001, ge=2)
    # bytes of stored time series per client (its jobs' runs): a client at its quota submits nothing more
    series_quota_bytes: int = Field(10 * 2**30, ge=0)
    # API tokens: "required" (always, loopback included: any local user could otherwise delete runs), or "off"
    # (everyone who reaches the port is admin: tests, a machine of one's own)
    auth: Literal["required", "off"] = "required"
    # the dashboard's sessions: their lifetime, and login attempts per client address and minute
    session_hours: float = Field(12.0, gt=0, le=24 * 90)
    login_attempts_per_minute: int = Field(10, ge=1)
    # Host header names accepted besides localhost, 127.0.0.1, [::1] and `host` (comma-separated)
    allowed_hosts: str = ""
    # proxies whose X-Forwarded-For names the client (comma-separated addresses); none: the peer is the client
    trusted_proxies: str = ""

    @field_validator("executor")
    @classmethod
    def _known_executor(cls, value: str) -> str:
        parse_executor(value)
        return value

    @field_validator("heartbeat_seconds")
    @classmethod
    def _heartbeat_below_lease(cls, value: float, info) -> float:
        lease = info.data.get("lease_seconds", 30.0)
        if value >= lease / 2:
            raise ValueError(f"must be below half of lease_seconds ({lease / 2:g} s)")
        return value

    def auth_required(self) -> bool:
        return self.auth == "required"

    def numba_threads(self) -> int:
        """Threads per pool process so that `workers` concurrent jobs do not oversubscribe the cores."""
        return max(1, (os.cpu_count() or 1) // max(1, self.workers))

    def with_overrides(self, **values) -> Settings:
        """A copy with the CLI flags that were given (None means not given)."""
        given = {k: v for k, v in values.items() if v is not None}
        return Settings(**{**self.model_dump(), **given}) if given else self
