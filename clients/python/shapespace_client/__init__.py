"""Python client of the shapespace morphing service (sync and async, on httpx).

::

    from shapespace_client import Client

    with Client("http://127.0.0.1:8000") as client:
        with client.morph_mesh_files("0.off", "10.off", frames=30) as frames:
            for frame in frames:                  # Frame(index, t, positions (n, 3))
                ...
        client.morph_mesh_files("0.off", "10.off", frames=30).write("hand.glb")

`Client` and `AsyncClient` share one base (`BaseClient`: configuration, request building,
retries) and differ only in I/O. Morph calls return lazy frame streams (`FrameStream`,
`AsyncFrameStream`) decoded from NDJSON, server-sent events, JSON or the f32 binary stream.
Every failure is a `ShapespaceError`: `APIError` (a problem+json answer), `TransportError`
(unreachable after retries), `StreamError` (a stream that ended short).
"""

from ._async import AsyncClient
from ._base import (
    DOCUMENT_FORMATS,
    MESH_OPTIONS,
    TOPOLOGY_HEADER,
    BaseClient,
    MorphRequest,
    __version__,
    count_vertices,
    topology_id,
)
from ._client import Client
from ._errors import APIError, ShapespaceError, StreamError, TransportError
from ._streams import AsyncFrameStream, FrameStream
from ._wire import STREAM_FORMATS, Frame

__all__ = [
    "APIError",
    "AsyncClient",
    "AsyncFrameStream",
    "BaseClient",
    "Client",
    "DOCUMENT_FORMATS",
    "Frame",
    "FrameStream",
    "MESH_OPTIONS",
    "MorphRequest",
    "STREAM_FORMATS",
    "ShapespaceError",
    "StreamError",
    "TOPOLOGY_HEADER",
    "TransportError",
    "__version__",
    "count_vertices",
    "topology_id",
]
