"""glTF files for the tests, independently of `shapespace.io`: reading the GLBs and .gltf files the
tests write or read (the container's chunks, buffers and accessors, by the glTF 2.0 specification's
layout: a 12-byte header, then JSON and BIN chunks, each an 8-byte length and type before its
bytes) and building small ones in memory (`Builder`)."""

from __future__ import annotations

import base64
import copy
import json
import struct
from pathlib import Path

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


def split_gltf(data: bytes, base: Path | None = None) -> tuple[dict, list[bytes]]:
    """JSON and buffers of a GLB or glTF file (GLB chunk, data: URI or file next to it)."""
    if data[:4] == b"glTF":
        json_length = struct.unpack_from("<I", data, 12)[0]
        doc = json.loads(data[20 : 20 + json_length])
        bin_start = 20 + json_length
        bin_chunk = data[bin_start + 8 : bin_start + 8 + struct.unpack_from("<I", data, bin_start)[0]]
    else:
        doc, bin_chunk = json.loads(data), None
    buffers = []
    for buffer in doc["buffers"]:
        uri = buffer.get("uri")
        if uri is None:
            buffers.append(bin_chunk)
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            buffers.append((base / uri).read_bytes())
    return doc, buffers


def plain_accessor(doc: dict, buffers: list[bytes], index: int) -> np.ndarray:
    """A float or unsigned accessor without sparse storage or normalization, as (count, n)."""
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    dtype = np.dtype({5126: "<f4", 5121: "<u1", 5123: "<u2", 5125: "<u4"}[acc["componentType"]])
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}[acc["type"]]
    stride = view.get("byteStride") or width * dtype.itemsize
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    rows = [
        np.frombuffer(buffers[view["buffer"]], dtype, width, start + i * stride) for i in range(acc["count"])
    ]
    return np.array(rows, dtype=np.float64)


class Builder:
    """Accumulates one binary buffer and the JSON that describes it."""

    def __init__(self) -> None:
        self.blob = bytearray()
        self.doc: dict = {"asset": {"version": "2.0"}, "buffers": [], "bufferViews": [], "accessors": []}

    def view(self, raw: bytes, stride: int | None = None) -> int:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        entry = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(raw)}
        if stride:
            entry["byteStride"] = stride
        self.blob.extend(raw)
        self.doc["bufferViews"].append(entry)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values, component: int, kind: str, *, normalized=False, view=True, **extra) -> int:
        dtype = {5120: "<i1", 5121: "<u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}[component]
        array = np.asarray(values, dtype=dtype)
        count = len(array)
        entry = {"componentType": component, "count": count, "type": kind, **extra}
        if view:
            entry["bufferView"] = self.view(array.tobytes())
        if normalized:
            entry["normalized"] = True
        self.doc["accessors"].append(entry)
        return len(self.doc["accessors"]) - 1

    def floats(self, values, kind: str) -> int:
        return self.accessor(values, 5126, kind)

    def gltf(self) -> bytes:
        doc = copy.deepcopy(self.doc)
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.blob)).decode()
        doc["buffers"] = [{"uri": uri, "byteLength": len(self.blob)}]
        return json.dumps(doc).encode()

    def glb(self) -> bytes:
        doc = copy.deepcopy(self.doc)
        doc["buffers"] = [{"byteLength": len(self.blob)}]
        text = json.dumps(doc).encode()
        text += b" " * (-len(text) % 4)
        blob = bytes(self.blob) + b"\0" * (-len(self.blob) % 4)
        body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
        return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def glb_from(doc: dict, bin_chunk: bytes | None) -> bytes:
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if bin_chunk is not None:
        blob = bin_chunk + b"\0" * (-len(bin_chunk) % 4)
        body += struct.pack("<II", len(blob), 0x004E4942) + blob
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


TRIANGLE = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype="<f4")
QUAD = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype="<f4")
# (name, positions, triangles, {target name: displacement})
MESHES = [
    ("plain", TRIANGLE, [[0, 1, 2]], {}),
    ("second", TRIANGLE, [[0, 1, 2]], {"up": [[0, 0, 0], [0, 0, 0], [0, 0, 1]]}),
    ("third", QUAD, [[0, 1, 2], [0, 2, 3]], {"slide": [[0, 0, 0], [0.5, 0, 0], [0.5, 0, 0], [0, 0, 0]],
                                              "fold": [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, -1, 1]]}),
]


def multi_mesh_glb() -> bytes:
    """A GLB of `MESHES` (mesh 0 "plain" without morph targets, mesh 1 "second" with one, mesh 2
    "third" with two), node i drawing mesh i, all in the scene."""
    blob = bytearray()
    views, accessors = [], []

    def add(values: np.ndarray, type_: str, component: int, target: int | None) -> int:
        blob.extend(b"\x00" * (-len(blob) % 4))
        view = {"buffer": 0, "byteOffset": len(blob), "byteLength": values.nbytes}
        if target is not None:
            view["target"] = target
        blob.extend(values.tobytes())
        views.append(view)
        rows = values.reshape(len(values), -1)
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": len(rows), "type": type_}
        if component == 5126:
            accessor.update(min=rows.min(axis=0).tolist(), max=rows.max(axis=0).tolist())
        accessors.append(accessor)
        return len(accessors) - 1

    meshes = []
    for name, positions, triangles, targets in MESHES:
        primitive = {"attributes": {"POSITION": add(positions, "VEC3", 5126, 34962)},
                     "indices": add(np.array(triangles, dtype="<u2").reshape(-1), "SCALAR", 5123, 34963)}
        mesh = {"name": name, "primitives": [primitive]}
        if targets:
            primitive["targets"] = [{"POSITION": add(np.array(d, dtype="<f4"), "VEC3", 5126, 34962)}
                                    for d in targets.values()]
            mesh["weights"] = [0.0] * len(targets)
            mesh["extras"] = {"targetNames": list(targets)}
        meshes.append(mesh)
    blob.extend(b"\x00" * (-len(blob) % 4))
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1, 2]}],
           "nodes": [{"name": f"node_{name}", "mesh": i, "translation": [2.0 * i, 0, 0]}
                     for i, (name, *_) in enumerate(MESHES)],
           "meshes": meshes, "accessors": accessors, "bufferViews": views, "buffers": [{"byteLength": len(blob)}]}
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    return b"".join([b"glTF", struct.pack("<II", 2, 12 + 8 + len(text) + 8 + len(blob)),
                     struct.pack("<I", len(text)), b"JSON", text, struct.pack("<I", len(blob)), b"BIN\x00",
                     bytes(blob)])
