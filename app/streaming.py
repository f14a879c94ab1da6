"""Output formats of a morph, format negotiation, and the streaming of decoded frames.

Stream formats (json, ndjson, sse, f32) send a header record at once and then each frame as
soon as it is decoded: decoding (and encoding to bytes) runs in a worker thread, one mesh frame
or a small batch of skeleton frames per step, so the event loop stays free and the first frame
leaves long before the last is computed. When the client goes away Starlette cancels the
response task; the step in flight finishes, no further step starts. A failure after the first
byte cannot change the status any more, so it becomes a final error record (and no end record).

Document formats (glb, gltf) are whole files: the frames are decoded in the same steps (the
request's disconnection is polled between steps), then `shapespace.io.gltf_writer` writes the file.

A skeleton morph with joint orientations (`MorphJob.orientations`, also the header's
``"orientations"``) decodes them in the same worker-thread step as the positions
(`MorphJob.decode_frames`); json, ndjson and sse frames then carry ``"orientations"`` (unit
quaternions xyzw per joint), glb/gltf joints rotate, and f32 frames stay positions only.

The f32 layout, all little-endian, every offset a multiple of 4:
``b"SSF1"``, u32 header_len, header JSON (space-padded to header_len, a multiple of 4), then
records ``u32 kind, u32 payload_len, payload``: kind 1 frame ``u32 index, u32 0, f64 t,
f32 positions[count * 3]``; kind 2 end ``u32 frames``; kind 3 error: JSON, space-padded.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import AsyncIterator
from typing import Any

import anyio
import numpy as np
from fastapi import Request
from fastapi.responses import Response, StreamingResponse

from app.problems import Problem, field_error, problem_of
from app.schemas import DOCUMENT_FORMATS, FORMATS
from shapespace.io.streams import ENCODERS, Encoder, estimate_bytes

log = logging.getLogger("app")

# Accept media ranges -> format; application/jsonl and friends are answered as NDJSON.
MEDIA_TO_FORMAT = {media: name for name, media in FORMATS.items()} | {
    "application/jsonl": "ndjson",
    "application/jsonlines": "ndjson",
    "application/x-jsonlines": "ndjson",
    "application/*": "json",
    "model/*": "glb",
    "*/*": "json",
}
STREAM_HEADERS = {"Cache-Control": "no-store", "X-Accel-Buffering": "no"}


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


def choose_format(explicit: str | None, accept: str | None) -> str:
    """`explicit` if given, else the best supported media range of the Accept header, else json.

    406 when Accept lists only types the service cannot produce.
    """
    if explicit is not None:
        return explicit
    if accept is None or not accept.strip():
        return "json"
    ranges = []
    for order, item in enumerate(accept.split(",")):
        parts = [p.strip() for p in item.split(";")]
        media = parts[0].lower()
        q = 1.0
        for param in parts[1:]:
            key, _, value = param.partition("=")
            if key.strip().lower() == "q":
                try:
                    q = float(value)
                except ValueError:
                    q = 0.0
        if media and q > 0:
            ranges.append((-q, order, media))
    for _, _, media in sorted(ranges):
        if media in MEDIA_TO_FORMAT:
            return MEDIA_TO_FORMAT[media]
    detail = (f"none of the types in Accept ({accept[:200]}) can be produced; accepted: "
              f"{', '.join(sorted(set(MEDIA_TO_FORMAT)))} (or set the format field)")
    raise Problem(406, "Not Acceptable", detail, slug="not-acceptable", errors=[field_error("format", detail)])


def error_record(problem: Problem) -> dict[str, Any]:
    return {"type": "error", "status": problem.status, "title": problem.title, "detail": problem.detail}


async def frame_stream(job, encoder: Encoder, header: bytes, stats: Stats) -> AsyncIterator[bytes]:
    """The header bytes, then each decoded step's frames as bytes, then end (or error)."""
    stats.add("streams_started")
    times = job.times

    last: list[np.ndarray | None] = [None]  # the previous batch's last orientations (sign continuity)

    def step(start: int) -> bytes:
        stop = min(start + job.batch, times.size)
        frames, rotations = job.decode_frames(times[start:stop], last[0])
        if rotations is not None:
            last[0] = rotations[-1]
        return b"".join(encoder.frame(i, float(times[i]), frames[i - start],
                                      None if rotations is None else rotations[i - start])
                        for i in range(start, stop))

    outcome = "streams_disconnected"
    try:
        yield header
        try:
            for start in range(0, times.size, job.batch):
                yield await anyio.to_thread.run_sync(step, start)
        except Exception as exc:
            outcome = "streams_failed"
            log.error("morph stream failed after its first byte: %s", exc, exc_info=exc)
            yield encoder.error(error_record(problem_of(exc)))
            return
        outcome = "streams_completed"
        yield encoder.end(int(times.size))
    finally:
        stats.add(outcome)


class FrameStreamResponse(StreamingResponse):
    """A StreamingResponse that closes its frame generator as soon as the response ends.

    Starlette cancels the sending task when the client disconnects, which can leave the
    generator suspended at a `yield` until garbage collection; closing it here ends the
    stream (and counts it) at once.
    """

    async def __call__(self, scope, receive, send) -> None:
        try:
            await super().__call__(scope, receive, send)
        finally:
            await self.body_iterator.aclose()


async def respond(job, request: Request, stats: Stats) -> Response:
    """The response for a built job: a stream, or a whole glTF document."""
    media = FORMATS[job.format]
    if job.format not in DOCUMENT_FORMATS:
        encoder = ENCODERS[job.format]()
        header = encoder.header(job.header())
        return FrameStreamResponse(frame_stream(job, encoder, header, stats), media_type=media,
                                   headers=STREAM_HEADERS)
    times = job.times
    frames = np.empty((times.size, job.count, 3))
    rotations = np.empty((times.size, job.count, 4)) if job.orientations else None
    for start in range(0, times.size, job.batch):
        if await request.is_disconnected():
            # Nobody reads this; 499 (nginx's "client closed request") keeps the access log honest.
            return Response(status_code=499)
        stop = min(start + job.batch, times.size)
        previous = rotations[start - 1] if rotations is not None and start else None
        frames[start:stop], batch_rotations = await anyio.to_thread.run_sync(job.decode_frames, times[start:stop],
                                                                             previous)
        if rotations is not None:
            rotations[start:stop] = batch_rotations
    data = await anyio.to_thread.run_sync(job.document, frames, rotations)
    stats.add("documents")
    filename = f"{job.stem}.{job.format}"
    return Response(data, media_type=media, headers={"Content-Disposition": f'attachment; filename="{filename}"'})
