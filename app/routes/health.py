"""Liveness and service description: GET /healthz, GET /v1/info, GET /v1/stats.

`/healthz` (GET or HEAD) answers without touching the core (for load balancers and the test fixture that
waits for uvicorn). `/v1/info` tells a client what this deployment accepts: methods, formats,
limits and the settings with secrets masked. `/v1/stats` counts this worker's decoded frames
and streams, which is how the tests see that a stream stops when its client goes away. Both,
like every /v1 route, need the API key when keys are configured; /healthz never does.
"""

from __future__ import annotations

from fastapi import APIRouter, Depends

from app import schemas
from app.routes import AUTH_RESPONSES, StatsDep, require_api_key
from app.settings import SettingsDep
from shapespace import __version__
from shapespace.io.registry import upload_formats
from shapespace.methods import METHODS

router = APIRouter(tags=["health"])
service_router = APIRouter(tags=["service"])


@router.get("/healthz", response_model=schemas.Health, summary="Liveness probe")
async def healthz() -> dict[str, str]:
    return {"status": "ok"}


@router.head("/healthz", include_in_schema=False)
async def healthz_head() -> dict[str, str]:
    return {"status": "ok"}


@service_router.get("/info", response_model=schemas.Info, summary="Version, methods, formats and limits",
                    dependencies=[Depends(require_api_key)], responses=AUTH_RESPONSES)
async def info(settings: SettingsDep) -> dict:
    return {
        "name": "shapespace",
        "version": __version__,
        "methods": list(METHODS),
        "method_options": {m.name: {o.name: {"default": o.default, "minimum": o.minimum, "maximum": o.maximum,
                                             "help": o.help} for o in m.options} for m in METHODS.values()},
        "formats": dict(schemas.FORMATS),
        "upload_formats": upload_formats(),
        "limits": settings.limits,
        "settings": settings.public(),
    }


@service_router.get("/stats", response_model=schemas.Stats, summary="Counters of this worker process",
                    dependencies=[Depends(require_api_key)], responses=AUTH_RESPONSES)
async def stats(counters: StatsDep) -> dict[str, int]:
    return counters.snapshot()
