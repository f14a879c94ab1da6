"""The service's one `Settings` object: network, logging, CORS, API keys, limits and operations.

Values come from the environment with the prefix ``SHAPESPACE_`` (``SHAPESPACE_MAX_FRAMES=500``);
list values may be JSON (``'["https://a.example", "https://b.example"]'``) or comma-separated
(``https://a.example,https://b.example``). `create_app` takes a `Settings` instance so that
tests build apps with other limits without touching the environment; routes read it through
`SettingsDep`. API keys are `SecretStr`, so they never appear in logs, reprs or `/v1/info`.

Each setting's `description` is the documentation: the README's one settings table is made from
them by docs/tables.py (and checked fresh by a test).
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

    host: str = Field("127.0.0.1", description="address to listen on (`0.0.0.0` in a container)")
    port: Annotated[int, Field(ge=1, le=65535)] = Field(8000, description="TCP port")
    workers: Annotated[int, Field(ge=1)] = Field(
        1, description="uvicorn worker processes; match the CPUs you give the service")
    log_level: Literal["critical", "error", "warning", "info", "debug", "trace"] = Field(
        "info", description="`critical`, `error`, `warning`, `info`, `debug` or `trace`; the access log is at `info`")
    cors_origins: Annotated[list[str], NoDecode] = Field(
        [], description="browser origins allowed by CORS; none: no CORS headers at all")
    api_keys: Annotated[list[SecretStr], NoDecode] = Field(
        [], description="API keys; when set, every `/v1` route needs one (see below)")
    max_body_bytes: Annotated[int, Field(gt=0)] = Field(
        128 * MIB, description="request body size; over it: 413, from Content-Length or while reading")
    max_vertices: Annotated[int, Field(gt=0)] = Field(_JOB.max_vertices, description="mesh vertices per request (422)")
    max_joints: Annotated[int, Field(gt=0)] = Field(_JOB.max_joints, description="skeleton joints per request (422)")
    max_frames: Annotated[int, Field(ge=2)] = Field(_JOB.max_frames, description="frames per request (422)")
    max_output_bytes: Annotated[int, Field(gt=0)] = Field(
        _JOB.max_output_bytes, description="estimated response size for the chosen format (422)")
    max_work: Annotated[int, Field(gt=0)] = Field(
        _JOB.max_work, description="compute budget of one morph: frames × points (vertices or joints); over it: 422 "
        "before any frame")
    max_document_bytes: Annotated[int, Field(gt=0)] = Field(
        _JOB.max_document_bytes, description="estimated size of a glb/gltf document, which is built whole in memory "
        "(422 before any work)")
    header_timeout_seconds: Annotated[float, Field(gt=0)] = Field(
        10.0, description="a request's headers must arrive within this, else the connection is closed (`python -m "
        "app.main`)")
    body_timeout_seconds: Annotated[float, Field(gt=0)] = Field(
        30.0, description="a morph's or encode's whole body must arrive within this, else 408 and the connection is "
        "closed")
    stream_write_timeout_seconds: Annotated[float, Field(gt=0)] = Field(
        10.0, description="a response (stream or document) whose client takes none of it for this long ends, and "
        "the connection is closed: a client that stops reading frees its morph slot")
    max_concurrent_morphs: Annotated[int, Field(ge=1)] = Field(
        2, description="morph requests that run at once in one worker")
    morph_queue_size: Annotated[int, Field(ge=0)] = Field(
        32, description="morph requests that may wait for a slot in one worker; beyond: 503 (0: no queue)")
    queue_timeout_seconds: Annotated[float, Field(gt=0)] = Field(
        30.0, description="longest wait in the queue; then 503")
    shutdown_timeout_seconds: Annotated[int, Field(ge=0)] = Field(
        25, description="after SIGTERM, how long running requests and streams may go on (0: cut at once)")
    topology_cache_bytes: Annotated[int, Field(ge=0)] = Field(
        256 * MIB, description="bytes of mesh topologies (edges, dual graph, the lsq factorisation) each worker keeps "
        "for reuse by later morphs of the same connectivity, least recently used out (0: no cache)")
    topology_store_bytes: Annotated[int, Field(ge=0)] = Field(
        64 * MIB, description="bytes of faces each worker keeps by topology id (`PUT /v1/meshes/topologies`, and "
        "the faces of every mesh morph or encode), so later requests may send `topology` instead of `faces`; least "
        "recently used out (an evicted id is a 404: send the faces again; 0: none kept); as many bytes again of their "
        "JSON text for stream headers")
    retain_memory: bool = Field(
        True, description="keep the memory a worker frees for its next requests (glibc's malloc: one arena, no mmap, "
        "no trimming), so that a large morph does not page-fault its arrays in again; the resident size stays at its "
        "peak")
    access_log: bool = Field(True, description="one JSON line per request on stderr")
    metrics_enabled: bool = Field(True, description="`GET /metrics` (Prometheus)")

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
