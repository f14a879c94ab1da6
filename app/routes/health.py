"""Liveness, readiness and service description: GET /healthz, GET /readyz, GET /v1/info, GET /v1/stats.

`/healthz` (GET or HEAD) answers without touching the core (liveness: the process serves HTTP; for the test
fixture that waits for uvicorn). `/readyz` (readiness: send this worker traffic) answers 200 only
once `shapespace.warmup.warm_up()` has run in this worker, started by the app's lifespan
(`warm_up_worker`) on a thread so the event loop keeps answering meanwhile; until then, or if
the warm-up failed, it is a 503 problem+json with Retry-After. So no request routed by
readiness pays a numba compile. `/metrics` carries `shapespace_ready` and
`shapespace_warmup_seconds`. `/v1/info` tells a client what this deployment accepts: methods, formats,
limits and the settings with secrets masked. `/v1/stats` counts this worker's decoded frames
and streams, which is how the tests see that a stream stops when its client goes away. Both,
like every /v1 route, need the API key when keys are configured; /healthz never does.
"""

from __future__ import annotations

import asyncio
import logging
import time

from fastapi import APIRouter, Depends, FastAPI, Request
from prometheus_client import Gauge

from app import schemas
from app.problems import Problem
from app.routes.dependencies import StatsDep, require_api_key
from app.routes.openapi import AUTH_RESPONSES, READY_RESPONSES
from app.settings import SettingsDep
from shapespace import __version__, blas, lsq, warmup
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


class Readiness:
    """This worker's warm-up state (one per app, on ``app.state.readiness``) and its gauges."""

    def __init__(self, metrics) -> None:
        self.ready = False
        self.started: float | None = None
        self.seconds: float | None = None
        self.error: str | None = None
        self.gauge_ready = self.gauge_seconds = None
        if metrics is not None:
            self.gauge_ready = Gauge("shapespace_ready", "1 when this worker has compiled its kernels and reports "
                                     "ready on /readyz (summed over workers: the ready workers)",
                                     multiprocess_mode="livesum", registry=metrics.registry)
            self.gauge_seconds = Gauge("shapespace_warmup_seconds", "Seconds the kernel warm-up took at start "
                                       "(compile or cache load; the largest over workers)",
                                       multiprocess_mode="livemax", registry=metrics.registry)
            self.gauge_ready.set(0)

    def done(self, seconds: float) -> None:
        self.seconds = seconds
        self.ready = True
        if self.gauge_seconds is not None:
            self.gauge_seconds.set(seconds)
            self.gauge_ready.set(1)


def readiness(app: FastAPI) -> Readiness:
    state = getattr(app.state, "readiness", None)
    if state is None:
        state = app.state.readiness = Readiness(app.state.metrics)
    return state


async def warm_up_worker(app: FastAPI) -> None:
    """Compile every kernel on a thread, then mark this worker ready (the lifespan's task)."""
    state = readiness(app)
    if state.ready:
        return
    state.started = time.monotonic()
    state.error = None
    logging.getLogger("app").info("compiling the kernels: about 20 s into an empty numba cache (the first start "
                                  "after an install; `shapespace warmup` fills it ahead), under a second from a "
                                  "filled one; until then /readyz is 503 and a morph waits for the kernels it needs")
    try:
        seconds = await asyncio.to_thread(warmup.warm_up)
    except Exception as exc:  # stay live but never ready; the log says why
        state.error = f"{type(exc).__name__}: {exc}"
        logging.getLogger("app").exception("kernel warm-up failed; /readyz stays 503")
        return
    state.done(seconds)
    logging.getLogger("app").info("kernels ready in %.2f s; /readyz is 200; %s", seconds, solver_description())


def solver_description() -> str:
    """What this worker's lsq factorisations run on, for its ready line: "lsq factorises with
    cholmod calling libopenblas.so.0"; with the reference BLAS the CHOLMOD wheel bundles, how to
    get the faster one; or colamd (scipy's SuperLU) without CHOLMOD. Info, not a warning: the
    worker is sound either way (and a warning is a request's, with its request id)."""
    backend = lsq.default_backend()
    if backend != "cholmod":
        return f"lsq factorises with {backend} (scipy's SuperLU: sksparse-minimal is not installed)"
    if lsq.BLAS == blas.BUNDLED:
        return (f"lsq factorises with cholmod calling its {lsq.BLAS}: new meshes factorise about 2.7 times as "
                "fast with the system's OpenBLAS (Debian: apt-get install libopenblas0-pthread)")
    return f"lsq factorises with cholmod calling {lsq.BLAS}"


class NotReady(Problem):
    def __init__(self, state: Readiness):
        if state.error is not None:
            detail = f"the kernel warm-up failed ({state.error}); this worker will not become ready"
        elif state.started is None:
            detail = "the kernel warm-up has not started (the app's lifespan did not run)"
        else:
            detail = (f"compiling the kernels (warm-up running for {time.monotonic() - state.started:.1f} s); "
                      "retry after the time in Retry-After")
        super().__init__(503, "Service Unavailable", detail, slug="not-ready", headers={"Retry-After": "1"})


@router.get("/readyz", summary="Readiness probe", responses=READY_RESPONSES)
async def readyz(request: Request) -> dict:
    state = readiness(request.app)
    if not state.ready:
        raise NotReady(state)
    return {"status": "ready", "warmup_seconds": round(state.seconds, 3)}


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
