"""What `Client` and `AsyncClient` share: configuration, request building, retry policy.

Nothing here does I/O except reading upload files from disk. A morph call becomes a
`MorphRequest` (path, JSON body or multipart fields and files, and the stream format chosen);
the two clients send it with `httpx.Client` / `httpx.AsyncClient` and decode the answer with
`_wire.StreamReader`.
"""

from __future__ import annotations

import email.utils
import hashlib
import json
import math
import os
import re
import struct
import time
import urllib.parse
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import numpy as np

from ._errors import APIError
from ._wire import STREAM_FORMATS

try:
    import orjson as _orjson
except ImportError:  # pragma: no cover - depends on the environment
    _orjson = None

__all__ = ["MESH_OPTIONS", "TOPOLOGY_HEADER", "BaseClient", "MorphRequest", "topology_id"]

__version__ = "0.1.0"

MEDIA_TYPES = {
    "json": "application/json",
    "ndjson": "application/x-ndjson",
    "sse": "text/event-stream",
    "f32": "application/octet-stream",
    "glb": "model/gltf-binary",
    "gltf": "model/gltf+json",
}
DOCUMENT_FORMATS = ("glb", "gltf")
MESH_SUFFIXES = ("obj", "ply", "off", "stl", "glb", "gltf")
GLTF_SUFFIXES = ("glb", "gltf")

MESH_OPTIONS: tuple[str, ...] = ("candidates", "budget", "iterations", "first_edges")
"""The integer options of the mesh methods, as the service names them (its ``/v1/info``
``method_options``): every one is a keyword argument of ``morph_mesh`` and ``morph_mesh_files``,
sent only when given, so the service's default applies otherwise."""

TOPOLOGY_HEADER = "X-Shapespace-Topology"
"""Sent with every mesh request whose topology id the client knows (it computes it from the
faces): a load balancer may route by it so that repeat requests of one mesh reach a worker that
has its faces and its precomputation (deploy/k8s/ingress.yaml hashes on it)."""

MAX_TOPOLOGY_MISSES = 3
"""After this many 404s for one id (a service that does not keep faces, or keeps too few), the
client sends that mesh's faces every time instead of trying its id first."""

FileSource = str | os.PathLike | tuple[str, bytes]
"""An upload: a path, or ``(filename, data)`` for bytes in memory (the name tells the format)."""


def _dumps(value: Any) -> bytes:
    if _orjson is not None:
        return _orjson.dumps(value, option=_orjson.OPT_SERIALIZE_NUMPY)
    return json.dumps(value, allow_nan=False, default=_plain).encode()


def _plain(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"{type(value).__name__} is not JSON serialisable")


def _points(name: str, value: Any) -> np.ndarray:
    """(n, 3) float64 from anything array-like; non-finite values are refused (JSON cannot carry them)."""
    array = np.asarray(value, dtype=np.float64)
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"{name} must be an (n, 3) array of points, got shape {array.shape}")
    bad = np.flatnonzero(~np.isfinite(array).all(axis=1))
    if bad.size:
        raise ValueError(f"{name}[{bad[0]}] has non-finite coordinates {array[bad[0]].tolist()}")
    return np.ascontiguousarray(array)


def _indices(name: str, value: Any, width: int | None) -> np.ndarray:
    array = np.asarray(value)
    if array.dtype.kind not in "iu":
        if array.dtype.kind == "f" and np.all(np.isfinite(array)) and np.all(array == np.round(array)):
            array = array.astype(np.int64)
        else:
            raise ValueError(f"{name} must hold integers, got dtype {array.dtype}")
    array = array.astype(np.int64, copy=False)
    if width is not None and (array.ndim != 2 or array.shape[1] != width):
        raise ValueError(f"{name} must be an (m, {width}) integer array, got shape {array.shape}")
    if width is None and array.ndim != 1:
        raise ValueError(f"{name} must be a 1-D integer array, got shape {array.shape}")
    return np.ascontiguousarray(array)


def topology_id(faces: Any) -> str:
    """The service's content address of `faces` (m, 3) integers: ``"sha256:"`` and the hex SHA-256
    of their little-endian int64 bytes, row-major; the same on every replica (docs/api.md)."""
    array = _indices("faces", faces, 3)
    return "sha256:" + hashlib.sha256(array.astype("<i8", copy=False).tobytes()).hexdigest()


def _clip(timeline: str | None, interpolation: str | None, name: str | None) -> dict[str, Any]:
    """The clip fields that were given (None: the service's default): where frames sit on the
    clip (``uniform`` or ``times``), ``STEP`` or ``LINEAR`` in glTF output, the animation name."""
    out: dict[str, Any] = {}
    for key, value in (("timeline", timeline), ("interpolation", interpolation), ("name", name)):
        if value is not None:
            if not isinstance(value, str):
                raise TypeError(f"{key} must be a string, got {type(value).__name__}")
            out[key] = value
    return out


def _timing(frames: int | None, times: Sequence[float] | None) -> dict[str, Any]:
    if (frames is None) == (times is None):
        raise ValueError("give exactly one of frames (an integer >= 2) and times (numbers in [0, 1])")
    if frames is not None:
        if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)):
            raise TypeError(f"frames must be an integer, got {type(frames).__name__}")
        return {"frames": int(frames)}
    values = [float(t) for t in np.asarray(times, dtype=np.float64).reshape(-1)]
    if not all(math.isfinite(t) for t in values):
        raise ValueError("times must be finite numbers in [0, 1]")
    return {"times": values}


def _mesh_options(options: Mapping[str, Any] | None) -> dict[str, int]:
    """The given mesh options (None values dropped) as ints, in `MESH_OPTIONS` order.

    Names outside `MESH_OPTIONS` and values that are not integers raise TypeError before
    anything is sent; ranges are the service's to check (422 naming the option).
    """
    options = dict(options or {})
    unknown = sorted(set(options) - set(MESH_OPTIONS))
    if unknown:
        raise TypeError(f"unknown mesh option {unknown[0]!r}; expected one of {', '.join(MESH_OPTIONS)}")
    chosen: dict[str, int] = {}
    for name in MESH_OPTIONS:
        value = options.get(name)
        if value is None:
            continue
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
        chosen[name] = int(value)
    return chosen


def _stream_format(fmt: str | None, count: int | None, threshold: int) -> str:
    """The stream format: `fmt` if given, else f32 above `threshold` points, else ndjson (`count`
    None: ndjson; an intersections report, which f32 cannot carry, asks that way)."""
    if fmt is None or fmt == "auto":
        return "f32" if count is not None and count > threshold else "ndjson"
    if fmt in DOCUMENT_FORMATS:
        raise ValueError(f"{fmt} is a whole document, not a frame stream: fetch it with "
                         f"client.morph_...(...).download({fmt!r}) or .write('out.{fmt}')")
    if fmt not in STREAM_FORMATS:
        raise ValueError(f"unknown stream format {fmt!r}; use one of auto, {', '.join(STREAM_FORMATS)}")
    return fmt


def _suffix(name: str) -> str:
    return Path(name).suffix.lower().lstrip(".")


def read_upload(source: FileSource) -> tuple[str, bytes]:
    """``(filename, data)`` of an upload given as a path or as ``(filename, data)``."""
    if isinstance(source, tuple):
        name, data = source
        return str(name), bytes(data)
    path = Path(source)
    return path.name, path.read_bytes()


MAX_RESOURCES = 64


def gltf_resources(source: FileSource, data: bytes) -> list[tuple[str, tuple[str, bytes]]]:
    """The ``resources`` parts of a .gltf given as a path: every relative external URI of its
    buffers and images (``data:`` and remote URIs, and paths with ``..`` or absolute ones, which
    the service refuses anyway, are not read), read beside the file and named by the URI.

    Files that are not there are left out: the service then names the missing one. Not a .gltf
    path (a .glb, ``(filename, data)``, unreadable JSON): no parts.
    """
    if isinstance(source, tuple) or _suffix(os.fspath(source)) != "gltf":
        return []
    try:
        doc = json.loads(data)
    except (ValueError, UnicodeDecodeError):
        return []
    if not isinstance(doc, dict):
        return []
    folder = Path(source).parent
    parts: dict[str, bytes] = {}
    for key in ("buffers", "images"):
        items = doc.get(key)
        for item in items if isinstance(items, list) else []:
            uri = item.get("uri") if isinstance(item, dict) else None
            if not isinstance(uri, str) or uri.startswith("data:") or ":" in uri.split("/", 1)[0]:
                continue
            name = urllib.parse.unquote(uri).replace("\\", "/")
            segments = [s for s in name.split("/") if s not in ("", ".")]
            if name.startswith("/") or not segments or ".." in segments:
                continue
            name = "/".join(segments)
            path = folder.joinpath(*segments)
            if name not in parts and path.is_file():
                parts[name] = path.read_bytes()
    if len(parts) > MAX_RESOURCES:
        raise ValueError(f"{os.fspath(source)} refers to {len(parts)} external files; the service takes at most "
                         f"{MAX_RESOURCES} (pack it as a .glb)")
    return [("resources", (name, content)) for name, content in parts.items()]


def count_vertices(filename: str, data: bytes, file_type: str | None = None) -> int | None:
    """The vertex count of a mesh file, read cheaply from its header; None when unsure.

    Only used to choose the stream format of an upload (f32 above the threshold), so a wrong
    guess costs a little speed or precision, never correctness.
    """
    fmt = (file_type or _suffix(filename)).lower().lstrip(".")
    try:
        if fmt == "off":
            tokens: list[bytes] = []
            for line in data[:4096].splitlines():
                line = line.split(b"#", 1)[0].strip()
                if line:
                    tokens += line.split()
                if len(tokens) >= 2:
                    break
            if tokens and tokens[0].upper().endswith(b"OFF"):
                tokens = tokens[1:]
            return int(tokens[0]) if tokens else None
        if fmt == "ply":
            found = re.search(rb"element\s+vertex\s+(\d+)", data[:65536])
            return int(found.group(1)) if found else None
        if fmt == "obj":
            return data.count(b"\nv ") + data.count(b"\nv\t") + (data[:2] in (b"v ", b"v\t"))
        if fmt == "stl":
            if len(data) >= 84 and 84 + 50 * int.from_bytes(data[80:84], "little") == len(data):
                return 3 * int.from_bytes(data[80:84], "little")
            return data.count(b"vertex")
        if fmt in GLTF_SUFFIXES:
            if data[:4] == b"glTF":
                (length,) = struct.unpack_from("<I", data, 12)
                doc = json.loads(data[20:20 + length])
            else:
                doc = json.loads(data)
            accessors = doc.get("accessors", [])
            total = 0
            for mesh in doc.get("meshes", [])[:1]:
                for primitive in mesh.get("primitives", []):
                    index = primitive.get("attributes", {}).get("POSITION")
                    if isinstance(index, int) and 0 <= index < len(accessors):
                        total += int(accessors[index].get("count", 0))
            return total or None
    except (ValueError, IndexError, struct.error, AttributeError, TypeError):
        return None
    return None


@dataclass
class MorphRequest:
    """A prepared morph: where it goes, what it carries, and the stream format to ask for.

    ``json`` is the JSON body, or ``fields`` and ``files`` the multipart form; ``format`` is the
    stream format chosen at the call (`FrameStream.download` asks the same request for a
    glTF document instead).
    """

    kind: str
    path: str
    format: str
    json: dict[str, Any] | None = None
    fields: dict[str, str] = field(default_factory=dict)
    files: list[tuple[str, tuple[str, bytes]]] = field(default_factory=list)
    topology: str | None = None
    """The topology id of the JSON body's faces (mesh requests), sent in `TOPOLOGY_HEADER`."""

    def http_arguments(self, fmt: str | None, *, by_id: bool = False) -> dict[str, Any]:
        """Keyword arguments of ``httpx.Client.build_request`` asking for output format `fmt`
        (None: no format, JSON back, as encode answers); `by_id`: the body names its faces by
        `topology` instead of carrying them."""
        headers = {"Accept": MEDIA_TYPES[fmt or "json"]}
        if self.topology is not None:
            headers[TOPOLOGY_HEADER] = self.topology
        if self.json is not None:
            headers["Content-Type"] = "application/json"
            body = dict(self.json) if fmt is None else {**self.json, "format": fmt}
            if by_id and self.topology is not None:
                del body["faces"]
                body["topology"] = self.topology
            return {"method": "POST", "url": self.path, "content": _dumps(body), "headers": headers}
        return {"method": "POST", "url": self.path, "data": {**self.fields, "format": fmt},
                "files": self.files, "headers": headers}


def _form_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return ",".join(repr(float(v)) for v in value)
    return str(value)


class BaseClient:
    """Configuration, request building and the retry policy of `Client` and `AsyncClient`.

    Parameters
    ----------
    base_url : str
        The service, e.g. ``"http://127.0.0.1:8000"``.
    api_key : str, optional
        Sent as ``Authorization: Bearer <key>`` (needed when the service has API keys).
    timeout : float
        Idle timeout in seconds: the longest wait for the next bytes (connect excluded), not a
        limit on the whole request, so a long stream is never cut while frames keep coming.
    connect_timeout : float
        Longest wait to establish a connection.
    retries : int
        Further attempts after a refused connection (or connect timeout), a connection that broke
        before the answer's status line (the server's worker died: ``RemoteProtocolError``,
        ``ReadError``) or a 503, with exponential backoff ``backoff * 2**attempt`` capped at
        ``max_backoff`` seconds; a 503's ``Retry-After`` is honoured up to the same cap. A morph
        is a pure function of its inputs (and storing faces is by their content), so a retry is
        safe; streams retry only before their first frame.
    headers : dict, optional
        Extra headers for every request.
    transport : httpx transport, optional
        Passed to httpx (a custom transport, proxies or mounts are configured there).
    reuse_topologies : bool
        Send a mesh's faces once: the client computes their topology id (`topology_id`), and
        once a request with those faces has succeeded (the service then keeps them), later
        mesh morphs and encodes with the same faces send the id instead. A 404 for the id (the
        worker never had it, or evicted it) is answered by sending the same request once more
        with the faces; after `MAX_TOPOLOGY_MISSES` such 404s for one mesh its faces are always
        sent. False: always send the faces. The id goes in `TOPOLOGY_HEADER` either way.
    """

    F32_THRESHOLD = 5000
    """Meshes with more vertices than this stream as f32 by default, smaller ones as NDJSON."""

    def __init__(self, base_url: str, api_key: str | None = None, *, timeout: float = 60.0,
                 connect_timeout: float = 10.0, retries: int = 3, backoff: float = 0.25, max_backoff: float = 10.0,
                 headers: dict[str, str] | None = None, transport: Any = None, reuse_topologies: bool = True):
        if retries < 0:
            raise ValueError("retries must be >= 0")
        self.base_url = str(base_url).rstrip("/")
        self.api_key = api_key
        self.timeout = float(timeout)
        self.connect_timeout = float(connect_timeout)
        self.retries = int(retries)
        self.backoff = float(backoff)
        self.max_backoff = float(max_backoff)
        self._headers = {"User-Agent": f"shapespace-client/{__version__}", **(headers or {})}
        if api_key:
            self._headers["Authorization"] = f"Bearer {api_key}"
        self._transport = transport
        self.reuse_topologies = bool(reuse_topologies)
        self._topologies: OrderedDict[str, None] = OrderedDict()  # ids of faces the service has taken
        self._topology_misses: dict[str, int] = {}  # 404s so far, by id

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.base_url!r})"

    def _timeout(self, idle: float) -> httpx.Timeout:
        """Per-read (idle) timeouts, no total: httpx applies read/write to each socket operation."""
        return httpx.Timeout(connect=self.connect_timeout, read=idle, write=idle, pool=idle)

    def _http_options(self) -> dict[str, Any]:
        """Options of the httpx client: base URL, headers, idle timeouts, transport."""
        options: dict[str, Any] = {"base_url": self.base_url, "headers": self._headers,
                                   "timeout": self._timeout(self.timeout)}
        if self._transport is not None:
            options["transport"] = self._transport
        return options

    # -- retry policy ------------------------------------------------------------------------

    @staticmethod
    def _retriable_error(exc: BaseException) -> bool:
        """No answer at all: the connection failed, or broke before the status line (a worker that
        died with the request). Every request of this client is a pure function of what it sends,
        so sending it again is safe; a timeout (the server is slow, not gone) is not retried."""
        return isinstance(exc, (httpx.ConnectError, httpx.ConnectTimeout, httpx.RemoteProtocolError,
                                httpx.ReadError))

    @staticmethod
    def _retriable_status(status: int) -> bool:
        return status == 503

    def _retry_delay(self, attempt: int, response: httpx.Response | None = None) -> float:
        """Seconds to wait before retry number `attempt` (0-based): Retry-After, else backoff."""
        if response is not None:
            after = _retry_after(response.headers.get("retry-after"))
            if after is not None:
                return min(self.max_backoff, after)
        return min(self.max_backoff, self.backoff * (2 ** attempt))

    @staticmethod
    def _api_error(response: httpx.Response, body: bytes) -> APIError:
        return APIError.from_response(response.status_code, response.reason_phrase,
                                      response.headers.get("content-type", ""), body, str(response.request.url))

    # -- topologies --------------------------------------------------------------------------

    MAX_TOPOLOGIES = 1024
    """Topology ids remembered per client (least recently used forgotten first)."""

    def _by_id(self, topology: str | None) -> bool:
        """Whether to name the faces by `topology`: reuse is on, a request with them succeeded,
        and they have not been missed too often."""
        if not self.reuse_topologies or topology is None or topology not in self._topologies:
            return False
        self._topologies.move_to_end(topology)
        return self._topology_misses.get(topology, 0) < MAX_TOPOLOGY_MISSES

    def _remember(self, topology: str | None) -> None:
        if topology is None:
            return
        self._topologies[topology] = None
        self._topologies.move_to_end(topology)
        while len(self._topologies) > self.MAX_TOPOLOGIES:
            old, _ = self._topologies.popitem(last=False)
            self._topology_misses.pop(old, None)

    def _missed(self, topology: str) -> None:
        self._topology_misses[topology] = self._topology_misses.get(topology, 0) + 1

    @staticmethod
    def _unknown_topology(exc: APIError) -> bool:
        return exc.status == 404 and exc.slug == "unknown-topology"

    @staticmethod
    def _put_topology_arguments(faces: Any) -> tuple[str, dict[str, Any]]:
        """(the id, the ``PUT /v1/meshes/topologies`` request of `faces`)."""
        array = _indices("faces", faces, 3)
        key = topology_id(array)
        return key, {"method": "PUT", "url": "/v1/meshes/topologies", "content": _dumps({"faces": array}),
                     "headers": {"Content-Type": "application/json", TOPOLOGY_HEADER: key}}

    # -- request building --------------------------------------------------------------------

    def _skeleton_request(self, parents, pose0, pose1, *, frames, times, names, align, fps, rotations0,
                          rotations1, format, clip: Mapping[str, Any] | None = None) -> MorphRequest:
        body: dict[str, Any] = {"parents": _indices("parents", parents, None), "pose0": _points("pose0", pose0),
                                "pose1": _points("pose1", pose1), **_timing(frames, times), "align": bool(align),
                                "fps": float(fps), **_clip(**(clip or {}))}
        if names is not None:
            body["names"] = [str(n) for n in names]
        for key, value in (("rotations0", rotations0), ("rotations1", rotations1)):
            if value is not None:
                body[key] = np.asarray(value, dtype=np.float64)
        return MorphRequest("skeleton", "/v1/skeletons/morph", _stream_format(format, None, self.F32_THRESHOLD),
                            json=body)

    def _mesh_request(self, faces, pose0, pose1, *, frames, times, method, align, weld, fps, format,
                      options: Mapping[str, Any] | None = None, clip: Mapping[str, Any] | None = None,
                      intersections: bool = False, avoid_intersections: bool = False) -> MorphRequest:
        pose0 = _points("pose0", pose0)
        faces = _indices("faces", faces, 3)
        body: dict[str, Any] = {"faces": faces, "pose0": pose0, "pose1": _points("pose1", pose1),
                                **_timing(frames, times), "method": method, "align": bool(align),
                                "weld": weld if isinstance(weld, bool) else float(weld), "fps": float(fps),
                                **_mesh_options(options), **_clip(**(clip or {}))}
        if intersections:
            body["intersections"] = True
        if avoid_intersections:
            body["avoid_intersections"] = True
        return MorphRequest("mesh", "/v1/meshes/morph",
                            _stream_format(format, None if intersections else len(pose0), self.F32_THRESHOLD),
                            json=body, topology=topology_id(faces))

    def _mesh_files_request(self, path0, path1, *, target, mesh, file_type, frames, times, method, align, weld, fps,
                            format, options: Mapping[str, Any] | None = None,
                            clip: Mapping[str, Any] | None = None, intersections: bool = False,
                            avoid_intersections: bool = False) -> MorphRequest:
        fields = {k: _form_value(v) for k, v in _timing(frames, times).items()}
        fields.update(_clip(**(clip or {})))
        fields.update(method=method, align=_form_value(bool(align)), weld=_form_value(weld), fps=_form_value(fps))
        fields.update({name: str(value) for name, value in _mesh_options(options).items()})
        if file_type is not None:
            fields["file_type"] = str(file_type)
        if intersections:
            fields["intersections"] = "true"
        if avoid_intersections:
            fields["avoid_intersections"] = "true"
        first = read_upload(path0)
        if path1 is None:
            if (file_type or _suffix(first[0])) not in GLTF_SUFFIXES:
                raise ValueError(f"one file is a glTF/GLB with morph targets; {first[0]} is not (give path1 too)")
            if target is not None:
                fields["target"] = str(target)
            if mesh is not None:
                fields["mesh"] = str(mesh)
            files = [("model", first), *gltf_resources(path0, first[1])]
        else:
            if target is not None or mesh is not None:
                raise ValueError("target and mesh go with one glTF/GLB file that has morph targets, not with two files")
            files = [("pose0", first), ("pose1", read_upload(path1))]
        count = None if intersections else count_vertices(first[0], first[1], file_type)
        return MorphRequest("mesh", "/v1/meshes/morph", _stream_format(format, count, self.F32_THRESHOLD),
                            fields=fields, files=files)

    def _skeleton_file_request(self, path, *, frame0, frame1, time0, time1, animation, frames, times, align, fps,
                               format, clip: Mapping[str, Any] | None = None) -> MorphRequest:
        fields = {k: _form_value(v) for k, v in _timing(frames, times).items()}
        fields.update(_clip(**(clip or {})))
        fields.update(align=_form_value(bool(align)), fps=_form_value(fps))
        upload = read_upload(path)
        if _suffix(upload[0]) == "bvh":
            if frame0 is None or frame1 is None or time0 is not None or time1 is not None:
                raise ValueError("a BVH file takes frame0 and frame1 (0-based frame numbers), not times")
            fields.update(frame0=str(int(frame0)), frame1=str(int(frame1)))
            files = [("bvh", upload)]
        elif _suffix(upload[0]) in GLTF_SUFFIXES:
            if time0 is None or time1 is None or frame0 is not None or frame1 is not None:
                raise ValueError("a glTF/GLB file takes time0 and time1 (animation times in seconds), not frames")
            fields.update(time0=repr(float(time0)), time1=repr(float(time1)))
            if animation is not None:
                fields["animation"] = str(animation)
            files = [("model", upload), *gltf_resources(path, upload[1])]
        else:
            raise ValueError(f"{upload[0]}: a skeleton file must be .bvh, .glb or .gltf")
        return MorphRequest("skeleton", "/v1/skeletons/morph", _stream_format(format, None, self.F32_THRESHOLD),
                            fields=fields, files=files)

    @staticmethod
    def _encode_skeleton_body(parents, pose0, pose1, names, align) -> bytes:
        body: dict[str, Any] = {"parents": _indices("parents", parents, None), "pose0": _points("pose0", pose0),
                                "align": bool(align)}
        if pose1 is not None:
            body["pose1"] = _points("pose1", pose1)
        if names is not None:
            body["names"] = [str(n) for n in names]
        return _dumps(body)

    @staticmethod
    def _encode_mesh_request(faces, pose0, pose1, align, weld) -> MorphRequest:
        faces = _indices("faces", faces, 3)
        body: dict[str, Any] = {"faces": faces, "pose0": _points("pose0", pose0),
                                "align": bool(align), "weld": weld if isinstance(weld, bool) else float(weld)}
        if pose1 is not None:
            body["pose1"] = _points("pose1", pose1)
        return MorphRequest("mesh", "/v1/meshes/encode", "json", json=body, topology=topology_id(faces))


def document_format(path: str | os.PathLike, fmt: str | None) -> str:
    """glb or gltf: `fmt` if given, else from the file name's suffix."""
    fmt = fmt or _suffix(str(path))
    if fmt not in DOCUMENT_FORMATS:
        raise ValueError(f"cannot tell glb or gltf from {os.fspath(path)!r}; name it .glb or .gltf or pass format=")
    return fmt


def check_document_format(fmt: str) -> str:
    if fmt not in DOCUMENT_FORMATS:
        raise ValueError(f"download gives a glTF document: format must be glb or gltf, not {fmt!r}")
    return fmt


def _retry_after(value: str | None) -> float | None:
    """Seconds from a Retry-After header (delta-seconds or an HTTP date); None if absent or bad."""
    if value is None:
        return None
    value = value.strip()
    try:
        seconds = float(value)
    except ValueError:
        try:
            when = email.utils.parsedate_to_datetime(value)
        except (TypeError, ValueError):
            return None
        if when is None:
            return None
        seconds = when.timestamp() - time.time()
    return max(0.0, seconds) if math.isfinite(seconds) else None
