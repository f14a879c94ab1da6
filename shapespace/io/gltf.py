"""Read morph targets, skeleton poses and skinned mesh poses from glTF 2.0 uploads (GLB or glTF JSON).

The service morphs between two poses, and glTF files carry poses in three ways, one reader each:

* ``read_morph_targets``: a mesh and one of its morph targets (base = pose 0, base plus the
  target's POSITION displacement = pose 1);
* ``read_skin_poses``: the joints of a skin at two animation times, as a skeleton (world
  positions, world rotations, parent indices);
* ``skin_mesh``: the skinned mesh itself at any number of animation times, by linear blend
  skinning on the CPU.  Every keyframe between two sampled times is then a ground-truth
  in-between frame for tests and benchmarks.

``animation_info`` lists the animations so that callers can pick one and a time range.

The GLB container and the buffers are handled here and gltflib's model classes
(``GLTFModel.from_dict``) decode the JSON, because ``GLTF.read_glb`` only warns about truncated
chunks and ``GLTF``'s resource loader decodes every image data URI and rejects valid ones it
cannot parse.  gltflib checks very little, so the JSON types are checked against its model
fields first (errors name the JSON path) and every index, count and byte range before use.
Accessors are decoded per the glTF 2.0 specification: byte strides, matrix column padding,
sparse substitution and normalized integers (``KHR_mesh_quantization``-style integer positions
are accepted too).  Node transforms (``matrix`` or TRS) are composed over the whole node
hierarchy, and animation channels are sampled with LINEAR (spherical for rotations), STEP or
CUBICSPLINE interpolation, clamped outside each sampler's key range.

Buffers may be the GLB binary chunk, ``data:`` URIs, or (only when ``base_dir`` is given, as for
files already on the server) files relative to ``base_dir``; a URI that leaves ``base_dir`` is
refused.  For uploads, ``base_dir`` may instead be a mapping of resources (`resource_name` of
each uploaded file -> its bytes, as `shapespace.io.inputs.Upload.resources`): a relative URI is
then looked up there by name, never on disk (absolute URIs and ``..`` are refused, a URI that
names no resource is an error naming the missing file).  Every problem raises ``FileFormatError`` naming the file and the offending object
(``accessor 7``, ``animation 'Walk' channel 3``, ...).

Sizes are bounded before anything is allocated: at most `MAX_NODES` nodes; with
``max_vertices`` (the readers' argument, from the job limits) every POSITION accessor and the
sum over the primitives read are held to it, and an accessor without a bufferView (zero-filled)
to a few values per allowed vertex; with ``max_joints`` a skin's joints. Buffer-backed
accessors are bounded by the bytes of the file. The node tree is walked once (parents,
breadth-first order, each joint's nearest joint ancestor): linear in the nodes.
"""

from __future__ import annotations

import base64
import binascii
import dataclasses
import functools
import json
import math
import re
import struct
import typing
from dataclasses import dataclass
from pathlib import Path
from collections.abc import Mapping
from typing import Any, Sequence
from urllib.parse import unquote, unquote_to_bytes, urlparse

import numpy as np

from .. import kinematics
from ..errors import LimitExceededError
from .errors import FileFormatError, guard

__all__ = [
    "SkinPoses",
    "read_morph_targets",
    "read_skin_poses",
    "skin_mesh",
    "animation_info",
    "read_scene_mesh",
]

_GLB_MAGIC = b"glTF"
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942

_COMPONENT_TYPES = {
    5120: np.dtype("<i1"),
    5121: np.dtype("<u1"),
    5122: np.dtype("<i2"),
    5123: np.dtype("<u2"),
    5125: np.dtype("<u4"),
    5126: np.dtype("<f4"),
}
_NORMALIZE_DIVISOR = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}
_ACCESSOR_TYPES = {  # type -> (rows, columns)
    "SCALAR": (1, 1),
    "VEC2": (2, 1),
    "VEC3": (3, 1),
    "VEC4": (4, 1),
    "MAT2": (2, 2),
    "MAT3": (3, 3),
    "MAT4": (4, 4),
}
_UNSIGNED_INDEX_TYPES = (5121, 5123, 5125)
_PRIMITIVE_MODES = {
    0: "POINTS",
    1: "LINES",
    2: "LINE_LOOP",
    3: "LINE_STRIP",
    4: "TRIANGLES",
    5: "TRIANGLE_STRIP",
    6: "TRIANGLE_FAN",
}
_PATH_WIDTH = {"translation": 3, "rotation": 4, "scale": 3}
_INTERPOLATIONS = ("LINEAR", "STEP", "CUBICSPLINE")
# Required extensions that store vertex data outside the accessors read here.
_COMPRESSION_EXTENSIONS = {"KHR_draco_mesh_compression", "EXT_meshopt_compression"}
# Accessors without a bufferView are zero-filled; cap them so a forged count cannot exhaust memory.
_MAX_ZERO_FILLED = 1 << 26
_ZERO_FILLED_PER_VERTEX = 16  # values per allowed vertex, when a vertex limit is given
MAX_NODES = 12_000
"""Most nodes a glTF upload may have: a skin of max_joints (10,000) joints fits; gltflib decodes about
1,000 nodes a second, so this also bounds the CPU time of a forged node list."""
# Times may exceed the last key by float32 rounding of the key times.
_TIME_TOLERANCE = 1e-6


@dataclass(frozen=True, eq=False)
class SkinPoses:
    """A skin's joints at several animation times.

    ``names`` and ``parents`` follow ``skin.joints``; ``parents[j]`` is the position in that list
    of the nearest ancestor node that is also a joint, ``-1`` for the root.  ``positions`` is
    ``(len(times), n, 3)`` world positions and ``rotations`` ``(len(times), n, 4)`` world
    rotations as unit quaternions ``(x, y, z, w)`` (the rotation part of the world matrix, with
    scale removed).  Arrays are read-only.
    """

    names: list[str]
    parents: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray
    times: tuple[float, ...]


@dataclass(frozen=True)
class _Channel:
    node: int
    path: str
    interpolation: str
    times: np.ndarray
    values: np.ndarray
    where: str


def resource_name(path: str) -> str:
    """A relative resource path normalised (``/`` separators, no ``.`` or empty segments), or
    ValueError for an absolute path, one with ``..``, or an empty one."""
    text = path.replace("\\", "/")
    if text.startswith("/") or re.match(r"^[A-Za-z]:", text):
        raise ValueError("is absolute")
    parts = [part for part in text.split("/") if part not in ("", ".")]
    if ".." in parts:
        raise ValueError("contains '..'")
    if not parts or any("\x00" in part for part in parts):
        raise ValueError("names no file")
    return "/".join(parts)


def _is_int(value: Any) -> bool:
    return isinstance(value, (int, np.integer)) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)


class _Document:
    """A parsed upload with checked, cached access to buffers, accessors and nodes."""

    def __init__(self, data: bytes, filename: str | None, base_dir: str | Path | None,
                 max_vertices: int | None = None):
        from gltflib.models import GLTFModel

        self.filename = filename
        self.max_vertices = max_vertices
        self.max_zero_filled = _MAX_ZERO_FILLED if max_vertices is None else \
            min(_MAX_ZERO_FILLED, _ZERO_FILLED_PER_VERTEX * max_vertices)
        self.resources: Mapping[str, bytes] | None = base_dir if isinstance(base_dir, Mapping) else None
        self.base_dir = None if base_dir is None or self.resources is not None else Path(base_dir)
        data = bytes(data)
        self.bin_chunk: bytes | None = None
        if data[:4] == _GLB_MAGIC:
            json_bytes, self.bin_chunk = self._split_glb(data)
        else:
            if not data.strip():
                raise self.error("the file is empty")
            json_bytes = data
        self.raw = self._parse_json(json_bytes)
        nodes = self.raw.get("nodes") if isinstance(self.raw, dict) else None
        if isinstance(nodes, list) and len(nodes) > MAX_NODES:
            raise LimitExceededError(f"{self.filename or 'the file'} has {len(nodes):,} nodes, the limit is "
                                     f"{MAX_NODES:,}")
        _fill_sparse_offsets(self.raw)
        _check_json_types(self, self.raw, GLTFModel, "")
        try:
            self.model = GLTFModel.from_dict(self.raw)
        except Exception as exc:  # noqa: BLE001 - the model decoder raises whatever it hits
            detail = f"{type(exc).__name__}: {str(exc)[:200]}"
            raise self.error(f"the JSON does not have the glTF structure ({detail})") from exc
        version = getattr(self.model.asset, "version", None) if self.model.asset is not None else None
        if not isinstance(version, str) or not version.startswith("2."):
            raise self.error(f"not a glTF 2.0 file (asset.version is {version!r})")
        compressed = sorted(set(self.model.extensionsRequired or []) & _COMPRESSION_EXTENSIONS)
        if compressed:
            raise self.error(f"the geometry is compressed with {', '.join(compressed)}, which is not supported")
        self._buffers: dict[int, memoryview] = {}
        self._accessors: dict[int, np.ndarray] = {}
        self._node_parents: np.ndarray | None = None
        self._node_order: list[int] | None = None

    def error(self, problem: str, where: str | None = None) -> FileFormatError:
        return FileFormatError(problem, filename=self.filename, where=where)

    # -- container -------------------------------------------------------------------------

    def _split_glb(self, data: bytes) -> tuple[bytes, bytes | None]:
        if len(data) < 12:
            raise self.error(f"truncated GLB: the header needs 12 bytes, the file has {len(data)}")
        _, version, length = struct.unpack_from("<4sII", data, 0)
        if version != 2:
            raise self.error(f"unsupported GLB container version {version} (only 2 is glTF 2.0)", "GLB header")
        if length != len(data):
            raise self.error(
                f"the GLB header declares {length} bytes but the file has {len(data)} (truncated or padded upload?)",
                "GLB header",
            )
        chunks: list[tuple[int, bytes]] = []
        pos = 12
        while pos < len(data):
            if pos + 8 > len(data):
                raise self.error(f"truncated chunk header at byte {pos}", f"GLB chunk {len(chunks)}")
            size, kind = struct.unpack_from("<II", data, pos)
            if pos + 8 + size > len(data):
                raise self.error(
                    f"chunk at byte {pos} declares {size} bytes but only {len(data) - pos - 8} remain",
                    f"GLB chunk {len(chunks)}",
                )
            chunks.append((kind, data[pos + 8 : pos + 8 + size]))
            pos += 8 + size
        if not chunks or chunks[0][0] != _CHUNK_JSON or not chunks[0][1]:
            raise self.error("the first GLB chunk must be a non-empty JSON chunk", "GLB chunk 0")
        bins = [body for kind, body in chunks[1:] if kind == _CHUNK_BIN]
        if len(bins) > 1:
            raise self.error(f"{len(bins)} binary chunks; a GLB has at most one")
        return chunks[0][1], (bins[0] if bins else None)

    def _parse_json(self, json_bytes: bytes) -> dict:
        try:
            text = json_bytes.decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            raise self.error(f"not a glTF file: the JSON is not UTF-8 (byte {exc.start})") from exc
        try:
            raw = json.loads(text)
        except json.JSONDecodeError as exc:
            raise self.error(f"not valid glTF JSON: {exc.msg}", f"line {exc.lineno} column {exc.colno}") from exc
        except RecursionError as exc:
            raise self.error("not a glTF file: the JSON is nested too deeply") from exc
        if not isinstance(raw, dict):
            raise self.error(f"not a glTF file: the JSON top level is a {type(raw).__name__}, not an object")
        return raw

    # -- generic checked access -------------------------------------------------------------

    def items(self, collection: str) -> list:
        value = getattr(self.model, collection, None)
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.error(f"'{collection}' is not an array")
        return value

    def index(self, value: Any, collection: str, where: str) -> int:
        count = len(self.items(collection))
        if not _is_int(value) or not 0 <= value < count:
            raise self.error(f"refers to {collection}[{value!r}] but the file has {count} {collection}", where)
        return int(value)

    def item(self, collection: str, value: Any, where: str) -> Any:
        i = self.index(value, collection, where)
        obj = self.items(collection)[i]
        if obj is None:
            raise self.error(f"{collection}[{i}] is null", where)
        return obj

    def number_list(self, value: Any, length: int, where: str) -> np.ndarray:
        if not isinstance(value, list) or len(value) != length or not all(_is_number(v) for v in value):
            raise self.error(f"expected {length} numbers, got {str(value)[:80]}", where)
        array = np.asarray(value, dtype=np.float64)
        if not np.isfinite(array).all():
            raise self.error(f"non-finite number in {value}", where)
        return array

    # -- buffers and accessors ---------------------------------------------------------------

    def buffer(self, index: Any, where: str) -> memoryview:
        i = self.index(index, "buffers", where)
        if i in self._buffers:
            return self._buffers[i]
        buf = self.items("buffers")[i]
        here = f"buffer {i}"
        uri = getattr(buf, "uri", None)
        if uri is None:
            if i != 0 or self.bin_chunk is None:
                raise self.error("has no uri, and only buffer 0 of a GLB may use the binary chunk", here)
            content = self.bin_chunk
        elif not isinstance(uri, str):
            raise self.error(f"uri is not a string: {uri!r}", here)
        elif uri.startswith("data:"):
            content = self._data_uri(uri, here)
        else:
            content = self._external(uri, here)
        length = getattr(buf, "byteLength", None)
        if not _is_int(length) or length < 1:
            raise self.error(f"byteLength must be a positive integer, got {length!r}", here)
        if len(content) < length:
            raise self.error(f"declares byteLength {length} but holds {len(content)} bytes (truncated?)", here)
        view = memoryview(content)[:length]
        self._buffers[i] = view
        return view

    def _data_uri(self, uri: str, where: str) -> bytes:
        header, comma, payload = uri[5:].partition(",")
        if not comma:
            raise self.error("malformed data: URI (no comma before the data)", where)
        if header.split(";")[-1].strip().lower() != "base64":
            return unquote_to_bytes(payload)
        try:
            return base64.b64decode(re.sub(r"\s+", "", payload), validate=True)
        except binascii.Error as exc:
            raise self.error(f"the data: URI is not valid base64 ({exc})", where) from exc

    def _external(self, uri: str, where: str) -> bytes:
        parsed = urlparse(uri)
        if parsed.netloc or (parsed.scheme and len(parsed.scheme) > 1):
            raise self.error(f"refers to the remote resource {uri[:100]!r}, which is not fetched", where)
        if self.resources is not None:
            return self._resource(uri, where)
        if self.base_dir is None:
            raise self.error(
                f"is stored in the external file {uri[:100]!r}; upload a .glb or a .gltf with embedded (data:) buffers",
                where,
            )
        base = self.base_dir.resolve()
        path = (base / unquote(uri)).resolve()
        if not path.is_relative_to(base):
            raise self.error(f"the file {uri[:100]!r} lies outside the base directory {str(base)!r}", where)
        try:
            return path.read_bytes()
        except OSError as exc:
            raise self.error(f"cannot read the external file {uri[:100]!r} ({exc.strerror or exc})", where) from exc

    def _resource(self, uri: str, where: str) -> bytes:
        """The uploaded resource a relative URI names: by its normalised path, else by its file
        name when exactly one resource has it (browsers and curl send base names)."""
        assert self.resources is not None
        try:
            name = resource_name(unquote(uri))
        except ValueError as exc:
            raise self.error(f"the URI {uri[:100]!r} {exc}; only relative paths inside the upload are read",
                             where) from None
        if name in self.resources:
            return self.resources[name]
        base = name.rsplit("/", 1)[-1]
        same = [k for k in self.resources if k.rsplit("/", 1)[-1] == base]
        if len(same) == 1:
            return self.resources[same[0]]
        given = ", ".join(sorted(self.resources)[:10]) or "none"
        raise self.error(f"is stored in the external file {name[:100]!r}, which was not uploaded (resources given: "
                         f"{given[:300]}); send it as a resources part (curl -F 'resources=@{base[:100]}'), "
                         "zip the .gltf with its files, or upload a .glb", where)

    def buffer_view(self, index: Any, where: str) -> tuple[memoryview, int | None]:
        i = self.index(index, "bufferViews", where)
        view = self.items("bufferViews")[i]
        here = f"bufferView {i}"
        data = self.buffer(getattr(view, "buffer", None), here)
        offset = view.byteOffset if view.byteOffset is not None else 0
        length = view.byteLength
        stride = view.byteStride
        if not _is_int(offset) or offset < 0:
            raise self.error(f"bad byteOffset {offset!r}", here)
        if not _is_int(length) or length < 1:
            raise self.error(f"bad byteLength {length!r}", here)
        if stride is not None and (not _is_int(stride) or not 4 <= stride <= 252 or stride % 4):
            raise self.error(f"byteStride must be a multiple of 4 in 4..252, got {stride!r}", here)
        if offset + length > len(data):
            raise self.error(
                f"bytes {offset}..{offset + length} lie beyond the end of its buffer ({len(data)} bytes)", here
            )
        return data[offset : offset + length], stride

    def _elements(
        self,
        view: memoryview,
        offset: int,
        count: int,
        stride: int | None,
        dtype: np.dtype,
        shape: tuple[int, int],
        where: str,
    ) -> np.ndarray:
        rows, cols = shape
        column_bytes = rows * dtype.itemsize
        if cols > 1:
            column_bytes = (column_bytes + 3) // 4 * 4
        element = cols * column_bytes
        step = element if stride is None else stride
        if step < element:
            raise self.error(f"byteStride {step} is smaller than one element ({element} bytes)", where)
        needed = offset + step * (count - 1) + element
        if needed > len(view):
            raise self.error(
                f"{count} elements from byte {offset} need {needed} bytes but the bufferView has {len(view)}", where
            )
        raw = np.ndarray((count, element), dtype=np.uint8, buffer=view, offset=offset, strides=(step, 1)).copy()
        if cols > 1 and column_bytes != rows * dtype.itemsize:
            raw = np.ascontiguousarray(raw.reshape(count, cols, column_bytes)[:, :, : rows * dtype.itemsize])
        return raw.reshape(count, -1).view(dtype).reshape(count, rows * cols)

    def accessor(self, index: Any, where: str) -> np.ndarray:
        """``(count, components)`` values: float64 for float and normalized data, else int64.

        Matrices come as 16 (9, 4) column-major numbers per element.
        """
        i = self.index(index, "accessors", where)
        if i in self._accessors:
            return self._accessors[i]
        acc = self.items("accessors")[i]
        here = f"accessor {i}" + (f" ({acc.name!r})" if isinstance(getattr(acc, "name", None), str) else "")
        ctype = acc.componentType
        if not _is_int(ctype) or ctype not in _COMPONENT_TYPES:
            raise self.error(f"unknown componentType {ctype!r}", here)
        if not isinstance(acc.type, str) or acc.type not in _ACCESSOR_TYPES:
            raise self.error(f"unknown type {acc.type!r}", here)
        count = acc.count
        if not _is_int(count) or count < 1:
            raise self.error(f"count must be a positive integer, got {count!r}", here)
        dtype = _COMPONENT_TYPES[ctype]
        shape = _ACCESSOR_TYPES[acc.type]
        width = shape[0] * shape[1]
        offset = acc.byteOffset if acc.byteOffset is not None else 0
        if not _is_int(offset) or offset < 0:
            raise self.error(f"bad byteOffset {offset!r}", here)
        if acc.bufferView is None:
            if count * width > self.max_zero_filled:
                raise self.error(f"count {count} is too large for an accessor without a bufferView", here)
            values = np.zeros((count, width), dtype=dtype)
        else:
            view, stride = self.buffer_view(acc.bufferView, here)
            values = self._elements(view, offset, count, stride, dtype, shape, here)
        if acc.sparse is not None:
            values = self._apply_sparse(acc.sparse, values, dtype, shape, here)
        if acc.normalized not in (None, True, False):
            raise self.error(f"normalized must be true or false, got {acc.normalized!r}", here)
        if acc.normalized:
            if ctype not in _NORMALIZE_DIVISOR:
                raise self.error(f"normalized is not allowed for componentType {ctype}", here)
            result = np.maximum(values.astype(np.float64) / _NORMALIZE_DIVISOR[ctype], -1.0)
        elif ctype == 5126:
            result = values.astype(np.float64)
            bad = np.flatnonzero(~np.isfinite(result).all(axis=1))
            if len(bad):
                raise self.error(f"element {bad[0]} is not finite ({result[bad[0]].tolist()})", here)
        else:
            result = values.astype(np.int64)
        result.setflags(write=False)
        self._accessors[i] = result
        return result

    def _apply_sparse(
        self, sparse: Any, values: np.ndarray, dtype: np.dtype, shape: tuple[int, int], where: str
    ) -> np.ndarray:
        here = f"{where} sparse"
        count = getattr(sparse, "count", None)
        if not _is_int(count) or not 1 <= count <= len(values):
            raise self.error(f"sparse count must be in 1..{len(values)}, got {count!r}", here)
        indices, values_spec = getattr(sparse, "indices", None), getattr(sparse, "values", None)
        if indices is None or values_spec is None:
            raise self.error("sparse storage needs both indices and values", here)
        ictype = indices.componentType
        if ictype not in _UNSIGNED_INDEX_TYPES:
            raise self.error(f"sparse indices componentType must be unsigned, got {ictype!r}", here)
        ioffset = indices.byteOffset if indices.byteOffset is not None else 0
        voffset = values_spec.byteOffset if values_spec.byteOffset is not None else 0
        if not _is_int(ioffset) or ioffset < 0 or not _is_int(voffset) or voffset < 0:
            raise self.error("bad sparse byteOffset", here)
        iview, _ = self.buffer_view(indices.bufferView, f"{here} indices")
        index_type = _COMPONENT_TYPES[ictype]
        positions = self._elements(iview, ioffset, count, None, index_type, (1, 1), f"{here} indices")[:, 0]
        positions = positions.astype(np.int64)
        if (np.diff(positions) <= 0).any():
            raise self.error("sparse indices must strictly increase", here)
        if positions[-1] >= len(values):
            raise self.error(f"sparse index {positions[-1]} is beyond the accessor's {len(values)} elements", here)
        vview, _ = self.buffer_view(values_spec.bufferView, f"{here} values")
        substitutes = self._elements(vview, voffset, count, None, dtype, shape, f"{here} values")
        values = values.copy()
        values[positions] = substitutes
        return values

    def typed_accessor(
        self,
        index: Any,
        where: str,
        *,
        types: Sequence[str],
        floats: bool | None = None,
        integers: Sequence[int] = (),
    ) -> np.ndarray:
        """An accessor that must have one of ``types``; ``floats=True`` wants float/normalized
        data, ``integers`` lists allowed non-normalized integer component types."""
        values = self.accessor(index, where)
        acc = self.items("accessors")[int(index)]
        here = f"{where}: accessor {int(index)}"
        if acc.type not in types:
            raise self.error(f"has type {acc.type}, expected {' or '.join(types)}", here)
        is_float = acc.componentType == 5126 or acc.normalized is True
        if floats is True and not is_float and acc.componentType not in integers:
            raise self.error(f"componentType {acc.componentType} is not float or normalized", here)
        if floats is False and (is_float or acc.componentType not in integers):
            allowed = list(integers)
            raise self.error(f"componentType {acc.componentType} is not one of {allowed} (unnormalized)", here)
        return values

    # -- meshes -----------------------------------------------------------------------------

    def mesh(self, value: Any, where: str = "mesh") -> tuple[int, Any]:
        i = self.index(value, "meshes", where)
        mesh = self.items("meshes")[i]
        primitives = getattr(mesh, "primitives", None)
        if not isinstance(primitives, list) or not primitives:
            raise self.error("has no primitives", self.mesh_label(i))
        return i, mesh

    def mesh_label(self, i: int) -> str:
        name = getattr(self.items("meshes")[i], "name", None)
        return f"mesh {i}" + (f" ({name!r})" if isinstance(name, str) else "")

    def raw_attributes(self, mesh: int, primitive: int) -> dict:
        try:
            attributes = self.raw["meshes"][mesh]["primitives"][primitive]["attributes"]
        except (KeyError, IndexError, TypeError) as exc:
            raise self.error("has no attributes object", f"{self.mesh_label(mesh)} primitive {primitive}") from exc
        if not isinstance(attributes, dict):
            raise self.error("attributes is not an object", f"{self.mesh_label(mesh)} primitive {primitive}")
        return attributes

    def position_count(self, accessor: Any, where: str) -> int:
        """The declared count of a POSITION accessor, held to the vertex limit before it is read."""
        i = self.index(accessor, "accessors", where)
        count = getattr(self.items("accessors")[i], "count", None)
        count = count if _is_int(count) else 0
        if self.max_vertices is not None and count > self.max_vertices:
            raise LimitExceededError(f"{where}: accessor {i} has {count:,} vertices, the limit is "
                                     f"{self.max_vertices:,} (max_vertices)")
        return count

    def check_vertex_total(self, meshes: Sequence[int], label: str) -> None:
        """The vertices of every primitive of `meshes` (counted from the accessors, nothing read)
        held to the vertex limit."""
        if self.max_vertices is None:
            return
        total = 0
        for m in meshes:
            for p, prim in enumerate(getattr(self.items("meshes")[m], "primitives", None) or []):
                position = getattr(getattr(prim, "attributes", None), "POSITION", None)
                if position is not None:
                    total += self.position_count(position, f"{self.mesh_label(m)} primitive {p} POSITION")
        if total > self.max_vertices:
            raise LimitExceededError(f"{label} has {total:,} vertices in all, the limit is {self.max_vertices:,} "
                                     "(max_vertices)")

    def positions(self, accessor: Any, where: str) -> np.ndarray:
        self.position_count(accessor, where)
        return self.typed_accessor(accessor, where, types=("VEC3",), floats=True, integers=(5120, 5121, 5122, 5123))

    def primitive_geometry(self, mesh: int, p: int) -> tuple[np.ndarray, np.ndarray]:
        """Base positions and triangles of one primitive."""
        prim = self.items("meshes")[mesh].primitives[p]
        here = f"{self.mesh_label(mesh)} primitive {p}"
        attributes = getattr(prim, "attributes", None)
        position = getattr(attributes, "POSITION", None)
        if position is None:
            raise self.error("has no POSITION attribute", here)
        vertices = self.positions(position, f"{here} POSITION")
        mode = prim.mode if prim.mode is not None else 4
        if mode not in (4, 5, 6):
            name = _PRIMITIVE_MODES.get(mode, repr(mode)) if _is_int(mode) else repr(mode)
            raise self.error(f"mode {name} is not a triangle mode", here)
        if prim.indices is None:
            corners = np.arange(len(vertices), dtype=np.int64)
        else:
            corners = self.typed_accessor(
                prim.indices, f"{here} indices", types=("SCALAR",), floats=False, integers=_UNSIGNED_INDEX_TYPES
            )[:, 0]
        faces = _triangles(corners, mode)
        if faces is None:
            mode_name = _PRIMITIVE_MODES[mode]
            raise self.error(f"{len(corners)} indices do not make whole triangles in mode {mode_name}", here)
        if len(faces) and faces.max() >= len(vertices):
            raise self.error(f"index {int(faces.max())} is beyond the {len(vertices)} vertices", here)
        return vertices, faces

    # -- nodes ------------------------------------------------------------------------------

    def hierarchy(self) -> tuple[np.ndarray, list[int]]:
        """Parent of every node (``-1`` for roots) and an order with parents before children."""
        if self._node_parents is not None and self._node_order is not None:
            return self._node_parents, self._node_order
        nodes = self.items("nodes")
        parents = np.full(len(nodes), -1, dtype=np.int64)
        for n, node in enumerate(nodes):
            children = getattr(node, "children", None) or []
            if not isinstance(children, list):
                raise self.error("children is not an array", f"node {n}")
            for c in children:
                c = self.index(c, "nodes", f"node {n} children")
                if c == n or parents[c] != -1:
                    problem = f"node {c} has more than one parent (or is its own child)"
                    raise self.error(problem, f"node {n} children")
                parents[c] = n
        children_of: list[list[int]] = [[] for _ in nodes]
        for n, p in enumerate(parents):
            if p >= 0:
                children_of[p].append(n)
        order = [n for n in range(len(nodes)) if parents[n] == -1]
        k = 0
        while k < len(order):
            order.extend(children_of[order[k]])
            k += 1
        if len(order) != len(nodes):
            cyclic = sorted(set(range(len(nodes))) - set(order))
            raise self.error(f"the node hierarchy has a cycle through nodes {cyclic[:10]}")
        self._node_parents, self._node_order = parents, order
        return parents, order

    def node_label(self, n: int) -> str:
        name = getattr(self.items("nodes")[n], "name", None)
        return f"node {n}" + (f" ({name!r})" if isinstance(name, str) else "")

    def node_name(self, n: int) -> str:
        name = getattr(self.items("nodes")[n], "name", None)
        return name if isinstance(name, str) and name else f"node{n}"

    def local_matrix(self, n: int, animated: dict[str, np.ndarray]) -> np.ndarray:
        node = self.items("nodes")[n]
        here = self.node_label(n)
        if node.matrix is not None:
            if animated:
                raise self.error("is animated but has a matrix (glTF allows animating TRS nodes only)", here)
            return self.number_list(node.matrix, 16, f"{here} matrix").reshape(4, 4).T
        t = self._trs(animated, "translation", node.translation, [0.0, 0.0, 0.0], here)
        r = self._trs(animated, "rotation", node.rotation, [0.0, 0.0, 0.0, 1.0], here)
        s = self._trs(animated, "scale", node.scale, [1.0, 1.0, 1.0], here)
        if not float(np.linalg.norm(r)) > 1e-12:
            raise self.error(f"rotation quaternion {r.tolist()} has zero length", here)
        return kinematics.trs_matrix(t, r, s)

    def _trs(
        self, animated: dict[str, np.ndarray], path: str, static: Any, default: list[float], where: str
    ) -> np.ndarray:
        if path in animated:
            return animated[path]
        if static is None:
            return np.array(default)
        return self.number_list(static, len(default), f"{where} {path}")

    def world_matrices(self, animated: dict[int, dict[str, np.ndarray]]) -> np.ndarray:
        """World matrices ``(nodes, 4, 4)`` with the ``animated`` TRS values (node -> path -> value)
        replacing the static ones; local matrices are read parents first, so the first bad node
        in that order is the one reported."""
        parents, order = self.hierarchy()
        local = np.empty((len(parents), 4, 4))
        for n in order:
            local[n] = self.local_matrix(n, animated.get(n, {}))
        return kinematics.world_matrices(parents, local, order)

    # -- skins and animations ---------------------------------------------------------------

    def skin(self, value: Any) -> tuple[int, list[int]]:
        if not self.items("skins"):
            raise self.error("has no skins", "skin")
        i = self.index(value, "skins", "skin")
        joints = getattr(self.items("skins")[i], "joints", None)
        here = f"skin {i}"
        if not isinstance(joints, list) or not joints:
            raise self.error("has no joints", here)
        joints = [self.index(j, "nodes", f"{here} joints") for j in joints]
        if len(set(joints)) != len(joints):
            raise self.error("lists a node twice", f"{here} joints")
        return i, joints

    def inverse_bind_matrices(self, skin: int, count: int) -> np.ndarray:
        accessor = self.items("skins")[skin].inverseBindMatrices
        if accessor is None:
            return np.broadcast_to(np.eye(4), (count, 4, 4))
        here = f"skin {skin} inverseBindMatrices"
        values = self.typed_accessor(accessor, here, types=("MAT4",), floats=True)
        if len(values) < count:
            raise self.error(f"{len(values)} matrices for {count} joints", here)
        return values[:count].reshape(count, 4, 4).transpose(0, 2, 1)

    def animation(self, value: Any) -> tuple[int, str]:
        animations = self.items("animations")
        if not animations:
            raise self.error("has no animations", "animation")
        names = [getattr(a, "name", None) for a in animations]
        if isinstance(value, str):
            if value in names:
                i = names.index(value)
            elif value.strip().isdigit() and int(value) < len(animations):
                i = int(value)
            else:
                listed = ", ".join(f"{k}: {n!r}" for k, n in enumerate(names))
                raise self.error(f"no animation named {value!r}; the file has {listed}", "animation")
        else:
            i = self.index(value, "animations", "animation")
        label = f"animation {i}" + (f" ({names[i]!r})" if isinstance(names[i], str) else "")
        return i, label

    def sampler_times(self, anim: int, s: Any, where: str) -> tuple[Any, np.ndarray]:
        samplers = getattr(self.items("animations")[anim], "samplers", None)
        if not isinstance(samplers, list) or not _is_int(s) or not 0 <= s < len(samplers):
            raise self.error(f"refers to sampler {s!r} of {len(samplers) if isinstance(samplers, list) else 0}", where)
        sampler = samplers[s]
        here = f"{where} sampler {s}"
        times = self.typed_accessor(sampler.input, f"{here} input", types=("SCALAR",), floats=True)[:, 0]
        if (np.diff(times) < 0).any():
            raise self.error("key times decrease", f"{here} input")
        return sampler, times

    def duration(self, anim: int, label: str) -> float:
        samplers = getattr(self.items("animations")[anim], "samplers", None)
        if not isinstance(samplers, list) or not samplers:
            raise self.error("has no samplers", label)
        return max(float(self.sampler_times(anim, s, label)[1][-1]) for s in range(len(samplers)))

    def channels(self, anim: int, label: str) -> list[_Channel]:
        channels = getattr(self.items("animations")[anim], "channels", None)
        if not isinstance(channels, list) or not channels:
            raise self.error("has no channels", label)
        result: list[_Channel] = []
        seen: set[tuple[int, str]] = set()
        for c, channel in enumerate(channels):
            here = f"{label} channel {c}"
            target = getattr(channel, "target", None)
            path = getattr(target, "path", None)
            if path == "weights" or (target is not None and target.node is None):
                continue
            if not isinstance(path, str) or path not in _PATH_WIDTH:
                raise self.error(f"unknown target path {path!r}", here)
            node = self.index(target.node, "nodes", f"{here} target")
            if (node, path) in seen:
                raise self.error(f"a second channel animates {path} of {self.node_label(node)}", here)
            seen.add((node, path))
            sampler, times = self.sampler_times(anim, channel.sampler, here)
            interpolation = sampler.interpolation if sampler.interpolation is not None else "LINEAR"
            if not isinstance(interpolation, str) or interpolation not in _INTERPOLATIONS:
                raise self.error(f"unknown interpolation {interpolation!r}", here)
            width = _PATH_WIDTH[path]
            kind = "VEC4" if path == "rotation" else "VEC3"
            values = self.typed_accessor(sampler.output, f"{here} output", types=(kind,), floats=True)
            expected = len(times) * (3 if interpolation == "CUBICSPLINE" else 1)
            if len(values) != expected:
                problem = f"{len(values)} output values for {len(times)} keys with {interpolation} interpolation"
                raise self.error(problem, here)
            if interpolation == "CUBICSPLINE":
                values = values.reshape(len(times), 3, width)
            result.append(_Channel(node, path, interpolation, times, values, here))
        return result

    def animated_values(self, channels: list[_Channel], time: float) -> dict[int, dict[str, np.ndarray]]:
        animated: dict[int, dict[str, np.ndarray]] = {}
        for channel in channels:
            animated.setdefault(channel.node, {})[channel.path] = _sample(channel, time, self)
        return animated


@functools.lru_cache(maxsize=None)
def _field_types(cls: type) -> dict[str, tuple[Any, bool]]:
    """Type hint of every field of a gltflib model, and whether glTF requires it (gltflib types
    required properties without ``Optional`` and gives them the default ``None``)."""
    hints = typing.get_type_hints(cls)
    fields = {}
    for f in dataclasses.fields(cls):
        hint = hints[f.name]
        fields[f.name] = (hint, f.default is None and typing.get_origin(hint) is not typing.Union and hint is not Any)
    return fields


def _check_json_types(doc: _Document, value: Any, hint: Any, path: str) -> None:
    """Check the raw JSON against the types of gltflib's model fields, so that a wrong type is
    reported with its JSON path instead of as whatever the model decoder raises."""
    if value is None or hint is Any:
        return
    origin = typing.get_origin(hint)
    if origin is typing.Union:
        options = [h for h in typing.get_args(hint) if h is not type(None)]
        _check_json_types(doc, value, options[0], path)
        return
    where = path or "top level"
    if origin is list:
        if not isinstance(value, list):
            raise doc.error(f"expected an array, got {_short(value)}", where)
        (item,) = typing.get_args(hint)
        for i, element in enumerate(value):
            if element is None:
                raise doc.error("null is not allowed in this array", f"{path}[{i}]")
            _check_json_types(doc, element, item, f"{path}[{i}]")
    elif dataclasses.is_dataclass(hint):
        if not isinstance(value, dict):
            raise doc.error(f"expected an object, got {_short(value)}", where)
        for name, (field_hint, required) in _field_types(hint).items():
            if value.get(name) is not None:
                _check_json_types(doc, value[name], field_hint, f"{path}.{name}" if path else name)
            elif required:
                raise doc.error(f"the required property '{name}' is missing", where)
    elif hint is int:
        if not _is_int(value):
            raise doc.error(f"expected an integer, got {_short(value)}", where)
    elif hint is float:
        if not _is_number(value):
            raise doc.error(f"expected a number, got {_short(value)}", where)
    elif hint is str:
        if not isinstance(value, str):
            raise doc.error(f"expected a string, got {_short(value)}", where)
    elif hint is bool:
        if not isinstance(value, bool):
            raise doc.error(f"expected true or false, got {_short(value)}", where)


def _fill_sparse_offsets(raw: dict) -> None:
    """gltflib types the optional sparse ``byteOffset`` as required and its decoder warns about
    every file that omits it; fill in the specification's default of 0."""
    for accessor in raw.get("accessors") or []:
        sparse = accessor.get("sparse") if isinstance(accessor, dict) else None
        if isinstance(sparse, dict):
            for part in ("indices", "values"):
                if isinstance(sparse.get(part), dict):
                    sparse[part].setdefault("byteOffset", 0)


def _short(value: Any) -> str:
    text = json.dumps(value) if isinstance(value, (dict, list, str, int, float, bool)) else repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _triangles(corners: np.ndarray, mode: int) -> np.ndarray | None:
    n = len(corners)
    if mode == 4:
        return corners.reshape(-1, 3) if n % 3 == 0 else None
    if n < 3:
        return None
    k = np.arange(n - 2)
    if mode == 5:
        even = k % 2 == 0
        a = corners[k]
        b = np.where(even, corners[k + 1], corners[k + 2])
        c = np.where(even, corners[k + 2], corners[k + 1])
        return np.stack([a, b, c], axis=1)
    return np.stack([np.full(n - 2, corners[0]), corners[k + 1], corners[k + 2]], axis=1)


def _sample(channel: _Channel, time: float, doc: _Document) -> np.ndarray:
    times, values = channel.times, channel.values
    cubic = channel.interpolation == "CUBICSPLINE"
    keys = values[:, 1] if cubic else values
    if time <= times[0]:
        value = keys[0]
    elif time >= times[-1]:
        value = keys[-1]
    else:
        k = int(np.searchsorted(times, time, side="right")) - 1
        t0, t1 = float(times[k]), float(times[k + 1])
        span = t1 - t0
        s = (time - t0) / span
        if channel.interpolation == "STEP":
            value = keys[k]
        elif cubic:
            s2, s3 = s * s, s * s * s
            value = (
                (2 * s3 - 3 * s2 + 1) * values[k, 1]
                + (s3 - 2 * s2 + s) * span * values[k, 2]
                + (-2 * s3 + 3 * s2) * values[k + 1, 1]
                + (s3 - s2) * span * values[k + 1, 0]
            )
        elif channel.path == "rotation":
            norms = np.linalg.norm(np.stack([keys[k], keys[k + 1]]), axis=1)
            if not (norms > 1e-12).all():
                bad_key = k if norms[0] <= 1e-12 else k + 1
                raise doc.error(f"zero-length rotation quaternion at key {bad_key}", channel.where)
            value = kinematics.slerp(keys[k], keys[k + 1], s)
        else:
            value = (1 - s) * keys[k] + s * keys[k + 1]
    if channel.path == "rotation":
        norm = float(np.linalg.norm(value))
        if not norm > 1e-12:
            raise doc.error(f"the rotation at time {time} has zero length", channel.where)
        value = value / norm
    return np.asarray(value, dtype=np.float64)


def _check_times(doc: _Document, times: Any, duration: float, label: str, exact: int | None) -> tuple[float, ...]:
    try:
        values = tuple(float(t) for t in times)
    except (TypeError, ValueError) as exc:
        raise doc.error(f"times must be numbers, got {times!r}", label) from exc
    if exact is not None and len(values) != exact:
        raise doc.error(f"need exactly {exact} times, got {len(values)}", label)
    if not values:
        raise doc.error("need at least one time", label)
    for t in values:
        if not math.isfinite(t) or t < 0.0 or t > duration + _TIME_TOLERANCE:
            raise doc.error(f"time {t} s is outside the animation (0 to {duration:.6g} s)", label)
    return values


def _joint_parents(doc: _Document, skin: int, joints: list[int]) -> np.ndarray:
    """Each joint's nearest ancestor among the joints (its position in `joints`, -1 for none):
    one pass over the nodes, parents first (a deep chain of nodes costs its length, once)."""
    node_parents, order = doc.hierarchy()
    position = {node: j for j, node in enumerate(joints)}
    nearest = np.full(len(node_parents), -1, dtype=np.int64)  # per node: the nearest joint above it
    for n in order:
        p = int(node_parents[n])
        if p >= 0:
            nearest[n] = position.get(p, nearest[p])
    parents = np.asarray([nearest[node] for node in joints], dtype=np.int64)
    roots = [j for j in range(len(joints)) if parents[j] < 0]
    if len(roots) > 1:
        listed = ", ".join(f"{doc.node_name(joints[j])!r} (node {joints[j]})" for j in roots)
        problem = f"the joints form {len(roots)} separate trees with roots {listed}; a skeleton needs one root"
        raise doc.error(problem, f"skin {skin}")
    return parents


@guard
def read_scene_mesh(
    data: bytes, *, filename: str | None = None, base_dir: str | Path | None = None,
    max_vertices: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``(vertices, faces)`` of everything the default scene draws, as placed in the scene.

    The nodes of ``scene`` (else the first scene, else every root node) are walked depth first in
    the order listed; each node's mesh contributes its primitives in order, base POSITION
    transformed by the node's world matrix.  Skins and morph targets are not applied (the bind
    pose is drawn), as in trimesh.  ``meshes.read_mesh`` uses this for GLB and glTF.
    """
    doc = _Document(data, filename, base_dir, max_vertices)
    parents, _ = doc.hierarchy()
    drawn = _scene_nodes(doc, parents)
    meshes = [getattr(doc.items("nodes")[n], "mesh", None) for n in drawn]
    doc.check_vertex_total([doc.index(m, "meshes", f"{doc.node_label(n)} mesh") for n, m in zip(drawn, meshes)
                            if m is not None], "the scene")
    world = doc.world_matrices({})
    vertices, faces = [], []
    offset = 0
    for n in drawn:
        mesh = getattr(doc.items("nodes")[n], "mesh", None)
        if mesh is None:
            continue
        mesh_index, mesh_obj = doc.mesh(mesh, f"{doc.node_label(n)} mesh")
        for p in range(len(mesh_obj.primitives)):
            base, triangles = doc.primitive_geometry(mesh_index, p)
            vertices.append(kinematics.transform_points(world[n], base))
            faces.append(triangles + offset)
            offset += len(base)
    if not vertices:
        raise doc.error("the scene draws no mesh")
    return np.concatenate(vertices), np.concatenate(faces).astype(np.int64)


def _scene_nodes(doc: _Document, parents: np.ndarray) -> list[int]:
    scenes = doc.items("scenes")
    if scenes:
        chosen = doc.model.scene if doc.model.scene is not None else 0
        scene = doc.item("scenes", chosen, "scene")
        roots = getattr(scene, "nodes", None) or []
        if not isinstance(roots, list):
            raise doc.error("nodes is not an array", f"scene {chosen}")
        roots = [doc.index(r, "nodes", f"scene {chosen} nodes") for r in roots]
    else:
        roots = [n for n in range(len(parents)) if parents[n] < 0]
    order: list[int] = []
    seen: set[int] = set()
    stack = list(reversed(roots))
    while stack:
        n = stack.pop()
        if n in seen:
            continue
        seen.add(n)
        order.append(n)
        stack.extend(reversed(getattr(doc.items("nodes")[n], "children", None) or []))
    return order


@guard
def read_morph_targets(
    data: bytes,
    *,
    filename: str | None = None,
    target: str | int = 1,
    mesh: int | str | None = None,
    base_dir: str | Path | None = None,
    max_vertices: int | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[str]]:
    """``(faces, pose0, pose1, target_names)`` for morph target ``target`` of mesh ``mesh``.

    ``mesh`` is a 0-based index, a mesh name or a string of digits; None: the first mesh that
    has morph targets.

    ``pose0`` is the base POSITION of the mesh's primitives (concatenated in order, in mesh
    coordinates), ``pose1`` is ``pose0`` plus the target's POSITION displacement.  ``target`` is a
    0-based index into the targets or a name; names come from ``mesh.extras.targetNames`` (the
    common exporter convention), else from the name of the first primitive's target POSITION
    accessor, else ``"target<i>"``.  A name matches exactly, else case-insensitively if that is
    unique; a string of digits that is not a name is an index.
    """
    doc = _Document(data, filename, base_dir, max_vertices)
    if not doc.items("meshes"):
        raise doc.error("has no meshes", "mesh")
    mesh_index, mesh_obj = doc.mesh(_choose_mesh(doc, mesh))
    label = doc.mesh_label(mesh_index)
    doc.check_vertex_total([mesh_index], label)
    primitives = mesh_obj.primitives
    target_lists = [getattr(p, "targets", None) or [] for p in primitives]
    counts = {len(t) if isinstance(t, list) else -1 for t in target_lists}
    if counts == {0}:
        raise doc.error("has no morph targets", label)
    if len(counts) != 1 or -1 in counts:
        per_primitive = [len(t) for t in target_lists]
        raise doc.error(f"its primitives have different numbers of morph targets: {per_primitive}", label)
    count = counts.pop()
    names = _target_names(doc, mesh_obj, target_lists[0], count)
    chosen = _choose_target(doc, target, names, label)

    faces, pose0, pose1 = [], [], []
    offset = 0
    any_position = False
    for p, targets in enumerate(target_lists):
        vertices, triangles = doc.primitive_geometry(mesh_index, p)
        displacement_index = getattr(targets[chosen], "POSITION", None)
        if displacement_index is None:
            displacement = np.zeros_like(vertices)
        else:
            any_position = True
            here = f"{label} primitive {p} target {chosen} POSITION"
            displacement = doc.positions(displacement_index, here)
            if len(displacement) != len(vertices):
                raise doc.error(f"{len(displacement)} displacements for {len(vertices)} vertices", here)
        faces.append(triangles + offset)
        pose0.append(vertices)
        pose1.append(vertices + displacement)
        offset += len(vertices)
    if not any_position:
        raise doc.error(f"morph target {chosen} ({names[chosen]!r}) has no POSITION displacement", label)
    all_faces = np.concatenate(faces).astype(np.int64)
    if len(all_faces) == 0:
        raise doc.error("has no triangles", label)
    return all_faces, np.concatenate(pose0), np.concatenate(pose1), names


def _has_targets(mesh_obj: Any) -> bool:
    primitives = getattr(mesh_obj, "primitives", None)
    return isinstance(primitives, list) and any(isinstance(getattr(p, "targets", None), list) and p.targets
                                                for p in primitives)


def _choose_mesh(doc: _Document, mesh: Any) -> int:
    """The index of the mesh asked for: an index, a name, a string of digits; None: the first
    mesh with morph targets (mesh 0 when none has any, which then says so)."""
    meshes = doc.items("meshes")
    if mesh is None:
        return next((i for i, m in enumerate(meshes) if _has_targets(m)), 0)
    if isinstance(mesh, str):
        names = [getattr(m, "name", None) for m in meshes]
        if mesh in names:
            return names.index(mesh)
        if mesh.strip().isdigit():
            mesh = int(mesh)
        else:
            listed = ", ".join(f"{i}: {n!r}" for i, n in enumerate(names[:20]))
            raise doc.error(f"no mesh named {mesh[:80]!r}; the meshes are {listed}", "mesh")
    return doc.index(mesh, "meshes", "mesh")


def _target_names(doc: _Document, mesh_obj: Any, first_targets: list, count: int) -> list[str]:
    extras = getattr(mesh_obj, "extras", None)
    listed = extras.get("targetNames") if isinstance(extras, dict) else None
    if not (isinstance(listed, list) and len(listed) == count and all(isinstance(n, str) for n in listed)):
        listed = None
    names = []
    for i in range(count):
        name = listed[i] if listed else None
        if name is None:
            accessor = getattr(first_targets[i], "POSITION", None)
            accessors = doc.items("accessors")
            if _is_int(accessor) and 0 <= accessor < len(accessors):
                candidate = getattr(accessors[accessor], "name", None)
                name = candidate if isinstance(candidate, str) and candidate else None
        names.append(name if name is not None else f"target{i}")
    return names


def _choose_target(doc: _Document, target: Any, names: list[str], label: str) -> int:
    listed = ", ".join(f"{i}: {n!r}" for i, n in enumerate(names))
    if isinstance(target, str):
        if target in names:
            return names.index(target)
        folded = [i for i, n in enumerate(names) if n.casefold() == target.casefold()]
        if len(folded) == 1:
            return folded[0]
        if target.strip().isdigit():
            target = int(target)
        else:
            raise doc.error(f"no morph target named {target!r}; the targets are {listed}", label)
    if not _is_int(target) or not 0 <= target < len(names):
        raise doc.error(f"no morph target {target!r}; the targets are {listed}", label)
    return int(target)


@guard
def read_skin_poses(
    data: bytes,
    *,
    filename: str | None = None,
    times: tuple[float, float],
    animation: int | str = 0,
    skin: int = 0,
    base_dir: str | Path | None = None,
    max_joints: int | None = None,
) -> SkinPoses:
    """The joints of ``skin`` at the two ``times`` (seconds) of ``animation`` (index or name);
    a skin of more than ``max_joints`` joints is refused before the nodes are walked."""
    doc = _Document(data, filename, base_dir)
    skin_index, joints = doc.skin(skin)
    if max_joints is not None and len(joints) > max_joints:
        raise LimitExceededError(f"skin {skin_index} has {len(joints):,} joints, the limit is {max_joints:,} "
                                 "(max_joints)")
    parents = _joint_parents(doc, skin_index, joints)
    anim, label = doc.animation(animation)
    checked = _check_times(doc, times, doc.duration(anim, label), label, exact=2)
    channels = doc.channels(anim, label)
    positions = np.empty((len(checked), len(joints), 3))
    rotations = np.empty((len(checked), len(joints), 4))
    for k, t in enumerate(checked):
        world = doc.world_matrices(doc.animated_values(channels, t))[joints]
        positions[k] = world[:, :3, 3]
        rotations[k] = kinematics.polar_rotations(world[:, :3, :3])
    for array in (parents, positions, rotations):
        array.setflags(write=False)
    return SkinPoses([doc.node_name(n) for n in joints], parents, positions, rotations, checked)


@guard
def skin_mesh(
    data: bytes,
    *,
    filename: str | None = None,
    times: Sequence[float],
    animation: int | str = 0,
    skin: int = 0,
    mesh: int | None = None,
    base_dir: str | Path | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``(faces, poses)``: the mesh drawn with ``skin``, linear-blend skinned at each time.

    ``poses`` is ``(len(times), n, 3)``.  Per the glTF specification the skinned mesh node's own
    transform is ignored: vertices are placed by the joints' world matrices times the inverse
    bind matrices, weighted by every ``JOINTS_n``/``WEIGHTS_n`` set (weights normalised to sum
    1).  ``mesh`` picks the mesh when several nodes use the skin.  Morph targets of the mesh
    are not applied.
    """
    doc = _Document(data, filename, base_dir)
    skin_index, joints = doc.skin(skin)
    mesh_index = _skinned_mesh(doc, skin_index, mesh)
    anim, label = doc.animation(animation)
    checked = _check_times(doc, times, doc.duration(anim, label), label, exact=None)
    channels = doc.channels(anim, label)
    inverse_bind = doc.inverse_bind_matrices(skin_index, len(joints))

    vertices, faces, influences, weights = [], [], [], []
    offset = 0
    for p in range(len(doc.items("meshes")[mesh_index].primitives)):
        base, triangles = doc.primitive_geometry(mesh_index, p)
        joint_ids, joint_weights = _influences(doc, mesh_index, p, len(base), len(joints))
        vertices.append(base)
        faces.append(triangles + offset)
        influences.append(joint_ids)
        weights.append(joint_weights)
        offset += len(base)
    width = max(w.shape[1] for w in weights)
    influences = [np.pad(a, ((0, 0), (0, width - a.shape[1]))) for a in influences]
    weights = [np.pad(a, ((0, 0), (0, width - a.shape[1]))) for a in weights]
    base = np.concatenate(vertices)
    joint_ids = np.concatenate(influences)
    joint_weights = np.concatenate(weights)

    poses = np.empty((len(checked), len(base), 3))
    for k, t in enumerate(checked):
        world = doc.world_matrices(doc.animated_values(channels, t))
        poses[k] = kinematics.skin_vertices(base, joint_ids, joint_weights, world[joints], inverse_bind)
    all_faces = np.concatenate(faces).astype(np.int64)
    if len(all_faces) == 0:
        raise doc.error("has no triangles", doc.mesh_label(mesh_index))
    return all_faces, poses


def _skinned_mesh(doc: _Document, skin: int, mesh: int | None) -> int:
    users = [
        (n, doc.index(node.mesh, "meshes", f"{doc.node_label(n)} mesh"))
        for n, node in enumerate(doc.items("nodes"))
        if getattr(node, "skin", None) == skin and getattr(node, "mesh", None) is not None
    ]
    if mesh is not None:
        mesh_index, _ = doc.mesh(mesh)
        if not any(m == mesh_index for _, m in users):
            raise doc.error(f"no node draws this mesh with skin {skin}", doc.mesh_label(mesh_index))
        return mesh_index
    meshes = sorted({m for _, m in users})
    if not meshes:
        raise doc.error("no node draws a mesh with this skin", f"skin {skin}")
    if len(meshes) > 1:
        raise doc.error(f"several meshes use this skin ({meshes}); choose one with mesh=", f"skin {skin}")
    mesh_index, _ = doc.mesh(meshes[0])
    return mesh_index


def _influences(doc: _Document, mesh: int, p: int, count: int, joint_count: int) -> tuple[np.ndarray, np.ndarray]:
    here = f"{doc.mesh_label(mesh)} primitive {p}"
    attributes = doc.raw_attributes(mesh, p)
    sets = 0
    while f"JOINTS_{sets}" in attributes or f"WEIGHTS_{sets}" in attributes:
        sets += 1
    if sets == 0:
        raise doc.error("has no JOINTS_0/WEIGHTS_0 attributes, so it is not skinned", here)
    ids, weights = [], []
    for s in range(sets):
        if f"JOINTS_{s}" not in attributes or f"WEIGHTS_{s}" not in attributes:
            raise doc.error(f"JOINTS_{s} and WEIGHTS_{s} must come together", here)
        j = doc.typed_accessor(
            attributes[f"JOINTS_{s}"], f"{here} JOINTS_{s}", types=("VEC4",), floats=False, integers=(5121, 5123)
        )
        w = doc.typed_accessor(attributes[f"WEIGHTS_{s}"], f"{here} WEIGHTS_{s}", types=("VEC4",), floats=True)
        if len(j) != count or len(w) != count:
            raise doc.error(f"JOINTS_{s}/WEIGHTS_{s} have {len(j)}/{len(w)} entries for {count} vertices", here)
        ids.append(j)
        weights.append(w)
    ids_all, weights_all = np.hstack(ids), np.hstack(weights)
    used = weights_all != 0
    bad = np.flatnonzero(((ids_all >= joint_count) & used).any(axis=1))
    if len(bad):
        joint = int(ids_all[bad[0]].max())
        raise doc.error(f"vertex {bad[0]} uses joint {joint} but the skin has {joint_count} joints", here)
    bad = np.flatnonzero((weights_all < 0).any(axis=1))
    if len(bad):
        raise doc.error(f"vertex {bad[0]} has negative skin weights {weights_all[bad[0]].tolist()}", here)
    totals = weights_all.sum(axis=1)
    bad = np.flatnonzero(totals <= 0)
    if len(bad):
        raise doc.error(f"vertex {bad[0]} has all skin weights zero", here)
    ids_all = np.where(used, ids_all, 0)
    return ids_all, weights_all / totals[:, None]


@guard
def animation_info(
    data: bytes, *, filename: str | None = None, base_dir: str | Path | None = None
) -> list[dict[str, Any]]:
    """One dict per animation: ``index``, ``name`` (``None`` if unnamed), ``duration`` (the
    largest key time, seconds) and ``channel_count``."""
    doc = _Document(data, filename, base_dir)
    info = []
    for i, anim in enumerate(doc.items("animations")):
        _, label = doc.animation(i)
        channels = getattr(anim, "channels", None)
        name = getattr(anim, "name", None)
        info.append(
            {
                "index": i,
                "name": name if isinstance(name, str) else None,
                "duration": doc.duration(i, label),
                "channel_count": len(channels) if isinstance(channels, list) else 0,
            }
        )
    return info


# -- the input document, for writing it back with the morph added ---------------------------

_IMAGE_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".webp": "image/webp",
                ".ktx2": "image/ktx2"}


@dataclass(frozen=True, eq=False)
class SourceDocument:
    """An input glTF as `shapespace.io.gltf_roundtrip` writes it back: its JSON (``raw``, never
    changed here), the bytes of every buffer a bufferView uses, and the external images beside a
    .gltf (index -> (bytes, media type), read only when ``base_dir`` was given).

    ``kind`` is ``"skin"`` (``skin``, its ``joints`` as node indices, in the order of the
    spec's joints) or ``"mesh"`` (``mesh``, the vertex count of each of its primitives in the
    order the spec concatenates them, each primitive's NORMAL and TANGENT as float arrays or
    None, and the outputs of the existing weights samplers on nodes of the mesh as
    ``(animation, sampler) -> (rows, targets)`` float arrays). ``size`` is the bytes read.
    """

    raw: dict
    buffers: dict[int, bytes]
    images: dict[int, tuple[bytes, str]]
    kind: str
    size: int
    filename: str | None = None
    skin: int | None = None
    joints: tuple[int, ...] = ()
    mesh: int | None = None
    vertex_counts: tuple[int, ...] = ()
    normals: tuple[np.ndarray | None, ...] = ()
    tangents: tuple[np.ndarray | None, ...] = ()
    weight_outputs: dict[tuple[int, int], np.ndarray] = dataclasses.field(default_factory=dict)


class _FirstMorphed:
    def __repr__(self) -> str:
        return "FIRST_MORPHED"


FIRST_MORPHED = _FirstMorphed()
"""`read_source`'s ``mesh`` for the mesh `read_morph_targets` takes when given none (its ``mesh=None``)."""


@guard
def read_source(
    data: bytes,
    *,
    filename: str | None = None,
    skin: int | None = None,
    mesh: int | str | _FirstMorphed | None = None,
    base_dir: str | Path | None = None,
) -> SourceDocument:
    """The document of an upload whose skin ``skin`` or mesh ``mesh`` (give one) is morphed, with
    what writing it back needs (see `SourceDocument`); the same checks as the pose readers.

    ``mesh`` is chosen as `read_morph_targets` chooses it: a 0-based index, a name or a string of
    digits, or `FIRST_MORPHED` for the first mesh that has morph targets (its ``mesh=None``), so the
    morph is written into the mesh its poses came from."""
    import copy

    doc = _Document(data, filename, base_dir)
    views = doc.items("bufferViews")
    buffers: dict[int, bytes] = {}
    for v, view in enumerate(views):
        b = doc.index(getattr(view, "buffer", None), "buffers", f"bufferView {v}")
        if b not in buffers:
            buffers[b] = bytes(doc.buffer(b, f"bufferView {v}"))
    images: dict[int, tuple[bytes, str]] = {}
    size = len(data)
    for i, image in enumerate(doc.raw.get("images") or []):
        uri = image.get("uri") if isinstance(image, dict) else None
        if isinstance(uri, str) and not uri.startswith("data:") and (doc.base_dir is not None or
                                                                     doc.resources is not None):
            content = doc._external(uri, f"image {i}")
            mime = image.get("mimeType") or _IMAGE_TYPES.get(Path(unquote(uri)).suffix.lower())
            if mime is None:
                raise doc.error(f"cannot tell the media type of {uri[:100]!r}", f"image {i}")
            images[i] = (content, mime)
            size += len(content)
    raw = copy.deepcopy(doc.raw)
    if skin is not None:
        skin_index, joints = doc.skin(skin)
        return SourceDocument(raw, buffers, images, "skin", size, filename, skin=skin_index, joints=tuple(joints))
    if mesh is None:
        raise ValueError("give skin or mesh")
    mesh_index, mesh_obj = doc.mesh(_choose_mesh(doc, None if mesh is FIRST_MORPHED else mesh))
    counts, normals, tangents = [], [], []
    for p in range(len(mesh_obj.primitives)):
        vertices, _ = doc.primitive_geometry(mesh_index, p)
        attributes = doc.raw_attributes(mesh_index, p)
        here = f"{doc.mesh_label(mesh_index)} primitive {p}"
        counts.append(len(vertices))
        normals.append(None if "NORMAL" not in attributes else
                       doc.typed_accessor(attributes["NORMAL"], f"{here} NORMAL", types=("VEC3",), floats=True))
        tangents.append(None if "TANGENT" not in attributes else
                        doc.typed_accessor(attributes["TANGENT"], f"{here} TANGENT", types=("VEC4",), floats=True))
    drawing = {n for n, node in enumerate(doc.items("nodes")) if getattr(node, "mesh", None) == mesh_index}
    outputs: dict[tuple[int, int], np.ndarray] = {}
    for a, animation in enumerate(doc.items("animations")):
        for c, channel in enumerate(getattr(animation, "channels", None) or []):
            target = getattr(channel, "target", None)
            if getattr(target, "path", None) != "weights" or getattr(target, "node", None) not in drawing:
                continue
            sampler = doc.sampler_times(a, channel.sampler, f"animation {a} channel {c}")[0]
            outputs[(a, channel.sampler)] = np.array(doc.typed_accessor(
                sampler.output, f"animation {a} sampler {channel.sampler} output", types=("SCALAR",), floats=True))
    return SourceDocument(raw, buffers, images, "mesh", size, filename, mesh=mesh_index, vertex_counts=tuple(counts),
                          normals=tuple(normals), tangents=tuple(tangents), weight_outputs=outputs)
