"""Stream encoders of morph frames: JSON, NDJSON, server-sent events and the binary f32 framing.

A stream starts with the header record (`shapespace.jobs.MorphJob.header`), then one record per
frame as it is decoded, then an end record, or an error record when decoding failed after the
first byte. Each encoder turns those records into bytes; none of them needs the whole morph.

The f32 layout, all little-endian, every offset a multiple of 4:
``b"SSF1"``, u32 header_len, header JSON (space-padded to header_len, a multiple of 4), then
records ``u32 kind, u32 payload_len, payload``: kind 1 frame ``u32 index, u32 0, f64 t,
f32 positions[count * 3]``; kind 2 end ``u32 frames``; kind 3 error: JSON, space-padded.
"""

from __future__ import annotations

import struct
from abc import ABC, abstractmethod
from typing import Any

import numpy as np
import orjson

from .entries import Output
from .json_text import rows_fragment

# Output size estimate: bytes per coordinate in text (shortest float64 repr and a separator).
TEXT_COORDINATE = 25
TEXT_POINT = 3 * TEXT_COORDINATE + 3
TEXT_QUATERNION = 4 * TEXT_COORDINATE + 3
TEXT_INDEX = 8
FRAME_OVERHEAD = 64
HEADER_OVERHEAD = 4096


def _header_bytes(kind: str, n: int, k: int, faces: int) -> int:
    return HEADER_OVERHEAD + faces * 3 * TEXT_INDEX + n * 32 * (kind == "skeleton") + k * TEXT_COORDINATE


def text_bytes(kind: str, n: int, k: int, faces: int, orientations: bool) -> int:
    """Upper estimate of a JSON, NDJSON or SSE morph of k frames of n points (`orientations`:
    a quaternion per joint too)."""
    return _header_bytes(kind, n, k, faces) + k * (n * (TEXT_POINT + TEXT_QUATERNION * orientations)
                                                    + FRAME_OVERHEAD)


def f32_bytes(kind: str, n: int, k: int, faces: int, orientations: bool) -> int:
    """Upper estimate of an f32 morph: positions only, whatever `orientations` says."""
    return _header_bytes(kind, n, k, faces) + k * (24 + 12 * n)


def _json(value: Any) -> bytes:
    return orjson.dumps(value, option=orjson.OPT_SERIALIZE_NUMPY)


def _header_json(head: dict, written: dict | None = None) -> bytes:
    """The header record's JSON, its integer tables (a mesh's faces: a million integers at
    332,000 triangles) written by `json_text.int_rows`, the same bytes in a third of the time,
    unless `written` has them as JSON text already (an `orjson.Fragment` by key)."""
    written = written or {}
    return _json({key: written[key] if key in written else rows_fragment(value) if isinstance(value, np.ndarray)
                  and value.ndim == 2 and value.dtype.kind in "iu" and value.dtype != np.uint64 else value
                  for key, value in head.items()})


def _padded(data: bytes) -> bytes:
    return data + b" " * (-len(data) % 4)


def _frame_record(record: dict[str, Any], positions: np.ndarray, orientations: np.ndarray | None,
                  report: dict[str, Any] | None) -> dict[str, Any]:
    record["positions"] = positions
    if orientations is not None:
        record["orientations"] = orientations
    if report is not None:
        record.update(report)
    return record


def _end_record(frames: int, summary: dict[str, Any] | None) -> dict[str, Any]:
    return {"type": "end", "frames": frames, **({} if summary is None else {"intersections": summary})}


class Encoder(ABC):
    """Bytes of the records of one stream format."""

    @abstractmethod
    def header(self, head: dict, written: dict | None = None) -> bytes:
        """The header record (`MorphJob.header`); `written`: values of it already written as
        JSON text, by key (`orjson.Fragment`s: a mesh's faces, `MorphJob.faces_text`), for the
        formats whose header is JSON."""

    @abstractmethod
    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None,
              report: dict[str, Any] | None = None) -> bytes:
        """One frame: its index, its time, its (n, 3) float64 positions and, for a skeleton
        with orientations, its (n, 4) unit quaternions xyzw; `report`: further fields of its
        record (`shapespace.contact.ContactReport.frame`), for the formats that carry them."""

    @abstractmethod
    def end(self, frames: int, summary: dict[str, Any] | None = None) -> bytes:
        """The closing record after the last frame; `summary`: the intersections report's
        (`ContactReport.summary`), for the formats that carry it."""

    @abstractmethod
    def error(self, record: dict) -> bytes:
        """The closing record of a stream that failed after its first byte."""


class JSONEncoder(Encoder):
    """One JSON document, written incrementally: {"header": ..., "frames": [...]} (+ "error")."""

    def header(self, head: dict, written: dict | None = None) -> bytes:
        return b'{"header":' + _header_json(head, written) + b',"frames":['

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None,
              report: dict[str, Any] | None = None) -> bytes:
        record = _json(_frame_record({"index": index, "t": t}, positions, orientations, report))
        return record if index == 0 else b"," + record

    def end(self, frames: int, summary: dict[str, Any] | None = None) -> bytes:
        return b"]}" if summary is None else b'],"intersections":' + _json(summary) + b"}"

    def error(self, record: dict) -> bytes:
        return b'],"error":' + _json(record) + b"}"


class NDJSONEncoder(Encoder):
    """One JSON record per line: header, frames, then end or error."""

    def header(self, head: dict, written: dict | None = None) -> bytes:
        return _header_json(head, written) + b"\n"

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None,
              report: dict[str, Any] | None = None) -> bytes:
        return _json(_frame_record({"type": "frame", "index": index, "t": t}, positions, orientations, report)) + b"\n"

    def end(self, frames: int, summary: dict[str, Any] | None = None) -> bytes:
        return _json(_end_record(frames, summary)) + b"\n"

    def error(self, record: dict) -> bytes:
        return _json(record) + b"\n"


class SSEEncoder(NDJSONEncoder):
    """The NDJSON records as server-sent events named header, frame, end and error."""

    @staticmethod
    def _event(name: str, line: bytes) -> bytes:
        return b"event: " + name.encode() + b"\ndata: " + line[:-1] + b"\n\n"

    def header(self, head: dict, written: dict | None = None) -> bytes:
        return self._event("header", super().header(head, written))

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None,
              report: dict[str, Any] | None = None) -> bytes:
        line = super().frame(index, t, positions, orientations, report)
        return b"id: " + str(index).encode() + b"\n" + self._event("frame", line)

    def end(self, frames: int, summary: dict[str, Any] | None = None) -> bytes:
        return self._event("end", super().end(frames, summary))

    def error(self, record: dict) -> bytes:
        return self._event("error", super().error(record))


class F32Encoder(Encoder):
    """The binary SSF1 stream (see the module docstring and docs/api.md)."""

    MAGIC = b"SSF1"
    FRAME, END, ERROR = 1, 2, 3

    def header(self, head: dict, written: dict | None = None) -> bytes:
        text = _padded(_header_json(head, written))
        return self.MAGIC + struct.pack("<I", len(text)) + text

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None,
              report: dict[str, Any] | None = None) -> bytes:
        """Positions only: orientations and reports are not part of the f32 layout (the header's
        ``"orientations"`` says whether the morph has them; ask json, ndjson or sse for them)."""
        data = np.ascontiguousarray(positions, dtype="<f4").tobytes()
        return struct.pack("<IIIId", self.FRAME, 16 + len(data), index, 0, t) + data

    def end(self, frames: int, summary: dict[str, Any] | None = None) -> bytes:
        return struct.pack("<III", self.END, 4, frames)

    def error(self, record: dict) -> bytes:
        text = _padded(_json(record))
        return struct.pack("<II", self.ERROR, len(text)) + text


_RECORDS = {"type": "string", "description": "one JSON record per line: header, frame..., end|error",
            "example": '{"type":"header","kind":"mesh","count":4,"frames":2,...}\n'
                       '{"type":"frame","index":0,"t":0.0,"positions":[[0.0,0.0,0.0],...]}\n'
                       '{"type":"frame","index":1,"t":1.0,"positions":[[0.0,0.0,0.0],...]}\n'
                       '{"type":"end","frames":2}\n'}
_SSE_EVENT = {  # one server-sent event as OpenAPI tools read text/event-stream: name, id (frames), JSON data
    "type": "object", "required": ["event", "data"],
    "description": "events header, frame, end, error; data is the record as JSON",
    "properties": {"event": {"type": "string", "enum": ["header", "frame", "end", "error"]},
                   "data": {"type": "string", "contentMediaType": "application/json"},
                   "id": {"type": "string"}}}
_SSF1 = {"type": "string", "format": "binary", "description": (
    "SSF1, all little-endian, every offset a multiple of 4: the bytes 'SSF1', u32 header_len, the header "
    "record as JSON space-padded to header_len; then records u32 kind, u32 payload_len, payload: kind 1 a frame "
    "(u32 index, u32 0, f64 t, f32 positions[count * 3]), kind 2 the end (u32 frames), kind 3 an error (JSON, "
    "space-padded)")}

STREAM_OUTPUTS: dict[str, Output] = {o.name: o for o in (
    Output("json", "application/json", 'one document {"header", "frames": [{"index", "t", "positions"}]}',
           text_bytes, {"$ref": "#/components/schemas/MorphDocument"}, encoder=JSONEncoder, suffixes=(".json",),
           reports=True),
    Output("ndjson", "application/x-ndjson", "a header record, one frame record per frame as it is decoded, "
           "then end (or a final error)", text_bytes, _RECORDS, encoder=NDJSONEncoder,
           aliases=("application/jsonl", "application/jsonlines", "application/x-jsonlines"),
           suffixes=(".ndjson", ".jsonl"), reports=True),
    Output("sse", "text/event-stream", "the same records as server-sent events", text_bytes, _SSE_EVENT,
           encoder=SSEEncoder, suffixes=(".sse",), reports=True),
    Output("f32", "application/octet-stream", "little-endian binary framing: JSON header, then per frame "
           "index, t and float32 positions; for large meshes", f32_bytes, _SSF1, encoder=F32Encoder,
           suffixes=(".f32", ".ssf")),
)}
