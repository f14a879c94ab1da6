"""Output formats of a morph, format negotiation, and the streaming of decoded frames.

Stream formats (json, ndjson, sse, f32) send a header record at once and then each frame as
soon as it is decoded: decoding (and encoding to bytes) runs in a worker thread, one mesh frame
or a small batch of skeleton frames per step, so the event loop stays free and the first frame
leaves long before the last is computed. When the client goes away Starlette cancels the
response task; the step in flight finishes, no further step starts. A failure after the first
byte cannot change the status any more, so it becomes a final error record (and no end record).

Document formats (glb, gltf) are whole files: the frames are decoded in the same steps (the
request's disconnection is polled between steps), then `app.gltf_writer` writes the file.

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
import struct
import threading
from abc import ABC, abstractmethod
from collections.abc import AsyncIterator
from typing import Any

import anyio
import numpy as np
import orjson
from fastapi import Request
from fastapi.responses import Response, StreamingResponse

from app.problems import Problem, field_error, problem_of
from app.schemas import DOCUMENT_FORMATS, FORMATS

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

# Output size estimate: bytes per coordinate in text (shortest float64 repr and a separator).
TEXT_COORDINATE = 25
TEXT_POINT = 3 * TEXT_COORDINATE + 3
TEXT_QUATERNION = 4 * TEXT_COORDINATE + 3
TEXT_INDEX = 8
FRAME_OVERHEAD = 64
HEADER_OVERHEAD = 4096
GLTF_SKELETON_JOINT = 1200 + 64 + 320  # node, accessors, channels as JSON; bind matrix; bone mesh
GLTF_MESH_FRAME = 160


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


def estimate_bytes(fmt: str, kind: str, n: int, k: int, faces: int, *, orientations: bool = False) -> int:
    """An upper estimate of the response size of k frames of n points (and `faces` triangles);
    `orientations`: the text frames also carry a quaternion per joint (f32 and glTF sizes are
    the same either way: f32 carries positions only, glTF always has rotation channels)."""
    header = HEADER_OVERHEAD + faces * 3 * TEXT_INDEX + n * 32 * (kind == "skeleton") + k * TEXT_COORDINATE
    if fmt in ("json", "ndjson", "sse"):
        return header + k * (n * (TEXT_POINT + TEXT_QUATERNION * orientations) + FRAME_OVERHEAD)
    if fmt == "f32":
        return header + k * (24 + 12 * n)
    if kind == "mesh":
        size = HEADER_OVERHEAD + 12 * n + 12 * faces + k * (12 * n + 8 + GLTF_MESH_FRAME) + 4 * k * k
    else:
        size = HEADER_OVERHEAD + n * GLTF_SKELETON_JOINT + k * (4 + 28 * n)
    return size if fmt == "glb" else size * 4 // 3 + HEADER_OVERHEAD


def _json(value: Any) -> bytes:
    return orjson.dumps(value, option=orjson.OPT_SERIALIZE_NUMPY)


def _padded(data: bytes) -> bytes:
    return data + b" " * (-len(data) % 4)


def _frame_record(record: dict[str, Any], positions: np.ndarray, orientations: np.ndarray | None) -> dict[str, Any]:
    record["positions"] = positions
    if orientations is not None:
        record["orientations"] = orientations
    return record


def error_record(problem: Problem) -> dict[str, Any]:
    return {"type": "error", "status": problem.status, "title": problem.title, "detail": problem.detail}


class Encoder(ABC):
    """Bytes of the records of one stream format."""

    @abstractmethod
    def header(self, head: dict) -> bytes:
        """The header record (`MorphJob.header`)."""

    @abstractmethod
    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None) -> bytes:
        """One frame: its index, its time, its (n, 3) float64 positions and, for a skeleton
        with orientations, its (n, 4) unit quaternions xyzw."""

    @abstractmethod
    def end(self, frames: int) -> bytes:
        """The closing record after the last frame."""

    @abstractmethod
    def error(self, record: dict) -> bytes:
        """The closing record of a stream that failed after its first byte."""


class JSONEncoder(Encoder):
    """One JSON document, written incrementally: {"header": ..., "frames": [...]} (+ "error")."""

    def header(self, head: dict) -> bytes:
        return b'{"header":' + _json(head) + b',"frames":['

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None) -> bytes:
        record = _json(_frame_record({"index": index, "t": t}, positions, orientations))
        return record if index == 0 else b"," + record

    def end(self, frames: int) -> bytes:
        return b"]}"

    def error(self, record: dict) -> bytes:
        return b'],"error":' + _json(record) + b"}"


class NDJSONEncoder(Encoder):
    """One JSON record per line: header, frames, then end or error."""

    def header(self, head: dict) -> bytes:
        return _json(head) + b"\n"

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None) -> bytes:
        return _json(_frame_record({"type": "frame", "index": index, "t": t}, positions, orientations)) + b"\n"

    def end(self, frames: int) -> bytes:
        return _json({"type": "end", "frames": frames}) + b"\n"

    def error(self, record: dict) -> bytes:
        return _json(record) + b"\n"


class SSEEncoder(NDJSONEncoder):
    """The NDJSON records as server-sent events named header, frame, end and error."""

    @staticmethod
    def _event(name: str, line: bytes) -> bytes:
        return b"event: " + name.encode() + b"\ndata: " + line[:-1] + b"\n\n"

    def header(self, head: dict) -> bytes:
        return self._event("header", super().header(head))

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None) -> bytes:
        line = super().frame(index, t, positions, orientations)
        return b"id: " + str(index).encode() + b"\n" + self._event("frame", line)

    def end(self, frames: int) -> bytes:
        return self._event("end", super().end(frames))

    def error(self, record: dict) -> bytes:
        return self._event("error", super().error(record))


class F32Encoder(Encoder):
    """The binary SSF1 stream (see the module docstring and docs/api.md)."""

    MAGIC = b"SSF1"
    FRAME, END, ERROR = 1, 2, 3

    def header(self, head: dict) -> bytes:
        text = _padded(_json(head))
        return self.MAGIC + struct.pack("<I", len(text)) + text

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None) -> bytes:
        """Positions only: orientations are not part of the f32 layout (the header's
        ``"orientations"`` says whether the morph has them; ask json, ndjson or sse for them)."""
        data = np.ascontiguousarray(positions, dtype="<f4").tobytes()
        return struct.pack("<IIIId", self.FRAME, 16 + len(data), index, 0, t) + data

    def end(self, frames: int) -> bytes:
        return struct.pack("<III", self.END, 4, frames)

    def error(self, record: dict) -> bytes:
        text = _padded(_json(record))
        return struct.pack("<II", self.ERROR, len(text)) + text


ENCODERS: dict[str, type[Encoder]] = {"json": JSONEncoder, "ndjson": NDJSONEncoder, "sse": SSEEncoder,
                                      "f32": F32Encoder}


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
