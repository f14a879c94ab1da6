"""The container of a glTF upload: the GLB chunks or the .gltf JSON, its buffers and bufferViews,
and the limits on what the file may ask for.

The GLB container and the buffers are handled here and gltflib's model classes decode the JSON
(`shapespace.io.gltf.model`), because ``GLTF.read_glb`` only warns about truncated chunks and
``GLTF``'s resource loader decodes every image data URI and rejects valid ones it cannot parse.
A buffer is the GLB binary chunk, a ``data:`` URI, or an external file
(`shapespace.io.gltf.resources`).  Every index into a collection, byte range and length is
checked before use, and at most `MAX_NODES` nodes are decoded.
"""

from __future__ import annotations

import base64
import binascii
import json
import re
import struct
from collections.abc import Mapping
from pathlib import Path
from typing import Any
from urllib.parse import unquote_to_bytes

import numpy as np
import orjson

from ...errors import LimitExceededError
from ..errors import FileFormatError
from .model import decode_model, is_int, is_number
from .resources import ExternalFiles

_GLB_MAGIC = b"glTF"
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942
# Required extensions that store vertex data outside the accessors read here.
_COMPRESSION_EXTENSIONS = {"KHR_draco_mesh_compression", "EXT_meshopt_compression"}
MAX_NODES = 12_000
"""Most nodes a glTF upload may have: a skin of max_joints (10,000) joints fits; gltflib decodes about
1,000 nodes a second, so this also bounds the CPU time of a forged node list."""


class Container:
    """One upload, parsed: its JSON as sent (``raw``), gltflib's model of it (``model``), and
    checked access to its collections, buffers and bufferViews.

    ``filename`` names the file in every error; ``base_dir`` is where relative URIs are read
    from (`ExternalFiles`).  A file that is not glTF 2.0, has more than `MAX_NODES` nodes or
    needs a mesh compression extension is refused here, before any buffer is read.
    """

    def __init__(self, data: bytes, filename: str | None, base_dir: str | Path | Mapping[str, bytes] | None):
        self.filename = filename
        self.external = ExternalFiles(base_dir, self.error)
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
        self.model = decode_model(self.raw, self.error)
        version = getattr(self.model.asset, "version", None) if self.model.asset is not None else None
        if not isinstance(version, str) or not version.startswith("2."):
            raise self.error(f"not a glTF 2.0 file (asset.version is {version!r})")
        compressed = sorted(set(self.model.extensionsRequired or []) & _COMPRESSION_EXTENSIONS)
        if compressed:
            raise self.error(f"the geometry is compressed with {', '.join(compressed)}, which is not supported")
        self._buffers: dict[int, memoryview] = {}
        self.size = len(data)
        """the bytes of the file and of each distinct external file its buffers read"""
        self._external: set[int] = set()

    def error(self, problem: str, where: str | None = None) -> FileFormatError:
        """The `FileFormatError` for ``problem`` in this file, at ``where`` (``accessor 7``, ...)."""
        return FileFormatError(problem, filename=self.filename, where=where)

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
        self._check_unicode(raw)
        return raw

    def _check_unicode(self, raw: dict) -> None:
        """A string escaped as a lone surrogate (``"\\ud800"``) is not Unicode text: refused, as a JSON
        body with one is, before any name reaches an output (which must be UTF-8)."""
        try:
            orjson.dumps(raw)  # fast; refuses surrogates, and also integers over 64 bits and deep nesting
        except TypeError:
            try:
                json.dumps(raw, ensure_ascii=False).encode("utf-8")
            except UnicodeEncodeError as exc:
                raise self.error("a string in the JSON is not Unicode text: it has a lone surrogate escape "
                                 f"(\\u{ord(exc.object[exc.start]):04x})") from None

    # -- checked access to the collections -------------------------------------------------

    def items(self, collection: str) -> list:
        """The model's objects of a top-level collection (``"nodes"``, ...); none if it is absent."""
        value = getattr(self.model, collection, None)
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.error(f"'{collection}' is not an array")
        return value

    def index(self, value: Any, collection: str, where: str) -> int:
        """``value`` as an index into ``collection``, which ``where`` refers to, checked."""
        count = len(self.items(collection))
        if not is_int(value) or not 0 <= value < count:
            raise self.error(f"refers to {collection}[{value!r}] but the file has {count} {collection}", where)
        return int(value)

    def item(self, collection: str, value: Any, where: str) -> Any:
        """The object ``collection[value]``, which ``where`` refers to; it must not be null."""
        i = self.index(value, collection, where)
        obj = self.items(collection)[i]
        if obj is None:
            raise self.error(f"{collection}[{i}] is null", where)
        return obj

    def number_list(self, value: Any, length: int, where: str) -> np.ndarray:
        """A JSON array of ``length`` finite numbers as a float64 ``(length,)`` array."""
        if not isinstance(value, list) or len(value) != length or not all(is_number(v) for v in value):
            raise self.error(f"expected {length} numbers, got {str(value)[:80]}", where)
        array = np.asarray(value, dtype=np.float64)
        if not np.isfinite(array).all():
            raise self.error(f"non-finite number in {value}", where)
        return array

    # -- buffers and bufferViews -----------------------------------------------------------

    def buffer(self, index: Any, where: str) -> memoryview:
        """The ``byteLength`` bytes of buffer ``index`` (read once, then kept)."""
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
            content = self.external.read(uri, here)
            if id(content) not in self._external:
                self._external.add(id(content))
                self.size += len(content)
        length = getattr(buf, "byteLength", None)
        if not is_int(length) or length < 1:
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

    def buffer_view(self, index: Any, where: str) -> tuple[memoryview, int | None]:
        """The bytes of bufferView ``index`` and its ``byteStride`` (None when it has none)."""
        i = self.index(index, "bufferViews", where)
        view = self.items("bufferViews")[i]
        here = f"bufferView {i}"
        data = self.buffer(getattr(view, "buffer", None), here)
        offset = view.byteOffset if view.byteOffset is not None else 0
        length = view.byteLength
        stride = view.byteStride
        if not is_int(offset) or offset < 0:
            raise self.error(f"bad byteOffset {offset!r}", here)
        if not is_int(length) or length < 1:
            raise self.error(f"bad byteLength {length!r}", here)
        if stride is not None and (not is_int(stride) or not 4 <= stride <= 252 or stride % 4):
            raise self.error(f"byteStride must be a multiple of 4 in 4..252, got {stride!r}", here)
        if offset + length > len(data):
            raise self.error(
                f"bytes {offset}..{offset + length} lie beyond the end of its buffer ({len(data)} bytes)", here
            )
        return data[offset : offset + length], stride
