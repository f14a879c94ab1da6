"""The streaming of decoded frames over HTTP, and the per-process stream counters.

Stream formats (json, ndjson, sse, f32) send a header record at once and then each frame as
soon as it is decoded: each step of the job's one batching loop (`MorphJob.batches`, a mesh
frame or a small batch of skeleton frames) and its encoding to bytes run in a worker thread, so
the event loop stays free and the first frame leaves long before the last is computed; the next
step is decoded while the previous one is being sent (one step ahead). When the client goes
away Starlette cancels the response task; the step in flight finishes, no further step starts. A failure after the first byte cannot change the status any more, so it
becomes a final error record (and no end record).

Document formats (glb, gltf) are whole files: the frames are decoded in the same steps (the
request's disconnection is polled between steps), then the output's writer makes the file.
Which format is which, and its encoder or writer, is `shapespace.io.registry`'s.

A client that stops reading holds its morph slot no longer than `stream_write_timeout_seconds`:
every response is written in slices of at most `SLICE` bytes (a stream's step, a document), each
write waits for the connection's buffer to drain (uvicorn's flow control: at most its high-water
mark and one slice are buffered), and a write still waiting after that time ends the response; the
server closes the connection and the slot goes to the next request. A client is never cut while it
takes a slice within the timeout (1 MiB in 10 s by default), however large a frame or a document.
"""

from __future__ import annotations

import asyncio
import contextvars
import logging
import threading
from collections.abc import AsyncIterator
from typing import Any

import anyio
from fastapi import Request
from fastapi.responses import Response, StreamingResponse

from app.problems import Problem, problem_of
from shapespace.io.registry import output
from shapespace.io.streams import Encoder
from shapespace.jobs import Collected, MorphJob, stream_bytes, stream_end

log = logging.getLogger("app")

STREAM_HEADERS = {"Cache-Control": "no-store", "X-Accel-Buffering": "no"}
SLICE = 1 << 20


class Stalled(Exception):
    """A write of the response waited longer than the write timeout: the client reads nothing."""


def timed_send(send, timeout: float):
    """`send` that writes a body in slices of at most `SLICE` bytes and raises `Stalled` when one is
    not taken within `timeout` s (the connection's buffer did not drain: the client is not reading)."""

    async def within(message) -> None:
        with anyio.move_on_after(timeout) as scope:
            await send(message)
        if scope.cancelled_caught:
            raise Stalled(f"the client took less than {SLICE:,} bytes in {timeout:g} s "
                          "(stream_write_timeout_seconds)")

    async def timed(message) -> None:
        body = message.get("body", b"") if message["type"] == "http.response.body" else b""
        if len(body) <= SLICE:
            await within(message)
            return
        view = memoryview(body)
        for start in range(0, len(view), SLICE):
            last = start + SLICE >= len(view)
            await within({**message, "body": bytes(view[start:start + SLICE]),
                          "more_body": message.get("more_body", False) if last else True})

    return timed


async def _ending_stalled(call) -> None:
    """Run a response's ASGI call; a stalled write ends it (logged): returning before the response is
    complete makes the server close the connection."""
    try:
        await call
    except Stalled as exc:
        log.warning("response ended: %s", exc)


class Stats:
    """Counters of one process (`GET /v1/stats`), safe to bump from worker threads."""

    FIELDS = ("frames_decoded", "streams_started", "streams_completed", "streams_failed", "streams_disconnected",
              "documents")

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._values = dict.fromkeys(self.FIELDS, 0)

    def add(self, name: str, amount: int = 1) -> None:
        with self._lock:
            self._values[name] += amount

    def decoded(self, count: int) -> None:
        self.add("frames_decoded", count)

    def snapshot(self) -> dict[str, int]:
        with self._lock:
            return dict(self._values)


def error_record(problem: Problem) -> dict[str, Any]:
    return {"type": "error", "status": problem.status, "title": problem.title, "detail": problem.detail}


async def frame_stream(job: MorphJob, encoder: Encoder, header: bytes, stats: Stats) -> AsyncIterator[bytes]:
    """The header bytes, then each decoded step's frames as bytes, then end (or error).

    One step is always decoded ahead: the first starts before the header is sent, and step k + 1
    starts on a worker thread as soon as step k's bytes are handed on, so decoding the next
    frame overlaps sending this one. At most one step is in flight; when the client leaves, the
    one in flight finishes and no further step starts."""
    stats.add("streams_started")
    batches = job.batches()

    def step() -> bytes | None:
        batch = next(batches, None)
        return None if batch is None else stream_bytes(encoder, batch)

    loop = asyncio.get_running_loop()

    def ahead() -> asyncio.Future:
        return loop.run_in_executor(None, contextvars.copy_context().run, step)

    outcome = "streams_disconnected"
    pending: asyncio.Future | None = None
    try:
        pending = ahead()
        yield header
        try:
            while (chunk := await pending) is not None:
                pending = ahead()
                yield chunk
            pending = None
        except Exception as exc:
            pending = None
            outcome = "streams_failed"
            log.error("morph stream failed after its first byte: %s", exc, exc_info=exc)
            yield encoder.error(error_record(problem_of(exc)))
            return
        outcome = "streams_completed"
        yield stream_end(encoder, job, int(job.times.size))
    finally:
        if pending is not None and not pending.done():
            # the client left: the step in flight finishes on its thread; nobody reads its result
            pending.add_done_callback(_discard)
        stats.add(outcome)


def _discard(future: asyncio.Future) -> None:
    if not future.cancelled():
        future.exception()


class FrameStreamResponse(StreamingResponse):
    """A StreamingResponse that closes its frame generator as soon as the response ends, and ends
    when one write waits more than `write_timeout` s (`timed_send`).

    Starlette cancels the sending task when the client disconnects, which can leave the
    generator suspended at a `yield` until garbage collection; closing it here ends the
    stream (and counts it) at once.
    """

    def __init__(self, *args, write_timeout: float, **kwargs):
        super().__init__(*args, **kwargs)
        self.write_timeout = write_timeout

    async def __call__(self, scope, receive, send) -> None:
        try:
            await _ending_stalled(super().__call__(scope, receive, timed_send(send, self.write_timeout)))
        finally:
            await self.body_iterator.aclose()


class DocumentResponse(Response):
    """A whole document, written in slices, each within `write_timeout` s (`timed_send`)."""

    def __init__(self, *args, write_timeout: float, **kwargs):
        super().__init__(*args, **kwargs)
        self.write_timeout = write_timeout

    async def __call__(self, scope, receive, send) -> None:
        await _ending_stalled(super().__call__(scope, receive, timed_send(send, self.write_timeout)))


def cache_header(job: MorphJob) -> dict[str, str]:
    """`X-Shapespace-Cache: hit|miss|off` for a mesh morph (the header record's `cache`, for every
    format, documents included)."""
    return {"X-Shapespace-Cache": job.morph.cache_status or "off"} if job.kind == "mesh" else {}


async def respond(job: MorphJob, request: Request, stats: Stats) -> Response:
    """The response for a built job: a stream, or a whole document."""
    entry = output(job.format)
    write_timeout = request.app.state.settings.stream_write_timeout_seconds
    if not entry.document:
        encoder = entry.encoder()
        header = encoder.header(job.header(), job.header_written())
        return FrameStreamResponse(frame_stream(job, encoder, header, stats), media_type=entry.media_type,
                                   headers={**STREAM_HEADERS, **cache_header(job)}, write_timeout=write_timeout)
    collected = Collected(job)
    batches = job.batches()
    while not await request.is_disconnected():
        batch = await anyio.to_thread.run_sync(next, batches, None)
        if batch is None:
            data = await anyio.to_thread.run_sync(collected.document)
            stats.add("documents")
            return DocumentResponse(data, media_type=entry.media_type, write_timeout=write_timeout,
                                    headers={"Content-Disposition": f'attachment; filename="{job.name}.{job.format}"',
                                             **cache_header(job)})
        collected.add(batch)
    # Nobody reads this; 499 (nginx's "client closed request") keeps the access log honest.
    return Response(status_code=499)
