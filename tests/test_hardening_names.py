"""Hardening, second pass: deep joint chains, names from files, and BVH answers our own BVH
reader reads back (against the session's real server, `server`, default settings).

Expected values come from the request: the joint count and the names as sent (made safe only
where a BVH cannot hold them), read back by `shapespace.io.bvh.read_bvh`.
"""

from __future__ import annotations

import json
import struct

import httpx
import numpy as np
import pytest

from shapespace.io.bvh import MAX_JOINT_NAME, read_bvh

CHAIN = 1_500  # the writer recursed once per joint: a RecursionError (500) from about 990 on


def _chain(n: int, names: list[str] | None = None) -> dict:
    pose0 = np.stack([np.zeros(n), np.arange(n, dtype=float), np.zeros(n)], axis=1)
    pose1 = pose0.copy()
    pose1[n // 2:, 0] = np.arange(n - n // 2)  # bent half way up
    pose1[n // 2:, 1] = n // 2
    body = {"parents": [-1] + list(range(n - 1)), "pose0": pose0.tolist(), "pose1": pose1.tolist(), "frames": 3,
            "align": False}
    return body if names is None else {**body, "names": names}


def _glb(doc: dict, binary: bytes) -> bytes:
    binary += b"\0" * (-len(binary) % 4)
    text = json.dumps({**doc, "buffers": [{"byteLength": len(binary)}]}).encode()
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(binary), 0x004E4942) + binary
    return b"glTF" + struct.pack("<II", 2, 12 + len(chunks)) + chunks


def _skin(names: list[str], depth_chain: int = 0) -> bytes:
    """A skin of a chain of joints named `names`, with a two-key translation animation of the last."""
    n = len(names)
    times = np.array([0.0, 1.0], dtype=np.float32).tobytes()
    moves = np.array([[0, 1, 0], [1, 1, 0]], dtype=np.float32).tobytes()
    nodes = [{"name": name, "translation": [0, 1, 0], **({"children": [j + 1]} if j + 1 < n else {})}
             for j, name in enumerate(names)]
    doc = {"asset": {"version": "2.0"}, "nodes": nodes, "scenes": [{"nodes": [0]}], "scene": 0,
           "skins": [{"joints": list(range(n))}],
           "bufferViews": [{"buffer": 0, "byteLength": 8}, {"buffer": 0, "byteOffset": 8, "byteLength": 24}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0],
                          "max": [1]},
                         {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"}],
           "animations": [{"samplers": [{"input": 0, "output": 1}],
                           "channels": [{"sampler": 0, "target": {"node": n - 1, "path": "translation"}}]}]}
    return _glb(doc, times + moves)


def _bvh_chain(n: int) -> bytes:
    lines = ["HIERARCHY", "ROOT j0", "{", "OFFSET 0 0 0", "CHANNELS 6 Xposition Yposition Zposition Zrotation "
             "Xrotation Yrotation"]
    for i in range(1, n):
        lines += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 3 Zrotation Xrotation Yrotation"]
    lines += ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * n
    width = 6 + 3 * (n - 1)
    lines += ["MOTION", "Frames: 2", "Frame Time: 0.1", " ".join(["0"] * width), " ".join(["0"] * 6 + ["1"] * (width - 6))]
    return "\n".join(lines).encode()


def test_a_deep_chain_is_written_as_bvh_from_every_input(server):
    r = httpx.post(server + "/v1/skeletons/morph", json={**_chain(CHAIN), "format": "bvh"}, timeout=120)
    assert r.status_code == 200, r.text[:300]
    assert len(read_bvh(r.content).names) == CHAIN
    r = httpx.post(server + "/v1/skeletons/morph", files={"bvh": ("chain.bvh", _bvh_chain(CHAIN))},
                   data={"frame1": "1", "frames": "3", "format": "bvh"}, timeout=120)
    assert r.status_code == 200, r.text[:300]
    assert len(read_bvh(r.content).names) == CHAIN + 1  # the End Site
    r = httpx.post(server + "/v1/skeletons/morph", files={"model": ("chain.glb", _skin([f"j{i}" for i in range(CHAIN)]))},
                   data={"time0": "0", "time1": "1", "frames": "3", "format": "bvh"}, timeout=120)
    assert r.status_code == 200, r.text[:300]
    assert len(read_bvh(r.content).names) >= CHAIN


@pytest.mark.parametrize("fmt", ["json", "ndjson", "sse", "f32", "bvh", "glb", "gltf"])
def test_a_lone_surrogate_in_a_gltf_name_is_a_4xx(server, fmt):
    model = _skin(["hip", "\ud800", "foot"])
    assert b"\\ud800" in model  # escaped in the file's JSON, as a glTF writer writes it
    r = httpx.post(server + "/v1/skeletons/morph", files={"model": ("surrogate.glb", model)},
                   data={"time0": "0", "time1": "1", "frames": "3", "format": fmt}, timeout=60)
    assert 400 <= r.status_code < 500, (r.status_code, r.text[:300])
    assert r.headers["content-type"].startswith("application/problem+json")
    assert "surrogate" in r.json()["detail"]


def _read_back(r: httpx.Response, given: list[str]) -> list[str]:
    assert r.status_code == 200, r.text[:300]
    back = read_bvh(r.content).names  # before: "binary data", or a name over 256 characters
    assert len(back) >= len(given) and len(set(back)) == len(back)
    assert all(len(name) <= MAX_JOINT_NAME for name in back)
    return back


def test_every_bvh_answer_reads_back(server):
    names = ["nul\x00name", "tab\tbrace{}", "\x7fdel", "j3", "j4"]
    r = httpx.post(server + "/v1/skeletons/morph", json={**_chain(len(names), names), "format": "bvh"}, timeout=60)
    assert _read_back(r, names)[3:5] == ["j3", "j4"]  # names a BVH can hold are kept
    names = ["x" * 300, "x" * 300 + "y", "nul\x00", "j3", "j4"]  # glTF names have no length limit
    r = httpx.post(server + "/v1/skeletons/morph", files={"model": ("long.glb", _skin(names))},
                   data={"time0": "0", "time1": "1", "frames": "3", "format": "bvh"}, timeout=60)
    assert _read_back(r, names)[3:5] == ["j3", "j4"]


def test_a_bvh_joint_of_the_longest_name_may_have_an_end_site(server):
    text = _bvh_chain(3).decode().replace("JOINT j2", "JOINT " + "n" * MAX_JOINT_NAME)
    r = httpx.post(server + "/v1/skeletons/morph", files={"bvh": ("long.bvh", text.encode())},
                   data={"frame1": "1", "frames": "3", "format": "bvh"}, timeout=60)
    assert r.status_code == 200, r.text[:300]  # before: its End Site's name, <name>_end, was over the limit
    assert "n" * MAX_JOINT_NAME in read_bvh(r.content).names
