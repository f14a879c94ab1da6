"""The ASGI app (`app.main:app`), built by `create_app(settings)`.

Routers: `/healthz`, `/metrics` (Prometheus, unless metrics are disabled) and, under `/v1`,
service info and stats, skeletons and meshes. Around them, from the outside in:
`app.observability.Observability` (request id, JSON access log, metrics), CORS when origins
are configured, `app.admission.AdmissionMiddleware` (returns a morph's back-pressure slot when
its request ends) and `BodySizeLimit`, a pure ASGI middleware that refuses bodies over
`max_body_bytes` with a 413 both from the declared Content-Length and while a chunked body is
being read; inside, the problem-details error handlers (`app.problems`).

The OpenAPI document is FastAPI's plus the request schemas of the endpoints that read their
own bodies (JSON or multipart at one path) and, when API keys are configured, the key schemes.

Paths are matched exactly: ``/healthz/`` is a 404, never a redirect (whose Location would be
built from the client's Host header). ``HEAD /healthz`` answers like GET. A refused CORS
preflight is a 400 problem+json like every other error.

Run with ``python -m app.main`` (host, port, workers, log level, JSON logs, the graceful
shutdown timeout and the header timeout from `Settings`; see docs/operations.md) or
``python -m uvicorn app.main:app`` (then the headers have no timeout of ours: uvicorn's own
protocol knows none; the body timeout, an app matter, holds under any launcher).
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import os
import shutil
import tempfile
from collections.abc import AsyncIterator
from typing import Any

from fastapi import FastAPI, Request
import h11
from fastapi.middleware.cors import CORSMiddleware
from fastapi.openapi.utils import get_openapi
from pydantic.json_schema import models_json_schema
from starlette.requests import ClientDisconnect
from starlette.responses import Response
from starlette.datastructures import Headers
from starlette.types import ASGIApp, Message, Receive, Scope, Send
from uvicorn.protocols.http.h11_impl import H11Protocol

from app import memory, observability, problems
from app.admission import Admission, AdmissionMiddleware
from app.routes import health, meshes, pages, skeletons
from app.routes.openapi import METRICS_RESPONSES, OPENAPI_MODELS, UPLOAD_SCHEMAS
from app.settings import Settings
from shapespace import __version__

DESCRIPTION = (
    "Isometric morphing of skeletons and triangle meshes in shape space (Wuhrer et al. 2008). "
    "Send one skeleton or mesh in two poses; the in-between poses stream back as JSON, NDJSON, "
    "server-sent events, a float32 binary stream, or a glTF animation.\n\n"
    "Every output format's layout, the upload inputs and the errors are in the reference, "
    "[docs/api.md](/api.md) (served from the source tree the service runs from); this page lists "
    "every route and field. The viewer is at [/](/); [Swagger UI](/docs) and [ReDoc](/redoc) show "
    "[openapi.json](/openapi.json)."
)


class BodyTooLarge(problems.Problem):
    """413: the body is over the limit (declared by Content-Length, or counted while reading)."""

    def __init__(self, limit: int, declared: int | None = None):
        size = f"declares {declared:,} bytes" if declared is not None else "is larger"
        super().__init__(413, "Content Too Large", f"the request body {size}; the limit is {limit:,} bytes "
                         "(max_body_bytes)", slug="body-too-large")


class BodySizeLimit:
    """Refuse request bodies over `max_bytes` with a 413 problem, declared or chunked; and close the
    connection after any answer given before the request's body was read to its end.

    A route that does not read a body (``/healthz``, ``/v1/info``, a 404, 405 or 401) would leave the
    rest of it to the connection, where every trickled byte kept the connection open (the body timeout
    times only the routes that read one): its answer says ``Connection: close``, and the server closes
    the connection once it is sent.
    """

    def __init__(self, app: ASGIApp, max_bytes: int):
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = next((v for k, v in scope["headers"] if k == b"content-length"), None)
        if declared is not None and declared.isdigit() and int(declared) > self.max_bytes:
            await self._refuse(scope, send, BodyTooLarge(self.max_bytes, int(declared)))
            return
        received = 0
        started = False
        unread = declared not in (None, b"0") or any(k == b"transfer-encoding" for k, _ in scope["headers"])

        async def limited_receive() -> Message:
            nonlocal received, unread
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    raise BodyTooLarge(self.max_bytes)
                unread = unread and message.get("more_body", False)
            return message

        async def watched_send(message: Message) -> None:
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
                headers = list(message.get("headers", []))
                if unread and not any(k.lower() == b"connection" for k, _ in headers):
                    message = {**message, "headers": [*headers, (b"connection", b"close")]}
            await send(message)

        try:
            await self.app(scope, limited_receive, watched_send)
        except BodyTooLarge as exc:
            if started:
                raise
            await self._refuse(scope, watched_send, exc)

    @staticmethod
    async def _refuse(scope: Scope, send: Send, problem: problems.Problem) -> None:
        response = problem.response(scope.get("path"))
        response.headers["Connection"] = "close"
        await response(scope, _no_receive, send)


async def _no_receive() -> Message:
    return {"type": "http.disconnect"}


async def _client_gone(request: Request, exc: ClientDisconnect) -> Response:
    """The client left while its body was being read: nobody reads an answer; 499 (nginx's
    "client closed request") keeps the access log and the metrics honest."""
    return Response(status_code=499)


class ProblemCORS(CORSMiddleware):
    """Starlette's CORS middleware whose refused preflights are problem+json (not text/plain)."""

    def preflight_response(self, request_headers: Headers) -> Response:
        response = super().preflight_response(request_headers)
        if response.status_code < 400:
            return response
        reason = bytes(response.body).decode("utf-8", errors="replace")
        problem = problems.Problem(response.status_code, "CORS preflight refused",
                                   f"{reason[:200]}: the origin, method or headers of this preflight are not "
                                   "allowed (cors_origins)", slug="cors-preflight-refused")
        out = problem.response(None)
        for key, value in response.headers.items():
            if key.lower().startswith("access-control-") or key.lower() == "vary":
                out.headers[key] = value
        return out


class HeaderTimeoutProtocol(H11Protocol):
    """uvicorn's h11 protocol with a header timeout: a connection that does not complete a
    request's headers within `header_timeout_seconds` of connecting (or of the first byte of a
    later request on a keep-alive connection) is closed. uvicorn itself times only the idle
    time between requests (keep-alive), so a client trickling header bytes held a connection
    forever. The body has its own timeout (`app.routes.bodies.read_body`)."""

    _header_timer: asyncio.TimerHandle | None = None

    def connection_made(self, transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._arm_header_timer()

    def _arm_header_timer(self) -> None:
        if self._header_timer is None:
            timeout = app.state.settings.header_timeout_seconds
            self._header_timer = self.loop.call_later(timeout, self._headers_too_slow)

    def _disarm_header_timer(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def _headers_too_slow(self) -> None:
        self._header_timer = None
        if self.conn.their_state is h11.IDLE and not self.transport.is_closing():
            self.transport.close()

    def data_received(self, data: bytes) -> None:
        if self.conn.their_state is h11.IDLE:
            self._arm_header_timer()
        super().data_received(data)
        if self.conn.their_state is not h11.IDLE:
            self._disarm_header_timer()

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm_header_timer()
        super().connection_lost(exc)


def build_openapi(app: FastAPI) -> dict[str, Any]:
    if app.openapi_schema is None:
        schema = get_openapi(title=app.title, version=app.version, description=app.description, routes=app.routes)
        components = schema.setdefault("components", {}).setdefault("schemas", {})
        _, defs = models_json_schema([(m, "validation") for m in OPENAPI_MODELS],
                                     ref_template="#/components/schemas/{model}")
        components.update(defs.get("$defs", {}))
        for name, (form, files) in UPLOAD_SCHEMAS.items():
            components[name] = _upload_schema(form, files)
        if app.state.settings.api_keys:
            schema["components"]["securitySchemes"] = {
                "Bearer": {"type": "http", "scheme": "bearer"},
                "ApiKey": {"type": "apiKey", "in": "header", "name": "X-API-Key"}}
            for path, operations in schema.get("paths", {}).items():
                if path.startswith("/v1/"):
                    for operation in operations.values():
                        operation["security"] = [{"Bearer": []}, {"ApiKey": []}]
        app.openapi_schema = schema
    return app.openapi_schema


def _upload_schema(form, files: dict[str, str]) -> dict[str, Any]:
    """A multipart schema: the form model's fields (as plain, non-null values) plus the files."""
    schema = form.model_json_schema(ref_template="#/components/schemas/{model}")
    properties = {}
    for name, prop in schema.get("properties", {}).items():
        options = [p for p in prop.get("anyOf", []) if p.get("type") != "null"]
        if len(options) == 1:
            prop = {**{k: v for k, v in prop.items() if k != "anyOf"}, **options[0]}
        properties[name] = prop
    for name, description in files.items():
        properties[name] = {"type": "string", "format": "binary", "description": description}
    return {"type": "object", "title": schema.get("title"), "properties": properties,
            "additionalProperties": False}


@contextlib.asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    """Tune the allocator to keep freed memory (`app.memory`, unless `retain_memory` is off: before
    any thread of the worker's), then start the kernel warm-up off the event loop
    (`health.warm_up_worker`): /healthz answers at once, /readyz once the kernels are compiled."""
    if app.state.settings.retain_memory:
        retained = memory.retain_freed_memory()
        logging.getLogger("app").info("freed memory kept for reuse: %s", "yes" if retained else
                                      "no (not glibc's malloc)")
    task = asyncio.create_task(health.warm_up_worker(app))
    try:
        yield
    finally:
        task.cancel()


def create_app(settings: Settings | None = None) -> FastAPI:
    """A new app with its own settings, counters, metrics and admission state (tests build
    several with other limits)."""
    settings = settings if settings is not None else Settings()
    observability.setup_logging(settings)
    metrics = observability.Metrics() if settings.metrics_enabled else None
    # /docs and /redoc are app.routes.pages, from the package's own files (no CDN)
    app = FastAPI(title="shapespace", version=__version__, description=DESCRIPTION, docs_url=None, redoc_url=None,
                  redirect_slashes=False, lifespan=lifespan)
    app.state.settings = settings
    app.state.metrics = metrics
    app.state.stats = observability.MeteredStats(metrics)
    app.state.admission = Admission.from_settings(settings, metrics)
    if metrics is not None:
        metrics.slots.set(settings.max_concurrent_morphs)
    problems.install(app)
    app.add_exception_handler(ClientDisconnect, _client_gone)
    mounted = [(health.router, ""), (health.service_router, "/v1"), (skeletons.router, "/v1"),
               (meshes.router, "/v1"), (pages.router, "")]
    for router, prefix in mounted:
        app.include_router(router, prefix=prefix)
    if metrics is not None:
        app.add_api_route("/metrics", observability.metrics_endpoint, methods=["GET"], summary="Prometheus metrics",
                          responses=METRICS_RESPONSES)
    templates = [prefix + route.path for router, prefix in mounted for route in router.routes]
    templates += [route.path for route in app.router.routes if isinstance(getattr(route, "path", None), str)]
    app.add_middleware(BodySizeLimit, max_bytes=settings.max_body_bytes)
    app.add_middleware(AdmissionMiddleware)
    if settings.cors_origins:
        app.add_middleware(ProblemCORS, allow_origins=list(settings.cors_origins),
                           allow_methods=["GET", "POST", "PUT"], allow_headers=["*"],
                           expose_headers=["Content-Disposition", "X-Request-ID", "Retry-After", "Location"])
    app.add_middleware(observability.Observability, metrics=metrics, routes=observability.RouteTable(templates),
                       access_log=settings.access_log)
    app.openapi = lambda: build_openapi(app)
    return app


app = create_app()


def run() -> None:
    """Serve `app.main:app` with uvicorn, configured from the environment.

    Logs are JSON lines on stderr (`observability.log_config`); uvicorn's access log is off
    while ours is on. SIGTERM lets in-flight requests and streams finish for up to
    `shutdown_timeout_seconds`. With several workers and metrics on, prometheus-client's
    multiprocess mode gets a fresh directory (unless PROMETHEUS_MULTIPROC_DIR is set), so that
    /metrics adds up all workers; it is removed when the server stops.
    """
    import uvicorn

    settings = Settings()
    metrics_dir = None
    if settings.metrics_enabled and settings.workers > 1 and not observability.multiprocess_dir():
        metrics_dir = tempfile.mkdtemp(prefix="shapespace-metrics-")
        os.environ["PROMETHEUS_MULTIPROC_DIR"] = metrics_dir
    try:
        uvicorn.run("app.main:app", host=settings.host, port=settings.port, workers=settings.workers,
                    log_level=settings.log_level, log_config=observability.log_config(settings),
                    access_log=not settings.access_log, http="app.main:HeaderTimeoutProtocol",
                    timeout_graceful_shutdown=settings.shutdown_timeout_seconds)
    finally:
        if metrics_dir is not None:
            os.environ.pop("PROMETHEUS_MULTIPROC_DIR", None)
            shutil.rmtree(metrics_dir, ignore_errors=True)


if __name__ == "__main__":
    run()
