"""Frame streams: what a morph call returns.

A stream is lazy: the request goes out when the stream is entered (``with``), iterated, or
`open`-ed; retries (refused connections, 503) happen then, before any frame is yielded. After
that the stream is one-shot: frames are decoded as their bytes arrive and the response is
closed at the end record, on any error, on `close`, and when a ``with`` block is left.

A stream sends through its client, but knows it only by the two calls it makes (`Sender`,
`AsyncSender`: send the prepared request, fetch its document): the client modules import the
streams, never the other way round.
"""

from __future__ import annotations

import os
from collections.abc import AsyncIterator, Iterator
from pathlib import Path
from typing import Any, Protocol

import httpx
import numpy as np

from ._base import MEDIA_TYPES, MorphRequest, check_document_format, document_format
from ._errors import StreamError
from ._wire import END, Frame, StreamReader

__all__ = ["AsyncFrameStream", "FrameStream"]


class Sender(Protocol):
    """What a `FrameStream` needs of its client (`Client` has it)."""

    def _send_request(self, request: MorphRequest, fmt: str | None, *, stream: bool = False,
                      timeout: float | None = None) -> httpx.Response:
        """Send `request` asking for `fmt` (with the client's retries); with ``stream=True`` the
        body is left unread for the stream."""

    def _document(self, request: MorphRequest, fmt: str, timeout: float | None = None) -> bytes:
        """The same request's glTF document (`fmt` ``glb`` or ``gltf``), read whole."""


class AsyncSender(Protocol):
    """What an `AsyncFrameStream` needs of its client (`AsyncClient` has it): `Sender`'s calls,
    as coroutines."""

    async def _send_request(self, request: MorphRequest, fmt: str | None, *, stream: bool = False,
                            timeout: float | None = None) -> httpx.Response:
        """As `Sender._send_request`."""

    async def _document(self, request: MorphRequest, fmt: str, timeout: float | None = None) -> bytes:
        """As `Sender._document`."""


def _check_content_type(response: httpx.Response, fmt: str) -> None:
    media = response.headers.get("content-type", "").split(";")[0].strip().lower()
    if media != MEDIA_TYPES[fmt]:
        raise StreamError(f"asked for {fmt} ({MEDIA_TYPES[fmt]}) but the answer is {media or 'untyped'}")


def _cut(reader: StreamReader, exc: BaseException) -> StreamError:
    what = "went idle past the read timeout" if isinstance(exc, httpx.TimeoutException) else "broke"
    return StreamError(f"the connection {what} after {reader.frames} frames, before the end record: "
                       f"{type(exc).__name__}: {exc}", frames=reader.frames)


class _StreamBase:
    """State shared by the sync and async streams."""

    def __init__(self, request: MorphRequest):
        self._request = request
        self._response: httpx.Response | None = None
        self._reader: StreamReader | None = None
        self._closed = False

    @property
    def format(self) -> str:
        """The stream format asked for: ``ndjson``, ``f32``, ``sse`` or ``json``."""
        return self._request.format

    @property
    def kind(self) -> str:
        """``mesh`` or ``skeleton``."""
        return self._request.kind

    @property
    def header(self) -> dict[str, Any]:
        """The header record (``count``, ``frames``, ``times``, ``faces`` or ``names``/``parents``,
        ``method``, ``diagnostics``...); available once the stream is open."""
        if self._reader is None or self._reader.header is None:
            raise RuntimeError("the stream is not open yet: enter it (with / async with), iterate it, or open() it")
        return self._reader.header

    @property
    def frames_read(self) -> int:
        """Frames yielded so far."""
        return self._reader.frames if self._reader is not None else 0

    @property
    def done(self) -> bool:
        """True once the end record has been read (every frame arrived)."""
        return self._reader is not None and self._reader.done

    @property
    def intersections(self) -> dict[str, Any] | None:
        """With ``intersections=True``, once the stream is done: the end record's summary (``ends``,
        the pairs through each other in pose0 and pose1; ``frames_with_new``; ``most_new``;
        ``frame_most_new``); else None."""
        return None if self._reader is None or self._reader.end is None else self._reader.end.get("intersections")

    @property
    def response(self) -> httpx.Response | None:
        """The httpx response (status, headers) once open; its body belongs to the stream."""
        return self._response

    @property
    def closed(self) -> bool:
        """True once the stream has been closed (at its end, on an error, or by the caller)."""
        return self._closed

    def __repr__(self) -> str:
        state = "done" if self.done else "closed" if self._closed else "open" if self._response is not None \
            else "not started"
        return f"<{type(self).__name__} {self.kind} {self.format} {state}, {self.frames_read} frames read>"

    def _stacked(self, frames: list[Frame]) -> np.ndarray:
        count = self.header["count"]
        if not frames:
            return np.empty((0, count, 3))
        return np.stack([f.positions for f in frames])


class FrameStream(_StreamBase):
    """Frames of a morph as they arrive (returned by `Client.morph_*`).

    Use it as a context manager, which closes the response however the block ends::

        with client.morph_mesh(faces, pose0, pose1, frames=30) as frames:
            print(frames.header["method"])
            for frame in frames:
                use(frame.index, frame.t, frame.positions)

    or iterate it directly (the response is closed at the end record or on an error; close it
    yourself, or use ``with``, if you may stop early). `collect` reads everything into one
    array. A stream that does not reach its end record raises `StreamError`: never silently
    short. The same request can also be fetched as a glTF animation instead: `download`,
    `write`.
    """

    def __init__(self, client: Sender, request: MorphRequest):
        super().__init__(request)
        self._client = client
        self._chunks: Iterator[bytes] | None = None

    def open(self) -> FrameStream:
        """Send the request (retrying refused connections and 503s) and read the header record.

        Raises `APIError` for a refused request, `TransportError` when the service cannot be
        reached, `StreamError` when the answer is not the stream asked for.
        """
        if self._closed:
            raise StreamError("the stream is closed", frames=self.frames_read)
        if self._response is not None:
            return self
        response = self._client._send_request(self._request, self.format, stream=True)
        self._response = response
        self._reader = StreamReader(self.format)
        try:
            _check_content_type(response, self.format)
            self._chunks = response.iter_bytes()
            while not self._reader.take_header():
                self._pull()
        except BaseException:
            self.close()
            raise
        return self

    def _pull(self) -> None:
        try:
            chunk = next(self._chunks, None)
        except httpx.HTTPError as exc:
            raise _cut(self._reader, exc) from exc
        if chunk is None:
            self._reader.eof()
        else:
            self._reader.feed(chunk)

    def __enter__(self) -> FrameStream:
        return self.open()

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def __iter__(self) -> FrameStream:
        return self

    def __next__(self) -> Frame:
        if self.done:
            raise StopIteration
        self.open()
        try:
            while True:
                item = self._reader.next()
                if item is END:
                    break
                if item is not None:
                    return item
                self._pull()
        except BaseException:
            self.close()
            raise
        self.close()
        raise StopIteration

    def collect(self) -> np.ndarray:
        """Read every (remaining) frame: positions as one (k, n, 3) array."""
        return self._stacked(list(self))

    def close(self) -> None:
        """Close the response (idempotent); a stream closed before its end cannot be resumed."""
        if not self._closed:
            self._closed = True
            if self._response is not None:
                self._response.close()

    def __del__(self) -> None:  # an abandoned, unexhausted stream gives its connection back
        try:
            self.close()
        except Exception:  # noqa: BLE001 - never raise from a finalizer
            pass

    def download(self, format: str = "glb", *, timeout: float | None = None) -> bytes:
        """The same morph as a glTF 2.0 animation: GLB (``"glb"``) or embedded glTF (``"gltf"``) bytes.

        A separate request; the stream itself is not touched. A document is computed whole
        before its first byte is sent, so the client's idle timeout must cover the whole
        computation: `timeout` (seconds) overrides it for this request.
        """
        return self._client._document(self._request, check_document_format(format), timeout)

    def write(self, path: str | os.PathLike, format: str | None = None, *, timeout: float | None = None) -> Path:
        """Write the glTF animation to `path` (glb or gltf from its suffix unless `format` is
        given); returns the path. `timeout` as in `download`."""
        fmt = document_format(path, format)
        data = self.download(fmt, timeout=timeout)
        target = Path(path)
        target.write_bytes(data)
        return target


class AsyncFrameStream(_StreamBase):
    """Frames of a morph as they arrive (returned by `AsyncClient.morph_*`).

    ::

        async with client.morph_mesh(faces, pose0, pose1, frames=30) as frames:
            async for frame in frames:
                use(frame.positions)

    Iterating without ``async with`` works too (closed at the end record or on an error).
    `collect`, `download` and `write` are coroutines. Ends short only with `StreamError`.
    """

    def __init__(self, client: AsyncSender, request: MorphRequest):
        super().__init__(request)
        self._client = client
        self._chunks: AsyncIterator[bytes] | None = None

    async def open(self) -> AsyncFrameStream:
        """Send the request (with retries) and read the header record; see `FrameStream.open`."""
        if self._closed:
            raise StreamError("the stream is closed", frames=self.frames_read)
        if self._response is not None:
            return self
        response = await self._client._send_request(self._request, self.format, stream=True)
        self._response = response
        self._reader = StreamReader(self.format)
        try:
            _check_content_type(response, self.format)
            self._chunks = response.aiter_bytes()
            while not self._reader.take_header():
                await self._pull()
        except BaseException:
            await self.aclose()
            raise
        return self

    async def _pull(self) -> None:
        try:
            chunk = await anext(self._chunks, None)
        except httpx.HTTPError as exc:
            raise _cut(self._reader, exc) from exc
        if chunk is None:
            self._reader.eof()
        else:
            self._reader.feed(chunk)

    async def __aenter__(self) -> AsyncFrameStream:
        return await self.open()

    async def __aexit__(self, *exc_info: object) -> None:
        await self.aclose()

    def __aiter__(self) -> AsyncFrameStream:
        return self

    async def __anext__(self) -> Frame:
        if self.done:
            raise StopAsyncIteration
        await self.open()
        try:
            while True:
                item = self._reader.next()
                if item is END:
                    break
                if item is not None:
                    return item
                await self._pull()
        except BaseException:
            await self.aclose()
            raise
        await self.aclose()
        raise StopAsyncIteration

    async def collect(self) -> np.ndarray:
        """Read every (remaining) frame: positions as one (k, n, 3) array."""
        return self._stacked([frame async for frame in self])

    async def aclose(self) -> None:
        """Close the response (idempotent)."""
        if not self._closed:
            self._closed = True
            if self._response is not None:
                await self._response.aclose()

    async def download(self, format: str = "glb", *, timeout: float | None = None) -> bytes:
        """The same morph as GLB or embedded glTF bytes (a separate request); `timeout` overrides
        the idle timeout for it (the document is computed whole before its first byte)."""
        return await self._client._document(self._request, check_document_format(format), timeout)

    async def write(self, path: str | os.PathLike, format: str | None = None, *,
                    timeout: float | None = None) -> Path:
        """Write the glTF animation to `path` (format from the suffix unless given); returns it."""
        fmt = document_format(path, format)
        data = await self.download(fmt, timeout=timeout)
        target = Path(path)
        target.write_bytes(data)
        return target
