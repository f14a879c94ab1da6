"""Structured logs and Prometheus metrics.

`Observability` is a pure ASGI middleware around the whole app. For every HTTP request it

- takes the request id from ``X-Request-ID`` (1 to 128 characters of ``A-Z a-z 0-9 . _ : -``)
  or makes one, and echoes it in the response's ``X-Request-ID``;
- counts the request body bytes read and the response body bytes sent; for a stream, only the
  bytes sent before the client went away (uvicorn drops writes after a disconnect);
- notes the status, the time to the first body byte and the duration, and whether the client
  disconnected before the response was complete;
- when the request is over (for a stream: when it ends, fails or is cut) writes one JSON object
  on one line to stderr through the logger ``app.access`` and updates the metrics.

An exception that escapes the app before the response started is answered here with the
500 problem (so that it carries the request id too) and re-raised for the server to log; the
request's context stays set for that log line, so the server's traceback record carries the
request id as well. A request cancelled by the server (a shutdown cutting it) is logged as
503 with ``"error": "cancelled"``, not as a 500. Python warnings (numpy's RuntimeWarnings)
are logged through ``py.warnings`` as JSON lines too, with the request id when a request's
work raised them.

`Metrics` holds the Prometheus metrics of one app (its own registry, so that tests can build
several apps). With ``PROMETHEUS_MULTIPROC_DIR`` set (``python -m app.main`` sets it when it
starts more than one worker), prometheus-client's multiprocess mode writes every worker's
values to files there and ``GET /metrics`` adds them up over the workers. `MeteredStats` is
`app.streaming.Stats` that also feeds the frame and stream counters.

`log_config` is the logging configuration ``python -m app.main`` hands to uvicorn: every logger
(uvicorn's and the app's) writes JSON lines to stderr. When the app runs under another launcher
(``uvicorn app.main:app``), `setup_logging` gives the ``app`` loggers that JSON handler itself.
"""

from __future__ import annotations

import json
import logging
import os
import re
import sys
import time
import uuid
from contextvars import ContextVar
from collections.abc import Iterable
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from prometheus_client import CONTENT_TYPE_LATEST, CollectorRegistry, Counter, Gauge, Histogram, generate_latest
from starlette.requests import Request
from starlette.responses import Response
from starlette.routing import compile_path
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.problems import problem_of
from app.settings import Settings
from app.streaming import Stats
from shapespace.cache import process_cache
from shapespace.topologies import process_store

ACCESS_LOGGER = "app.access"
APP_LOGGER = "app"
REQUEST_ID_HEADER = b"x-request-id"
UNMATCHED = "unmatched"
TRACE = 5
LEVELS = {"critical": logging.CRITICAL, "error": logging.ERROR, "warning": logging.WARNING, "info": logging.INFO,
          "debug": logging.DEBUG, "trace": TRACE}
_VALID_REQUEST_ID = re.compile(rb"[A-Za-z0-9._:\-]{1,128}")

LATENCY_BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0, 120.0, 300.0)
WAIT_BUCKETS = (0.001, 0.01, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0)


# -- request context --------------------------------------------------------------------------


class RouteTable:
    """The route templates of an app, to name a request by its template (``/v1/meshes/morph``)
    and never by its raw path, so that metric labels stay few. Built from the paths as
    mounted, it also names requests refused before routing (a 413 from BodySizeLimit)."""

    def __init__(self, templates: Iterable[str]):
        self._routes = [(template, compile_path(template)[0]) for template in dict.fromkeys(templates)]

    def match(self, path: str) -> str:
        for template, regex in self._routes:
            if regex.match(path):
                return template
        return UNMATCHED


@dataclass
class RequestInfo:
    """What the middleware knows about the request being answered (also for other log lines)."""

    request_id: str
    route: str


CURRENT: ContextVar[RequestInfo | None] = ContextVar("shapespace_request", default=None)


def _request_id(scope: Scope) -> str:
    for key, value in scope.get("headers", ()):
        if key == REQUEST_ID_HEADER:
            if _VALID_REQUEST_ID.fullmatch(value):
                return value.decode("ascii")
            break
    return uuid.uuid4().hex


# -- logs -------------------------------------------------------------------------------------


class JsonFormatter(logging.Formatter):
    """One JSON object per record: ts, level, logger, message, the request id when there is
    one, the access fields for access records, and the traceback as ``exc``."""

    def format(self, record: logging.LogRecord) -> str:
        out: dict[str, Any] = {
            "ts": datetime.fromtimestamp(record.created, timezone.utc).isoformat(timespec="milliseconds")
            .replace("+00:00", "Z"),
            "level": record.levelname.lower(),
            "logger": record.name,
            "message": record.getMessage(),
        }
        access = getattr(record, "access", None)
        if isinstance(access, dict):
            out.update(access)
        else:
            info = CURRENT.get()
            if info is not None:
                out["request_id"] = info.request_id
        if record.exc_info:
            out["exc"] = self.formatException(record.exc_info)
        if record.stack_info:
            out["stack"] = self.formatStack(record.stack_info)
        return json.dumps(out, default=str, separators=(",", ":"))


class StderrHandler(logging.StreamHandler):
    """A StreamHandler on whatever `sys.stderr` is at the time of each record (so that a
    replaced stderr, as under pytest, never leaves it writing to a closed file)."""

    def __init__(self) -> None:
        super().__init__(sys.stderr)

    @property
    def stream(self):  # type: ignore[override]
        return sys.stderr

    @stream.setter
    def stream(self, value) -> None:  # StreamHandler.__init__ assigns it
        pass


def log_level(settings: Settings) -> int:
    """SHAPESPACE_LOG_LEVEL, or uvicorn's level when uvicorn was told a stricter one
    (``uvicorn app.main:app --log-level warning`` also quiets the access log)."""
    level = LEVELS[settings.log_level]
    uvicorn_level = logging.getLogger("uvicorn.error").level
    return max(level, uvicorn_level) if uvicorn_level else level


def setup_logging(settings: Settings) -> None:
    """JSON lines on stderr for the ``app`` loggers, unless a log configuration gave them a
    handler already (``python -m app.main`` does, with `log_config`)."""
    app_logger = logging.getLogger(APP_LOGGER)
    if not app_logger.handlers:
        handler = StderrHandler()
        handler.setFormatter(JsonFormatter())
        app_logger.addHandler(handler)
        app_logger.propagate = False
    app_logger.setLevel(log_level(settings))
    logging.captureWarnings(True)
    warnings_logger = logging.getLogger("py.warnings")
    if not warnings_logger.handlers:
        handler = StderrHandler()
        handler.setFormatter(JsonFormatter())
        warnings_logger.addHandler(handler)
        warnings_logger.propagate = False


def log_config(settings: Settings) -> dict[str, Any]:
    """The `logging.config.dictConfig` for uvicorn: every logger writes JSON lines to stderr."""
    level = LEVELS[settings.log_level]
    handler = {"handlers": ["stderr"], "level": level, "propagate": False}
    return {
        "version": 1,
        "disable_existing_loggers": False,
        "formatters": {"json": {"()": "app.observability.JsonFormatter"}},
        "handlers": {"stderr": {"class": "app.observability.StderrHandler", "formatter": "json"}},
        "loggers": {
            "uvicorn": dict(handler),
            "uvicorn.error": {"level": level},
            "uvicorn.access": dict(handler),
            APP_LOGGER: dict(handler),
            "py.warnings": dict(handler),
        },
        "root": {"handlers": ["stderr"], "level": logging.WARNING},
    }


# -- metrics ----------------------------------------------------------------------------------


def multiprocess_dir() -> str | None:
    return os.environ.get("PROMETHEUS_MULTIPROC_DIR") or os.environ.get("prometheus_multiproc_dir")


_WORKER_FILE = re.compile(r"_(\d+)\.db$")


def forget_dead_workers(directory: str) -> list[int]:
    """Drop the live gauges (``livesum`` and the other ``live*`` modes) of the workers in `directory`
    that are no longer running, and return their pids.

    uvicorn replaces a worker that died (SIGKILL, the OOM killer) without telling prometheus-client
    (`multiprocess.mark_process_dead`), so its last in-flight and queue gauges stayed in every sum for
    the life of the server; each scrape of /metrics checks the pids of the files first. Counters and
    histograms of a dead worker stay: they are totals."""
    from prometheus_client import multiprocess

    dead = set()
    for path in Path(directory).glob("gauge_live*_*.db"):
        found = _WORKER_FILE.search(path.name)
        if found is None:
            continue
        pid = int(found.group(1))
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            dead.add(pid)
        except PermissionError:  # alive, another user's
            pass
    for pid in sorted(dead):
        multiprocess.mark_process_dead(pid, directory)
    return sorted(dead)


class Metrics:
    """The service's Prometheus metrics (names in docs/operations.md)."""

    def __init__(self) -> None:
        self.registry = CollectorRegistry(auto_describe=True)
        r = self.registry
        route = ["method", "route"]
        self.requests = Counter("shapespace_requests", "HTTP requests answered, by route template, method and "
                                "status", ["method", "route", "status"], registry=r)
        self.errors = Counter("shapespace_errors", "Failures: 5xx answers (kind server), back-pressure 503s "
                              "(kind overloaded), streams that ended with an error record (kind stream)",
                              ["route", "kind"], registry=r)
        self.duration = Histogram("shapespace_request_duration_seconds", "Time from the request to the end of "
                                  "its response (a stream's last byte)", route, buckets=LATENCY_BUCKETS, registry=r)
        self.ttfb = Histogram("shapespace_time_to_first_byte_seconds", "Time from the request to the first "
                              "response body byte", route, buckets=LATENCY_BUCKETS, registry=r)
        self.request_bytes = Counter("shapespace_request_bytes", "Request body bytes read", ["route"], registry=r)
        self.response_bytes = Counter("shapespace_response_bytes", "Response body bytes sent (for the morph "
                                      "routes: the bytes streamed)", ["route"], registry=r)
        self.disconnects = Counter("shapespace_client_disconnects", "Requests whose client went away before "
                                   "the response was complete", ["route"], registry=r)
        self.in_flight = Gauge("shapespace_requests_in_flight", "HTTP requests being answered",
                               multiprocess_mode="livesum", registry=r)
        self.frames = Counter("shapespace_frames_decoded", "Frames decoded (streams and documents)", registry=r)
        self.streams = Counter("shapespace_streams", "Frame streams, by outcome: started, completed, failed, "
                               "disconnected", ["outcome"], registry=r)
        self.documents = Counter("shapespace_documents", "glTF documents written", registry=r)
        self.morphs_in_flight = Gauge("shapespace_morphs_in_flight", "Morph requests holding a slot",
                                      multiprocess_mode="livesum", registry=r)
        self.queue_waiting = Gauge("shapespace_morph_queue_waiting", "Morph requests waiting for a slot",
                                   multiprocess_mode="livesum", registry=r)
        self.queue_wait = Histogram("shapespace_morph_queue_wait_seconds", "Time morph requests waited in the "
                                    "queue (those that had to wait)", buckets=WAIT_BUCKETS, registry=r)
        self.rejected = Counter("shapespace_morphs_rejected", "Morph requests refused with 503, by reason: "
                                "queue_full, timeout", ["reason"], registry=r)
        self.topology_cache = Counter("shapespace_topology_cache", "Topology cache lookups of mesh morphs, by "
                                      "result: hit, miss; and evict (entries pushed out by the byte bound)",
                                      ["result"], registry=r)
        process_cache().add_listener(self.topology_cache_event)
        self.topology_store = Counter("shapespace_topology_store", "The worker's store of faces by topology id, by "
                                      "event: stored (new faces), hit and miss (requests that named an id), evict "
                                      "(pushed out by topology_store_bytes)", ["event"], registry=r)
        process_store().add_listener(self.topology_store_event)
        self.slots = Gauge("shapespace_morph_slots", "Morph slots (max_concurrent_morphs, summed over workers)",
                           multiprocess_mode="livesum", registry=r)

    # shapespace.cache.PrecomputeCache listener
    def topology_cache_event(self, name: str) -> None:
        self.topology_cache.labels(result=name).inc()

    # shapespace.topologies.FaceStore listener
    def topology_store_event(self, name: str) -> None:
        self.topology_store.labels(event=name).inc()

    # app.admission.Observer
    def admission_changed(self, running: int, waiting: int) -> None:
        self.morphs_in_flight.set(running)
        self.queue_waiting.set(waiting)

    def admission_waited(self, seconds: float) -> None:
        self.queue_wait.observe(seconds)

    def admission_rejected(self, reason: str) -> None:
        self.rejected.labels(reason=reason).inc()

    # MeteredStats
    def stat(self, name: str, amount: int) -> None:
        if name == "frames_decoded":
            self.frames.inc(amount)
        elif name.startswith("streams_"):
            outcome = name.removeprefix("streams_")
            self.streams.labels(outcome=outcome).inc(amount)
            if outcome == "failed":
                info = CURRENT.get()
                self.errors.labels(route=info.route if info else UNMATCHED, kind="stream").inc(amount)
        elif name == "documents":
            self.documents.inc(amount)

    def exposition(self) -> bytes:
        """The text exposition: this app's metrics, or every worker's in multiprocess mode."""
        if multiprocess_dir():
            from prometheus_client import multiprocess

            forget_dead_workers(multiprocess_dir())
            registry = CollectorRegistry()
            multiprocess.MultiProcessCollector(registry)
            return generate_latest(registry)
        return generate_latest(self.registry)


class MeteredStats(Stats):
    """`Stats` (GET /v1/stats) whose every count also goes to the Prometheus counters."""

    def __init__(self, metrics: Metrics | None) -> None:
        super().__init__()
        self._metrics = metrics

    def add(self, name: str, amount: int = 1) -> None:
        super().add(name, amount)
        if self._metrics is not None:
            self._metrics.stat(name, amount)


async def metrics_endpoint(request: Request) -> Response:
    """GET /metrics: Prometheus text exposition format."""
    return Response(request.app.state.metrics.exposition(), media_type=CONTENT_TYPE_LATEST)


# -- the middleware ---------------------------------------------------------------------------


class Observability:
    """Request id, access log line and metrics for every HTTP request (see the module doc)."""

    def __init__(self, app: ASGIApp, metrics: Metrics | None, routes: RouteTable | None = None,
                 access_log: bool = True):
        self.app = app
        self.metrics = metrics
        self.access_log = access_log
        self.routes = routes if routes is not None else RouteTable(())
        self.log = logging.getLogger(ACCESS_LOGGER)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        start = time.perf_counter()
        info = RequestInfo(_request_id(scope), self.routes.match(scope.get("path", "")))
        token = CURRENT.set(info)
        header = (b"x-request-id", info.request_id.encode("ascii"))
        state = {"status": None, "request_bytes": 0, "response_bytes": 0, "first_byte": None, "complete": False,
                 "disconnected": False}
        if self.metrics is not None:
            self.metrics.in_flight.inc()

        async def counting_receive() -> Message:
            message = await receive()
            if message["type"] == "http.request":
                state["request_bytes"] += len(message.get("body", b""))
            elif message["type"] == "http.disconnect" and not state["complete"]:
                state["disconnected"] = True
            return message

        async def counting_send(message: Message) -> None:
            kind = message["type"]
            if kind == "http.response.start":
                state["status"] = message["status"]
                message = {**message, "headers": [*message.get("headers", ()), header]}
            elif kind == "http.response.body":
                if state["first_byte"] is None:
                    state["first_byte"] = time.perf_counter()
                if not state["disconnected"]:
                    state["response_bytes"] += len(message.get("body", b""))
                if not message.get("more_body", False):
                    state["complete"] = True
            await send(message)

        failed: BaseException | None = None
        try:
            await self.app(scope, counting_receive, counting_send)
        except Exception as exc:
            failed = exc
            if state["status"] is None:
                await problem_of(exc).response(scope.get("path"))(scope, counting_receive, counting_send)
            raise
        except BaseException as exc:  # cancelled: the server is stopping and cut this request
            failed = exc
            raise
        finally:
            if failed is None:
                CURRENT.reset(token)  # else kept: the server's traceback line carries the id
            if state["status"] is not None and not state["complete"]:
                state["disconnected"] = state["disconnected"] or failed is None
            self._record(info, scope, state, start, failed)

    def _record(self, info: RequestInfo, scope: Scope, state: dict, start: float,
                failed: BaseException | None) -> None:
        duration = time.perf_counter() - start
        cancelled = failed is not None and not isinstance(failed, Exception)
        status = state["status"] if state["status"] is not None else 503 if cancelled else 500
        route = info.route
        method = scope.get("method", "")
        ttfb = None if state["first_byte"] is None else state["first_byte"] - start
        metrics = self.metrics
        if metrics is not None:
            metrics.in_flight.dec()
            metrics.requests.labels(method=method, route=route, status=str(status)).inc()
            metrics.duration.labels(method=method, route=route).observe(duration)
            if ttfb is not None:
                metrics.ttfb.labels(method=method, route=route).observe(max(ttfb, 0.0))
            if state["request_bytes"]:
                metrics.request_bytes.labels(route=route).inc(state["request_bytes"])
            if state["response_bytes"]:
                metrics.response_bytes.labels(route=route).inc(state["response_bytes"])
            if state["disconnected"]:
                metrics.disconnects.labels(route=route).inc()
            if status >= 500:
                kind = "shutdown" if cancelled else "overloaded" if status == 503 else "server"
                metrics.errors.labels(route=route, kind=kind).inc()
        if self.access_log and self.log.isEnabledFor(logging.INFO):
            client = scope.get("client")
            record = {
                "request_id": info.request_id,
                "method": method,
                "route": route,
                "path": scope.get("path", "")[:256],
                "status": status,
                "duration_ms": round(duration * 1000, 3),
                "ttfb_ms": None if ttfb is None else round(max(ttfb, 0.0) * 1000, 3),
                "request_bytes": state["request_bytes"],
                "response_bytes": state["response_bytes"],
                "client_disconnected": state["disconnected"],
                "client": client[0] if client else None,
                "pid": os.getpid(),
            }
            if cancelled:
                record["error"] = "cancelled"
            elif failed is not None:
                record["error"] = type(failed).__name__
            self.log.info("%s %s %s", method, route, status, extra={"access": record})
