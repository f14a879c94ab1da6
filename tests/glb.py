"""Reading the GLBs the tests write, independently of `shapespace.io`: the container's two chunks
and float32 accessors, by the glTF 2.0 specification's layout (a 12-byte header, then JSON and
BIN chunks, each an 8-byte length and type before its bytes)."""

from __future__ import annotations

import json
import struct

import numpy as np

WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def glb_parts(data: bytes) -> tuple[dict, bytes]:
    """The JSON document and the BIN chunk's bytes of a GLB."""
    assert data[:4] == b"glTF", data[:4]
    (length,) = struct.unpack_from("<I", data, 12)
    return json.loads(data[20:20 + length]), data[28 + length:]


def glb_json(data: bytes) -> dict:
    """The JSON document of a GLB."""
    return glb_parts(data)[0]


def accessor(doc: dict, blob: bytes, index: int) -> np.ndarray:
    """A tightly packed float32 accessor (count, width) of a GLB's BIN chunk."""
    acc = doc["accessors"][index]
    assert acc["componentType"] == 5126  # float32
    width = WIDTHS[acc["type"]]
    view = doc["bufferViews"][acc["bufferView"]]
    assert view.get("byteStride") in (None, 4 * width)
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    return np.frombuffer(blob, dtype="<f4", count=acc["count"] * width, offset=start).reshape(acc["count"], width)
