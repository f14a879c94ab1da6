"""Hardening, second pass: glTF uploads whose output or memory would amplify their size.

Each hostile input is small and amplifies in proportion to a count in it (bufferViews over one
chunk, buffers naming one resource, animations sharing one weights sampler). The checks are
properties, not figures of the code under test: the document written is within a small multiple
of what it must hold (the input's bytes once, the morph's frames); the job's estimate is never
below what the writer wrote (a limit just under the written size refuses the job before any
frame); the reading and writing allocate (tracemalloc's peak) within a small multiple of that.
"""

from __future__ import annotations

import json
import struct
import tracemalloc

import numpy as np
import pytest

from shapespace.errors import OutputTooLargeError
from shapespace.io.inputs import Upload, read_input
from shapespace.jobs import mesh_job
from shapespace.specs import Limits, Timing

BASE = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float32)
MOVE = np.array([[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, -1, 1]], dtype=np.float32)
INDEX = np.array([0, 1, 2, 0, 2, 3], dtype=np.uint16)
GEOMETRY = BASE.tobytes() + MOVE.tobytes() + INDEX.tobytes() + b"\0\0\0\0"  # 112 bytes, 4-aligned


def _glb(doc: dict, binary: bytes) -> bytes:
    binary += b"\0" * (-len(binary) % 4)
    text = json.dumps({**doc, "buffers": [{"byteLength": len(binary)}]}).encode()
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(binary), 0x004E4942) + binary
    return b"glTF" + struct.pack("<II", 2, 12 + len(chunks)) + chunks


def _quad(extra_views: list[dict] = (), buffer: int = 0) -> dict:
    """A quad mesh with one morph target, its geometry in the first 112 bytes of `buffer`."""
    return {"asset": {"version": "2.0"},
            "bufferViews": [{"buffer": buffer, "byteLength": 48}, {"buffer": buffer, "byteOffset": 48, "byteLength": 48},
                            {"buffer": buffer, "byteOffset": 96, "byteLength": 12}, *extra_views],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 0]},
                          {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3",
                           "min": [0, -1, 0], "max": [0, 0, 1]},
                          {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 2, "targets": [{"POSITION": 1}]}]}],
            "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}


@pytest.fixture(scope="module", autouse=True)
def warm():
    """One morph of the plain quad first: the kernels' first load allocates about 16 MB, once a process."""
    spec = read_input("mesh", {"model": Upload("model", "quad.glb", _glb(_quad(), GEOMETRY))},
                      {"target": "0", "align": False}, Limits())
    mesh_job(spec, Timing(frames=3), "glb").render()


def _written(model: Upload, frames: int, fmt: str = "glb") -> tuple[bytes, int, int]:
    """The document of the model's morph, the peak bytes allocated while reading and writing it, and
    the bytes of the upload (the model and its resources)."""
    tracemalloc.start()
    try:
        spec = read_input("mesh", {"model": model}, {"target": "0", "align": False}, Limits())
        out = mesh_job(spec, Timing(frames=frames), fmt).render()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    size = len(model.data) + sum(len(v) for v in (model.resources or {}).values())
    return out, peak, size


def _refused_just_under(model: Upload, out: bytes, frames: int, fmt: str = "glb") -> None:
    """The job's estimate covers what was written: a limit one byte under it refuses before any frame."""
    spec = read_input("mesh", {"model": model}, {"target": "0", "align": False}, Limits())
    with pytest.raises(OutputTooLargeError, match="max_document_bytes"):
        mesh_job(spec, Timing(frames=frames), fmt, Limits(max_document_bytes=len(out) - 1))


def test_bufferviews_sharing_one_chunk_are_copied_once():
    pad = np.random.default_rng(0).bytes(200_000)
    binary = GEOMETRY + pad
    views = [{"buffer": 0, "byteLength": len(binary)} for _ in range(100)]  # 100 views over the whole chunk
    model = Upload("model", "shared-views.glb", _glb(_quad(views), binary))
    out, peak, size = _written(model, 3)
    # before: every view copied, 100 x 200 KB = 20 MB
    assert len(out) < 2 * size, (len(out), size)
    assert pad in out  # the bytes are there, once
    assert peak < 10 * size, (peak, size)
    _refused_just_under(model, out, 3)


@pytest.mark.parametrize("fmt", ["glb", "gltf"])
def test_buffers_naming_one_resource_are_read_and_copied_once(fmt):
    resource = GEOMETRY + np.random.default_rng(1).bytes(300_000)
    doc = _quad([{"buffer": b, "byteLength": len(resource)} for b in range(1, 60)])
    doc["buffers"] = [{"byteLength": len(resource), "uri": "big.bin"} for _ in range(60)]
    model = Upload("model", "many-buffers.gltf", json.dumps(doc).encode(), resources={"big.bin": resource})
    out, peak, size = _written(model, 3, fmt)
    # before: the resource copied once per buffer when read (60 x 300 KB) and again when written
    bound = size if fmt == "glb" else size * 4 // 3
    assert len(out) < 2 * bound, (len(out), size)
    assert peak < 10 * bound, (peak, size)
    _refused_just_under(model, out, 3, fmt)


def test_weights_samplers_shared_by_animations_are_padded_once_and_counted():
    rows = 2_000
    keys = np.arange(rows, dtype=np.float32) / 30
    weights = np.zeros(rows, dtype=np.float32)
    binary = GEOMETRY + keys.tobytes() + weights.tobytes()
    doc = _quad([{"buffer": 0, "byteOffset": 112, "byteLength": 4 * rows},
                 {"buffer": 0, "byteOffset": 112 + 4 * rows, "byteLength": 4 * rows}])
    doc["accessors"] += [{"bufferView": 3, "componentType": 5126, "count": rows, "type": "SCALAR",
                          "min": [0], "max": [float(keys[-1])]},
                         {"bufferView": 4, "componentType": 5126, "count": rows, "type": "SCALAR"}]
    # 50 animations share one weights sampler's accessors: each was padded to rows x (1 + frames) floats
    doc["animations"] = [{"samplers": [{"input": 3, "output": 4}],
                          "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]} for _ in range(50)]
    model = Upload("model", "weights.glb", _glb(doc, binary))
    frames = 40
    out, peak, size = _written(model, frames)
    padded = 4 * rows * (1 + frames)  # the one padded output, in float32
    assert len(out) < 2 * (size + padded), (len(out), size, padded)  # before: 50 x padded = 16 MB
    assert peak < 10 * (size + padded), (peak, size, padded)
    _refused_just_under(model, out, frames)


def _skin_with_samplers(samplers: int, keys: int = 100_000, zero_filled: bool = False) -> bytes:
    """A chain of `samplers` + 1 joints whose animation moves each but the root by a sampler with an input
    accessor of its own over one shared view of `keys` key times (or, `zero_filled`, without a view)."""
    times = np.arange(keys, dtype=np.float32) / 30
    binary = times.tobytes() + np.zeros((keys, 3), dtype=np.float32).tobytes()
    view = {} if zero_filled else {"bufferView": 0}
    accessors = [{**view, "componentType": 5126, "count": keys, "type": "SCALAR", "min": [0],
                  "max": [0.0 if zero_filled else float(times[-1])]} for _ in range(samplers)]
    accessors.append({"bufferView": 1, "componentType": 5126, "count": keys, "type": "VEC3"})
    nodes = [{"name": f"j{j}", **({"children": [j + 1]} if j < samplers else {})} for j in range(samplers + 1)]
    doc = {"asset": {"version": "2.0"}, "nodes": nodes,
           "scenes": [{"nodes": [0]}], "skins": [{"joints": list(range(samplers + 1))}],
           "bufferViews": [{"buffer": 0, "byteLength": 4 * keys},
                           {"buffer": 0, "byteOffset": 4 * keys, "byteLength": 12 * keys}],
           "accessors": accessors,
           "animations": [{"samplers": [{"input": s, "output": samplers} for s in range(samplers)],
                           "channels": [{"sampler": s, "target": {"node": s + 1, "path": "translation"}}
                                        for s in range(samplers)]}]}
    return _glb(doc, binary)


@pytest.mark.parametrize("zero_filled", [False, True])
def test_many_accessors_over_the_same_bytes_decode_within_a_bound(zero_filled):
    model = Upload("model", "samplers.glb", _skin_with_samplers(100, zero_filled=zero_filled))
    tracemalloc.start()
    try:
        with pytest.raises(Exception) as refused:
            read_input("skeleton", {"model": model}, {"time0": "0", "time1": "1"}, Limits())
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    # before: each of the 100 accessors decoded the shared 400 KB of keys to 800 KB: 89 MB from 1.6 MB; and
    # the zero-filled ones 100 x 100,000 values (each under its own cap)
    zero_filled_cap = 8 * (1 << 22) + 4 * 100_000  # 4M values as float64, one accessor's float32 zeros
    assert peak < 24 * len(model.data) + (zero_filled_cap if zero_filled else 0), (peak, refused.value)
