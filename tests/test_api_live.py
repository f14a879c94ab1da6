"""End to end against a real uvicorn process on loopback (the `server` fixture).

Real assets go in through the file endpoints and come back as NDJSON and GLB; every frame is
checked against the core run locally, the GLB with the Khronos validator and with three.js's
GLTFLoader (tests/node/three_check.mjs). Streaming is checked for real: the first frame
arrives while the server is still decoding, and a client that goes away stops the decoding
(the server's /v1/stats counts decoded frames).
"""

from __future__ import annotations

import json
import shutil
import socket
import struct
import subprocess
import time
from pathlib import Path

import httpx
import numpy as np
import pytest

import shapespace
from shapespace.io import read_mesh
from tests import gltf_validator, oracles
from tests.shapes import DATA, fold, grid_sheet, strip

HAND = DATA / "meshes" / "hand"
HORSE = DATA / "meshes" / "horse-gallop"
BVH = DATA / "bvh" / "01_01.bvh"
THREE_CHECK = Path(__file__).resolve().parent / "node" / "three_check.mjs"
TIMEOUT = httpx.Timeout(120.0)

needs_node = pytest.mark.skipif(shutil.which("node") is None, reason="node is not on PATH")


def stats(server: str) -> dict:
    return httpx.get(server + "/v1/stats", timeout=TIMEOUT).json()


def ndjson_records(response: httpx.Response):
    for line in response.iter_lines():
        if line:
            yield json.loads(line, parse_constant=lambda token: pytest.fail(f"{token} in the stream"))


def read_ndjson(server: str, path: str, **request) -> tuple[dict, np.ndarray, dict]:
    with httpx.stream("POST", server + path, timeout=TIMEOUT, **request) as r:
        assert r.status_code == 200, r.read()
        assert r.headers["content-type"] == "application/x-ndjson"
        header, *frames, end = list(ndjson_records(r))
    assert header["type"] == "header" and end == {"type": "end", "frames": header["frames"]}
    return header, np.array([f["positions"] for f in frames]), end


def edge_lengths(frames: np.ndarray, edges: np.ndarray) -> np.ndarray:
    return np.linalg.norm(frames[:, edges[:, 1]] - frames[:, edges[:, 0]], axis=-1)


def glb_morph_frames(data: bytes) -> np.ndarray:
    """Base + each morph target's displacement, decoded from the GLB bytes with numpy."""
    json_len = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_len])
    blob = data[28 + json_len:]
    accessors, views = doc["accessors"], doc["bufferViews"]

    def read(index: int) -> np.ndarray:
        acc = accessors[index]
        view = views[acc["bufferView"]]
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        return np.frombuffer(blob, dtype="<f4", count=acc["count"] * 3, offset=start).reshape(-1, 3)

    primitive = doc["meshes"][0]["primitives"][0]
    base = read(primitive["attributes"]["POSITION"]).astype(np.float64)
    return np.stack([base + read(t["POSITION"]) for t in primitive["targets"]])


def three_positions(data: bytes, kind: str, times: list[float]) -> np.ndarray:
    proc = subprocess.run(["node", str(THREE_CHECK), kind, *[repr(t) for t in times]], input=data,
                          capture_output=True, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr.decode()
    return np.asarray(json.loads(proc.stdout)["frames"], dtype=np.float64)


def assert_valid_gltf(data: bytes, name: str) -> None:
    report = gltf_validator.validate(data, name=name)
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)
    assert report["issues"]["numWarnings"] == 0, gltf_validator.summary(report)


def test_hand_upload_streams_the_core_frames(server):
    a, b = (HAND / "0.off").read_bytes(), (HAND / "10.off").read_bytes()
    header, frames, _ = read_ndjson(server, "/v1/meshes/morph", files={"pose0": ("0.off", a), "pose1": ("10.off", b)},
                                    data={"frames": "6", "format": "ndjson"})
    v0, faces = read_mesh(a, filename="0.off")
    v1, _ = read_mesh(b, filename="10.off")
    local = shapespace.MeshMorph(faces, v0, v1, weld=True)
    expected = local(np.linspace(0, 1, 6))
    assert header["method"] == local.method and header["diagnostics"] == local.diagnostics
    assert header["faces"] == faces.tolist()
    edges = local.space.edges
    np.testing.assert_allclose(edge_lengths(frames, edges), edge_lengths(expected, edges), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(frames, expected, rtol=1e-12, atol=1e-12)


def test_strip_over_http_is_exactly_isometric(server):
    n = 40
    faces = strip(n)
    x = np.arange(n) // 2 + 0.5 * (np.arange(n) % 2)
    flat = np.stack([x, (np.arange(n) % 2).astype(float), np.zeros(n)], axis=1)
    bent = np.stack([np.sin(0.2 * x) * 5, flat[:, 1], 5 - np.cos(0.2 * x) * 5], axis=1)
    request = {"faces": faces.tolist(), "pose0": flat.tolist(), "pose1": bent.tolist(), "frames": 9,
               "method": "polygon"}
    header, frames, _ = read_ndjson(server, "/v1/meshes/morph", json=request, headers={"accept": "application/jsonl"})
    edges = oracles.mesh_edges(faces)
    for t, frame in zip(header["times"], frames):
        # the two poses' own lengths (up to 0.0017 apart) lerped: 3.4e-15 off measured
        np.testing.assert_allclose(oracles.lengths_of(frame, edges), oracles.lerped_lengths(flat, bent, edges, t),
                                   rtol=0, atol=1e-13)


@needs_node
def test_horse_glb_is_valid_and_plays_the_json_frames_in_three(server):
    files = {"pose0": ("0001.obj", (HORSE / "0001.obj").read_bytes()),
             "pose1": ("0004.obj", (HORSE / "0004.obj").read_bytes())}
    k, fps = 5, 10.0
    r = httpx.post(server + "/v1/meshes/morph", files=files, data={"frames": str(k), "fps": str(fps), "format": "glb"},
                   timeout=TIMEOUT)
    assert r.status_code == 200, r.text
    assert r.headers["content-disposition"] == 'attachment; filename="0001-morph.glb"'
    glb = r.content
    assert_valid_gltf(glb, "0001-morph.glb")

    _, json_frames, _ = read_ndjson(server, "/v1/meshes/morph", files=files,
                                    data={"frames": str(k), "format": "ndjson"})
    v0, faces = read_mesh(files["pose0"][1], filename="0001.obj")
    v1, _ = read_mesh(files["pose1"][1], filename="0004.obj")
    local = shapespace.MeshMorph(faces, v0, v1, weld=True)(np.linspace(0, 1, k))
    np.testing.assert_allclose(json_frames, local, rtol=1e-12, atol=1e-12)
    scale = float(np.ptp(v0, axis=0).max())
    np.testing.assert_allclose(glb_morph_frames(glb), local, atol=1e-6 * scale)

    shown = three_positions(glb, "mesh", [(i + 0.5) / fps for i in range(k)])
    np.testing.assert_allclose(shown, json_frames, atol=1e-5 * scale)


@needs_node
def test_skeleton_glb_joints_in_three(server):
    """A BVH morph's joint hierarchy (the skeleton writer; a skinned glTF upload comes back as its
    own document instead, played by three.js in tests/test_roundtrip_gltf.py)."""
    files = {"bvh": ("01_01.bvh", BVH.read_bytes())}
    fields = {"frame0": "0", "frame1": "300", "frames": "4", "fps": "8"}
    r = httpx.post(server + "/v1/skeletons/morph", files=files, data={**fields, "format": "glb"}, timeout=TIMEOUT)
    assert r.status_code == 200, r.text
    assert_valid_gltf(r.content, "01_01-morph.glb")
    header, json_frames, _ = read_ndjson(server, "/v1/skeletons/morph", files=files,
                                         data={**fields, "format": "ndjson"})
    assert header["names"] == oracles.read_bvh(BVH).names
    shown = three_positions(r.content, "skeleton", [i / 8 for i in range(4)])
    scale = float(np.ptp(json_frames.reshape(-1, 3), axis=0).max())
    np.testing.assert_allclose(shown, json_frames, atol=1e-5 * scale)


def grid_request(frames: int, fmt: str) -> dict:
    verts, faces = grid_sheet(99, 99)
    return {"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
            "frames": frames, "format": fmt}


def test_first_frame_arrives_while_the_server_is_still_decoding(server):
    k = 100
    request = grid_request(k, "ndjson")
    before = stats(server)
    start = time.perf_counter()
    with httpx.stream("POST", server + "/v1/meshes/morph", json=request, timeout=TIMEOUT) as r:
        records = ndjson_records(r)
        assert next(records)["type"] == "header"
        first = next(records)
        first_at = time.perf_counter() - start
        during = stats(server)
        rest = list(records)
        end_at = time.perf_counter() - start
    assert first["type"] == "frame" and first["index"] == 0 and len(first["positions"]) == 10_000
    assert rest[-1] == {"type": "end", "frames": k} and len(rest) == k
    assert during["frames_decoded"] - before["frames_decoded"] < k
    assert during["streams_completed"] == before["streams_completed"]
    assert first_at < 0.5 * end_at, (first_at, end_at)


def test_decoding_stops_when_the_client_goes_away(server):
    k = 2000
    request = grid_request(k, "ndjson")
    before = stats(server)
    with httpx.stream("POST", server + "/v1/meshes/morph", json=request, timeout=TIMEOUT) as r:
        records = ndjson_records(r)
        for _ in range(4):
            next(records)
    settled, last = None, -1
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        time.sleep(0.5)
        now = stats(server)
        if now["frames_decoded"] == last and now["streams_disconnected"] > before["streams_disconnected"]:
            settled = now
            break
        last = now["frames_decoded"]
    assert settled is not None, "the server kept decoding after the client left"
    assert settled["frames_decoded"] - before["frames_decoded"] < 100, settled
    assert settled["streams_completed"] == before["streams_completed"]
    time.sleep(1.0)
    assert stats(server)["frames_decoded"] == settled["frames_decoded"]
    assert httpx.get(server + "/healthz", timeout=TIMEOUT).json() == {"status": "ok"}


def test_oversized_body_is_refused_before_it_is_sent(server):
    host, port = server.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=30) as sock:
        sock.sendall(b"POST /v1/meshes/morph HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                     b"Content-Length: 200000000\r\n\r\n{")
        reply = b""
        while b"\r\n\r\n" not in reply or not reply.rstrip().endswith(b"}"):
            chunk = sock.recv(65536)
            if not chunk:
                break
            reply += chunk
    head, _, body = reply.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 413 ")
    assert b"content-type: application/problem+json" in head.lower()
    assert json.loads(body)["detail"].startswith("the request body declares 200,000,000 bytes")
