"""Bad input of many kinds against a real one-worker ``python -m app.main`` on loopback.

Malformed JSON, wrong types, booleans for numbers, NaN/Infinity tokens, mismatched counts,
huge declared sizes (frames, indices, Content-Length that lies, chunked bodies), truncated and
garbage files in every accepted upload format (obj ply off stl glb gltf, and bvh and skinned
glTF for skeletons), broken multipart bodies, cyclic and rootless skeletons, degenerate and
non-manifold meshes: every answer is a 4xx problem+json (200 for messy but valid meshes),
never a 5xx, and the server keeps answering /healthz. Then hypothesis-generated bodies and
schemathesis in its fuzzing phase, both against the same server. At the end the server's log
holds no error and no 5xx.
"""

from __future__ import annotations

import io
import json
import random
import socket

import httpx
import numpy as np
import pytest
import schemathesis
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from schemathesis.generation.meta import TestPhase
from schemathesis.specs.openapi.checks import positive_data_acceptance

from shapespace.io.gltf_writer import mesh_animation
from bench.load import Server
from tests import oracles
from tests.shapes import DATA

SQUARE = {"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
          "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]], "frames": 3}
CHAIN = {"parents": [-1, 0, 1], "pose0": [[0, 0, 0], [0, 1, 0], [0, 2, 0]],
         "pose1": [[0, 0, 0], [0, 1, 0], [1, 1, 0]], "frames": 3}
MORPHS = ("/v1/meshes/morph", "/v1/skeletons/morph")
ENDPOINTS = ("/v1/meshes/morph", "/v1/skeletons/morph", "/v1/meshes/encode", "/v1/skeletons/encode")


@pytest.fixture(scope="module")
def server():
    with Server(workers=1) as s:
        yield s
        # nothing went wrong inside the server, whatever came in
        records = s.log_records()
        bad = [r for r in records if r.get("level") in ("error", "critical") or (r.get("status") or 0) >= 500]
        assert bad == [], bad[:5]


@pytest.fixture(scope="module")
def http(server):
    with httpx.Client(base_url=server.base, timeout=60) as c:
        yield c


def check(r: httpx.Response, allow_ok: bool = False) -> int:
    """4xx problem+json (or 200 when allowed); never 5xx."""
    assert r.status_code < 500, (r.status_code, r.text[:500])
    if r.status_code == 200:
        assert allow_ok, f"expected a refusal, got 200: {r.text[:300]}"
        return 200
    assert 400 <= r.status_code < 500, r.status_code
    assert r.headers["content-type"] == "application/problem+json", r.headers
    problem = r.json()
    assert problem["status"] == r.status_code and problem["type"].startswith("urn:shapespace:problem:")
    assert isinstance(problem["detail"], str) and problem["detail"]
    return r.status_code


def post_raw(http, path: str, body: bytes | str, content_type: str = "application/json") -> httpx.Response:
    return http.post(path, content=body.encode() if isinstance(body, str) else body,
                     headers={"Content-Type": content_type})


def alive(server) -> None:
    assert httpx.get(server.base + "/healthz", timeout=10).json() == {"status": "ok"}


# -- JSON bodies ------------------------------------------------------------------------------

MALFORMED = ["", "{", "}", "[", "nul", "{'faces': []}", '{"faces": [[0, 1, 2]], ', '{"a":}', '{"frames": 3,}',
             "\ufeff{}", '{"frames": 3} trailing', "[" * 20000 + "]" * 20000, '{"x": ' * 5000 + "1" + "}" * 5000]


@pytest.mark.parametrize("path", ENDPOINTS)
@pytest.mark.parametrize("body", MALFORMED, ids=range(len(MALFORMED)))
def test_malformed_json(server, http, path, body):
    assert check(post_raw(http, path, body)) in (400, 422)


@pytest.mark.parametrize("path", ENDPOINTS)
def test_bytes_that_are_not_utf8(http, path):
    for body in (b"\xff\xfe\x00{", b'{"faces": "\xc3\x28"}', bytes(range(256))):
        assert check(post_raw(http, path, body)) in (400, 422)


def mutations(base: dict) -> list[tuple[str, object, dict]]:
    """(field, value, body): the base body with one field changed to something of the wrong kind."""
    wrong = [None, True, False, "1", "", [], {}, [[]], [[0, 0]], [[0, 0, 0, 0]], [["0", "0", "0"]],
             [[True, 0, 0]], [[0, None, 0]], 1.5, -1, 2**63, [[[0, 0, 0]]], "NaN"]
    out = []
    for key in base:
        for value in wrong:
            out.append((key, value, {**base, key: value}))
    out.append(("unknown_field", 1, {**base, "unknown_field": 1}))
    out.append(("pose0", "missing", {k: v for k, v in base.items() if k != "pose0"}))
    return out


@pytest.mark.parametrize("path, base", [("/v1/meshes/morph", SQUARE), ("/v1/skeletons/morph", CHAIN),
                                        ("/v1/meshes/encode", {k: v for k, v in SQUARE.items() if k != "frames"}),
                                        ("/v1/skeletons/encode", {k: v for k, v in CHAIN.items() if k != "frames"})])
def test_wrong_types_and_bools_for_numbers(http, path, base):
    for key, value, body in mutations(base):
        # the one valid mutation: encode without pose1 (null is "not given")
        valid = path.endswith("/encode") and key == "pose1" and value is None
        check(http.post(path, json=body), allow_ok=valid)


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity", "1e999", "-1e999", "nan", "inf"])
@pytest.mark.parametrize("path", MORPHS)
def test_non_finite_tokens(http, path, token):
    base = json.dumps(SQUARE if "meshes" in path else CHAIN)
    for body in (base.replace("[1, 0, 0]", f"[{token}, 0, 0]", 1).replace("[0, 1, 0]", f"[{token}, 1, 0]", 1),
                 base.replace('"frames": 3', f'"frames": {token}'),
                 base.replace('"frames": 3', f'"times": [0, {token}, 1]')):
        assert check(post_raw(http, path, body)) in (400, 422)


def test_mismatched_counts_and_frames(http):
    cases = [
        ("/v1/meshes/morph", {**SQUARE, "pose1": SQUARE["pose1"][:3]}),
        ("/v1/meshes/morph", {**SQUARE, "faces": [[0, 1, 4]]}),
        ("/v1/meshes/morph", {**SQUARE, "faces": [[0, 1, -1]]}),
        ("/v1/meshes/morph", {**SQUARE, "faces": [[0, 1, 2**40]]}),
        ("/v1/meshes/morph", {**SQUARE, "faces": [[0, 1]]}),
        ("/v1/meshes/morph", {**SQUARE, "times": [0, 1]}),
        ("/v1/meshes/morph", {k: v for k, v in SQUARE.items() if k != "frames"}),
        ("/v1/meshes/morph", {**SQUARE, "frames": None, "times": []}),
        ("/v1/meshes/morph", {**SQUARE, "frames": None, "times": [0, 1.5]}),
        ("/v1/meshes/morph", {**SQUARE, "frames": None, "times": [-0.1, 1]}),
        ("/v1/meshes/morph", {**SQUARE, "frames": 1}),
        ("/v1/meshes/morph", {**SQUARE, "frames": 0}),
        ("/v1/meshes/morph", {**SQUARE, "frames": 10**9}),
        ("/v1/meshes/morph", {**SQUARE, "frames": 10**30}),
        ("/v1/meshes/morph", {**SQUARE, "frames": None, "times": [0.5] * 100_000}),
        ("/v1/meshes/morph", {**SQUARE, "method": "nope"}),
        ("/v1/meshes/morph", {**SQUARE, "method": "polygon", "faces": [[0, 1, 2], [0, 2, 3], [0, 1, 3]]}),
        ("/v1/meshes/morph", {**SQUARE, "candidates": 0}),
        ("/v1/meshes/morph", {**SQUARE, "candidates": 10**6}),
        ("/v1/meshes/morph", {**SQUARE, "weld": -1}),
        ("/v1/meshes/morph", {**SQUARE, "weld": 1e-300}),
        ("/v1/meshes/morph", {**SQUARE, "fps": 0}),
        ("/v1/meshes/morph", {**SQUARE, "fps": 1e9}),
        ("/v1/meshes/morph", {**SQUARE, "format": "xml"}),
        ("/v1/meshes/morph", {**SQUARE, "pose0": [[1e300, 0, 0]] + SQUARE["pose0"][1:]}),
        ("/v1/skeletons/morph", {**CHAIN, "pose1": CHAIN["pose1"][:2]}),
        ("/v1/skeletons/morph", {**CHAIN, "names": ["a", "b"]}),
        ("/v1/skeletons/morph", {**CHAIN, "frames": 100_000}),
    ]
    for path, body in cases:
        body = {k: v for k, v in body.items() if v is not None}
        check(http.post(path, json=body))


def test_too_many_points_is_refused_before_any_work(http):
    n = 250_001
    pose = [[0.0, 0.0, float(i)] for i in range(n)]
    r = http.post("/v1/meshes/morph", json={"faces": [[0, 1, 2]], "pose0": pose, "pose1": pose, "frames": 2})
    assert check(r) == 422 and "max_vertices" in r.json()["detail"]


# -- skeletons that are not trees -------------------------------------------------------------

BAD_TREES = [[1, 0, 1], [0, 0, 1], [-1, -1, 0], [1, 2, 0], [-1, 5, 0], [-1, 0, -2], [-1, 2, 1]]


@pytest.mark.parametrize("parents", BAD_TREES)
@pytest.mark.parametrize("path", ["/v1/skeletons/morph", "/v1/skeletons/encode"])
def test_cyclic_and_rootless_skeletons(http, path, parents):
    body = {**CHAIN, "parents": parents}
    if path.endswith("encode"):
        body.pop("frames")
    assert check(http.post(path, json=body)) == 422


@pytest.mark.parametrize("joints", [
    [{"name": "a", "parent": "b"}, {"name": "b", "parent": "a"}, {"name": "c", "parent": "a"}],
    [{"name": "a", "parent": None}, {"name": "b", "parent": "zz"}, {"name": "c", "parent": "a"}],
    [{"name": "a", "parent": None}, {"name": "a", "parent": "a"}, {"name": "c", "parent": "a"}],
    [{"name": "a", "parent": None}, {"name": "b", "parent": "b"}, {"name": "c", "parent": "a"}],
    [{"name": "a", "parent": None}, {"name": "b", "parent": None}, {"name": "c", "parent": "a"}],
    [{"name": "a"}, {"name": "b", "parent": "a"}, {"name": "c", "parent": 0}],
])
def test_bad_named_joints(http, joints):
    body = {"joints": joints, "pose0": CHAIN["pose0"], "pose1": CHAIN["pose1"], "frames": 3}
    assert check(http.post("/v1/skeletons/morph", json=body)) == 422


# -- messy and degenerate meshes --------------------------------------------------------------

FAN = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 1]]
MESSY = {
    "collinear": ({"faces": [[0, 1, 2]], "pose0": [[0, 0, 0], [1, 0, 0], [2, 0, 0]],
                   "pose1": [[0, 0, 0], [0, 1, 0], [0, 2, 0]]}),
    "repeated-vertex-in-a-face": ({"faces": [[0, 0, 1], [0, 1, 2]], "pose0": FAN[:3], "pose1": FAN[:3]}),
    "duplicate-faces": ({"faces": [[0, 1, 2], [0, 1, 2], [0, 2, 3]], "pose0": FAN[:4], "pose1": FAN[:4]}),
    "non-manifold-edge": ({"faces": [[0, 1, 2], [0, 1, 3], [0, 1, 4]], "pose0": FAN, "pose1": FAN}),
    "bowtie": ({"faces": [[0, 1, 2], [0, 3, 4]], "pose0": FAN, "pose1": FAN}),
    "isolated-vertex": ({"faces": [[0, 1, 2]], "pose0": FAN[:4], "pose1": FAN[:4]}),
    "no-faces": ({"faces": [], "pose0": FAN[:3], "pose1": FAN[:3]}),
    "one-vertex": ({"faces": [], "pose0": [[0, 0, 0]], "pose1": [[1, 1, 1]]}),
    "all-points-equal": ({"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[1, 1, 1]] * 4, "pose1": [[1, 1, 1]] * 4}),
    "opposite-orientations": ({"faces": [[0, 1, 2], [0, 3, 2]], "pose0": FAN[:4], "pose1": FAN[:4]}),
    "huge-coordinates": ({"faces": [[0, 1, 2]], "pose0": [[0, 0, 0], [1e15, 0, 0], [0, 1e15, 0]],
                          "pose1": [[0, 0, 0], [-1e15, 0, 0], [0, 1e15, 0]]}),
    "tiny-coordinates": ({"faces": [[0, 1, 2]], "pose0": [[0, 0, 0], [1e-300, 0, 0], [0, 1e-300, 0]],
                          "pose1": [[0, 0, 0], [0, 1e-300, 0], [1e-300, 0, 0]]}),
    "pose1-collapsed": ({"faces": [[0, 1, 2], [0, 2, 3]], "pose0": FAN[:4], "pose1": [[0, 0, 0]] * 4}),
}


# no mesh to morph at all: refused up front, whatever the method
UNMORPHABLE = {"no-faces", "one-vertex"}


@pytest.mark.parametrize("name", list(MESSY))
@pytest.mark.parametrize("method", ["auto", "lsq", "averaging", "linear", "polygon", "exponential"])
def test_degenerate_and_non_manifold_meshes(http, name, method):
    """Either a 4xx problem+json before anything is streamed, or every frame and a clean end:
    never a 200 whose stream ends in an error record (the checks run before the response)."""
    statuses = set()
    for fmt in ("ndjson", "glb"):
        body = {**MESSY[name], "frames": 3, "method": method, "format": fmt}
        r = http.post("/v1/meshes/morph", json=body)
        statuses.add(check(r, allow_ok=name not in UNMORPHABLE))
        if r.status_code != 200:
            continue
        if fmt == "ndjson":
            records = [json.loads(line) for line in r.text.splitlines()]
            assert [rec["type"] for rec in records] == ["header", "frame", "frame", "frame", "end"], records[-1]
            assert records[-1] == {"type": "end", "frames": 3}
            frames = np.array([rec["positions"] for rec in records[1:-1]], dtype=np.float64)
            assert frames.shape == (3, len(MESSY[name]["pose0"]), 3) and np.isfinite(frames).all()
        else:
            assert r.headers["content-type"] == "model/gltf-binary"
            assert r.content[:4] == b"glTF" and int.from_bytes(r.content[8:12], "little") == len(r.content)
    assert len(statuses) == 1, statuses  # the output format does not decide whether the input is good
    body = {k: v for k, v in MESSY[name].items()}
    check(http.post("/v1/meshes/encode", json=body), allow_ok=name not in UNMORPHABLE)


# -- Content-Length that lies, chunked bodies, bad HTTP ---------------------------------------


def raw(server, data: bytes, close_write: bool = False, timeout: float = 10.0) -> bytes:
    host, port = server.base.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=timeout) as sock:
        sock.sendall(data)
        if close_write:
            sock.shutdown(socket.SHUT_WR)
        reply = b""
        try:
            while True:
                chunk = sock.recv(65536)
                if not chunk:
                    break
                reply += chunk
                if b"\r\n\r\n" in reply and _complete(reply):
                    break
        except (socket.timeout, ConnectionResetError):
            pass
    return reply


def _complete(reply: bytes) -> bool:
    head, _, body = reply.partition(b"\r\n\r\n")
    for line in head.split(b"\r\n"):
        if line.lower().startswith(b"content-length:"):
            return len(body) >= int(line.split(b":")[1])
    return False


def request(path: str, body: bytes, headers: dict[str, str]) -> bytes:
    lines = [f"POST {path} HTTP/1.1", "Host: 127.0.0.1", "Connection: close"] + \
        [f"{k}: {v}" for k, v in headers.items()]
    return ("\r\n".join(lines) + "\r\n\r\n").encode() + body


def status_of(reply: bytes) -> int | None:
    if not reply.startswith(b"HTTP/1.1 "):
        return None
    return int(reply[9:12])


def body_of(reply: bytes) -> bytes:
    """The body of a raw reply, chunked transfer coding undone."""
    head, _, body = reply.partition(b"\r\n\r\n")
    if b"transfer-encoding: chunked" not in head.lower():
        return body
    out = b""
    while True:
        size_line, _, rest = body.partition(b"\r\n")
        size = int(size_line.split(b";")[0], 16)
        if size == 0:
            return out
        out += rest[:size]
        body = rest[size + 2:]


def assert_square_morph(reply: bytes) -> None:
    """A 200 whose body is the JSON document of SQUARE's 3 frames (pose0 first, pose1 last)."""
    assert status_of(reply) == 200, reply[:300]
    doc = json.loads(body_of(reply))
    assert "error" not in doc and [f["index"] for f in doc["frames"]] == [0, 1, 2]
    np.testing.assert_allclose(doc["frames"][0]["positions"], SQUARE["pose0"], atol=1e-9)
    np.testing.assert_allclose(doc["frames"][-1]["positions"], SQUARE["pose1"], atol=1e-9)


def test_content_length_larger_than_the_body(server):
    body = json.dumps(SQUARE).encode()
    reply = raw(server, request("/v1/meshes/morph", body, {"Content-Type": "application/json",
                                                            "Content-Length": str(len(body) + 1000)}),
                close_write=True)
    # the client shut its side before the declared body came: nobody is left to answer (today:
    # no reply), or a 400
    assert status_of(reply) in (None, 400), reply[:200]
    alive(server)


def test_content_length_smaller_than_the_body(server):
    body = json.dumps(SQUARE).encode()
    reply = raw(server, request("/v1/meshes/morph", body, {"Content-Type": "application/json",
                                                            "Content-Length": str(len(body) // 2)}))
    assert status_of(reply) == 400, reply[:300]
    assert b"application/problem+json" in reply.split(b"\r\n\r\n")[0]
    alive(server)


@pytest.mark.parametrize("value", ["-1", "abc", "1e3", "99999999999999999999999", "1, 2"])
def test_content_length_that_is_not_a_number(server, value):
    reply = raw(server, request("/v1/meshes/morph", b"{}", {"Content-Type": "application/json",
                                                             "Content-Length": value}))
    # refused by the HTTP layer before the app sees it (uvicorn's plain-text 400, not problem+json)
    assert status_of(reply) == 400, reply[:200]
    alive(server)


def test_declared_huge_body_is_413_before_reading(server):
    reply = raw(server, request("/v1/meshes/morph", b"{", {"Content-Type": "application/json",
                                                            "Content-Length": str(10**12)}))
    assert status_of(reply) == 413, reply[:200]
    head, _, body = reply.partition(b"\r\n\r\n")
    assert b"content-type: application/problem+json" in head.lower()
    assert json.loads(body)["status"] == 413
    alive(server)


def test_chunked_bodies(server):
    body = json.dumps(SQUARE).encode()
    good = f"{len(body):x}\r\n".encode() + body + b"\r\n0\r\n\r\n"
    reply = raw(server, request("/v1/meshes/morph", good, {"Content-Type": "application/json",
                                                            "Transfer-Encoding": "chunked"}))
    assert_square_morph(reply)
    lying = b"ffffffff\r\n" + body + b"\r\n"
    reply = raw(server, request("/v1/meshes/morph", lying, {"Content-Type": "application/json",
                                                             "Transfer-Encoding": "chunked"}), close_write=True)
    assert status_of(reply) in (None, 400)  # the client left mid-chunk (see the Content-Length case)
    garbage = b"zz\r\n" + body
    reply = raw(server, request("/v1/meshes/morph", garbage, {"Content-Type": "application/json",
                                                               "Transfer-Encoding": "chunked"}))
    assert status_of(reply) == 400, reply[:200]
    both = request("/v1/meshes/morph", good, {"Content-Type": "application/json", "Transfer-Encoding": "chunked",
                                              "Content-Length": str(len(good))})
    assert_square_morph(raw(server, both))  # Transfer-Encoding wins over Content-Length (RFC 9112 6.3)
    alive(server)


def test_garbage_instead_of_http(server):
    for data in (b"\x00" * 100, b"GET\r\n\r\n", bytes(range(256)) * 4,
                 b"POST /v1/meshes/morph HTTP/1.1\r\n" + b"X: " + b"a" * 100_000 + b"\r\n\r\n"):
        reply = raw(server, data, close_write=True)
        assert status_of(reply) in (400, 431), reply[:200]
    # An unknown HTTP version is parsed as HTTP/1.1 by uvicorn (505 would be the answer), so the
    # app refuses the body-less, Content-Type-less POST. With the write side shut the reply is
    # dropped (the app sees the client leave), so this one keeps the connection open.
    reply = raw(server, b"POST /v1/meshes/morph HTTP/9.9\r\nHost: 127.0.0.1\r\n\r\n")
    status = status_of(reply)
    assert status is not None and 400 <= status < 600 and status != 500, reply[:200]
    if status < 500:
        assert b"content-type: application/problem+json" in reply.split(b"\r\n\r\n")[0].lower()
    alive(server)


# -- uploads ----------------------------------------------------------------------------------


def sample_files() -> dict[str, bytes]:
    """A small valid mesh in every upload format, a BVH clip and skinned glTF files."""
    sphere = trimesh.creation.icosphere(subdivisions=1)
    out = {}
    for fmt in ("obj", "ply", "off", "stl"):
        data = sphere.export(file_type=fmt)
        out[fmt] = data.encode() if isinstance(data, str) else data
    frames = np.stack([sphere.vertices, sphere.vertices * 1.1])
    out["glb"] = mesh_animation(sphere.faces, sphere.vertices, frames, binary=True)
    out["gltf"] = mesh_animation(sphere.faces, sphere.vertices, frames, binary=False)
    bvh = (DATA / "bvh" / "01_01.bvh").read_text().splitlines()
    motion = bvh.index("MOTION")
    out["bvh"] = "\n".join(bvh[:motion + 1] + ["Frames: 3", bvh[motion + 2]] + bvh[motion + 3:motion + 6]).encode()
    out["skin.glb"] = (DATA / "gltf" / "RiggedSimple.glb").read_bytes()
    out["skin.gltf"] = (DATA / "gltf" / "SimpleSkin.gltf").read_bytes()
    return out


FILES = sample_files()


def damaged(data: bytes, magic: bytes) -> dict[str, bytes]:
    rng = random.Random(len(data))
    garbage = bytes(rng.randrange(256) for _ in range(2000))
    return {
        "empty": b"",
        "one-byte": data[:1],
        "head": data[:24],
        "half": data[:len(data) // 2],
        "all-but-one": data[:-1],
        "garbage": garbage,
        "magic-then-garbage": magic + garbage,
        "text-garbage": ("hello\n" * 50).encode(),
        "flipped": bytes(b ^ 0x5A if i % 97 == 13 else b for i, b in enumerate(data)),
    }


MAGIC = {"obj": b"v 0 0 0\n", "ply": b"ply\nformat binary_little_endian 1.0\n", "off": b"OFF\n", "stl": b"solid x\n",
         "glb": b"glTF\x02\x00\x00\x00", "gltf": b'{"asset": {"version": "2.0"}, ', "bvh": b"HIERARCHY\nROOT Hips\n{\n",
         "skin.glb": b"glTF\x02\x00\x00\x00", "skin.gltf": b'{"asset": {"version": "2.0"}, '}


def sample_vertices(fmt: str) -> np.ndarray:
    """The vertices of a sample file as an independent reader sees them (tests/oracles.py; for
    trimesh's binary PLY export, trimesh itself)."""
    data = FILES[fmt]
    if fmt == "obj":
        return oracles.read_obj(data.decode())[0]
    if fmt == "off":
        return oracles.read_off(data.decode())[0]
    if fmt == "stl":
        return oracles.read_binary_stl(data)[0]
    if fmt in ("glb", "gltf"):
        return oracles.GLTF(data).scene_mesh()[0]
    return trimesh.load(io.BytesIO(data), file_type=fmt, process=False, maintain_order=True, force="mesh").vertices


def morph_document(r: httpx.Response, what: str) -> np.ndarray:
    """The frames (k, n, 3) of a 200 JSON document that ends cleanly."""
    assert r.status_code == 200, (what, r.text[:300])
    assert r.headers["content-type"] == "application/json"
    doc = r.json()
    assert "error" not in doc, (what, doc.get("error"))
    return np.array([f["positions"] for f in doc["frames"]], dtype=np.float64)


def test_the_sample_files_are_accepted(http):
    sphere = trimesh.creation.icosphere(subdivisions=1)
    for fmt in ("obj", "ply", "off", "stl", "glb", "gltf"):
        r = http.post("/v1/meshes/morph", files={"pose0": (f"a.{fmt}", FILES[fmt]), "pose1": (f"b.{fmt}", FILES[fmt])},
                      data={"frames": "2", "weld": "false"})
        frames = morph_document(r, fmt)
        expected = sample_vertices(fmt)
        assert frames.shape == (2, len(expected), 3), (fmt, frames.shape)
        np.testing.assert_allclose(frames[0], expected, atol=1e-6, err_msg=fmt)
        np.testing.assert_allclose(frames[1], expected, atol=1e-6, err_msg=fmt)
    for fmt in ("glb", "gltf"):
        r = http.post("/v1/meshes/morph", files={"model": (f"m.{fmt}", FILES[fmt])},
                      data={"frames": "2", "target": "1"})
        frames = morph_document(r, f"model {fmt}")
        _, base, moved = oracles.GLTF(FILES[fmt]).morph_target(1)
        np.testing.assert_allclose(frames[0], base, atol=1e-6)
        np.testing.assert_allclose(frames[1], moved, atol=1e-6)  # the sphere scaled by 1.1
        np.testing.assert_allclose(moved, sphere.vertices * 1.1, atol=1e-6)
    r = http.post("/v1/skeletons/morph", files={"bvh": ("c.bvh", FILES["bvh"])},
                  data={"frame0": "0", "frame1": "2", "frames": "2"})
    frames = morph_document(r, "bvh")
    clip = oracles.BVH(FILES["bvh"].decode())
    assert clip.frame_count == 3
    np.testing.assert_allclose(frames[0], clip.pose(0)[0], atol=1e-9)
    np.testing.assert_allclose(frames[1], clip.pose(2)[0], atol=1e-9)


@pytest.mark.parametrize("fmt", ["obj", "ply", "off", "stl", "glb", "gltf"])
def test_truncated_and_garbage_mesh_files(server, http, fmt):
    for kind, data in damaged(FILES[fmt], MAGIC[fmt]).items():
        for files in ({"pose0": (f"a.{fmt}", data), "pose1": (f"b.{fmt}", FILES[fmt])},
                      {"pose0": (f"a.{fmt}", FILES[fmt]), "pose1": (f"b.{fmt}", data)}):
            r = http.post("/v1/meshes/morph", files=files, data={"frames": "2"})
            # still the same mesh: a text file without its last newline, or a binary one with
            # a few bits of its coordinates flipped
            check(r, allow_ok=kind in ("all-but-one", "flipped"))
        if fmt in ("glb", "gltf"):
            r = http.post("/v1/meshes/morph", files={"model": (f"m.{fmt}", data)}, data={"frames": "2"})
            check(r, allow_ok=kind == "flipped")
    alive(server)


@pytest.mark.parametrize("fmt", ["bvh", "skin.glb", "skin.gltf"])
def test_truncated_and_garbage_skeleton_files(server, http, fmt):
    for kind, data in damaged(FILES[fmt], MAGIC[fmt]).items():
        if fmt == "bvh":
            r = http.post("/v1/skeletons/morph", files={"bvh": ("c.bvh", data)},
                          data={"frame0": "0", "frame1": "2", "frames": "2"})
        else:
            ext = fmt.split(".")[1]
            r = http.post("/v1/skeletons/morph", files={"model": (f"s.{ext}", data)},
                          data={"time0": "0", "time1": "0.5", "frames": "2"})
        check(r, allow_ok=kind in ("flipped", "all-but-one"))
    alive(server)


def test_wrong_and_mixed_file_types(http):
    cases = [
        {"pose0": ("a.obj", FILES["stl"]), "pose1": ("b.obj", FILES["obj"])},
        {"pose0": ("a.glb", FILES["obj"]), "pose1": ("b.glb", FILES["glb"])},
        {"pose0": ("a.png", FILES["obj"]), "pose1": ("b.png", FILES["obj"])},
        {"pose0": ("noextension", FILES["obj"]), "pose1": ("b.obj", FILES["obj"])},
        {"pose0": ("a.obj", FILES["obj"])},
        {"pose0": ("a.obj", FILES["obj"]), "pose1": ("b.off", trimesh.creation.box().export(file_type="off").encode())},
        {"model": ("m.obj", FILES["obj"])},
        {"model": ("m.glb", FILES["skin.glb"])},
    ]
    for files in cases:
        check(http.post("/v1/meshes/morph", files=files, data={"frames": "2"}))
    check(http.post("/v1/skeletons/morph", files={"bvh": ("c.bvh", FILES["bvh"])},
                    data={"frame0": "0", "frame1": "99", "frames": "2"}))
    check(http.post("/v1/skeletons/morph", files={"model": ("s.glb", FILES["glb"])},
                    data={"time0": "0", "time1": "1", "frames": "2"}))
    check(http.post("/v1/skeletons/morph", files={"bvh": ("c.bvh", FILES["bvh"])},
                    data={"frame0": "0", "frame1": "2", "frames": "2", "format": "nope"}))


def test_broken_multipart_bodies(http):
    boundary = "XyZ"
    part = (f"--{boundary}\r\nContent-Disposition: form-data; name=\"frames\"\r\n\r\n2\r\n").encode()
    cases = [
        ("multipart/form-data", b"no boundary at all"),
        (f"multipart/form-data; boundary={boundary}", b"garbage without parts"),
        (f"multipart/form-data; boundary={boundary}", part),  # never closed
        (f"multipart/form-data; boundary={boundary}", part + f"--{boundary}--\r\n".encode()),  # no files
        (f"multipart/form-data; boundary={boundary}", (part * 40) + f"--{boundary}--\r\n".encode()),
        (f"multipart/form-data; boundary={boundary}",
         "".join(f"--{boundary}\r\nContent-Disposition: form-data; name=\"f{i}\"\r\n\r\n1\r\n" for i in range(100))
         .encode() + f"--{boundary}--\r\n".encode()),
        ("application/xml", b"<mesh/>"),
        ("text/plain", json.dumps(SQUARE).encode()),
    ]
    for path in MORPHS:
        for content_type, body in cases:
            check(post_raw(http, path, body, content_type))
    for path in MORPHS:  # a file where a field belongs, and a field where a file belongs
        check(http.post(path, files={"frames": ("f.txt", b"2"), "pose0": ("a.obj", FILES["obj"])}))
        check(http.post(path, data={"pose0": "not a file", "bvh": "not a file", "frames": "2"},
                        files={"dummy": ("d.txt", b"x")}))


# -- generated bodies -------------------------------------------------------------------------

json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-2**70, 2**70) | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=20),
    lambda children: st.lists(children, max_size=6) | st.dictionaries(st.text(max_size=10), children, max_size=6),
    max_leaves=40)
FIELDS = sorted(set(SQUARE) | set(CHAIN) | {"times", "method", "weld", "candidates", "align", "fps", "format",
                                             "names", "joints"})


def dumps(value) -> bytes:
    return json.dumps(value, allow_nan=True).encode()


@settings(max_examples=120, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True,
          database=None)
@given(path=st.sampled_from(ENDPOINTS), body=json_values)
def test_generated_json_values_never_fail_the_server(server, path, body):
    with httpx.Client(base_url=server.base, timeout=60) as c:
        check(post_raw(c, path, dumps(body)), allow_ok=True)


@settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True,
          database=None)
@given(path=st.sampled_from(MORPHS),
       changes=st.dictionaries(st.sampled_from(FIELDS), json_values, min_size=1, max_size=3),
       drop=st.sets(st.sampled_from(FIELDS), max_size=2))
def test_generated_mutations_of_valid_bodies_never_fail_the_server(server, path, changes, drop):
    base = dict(SQUARE if "meshes" in path else CHAIN)
    body = {k: v for k, v in {**base, **changes}.items() if k not in drop}
    with httpx.Client(base_url=server.base, timeout=60) as c:
        r = post_raw(c, path, dumps(body))
    if check(r, allow_ok=True) == 200:
        assert r.headers["content-type"] in ("application/json", "application/x-ndjson", "text/event-stream",
                                             "application/octet-stream", "model/gltf-binary", "model/gltf+json")


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True,
          database=None)
@given(path=st.sampled_from(ENDPOINTS), data=st.binary(max_size=2000),
       content_type=st.sampled_from(["application/json", "multipart/form-data; boundary=b", "text/plain",
                                     "application/octet-stream", ""]))
def test_generated_bytes_never_fail_the_server(server, path, data, content_type):
    with httpx.Client(base_url=server.base, timeout=60) as c:
        check(post_raw(c, path, data, content_type), allow_ok=True)


# -- schemathesis, fuzzing phase, against the real server -------------------------------------
# tests/test_api_schema.py runs schemathesis's pytest integration (every phase) in process,
# through ASGI. Here its fuzzing phase (positive and negative data drawn by hypothesis from the
# OpenAPI document, as `operation.as_strategy(..., phase=FUZZING)`) goes over real HTTP to the
# real server. (The lazy `schemathesis.pytest.from_fixture` loader needs a pytest internal,
# `Node._nodeid`, that this pytest no longer has, so the strategies are drawn here directly.)

FUZZ_EXAMPLES = 25


def test_schemathesis_fuzzing_phase_against_the_real_server(server):
    schema = schemathesis.openapi.from_url(server.base + "/openapi.json")
    operations = [result.ok() for result in schema.get_all_operations()]
    assert len(operations) == 11  # /healthz, /readyz, /metrics and the eight /v1 operations
    statuses = {}
    for operation in operations:
        strategy = st.one_of(operation.as_strategy(schemathesis.GenerationMode.POSITIVE, phase=TestPhase.FUZZING),
                             operation.as_strategy(schemathesis.GenerationMode.NEGATIVE, phase=TestPhase.FUZZING))

        @settings(max_examples=FUZZ_EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck),
                  derandomize=True, database=None)
        @given(case=strategy)
        def fuzz(case):
            response = case.call(timeout=60)
            statuses.setdefault(operation.label, set()).add(response.status_code)
            assert response.status_code < 500, (case.as_curl_command(), response.text[:300])
            case.validate_response(response, excluded_checks=[positive_data_acceptance])

        fuzz()
    assert set(statuses) == {op.label for op in operations}


def test_still_alive_after_everything(server):
    alive(server)
