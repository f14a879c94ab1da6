"""Sans-I/O decoding of the service's frame streams (the layouts of docs/api.md).

A decoder is fed the response body in whatever chunks arrive and hands back records:
``("header", dict)``, ``("frame", Frame)``, ``("end", dict)``, ``("error", dict)``. `StreamReader`
puts one decoder under the stream's rules (header first, frames numbered 0, 1, ... with
``count`` points each, then exactly one end record whose count matches) and turns every
breach, an error record, or an end of data before the end record into a `StreamError`. The
sync and async streams share all of it; they only differ in how they fetch the next chunk.
"""

from __future__ import annotations

import abc

import json
import struct
from collections import deque
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._errors import StreamError

try:  # optional: several times faster on large NDJSON frames
    import orjson as _orjson
except ImportError:  # pragma: no cover - depends on the environment
    _orjson = None

__all__ = ["END", "Frame", "StreamReader", "STREAM_FORMATS", "loads"]

STREAM_FORMATS = ("ndjson", "f32", "sse", "json")
"""Formats a frame stream can be read in (glb and gltf are documents: `FrameStream.download`)."""


def loads(data: bytes | str) -> Any:
    """JSON to Python (orjson when installed)."""
    if _orjson is not None:
        return _orjson.loads(data)
    return json.loads(data)


@dataclass(frozen=True, slots=True, eq=False)
class Frame:
    """One decoded frame of a morph.

    Attributes
    ----------
    index : int
        0-based frame number, in the order of the header's ``times``.
    t : float
        The morph time in [0, 1].
    positions : numpy.ndarray
        (n, 3) joint or vertex positions in the caller's order: float64 from the text formats
        (exactly what the service computed), float32 from the f32 binary stream.
    orientations : numpy.ndarray or None
        (n, 4) joint orientations as quaternions (x, y, z, w) when the service sends them,
        else None (the current service sends positions only).
    report : dict or None
        With ``intersections=True``: ``intersections`` (face pairs of this frame that pass
        through each other), ``new_intersections`` (of those, the ones neither pose has) and
        ``new_pairs`` (those pairs of face indices); else None.
    """

    index: int
    t: float
    positions: np.ndarray
    orientations: np.ndarray | None = None
    report: dict | None = None

    def __repr__(self) -> str:
        p = self.positions
        extra = "" if self.orientations is None else f", orientations=<{self.orientations.shape} array>"
        return f"Frame(index={self.index}, t={self.t!r}, positions=<{p.shape} {p.dtype} array>{extra})"


END = object()
"""Returned by `StreamReader.next` once the end record has been read."""

REPORT_FIELDS = ("intersections", "new_intersections", "new_pairs")
"""The fields of a frame record that make its `Frame.report` (a morph asked with intersections)."""


def _frame_from_record(record: dict) -> Frame:
    positions = np.asarray(record["positions"], dtype=np.float64)
    if positions.ndim != 2 or (positions.size and positions.shape[1] != 3):
        positions = positions.reshape(-1, 3)
    orientations = record.get("orientations")
    if orientations is not None:
        orientations = np.asarray(orientations, dtype=np.float64).reshape(-1, 4)
    report = {key: record[key] for key in REPORT_FIELDS if key in record} or None
    return Frame(int(record["index"]), float(record["t"]), positions, orientations, report)


class _Decoder(abc.ABC):
    """Bytes in, records out; `close` flushes at the end of the body."""

    @abc.abstractmethod
    def feed(self, chunk: bytes) -> list[tuple[str, Any]]:
        """The records completed by `chunk`."""

    @abc.abstractmethod
    def close(self) -> list[tuple[str, Any]]:
        """The records left at the end of the body (raises if it was cut mid-record)."""


def _record(obj: Any) -> tuple[str, Any]:
    if not isinstance(obj, dict) or obj.get("type") not in ("header", "frame", "end", "error"):
        raise StreamError(f"unexpected record in the stream: {str(obj)[:200]}")
    kind = obj["type"]
    if kind == "frame":
        try:
            return kind, _frame_from_record(obj)
        except (KeyError, TypeError, ValueError) as exc:
            raise StreamError(f"malformed frame record ({exc})") from None
    return kind, obj


class NDJSONDecoder(_Decoder):
    """One JSON record per line."""

    def __init__(self) -> None:
        self._rest = b""

    def _line(self, line: bytes) -> tuple[str, Any] | None:
        line = line.strip()
        if not line:
            return None
        try:
            record = loads(line)
        except ValueError as exc:
            raise StreamError(f"a line of the stream is not JSON ({exc}): {line[:80]!r}") from None
        return _record(record)

    def feed(self, chunk: bytes) -> list[tuple[str, Any]]:
        data = self._rest + chunk if self._rest else chunk
        lines = data.split(b"\n")
        self._rest = lines.pop()
        return [r for r in map(self._line, lines) if r is not None]

    def close(self) -> list[tuple[str, Any]]:
        rest, self._rest = self._rest, b""
        if rest.strip():
            # A last line without its newline: the body was cut inside a record.
            raise StreamError(f"the stream ends inside a record ({len(rest)} bytes of an unfinished line)")
        return []


class SSEDecoder(_Decoder):
    """Server-sent events whose data is the NDJSON record (events header, frame, end, error)."""

    def __init__(self) -> None:
        self._rest = b""

    @staticmethod
    def _event(block: bytes) -> tuple[str, Any] | None:
        data: list[bytes] = []
        event = None
        for line in block.split(b"\n"):
            line = line.rstrip(b"\r")
            if not line or line.startswith(b":"):
                continue
            name, _, value = line.partition(b":")
            value = value[1:] if value.startswith(b" ") else value
            if name == b"data":
                data.append(value)
            elif name == b"event":
                event = value.decode()
        if not data:
            return None
        try:
            record = loads(b"\n".join(data))
        except ValueError as exc:
            raise StreamError(f"an event's data is not JSON ({exc})") from None
        kind, value = _record(record)
        if event is not None and event != kind:
            raise StreamError(f"event {event!r} carries a {kind!r} record")
        return kind, value

    def feed(self, chunk: bytes) -> list[tuple[str, Any]]:
        data = (self._rest + chunk if self._rest else chunk).replace(b"\r\n", b"\n")
        blocks = data.split(b"\n\n")
        self._rest = blocks.pop()
        return [r for r in map(self._event, blocks) if r is not None]

    def close(self) -> list[tuple[str, Any]]:
        rest, self._rest = self._rest, b""
        if rest.strip():
            raise StreamError("the stream ends inside an event")
        return []


class F32Decoder(_Decoder):
    """The little-endian SSF1 binary stream: magic, header JSON, then kind/length records."""

    MAGIC = b"SSF1"

    def __init__(self) -> None:
        self._buf = bytearray()
        self._pos = 0
        self._count: int | None = None
        self._finished = False

    def feed(self, chunk: bytes) -> list[tuple[str, Any]]:
        if self._pos:
            del self._buf[:self._pos]
            self._pos = 0
        self._buf += chunk
        out: list[tuple[str, Any]] = []
        buf = self._buf
        while True:
            available = len(buf) - self._pos
            if self._finished:
                if available:
                    raise StreamError(f"{available} bytes after the stream's last record")
                return out
            if self._count is None:
                if available < 8:
                    return out
                if bytes(buf[0:4]) != self.MAGIC:
                    raise StreamError(f"not an SSF1 stream (starts with {bytes(buf[:4])!r})")
                (header_len,) = struct.unpack_from("<I", buf, 4)
                if header_len % 4:
                    raise StreamError(f"SSF1 header length {header_len} is not a multiple of 4")
                if available < 8 + header_len:
                    return out
                try:
                    header = loads(bytes(buf[8:8 + header_len]))
                except ValueError as exc:
                    raise StreamError(f"the SSF1 header is not JSON ({exc})") from None
                kind, header = _record(header)
                if kind != "header" or not isinstance(header.get("count"), int):
                    raise StreamError("the SSF1 stream does not start with a header record")
                self._count = header["count"]
                self._pos = 8 + header_len
                out.append(("header", header))
                continue
            if available < 8:
                return out
            kind, length = struct.unpack_from("<II", buf, self._pos)
            if length % 4:
                raise StreamError(f"record length {length} is not a multiple of 4")
            if available < 8 + length:
                return out
            start = self._pos + 8
            if kind == 1:
                n = self._count
                if length != 16 + 12 * n:
                    raise StreamError(f"frame record of {length} bytes, expected {16 + 12 * n} for {n} points")
                index, reserved, t = struct.unpack_from("<IId", buf, start)
                positions = np.frombuffer(buf, dtype="<f4", count=3 * n, offset=start + 16).astype(np.float32)
                out.append(("frame", Frame(index, t, positions.reshape(n, 3))))
            elif kind == 2:
                if length != 4:
                    raise StreamError(f"end record of {length} bytes, expected 4")
                (frames,) = struct.unpack_from("<I", buf, start)
                out.append(("end", {"type": "end", "frames": frames}))
                self._finished = True
            elif kind == 3:
                try:
                    record = loads(bytes(buf[start:start + length]))
                except ValueError as exc:
                    raise StreamError(f"the error record is not JSON ({exc})") from None
                out.append(("error", record if isinstance(record, dict) else {"detail": str(record)}))
                self._finished = True
            else:
                raise StreamError(f"unknown SSF1 record kind {kind}")
            self._pos = start + length

    def close(self) -> list[tuple[str, Any]]:
        available = len(self._buf) - self._pos
        if available and not self._finished:
            raise StreamError(f"the stream ends inside a record ({available} bytes of an unfinished record)")
        return []


class JSONDocumentDecoder(_Decoder):
    """``{"header": ..., "frames": [...]}`` (+ ``"error"``): parsed whole, at the end of the body."""

    def __init__(self) -> None:
        self._chunks: list[bytes] = []

    def feed(self, chunk: bytes) -> list[tuple[str, Any]]:
        self._chunks.append(chunk)
        return []

    def close(self) -> list[tuple[str, Any]]:
        data = b"".join(self._chunks)
        self._chunks = []
        if not data.strip():
            return []
        try:
            doc = loads(data)
        except ValueError as exc:
            raise StreamError(f"the JSON document is cut or malformed ({exc})") from None
        if not isinstance(doc, dict) or not isinstance(doc.get("header"), dict) or \
                not isinstance(doc.get("frames"), list):
            raise StreamError("the JSON document has no header and frames")
        out: list[tuple[str, Any]] = [_record(doc["header"])]
        out += [_record({"type": "frame", **frame}) for frame in doc["frames"]]
        if doc.get("error") is not None:
            out.append(("error", doc["error"]))
        else:
            end = {"type": "end", "frames": len(doc["frames"])}
            if doc.get("intersections") is not None:
                end["intersections"] = doc["intersections"]
            out.append(("end", end))
        return out


DECODERS: dict[str, type[_Decoder]] = {"ndjson": NDJSONDecoder, "sse": SSEDecoder, "f32": F32Decoder,
                                       "json": JSONDocumentDecoder}


class StreamReader:
    """One stream's records under the stream's rules; `next` gives frames, then `END`."""

    def __init__(self, fmt: str):
        self.format = fmt
        self._decoder = DECODERS[fmt]()
        self._pending: deque[tuple[str, Any]] = deque()
        self._eof = False
        self.header: dict | None = None
        self.frames = 0
        self.done = False
        self.end: dict | None = None

    def feed(self, chunk: bytes) -> None:
        """Hand over the next chunk of the body."""
        if chunk:
            self._pending.extend(self._decoder.feed(chunk))

    def eof(self) -> None:
        """The body is over (no more `feed`)."""
        if not self._eof:
            self._eof = True
            self._pending.extend(self._decoder.close())

    def _expected(self) -> str:
        total = self.header.get("frames") if self.header else None
        return f"{self.frames} of {total}" if isinstance(total, int) else str(self.frames)

    def _fail(self, message: str, **extra: Any) -> StreamError:
        return StreamError(message, frames=self.frames, **extra)

    def take_header(self) -> bool:
        """True once the header record has been read (raises if the stream breaks first)."""
        if self.header is not None:
            return True
        if self._pending:
            kind, value = self._pending.popleft()
            if kind == "error":
                raise self._error(value)
            if kind != "header":
                raise self._fail(f"the stream starts with a {kind!r} record instead of its header")
            if not isinstance(value.get("count"), int) or not isinstance(value.get("frames"), int):
                raise self._fail("the header record lacks its count and frames")
            self.header = value
            return True
        if self._eof:
            raise self._fail("the stream ended before its header record")
        return False

    def _error(self, record: dict) -> StreamError:
        status, title, detail = record.get("status"), record.get("title"), record.get("detail")
        return self._fail(f"the service failed after {self.frames} frames: {status} {title}: {detail}",
                          status=status, title=title, detail=detail, record=record)

    def next(self) -> Frame | object | None:
        """The next frame, `END` after the end record, or None when more bytes are needed."""
        if not self.take_header():
            return None
        if self.done:
            return END
        if self._pending:
            kind, value = self._pending.popleft()
            if kind == "frame":
                if value.index != self.frames:
                    raise self._fail(f"frame {value.index} arrived where frame {self.frames} was due")
                if value.positions.shape != (self.header["count"], 3):
                    raise self._fail(f"frame {value.index} has {value.positions.shape[0]} points, the header "
                                     f"says {self.header['count']}")
                self.frames += 1
                return value
            if kind == "end":
                if value.get("frames") != self.frames or self.frames != self.header["frames"]:
                    raise self._fail(f"the end record says {value.get('frames')} frames; {self._expected()} "
                                     "were received")
                self.done = True
                self.end = value
                return END
            if kind == "error":
                raise self._error(value)
            raise self._fail(f"a second {kind!r} record in the stream")
        if self._eof:
            raise self._fail(f"the stream ended after {self._expected()} frames without its end record")
        return None
