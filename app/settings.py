"""The service's one `Settings` object: network, logging, CORS, API keys, limits and operations.

Values come from the environment with the prefix ``SHAPESPACE_`` (``SHAPESPACE_MAX_FRAMES=500``);
list values may be JSON (``'["https://a.example", "https://b.example"]'``) or comma-separated
(``https://a.example,https://b.example``). `create_app` takes a `Settings` instance so that
tests build apps with other limits without touching the environment; routes read it through
`SettingsDep`. API keys are `SecretStr`, so they never appear in logs, reprs or `/v1/info`.

The operations settings (back-pressure, work budget, graceful shutdown, access log and metrics)
are described, with every other variable, in the one table of docs/operations.md.
"""

from __future__ import annotations

import json
from dataclasses import fields
from typing import Annotated, Any, Literal

from fastapi import Depends, Request
from pydantic import Field, SecretStr, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from shapespace.specs import MIB, Limits

_JOB = Limits()


def _split_list(value: Any) -> Any:
    """A JSON list or a comma-separated string from the environment, as a list of strings."""
    if isinstance(value, str):
        text = value.strip()
        if text.startswith("["):
            return json.loads(text)
        return [item.strip() for item in text.split(",") if item.strip()]
    return value


class Settings(BaseSettings):
    """Configuration of one service process (every uvicorn worker reads the same environment)."""

    model_config = SettingsConfigDict(env_prefix="SHAPESPACE_", extra="ignore", frozen=True)

    host: str = "127.0.0.1"
    port: Annotated[int, Field(ge=1, le=65535)] = 8000
    workers: Annotated[int, Field(ge=1)] = 1
    log_level: Literal["critical", "error", "warning", "info", "debug", "trace"] = "info"
    cors_origins: Annotated[list[str], NoDecode] = []
    api_keys: Annotated[list[SecretStr], NoDecode] = []
    max_body_bytes: Annotated[int, Field(gt=0)] = 128 * MIB
    # the job limits: defaults are the core's `shapespace.specs.Limits`
    max_vertices: Annotated[int, Field(gt=0)] = _JOB.max_vertices
    max_joints: Annotated[int, Field(gt=0)] = _JOB.max_joints
    max_frames: Annotated[int, Field(ge=2)] = _JOB.max_frames
    max_output_bytes: Annotated[int, Field(gt=0)] = _JOB.max_output_bytes
    # compute budget: frames x points (vertices or joints) of one morph request
    max_work: Annotated[int, Field(gt=0)] = _JOB.max_work
    # glb/gltf documents are built whole in memory: their estimated size has its own, smaller limit
    max_document_bytes: Annotated[int, Field(gt=0)] = _JOB.max_document_bytes
    # slow clients: a request's headers, and a morph's or encode's whole body, must arrive within these
    header_timeout_seconds: Annotated[float, Field(gt=0)] = 10.0
    body_timeout_seconds: Annotated[float, Field(gt=0)] = 30.0
    # back-pressure (app.admission), per worker process
    max_concurrent_morphs: Annotated[int, Field(ge=1)] = 2
    morph_queue_size: Annotated[int, Field(ge=0)] = 32
    queue_timeout_seconds: Annotated[float, Field(gt=0)] = 30.0
    # uvicorn's timeout_graceful_shutdown for `python -m app.main`
    shutdown_timeout_seconds: Annotated[int, Field(ge=0)] = 25
    # app.observability: our JSON access log (replaces uvicorn's) and GET /metrics
    access_log: bool = True
    metrics_enabled: bool = True

    @field_validator("cors_origins", "api_keys", mode="before")
    @classmethod
    def _lists_from_env(cls, value: Any) -> Any:
        return _split_list(value)

    @property
    def limits(self) -> dict[str, int]:
        """The request and output limits, as reported by `/v1/info`."""
        return {
            "max_body_bytes": self.max_body_bytes,
            "max_vertices": self.max_vertices,
            "max_joints": self.max_joints,
            "max_frames": self.max_frames,
            "max_output_bytes": self.max_output_bytes,
            "max_work": self.max_work,
            "max_document_bytes": self.max_document_bytes,
        }

    @property
    def job_limits(self) -> Limits:
        """The limits every morph and encode job of this service is held to."""
        return Limits(**{f.name: getattr(self, f.name) for f in fields(Limits)})

    def public(self) -> dict[str, Any]:
        """Every setting, with each API key replaced by a mask of fixed length."""
        out = self.model_dump(exclude={"api_keys"})
        out["api_keys"] = ["********"] * len(self.api_keys)
        return out


def get_settings(request: Request) -> Settings:
    """The settings the running app was built with."""
    return request.app.state.settings


SettingsDep = Annotated[Settings, Depends(get_settings)]
