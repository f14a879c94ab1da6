"""Hardening against a real server: slow clients, queue hygiene, early refusals,
500s and wrong 200s, and the real assets that must morph.

Most tests use the session's ``python -m uvicorn app.main:app`` (`server`, default settings);
those that need other settings, the header timeout (a ``python -m app.main`` matter) or the
server's log run their own ``python -m app.main`` (`bench.load.Server`).
"""

from __future__ import annotations

import base64
import json
import signal
import socket
import struct
import threading
import time
from pathlib import Path

import httpx
import numpy as np
import pytest

from bench.load import Server
from tests.shapes import fold, grid_sheet
from tests.test_ops_admission import gauge, wait_until

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"
SKELETON = {"parents": [-1, 0, 1], "pose0": [[0, 0, 0], [0, 1, 0], [0, 2, 0]],
            "pose1": [[0, 0, 0], [0, 1, 0], [1, 1, 0]], "frames": 5, "format": "ndjson"}
SHEET = {"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
         "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]], "frames": 3}
QUAD_OBJ = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"


def _addr(base: str) -> tuple[str, int]:
    host, port = base.removeprefix("http://").split(":")
    return host, int(port)


def _raw(base: str, data: bytes) -> socket.socket:
    s = socket.create_connection(_addr(base), timeout=30)
    s.sendall(data)
    return s


def _read_all(s: socket.socket, timeout: float) -> bytes:
    s.settimeout(timeout)
    out = b""
    try:
        while chunk := s.recv(65536):
            out += chunk
    except OSError:
        pass
    return out


def _obj(points: np.ndarray | list, faces: str = "f 1 2 3\nf 1 3 4\n") -> bytes:
    return ("".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in np.asarray(points, dtype=float).tolist())
            + faces).encode()


def _problem(r: httpx.Response, status: int) -> dict:
    assert r.status_code == status, r.text[:500]
    assert r.headers["content-type"].startswith("application/problem+json"), r.headers
    return r.json()


# -- denial of service ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def one_slot():
    env = {"SHAPESPACE_MAX_CONCURRENT_MORPHS": "1", "SHAPESPACE_MORPH_QUEUE_SIZE": "4",
           "SHAPESPACE_QUEUE_TIMEOUT_SECONDS": "60", "SHAPESPACE_BODY_TIMEOUT_SECONDS": "3",
           "SHAPESPACE_HEADER_TIMEOUT_SECONDS": "2"}
    with Server(workers=1, env=env) as server:
        yield server


def test_slow_bodies_hold_no_slot_and_are_closed(one_slot):
    head = (b"POST /v1/skeletons/morph HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: 1000\r\n\r\n{\"par")
    slow = [_raw(one_slot.base, head) for _ in range(2)]
    time.sleep(0.3)
    start = time.monotonic()
    r = httpx.post(one_slot.base + "/v1/skeletons/morph", json=SKELETON, timeout=30)
    assert r.status_code == 200 and time.monotonic() - start < 5, (r.status_code, time.monotonic() - start)
    for s in slow:
        answer = _read_all(s, 10)  # 408, then the server closes the connection
        s.close()
        assert answer.startswith(b"HTTP/1.1 408"), answer[:200]
        assert b"body_timeout_seconds" in answer and b"connection: close" in answer.lower()


def test_slow_headers_are_closed(one_slot):
    s = _raw(one_slot.base, b"POST /v1/skeletons/morph HTTP/1.1\r\nHost: x\r\n")
    start = time.monotonic()
    assert _read_all(s, 10) == b""  # closed without an answer
    assert 1.5 < time.monotonic() - start < 8
    s.close()
    r = httpx.post(one_slot.base + "/v1/skeletons/morph", json=SKELETON, timeout=30)
    assert r.status_code == 200


def _hold_the_slot(server: Server):
    """A slow stream (10,000 vertices, 2,000 frames): it holds the one slot until it is closed."""
    verts, faces = grid_sheet(99, 99)
    slow = {"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
            "frames": 2000, "format": "ndjson"}
    holder = httpx.stream("POST", server.base + "/v1/meshes/morph", json=slow, timeout=60)
    response = holder.__enter__()
    holder.lines = response.iter_lines()  # kept: a dropped iterator closes the response
    next(holder.lines)
    wait_until(lambda: gauge(server, "shapespace_morphs_in_flight") == 1)
    return holder


def test_waiters_whose_client_left_leave_the_queue_and_encode_is_admitted(one_slot):
    holder = _hold_the_slot(one_slot)
    try:
        body = json.dumps(SKELETON).encode()
        request = (b"POST /v1/skeletons/morph HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                   b"Content-Length: " + str(len(body)).encode() + b"\r\n\r\n" + body)
        waiters = [_raw(one_slot.base, request) for _ in range(3)]
        wait_until(lambda: gauge(one_slot, "shapespace_morph_queue_waiting") == 3)
        for s in waiters:
            s.close()
        wait_until(lambda: gauge(one_slot, "shapespace_morph_queue_waiting") == 0)
        # an encode waits for a slot like a morph: with the slot held, it is queued too
        results = {}
        encode = {k: SKELETON[k] for k in ("parents", "pose0", "pose1")}
        t = threading.Thread(target=lambda: results.update(
            r=httpx.post(one_slot.base + "/v1/skeletons/encode", json=encode, timeout=60)))
        t.start()
        wait_until(lambda: gauge(one_slot, "shapespace_morph_queue_waiting") == 1)
    finally:
        holder.__exit__(None, None, None)
    t.join(60)
    assert results["r"].status_code == 200 and results["r"].json()["kind"] == "skeleton"
    records = [r for r in one_slot.log_records() if r.get("route") == "/v1/skeletons/morph"]
    assert sum(r["status"] == 499 for r in records) >= 3


# -- memory and CPU amplification: refused early ------------------------------------------------


def test_oversize_json_is_refused_from_its_content_length_within_2_s(server):
    s = _raw(server, b"POST /v1/meshes/morph HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                     b"Content-Length: 125000000\r\n\r\n" + b"[" * 65536)
    start = time.monotonic()
    answer = _read_all(s, 10)
    s.close()
    assert answer.startswith(b"HTTP/1.1 413") and time.monotonic() - start < 2, answer[:300]


def test_millions_of_short_points_are_refused_before_parsing(server):
    points = b"[" + b",".join([b"[0,0,0]"] * 3_000_000) + b"]"
    body = b'{"faces":[[0,1,2]],"pose0":' + points + b',"pose1":' + points + b',"frames":2}'
    start = time.monotonic()
    r = httpx.post(server + "/v1/meshes/morph", content=body, headers={"content-type": "application/json"},
                   timeout=60)
    problem = _problem(r, 422)
    assert problem["type"].endswith("limit-exceeded") and "max_vertices" in problem["detail"]
    assert time.monotonic() - start < 5


def _glb(doc: dict, binary: bytes = b"") -> bytes:
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    if binary:
        chunks += struct.pack("<II", len(binary), 0x004E4942) + binary
    return b"glTF" + struct.pack("<II", 2, 12 + len(chunks)) + chunks


def test_gltf_counts_are_bounded_before_allocating(server):
    accessors = [{"componentType": 5126, "count": 3_000_000, "type": "VEC3"}]
    doc = {"asset": {"version": "2.0"}, "accessors": accessors,
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}} for _ in range(8)]}],
           "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]}
    glb = _glb(doc)
    assert len(glb) < 1000
    start = time.monotonic()
    r = httpx.post(server + "/v1/meshes/morph", files={"pose0": ("a.glb", glb), "pose1": ("b.glb", glb)},
                   data={"frames": "2"}, timeout=60)
    problem = _problem(r, 422)
    assert "max_vertices" in problem["detail"] and time.monotonic() - start < 2
    chain = {"asset": {"version": "2.0"}, "nodes": [{"children": [i + 1]} for i in range(199_999)] + [{}]}
    start = time.monotonic()
    r = httpx.post(server + "/v1/meshes/morph", files={"model": ("c.glb", _glb(chain))},
                   data={"frames": "2", "target": "0"}, timeout=60)
    assert "nodes" in _problem(r, 422)["detail"] and time.monotonic() - start < 5


def _skinned_chain(depth: int) -> bytes:
    """A skin of 2 joints at the bottom of a chain of `depth` plain nodes, with an animation."""
    times = np.array([0.0, 1.0], dtype=np.float32).tobytes()
    moves = np.array([[0, 0, 0], [0, 1, 0]], dtype=np.float32).tobytes()
    binary = times + moves
    nodes = [{"children": [i + 1]} for i in range(depth)]
    nodes += [{"name": "hip", "children": [depth + 1]}, {"name": "knee", "translation": [0, 1, 0]}]
    doc = {"asset": {"version": "2.0"}, "nodes": nodes, "scenes": [{"nodes": [0]}],
           "skins": [{"joints": [depth, depth + 1]}],
           "buffers": [{"byteLength": len(binary)}],
           "bufferViews": [{"buffer": 0, "byteLength": 8}, {"buffer": 0, "byteOffset": 8, "byteLength": 24}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0],
                          "max": [1]},
                         {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"}],
           "animations": [{"samplers": [{"input": 0, "output": 1}],
                           "channels": [{"sampler": 0, "target": {"node": depth + 1, "path": "translation"}}]}]}
    return _glb(doc, binary)


def test_a_skin_under_a_deep_node_chain_is_read_in_linear_time(server):
    start = time.monotonic()
    r = httpx.post(server + "/v1/skeletons/morph", files={"model": ("deep.glb", _skinned_chain(50_000))},
                   data={"time0": "0", "time1": "1", "frames": "3", "format": "ndjson"}, timeout=60)
    assert "nodes" in _problem(r, 422)["detail"] and time.monotonic() - start < 2
    start = time.monotonic()
    r = httpx.post(server + "/v1/skeletons/morph", files={"model": ("deep.glb", _skinned_chain(4_000))},
                   data={"time0": "0", "time1": "1", "frames": "3", "format": "ndjson"}, timeout=60)
    assert r.status_code == 200, r.text[:500]
    assert time.monotonic() - start < 15


def _bvh(joints: int, name_length: int = 4) -> bytes:
    lines = ["HIERARCHY", "ROOT r", "{", "OFFSET 0 0 0", "CHANNELS 3 Xposition Yposition Zposition"]
    for i in range(joints):
        lines += [f"JOINT {'j' * name_length}{i}", "{", "OFFSET 0 1 0"]
    lines += ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * (joints + 1)
    lines += ["MOTION", "Frames: 2", "Frame Time: 0.1", "0 0 0", "1 0 0"]
    return "\n".join(lines).encode()


def test_bvh_joints_and_names_are_bounded_while_parsing(server):
    start = time.monotonic()
    r = httpx.post(server + "/v1/skeletons/morph", files={"bvh": ("many.bvh", _bvh(100_000))},
                   data={"frame1": "1", "frames": "2"}, timeout=60)
    assert "max_joints" in _problem(r, 422)["detail"] and time.monotonic() - start < 5
    r = httpx.post(server + "/v1/skeletons/morph", files={"bvh": ("long.bvh", _bvh(2, name_length=300))},
                   data={"frame1": "1", "frames": "2"}, timeout=60)
    assert "at most 256" in _problem(r, 422)["detail"]


def test_glb_output_is_bounded_by_max_document_bytes(server):
    verts, faces = grid_sheet(140, 140)  # 19,881 vertices: 1,000 frames of glb are about 240 MB
    body = {"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
            "frames": 1000, "format": "glb"}
    start = time.monotonic()
    problem = _problem(httpx.post(server + "/v1/meshes/morph", json=body, timeout=60), 422)
    assert problem["type"].endswith("output-too-large") and "max_document_bytes" in problem["detail"]
    assert time.monotonic() - start < 10


def test_error_bodies_do_not_echo_input_without_bound(server):
    body = json.dumps({**SHEET, "x" * 3_000_000: 1}).encode()
    r = httpx.post(server + "/v1/meshes/morph", content=body, headers={"content-type": "application/json"},
                   timeout=60)
    _problem(r, 422)
    assert len(r.content) < 8_000
    r = httpx.post(server + "/v1/meshes/morph", files={"model": ("m.glb", _glb({"asset": {"version": "2.0"},
                                                                              "meshes": [{"primitives": [{}]}]}))},
                   data={"frames": "2", "mesh": "n" * 200_000}, timeout=60)
    assert 400 <= r.status_code < 500 and len(r.content) < 8_000


# -- 500s and wrong 200s ----------------------------------------------------------------------


def test_numeric_rules_apply_to_every_input_path(server):
    flat = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
    folded = flat.copy()
    folded[3] = [0, 0, 1]
    cases = [
        ("fps 1e-40 glb", {"files": {"pose0": ("a.obj", _obj(flat)), "pose1": ("b.obj", _obj(folded))},
                           "data": {"frames": "3", "fps": "1e-40", "format": "glb"}}),
        ("nested times", {"files": {"pose0": ("a.obj", _obj(flat)), "pose1": ("b.obj", _obj(folded))},
                          "data": {"times": "[" * 100_000 + "]" * 100_000}}),
        ("obj 1e40 glb", {"files": {"pose0": ("a.obj", _obj(flat * 1e40)), "pose1": ("b.obj", _obj(folded * 1e40))},
                          "data": {"frames": "3", "format": "glb"}}),
        ("obj 1e200 no weld", {"files": {"pose0": ("a.obj", _obj(flat * 1e200)),
                                         "pose1": ("b.obj", _obj(folded * 1e200))},
                               "data": {"frames": "3", "weld": "false"}}),
        ("obj 1e200 weld", {"files": {"pose0": ("a.obj", _obj(flat * 1e200)), "pose1": ("b.obj", _obj(folded * 1e200))},
                            "data": {"frames": "3", "format": "f32"}}),
        ("obj 1e16", {"files": {"pose0": ("a.obj", _obj(flat * 1e16)), "pose1": ("b.obj", _obj(folded * 1e16))},
                      "data": {"frames": "3"}}),
        ("bvh 1e300", {"files": {"bvh": ("big.bvh", _bvh(2).replace(b"OFFSET 0 1 0", b"OFFSET 0 1e300 0"))},
                       "data": {"frame1": "1", "frames": "3", "format": "f32"}}),
    ]
    for name, kwargs in cases:
        r = httpx.post(server + ("/v1/skeletons/morph" if "bvh" in name else "/v1/meshes/morph"), timeout=60,
                       **kwargs)
        assert r.status_code == 422, (name, r.status_code, r.text[:300])
    json_fps = {**SHEET, "fps": 1e-40, "format": "glb"}
    assert httpx.post(server + "/v1/meshes/morph", json=json_fps, timeout=60).status_code == 422


def test_a_multipart_body_without_its_closing_delimiter_is_400(server):
    request = httpx.Request("POST", server + "/v1/meshes/morph",
                            files={"pose0": ("a.obj", QUAD_OBJ.encode()), "pose1": ("b.obj", QUAD_OBJ.encode())},
                            data={"frames": "2"})
    body = request.read()
    boundary = request.headers["content-type"].split("boundary=")[1].encode()
    cut = body[:body.rindex(b"--" + boundary + b"--")]
    r = httpx.post(server + "/v1/meshes/morph", content=cut,
                   headers={"content-type": request.headers["content-type"]}, timeout=60)
    assert _problem(r, 400)["type"].endswith("malformed-multipart")
    r = httpx.post(server + "/v1/meshes/morph", content=body,
                   headers={"content-type": request.headers["content-type"]}, timeout=60)
    assert r.status_code == 200


def test_head_healthz_and_no_trailing_slash_redirect(server):
    assert httpx.head(server + "/healthz", timeout=10).status_code == 200
    r = httpx.get(server + "/healthz/", headers={"host": "evil.example"}, timeout=10)
    assert r.status_code == 404 and "location" not in r.headers
    r = httpx.post(server + "/v1/meshes/morph/", json=SHEET, timeout=10)
    assert r.status_code == 404 and "location" not in r.headers


def test_an_off_face_with_a_million_corners_is_refused(server):
    off = b"OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n1000000 0 1 2 3\n"
    r = httpx.post(server + "/v1/meshes/morph", files={"pose0": ("a.off", off), "pose1": ("b.off", off)},
                   data={"frames": "2"}, timeout=30)
    assert "corners" in _problem(r, 422)["detail"]


def test_cors_preflight_refusals_are_problems_and_log_lines_carry_ids():
    with Server(workers=1, env={"SHAPESPACE_CORS_ORIGINS": "https://a.example",
                                "SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS": "1",
                                "SHAPESPACE_MAX_CONCURRENT_MORPHS": "1"}) as server:
        r = httpx.options(server.base + "/v1/meshes/morph", timeout=10,
                          headers={"origin": "https://evil.example", "access-control-request-method": "POST"})
        assert _problem(r, 400)["type"].endswith("cors-preflight-refused")
        ok = httpx.options(server.base + "/v1/meshes/morph", timeout=10,
                           headers={"origin": "https://a.example", "access-control-request-method": "POST"})
        assert ok.status_code == 200
        # a morph still waiting for its slot when the shutdown timeout runs out is not a 500
        holder = _hold_the_slot(server)
        outcome: list = []

        def wait_in_the_queue() -> None:
            """The queued morph: the shutdown cuts it, so the answer is 503 or no answer at all."""
            try:
                outcome.append(httpx.post(server.base + "/v1/skeletons/morph", json=SKELETON, timeout=30).status_code)
            except httpx.TransportError as exc:
                outcome.append(type(exc).__name__)

        waiter = threading.Thread(target=wait_in_the_queue, daemon=True)
        waiter.start()
        wait_until(lambda: gauge(server, "shapespace_morph_queue_waiting") == 1)
        server.signal(signal.SIGTERM)
        server.proc.wait(timeout=20)
        try:
            holder.__exit__(None, None, None)
        except httpx.HTTPError:
            pass
        waiter.join(timeout=30)
        assert outcome and outcome[0] in (503, "RemoteProtocolError", "ReadError"), outcome
        records = server.log_records()
    assert not [r for r in records if "unparsed" in r], [r for r in records if "unparsed" in r][:3]
    # uvicorn may end the process before a cancelled request's access line is written; any
    # line written for a request cut by the shutdown says 503 cancelled, never 500
    assert not [r for r in records if r.get("status") == 500], records[-10:]
    assert all(r["status"] == 503 for r in records if r.get("error") == "cancelled")
    for r in records:
        if r.get("level") in ("error", "warning") and r.get("logger", "").startswith(("app", "py.warnings")):
            assert r.get("request_id"), r


# -- real assets --------------------------------------------------------------------------------


@pytest.mark.skipif(not (DATA / "bvh" / "01_01.bvh").exists(), reason="shared data not present")
def test_a_bvh_with_one_row_more_than_its_header_morphs(server):
    text = (DATA / "bvh" / "01_01.bvh").read_text()
    short = text.replace("Frames: 2752", "Frames: 2751")
    r = httpx.post(server + "/v1/skeletons/morph", files={"bvh": ("cmu.bvh", short.encode())},
                   data={"frame0": "0", "frame1": "2751", "frames": "3", "format": "ndjson"}, timeout=60)
    assert r.status_code == 200, r.text[:500]
    header = json.loads(r.text.split("\n", 1)[0])
    assert header["diagnostics"]["bvh_frames_declared"] == 2751
    assert header["diagnostics"]["bvh_frame_rows"] == 2752
    cut = text.replace("Frames: 2752", "Frames: 2753")
    r = httpx.post(server + "/v1/skeletons/morph", files={"bvh": ("cmu.bvh", cut.encode())},
                   data={"frame1": "1", "frames": "3"}, timeout=60)
    assert "truncated" in _problem(r, 422)["detail"]


def _two_mesh_gltf() -> bytes:
    """mesh 0 ('plain') has no targets; mesh 1 ('morphing') has one."""
    base = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float32)
    move = np.zeros_like(base)
    move[3] = [0, -1, 1]
    index = np.array([0, 1, 2, 0, 2, 3], dtype=np.uint16)
    binary = base.tobytes() + move.tobytes() + index.tobytes()
    uri = "data:application/octet-stream;base64," + base64.b64encode(binary).decode()
    doc = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": len(binary), "uri": uri}],
           "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                           {"buffer": 0, "byteOffset": 96, "byteLength": 12}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                          "min": [0, 0, 0], "max": [1, 1, 0]},
                         {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3",
                          "min": [0, -1, 0], "max": [0, 0, 1]},
                         {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
           "meshes": [{"name": "plain", "primitives": [{"attributes": {"POSITION": 0}, "indices": 2}]},
                      {"name": "morphing", "primitives": [{"attributes": {"POSITION": 0}, "indices": 2,
                                                           "targets": [{"POSITION": 1}]}]}],
           "nodes": [{"mesh": 0}, {"mesh": 1}], "scenes": [{"nodes": [0, 1]}]}
    return json.dumps(doc).encode()


def test_morph_targets_on_another_mesh_than_mesh_0(server, decode_stream):
    model = _two_mesh_gltf()
    for extra in ({}, {"mesh": "1"}, {"mesh": "morphing"}):
        r = httpx.post(server + "/v1/meshes/morph", files={"model": ("two.gltf", model)},
                       data={"frames": "2", "format": "ndjson", "align": "false", **extra}, timeout=60)
        assert r.status_code == 200, (extra, r.text[:300])
        _, frames, last = decode_stream(r.content, "ndjson")
        assert last["type"] == "end"
        np.testing.assert_allclose(frames[-1][3], [0, 0, 1], atol=1e-6)
    r = httpx.post(server + "/v1/meshes/morph", files={"model": ("two.gltf", model)},
                   data={"frames": "2", "mesh": "plain"}, timeout=60)
    assert "no morph targets" in _problem(r, 422)["detail"]
