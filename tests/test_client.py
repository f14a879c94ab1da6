"""The Python client (clients/python, `shapespace_client`) against the real uvicorn of the session.

Round trips in every format (ndjson, sse, json, f32 streams; glb and gltf documents) for
meshes and skeletons, as arrays and as files, sync and async, checked against the core run
here. The failure paths use real sockets: `RawServer` is a tiny TCP server on loopback that
replays a cut stream, answers 503 before proxying to the real service, stalls, or starts late,
so the client's StreamError, retries, backoff and idle timeout are exercised over a network
connection rather than a mocked transport.

The client is installed by .ci/run (`pip install -e clients/python`); without it, this module
imports it from the checkout.
"""

from __future__ import annotations

import asyncio
import inspect
import json
import socket
import struct
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path

import httpx
import numpy as np
import pytest

import shapespace
from shapespace.io import bvh_poses, read_bvh, read_mesh
from tests import gltf_validator
from tests.shapes import DATA, fold, grid_sheet, random_tree

ROOT = Path(__file__).resolve().parents[1]
try:
    import shapespace_client
except ImportError:  # not installed: use the checkout
    sys.path.insert(0, str(ROOT / "clients" / "python"))
    import shapespace_client

from shapespace_client import (  # noqa: E402
    APIError,
    AsyncClient,
    AsyncFrameStream,
    Client,
    Frame,
    FrameStream,
    ShapespaceError,
    StreamError,
    TransportError,
)

HAND = DATA / "meshes" / "hand"
CACTUS = DATA / "meshes" / "cactus"
BVH = DATA / "bvh" / "01_01.bvh"
CESIUM = DATA / "gltf" / "CesiumMan.glb"
STREAMS = ["ndjson", "f32", "sse", "json"]
F32_ATOL = 1e-6  # float32 of coordinates of order 1

needs_node = pytest.mark.skipif(not gltf_validator.node_available(), reason="node is not on PATH")


def run(coroutine):
    return asyncio.run(coroutine)


# -- inputs and the core's answers -------------------------------------------------------------


def sheet(n: int = 10) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    verts, faces = grid_sheet(n, n)
    return faces, verts, fold(verts, 0.5, 1.2)


def arm() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(7)
    parents = random_tree(12, rng)
    return parents, rng.normal(size=(12, 3)), rng.normal(size=(12, 3))


def expected_mesh(faces, pose0, pose1, times, **options) -> np.ndarray:
    return shapespace.MeshMorph(faces, pose0, pose1, **options)(np.asarray(times, dtype=np.float64))


def hand_pair() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    v0, faces = read_mesh((HAND / "0.off").read_bytes(), filename="0.off")
    v1, _ = read_mesh((HAND / "10.off").read_bytes(), filename="10.off")
    return faces, v0, v1


def check_frames(frames: list[Frame], header: dict, expected: np.ndarray, fmt: str) -> None:
    assert [f.index for f in frames] == list(range(len(expected)))
    assert [f.t for f in frames] == header["times"]
    got = np.stack([f.positions for f in frames])
    if fmt == "f32":
        assert got.dtype == np.float32
        np.testing.assert_allclose(got, expected, rtol=1e-6, atol=F32_ATOL)
    else:
        assert got.dtype == np.float64
        np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


def assert_valid_gltf(data: bytes, name: str) -> None:
    report = gltf_validator.validate(data, name=name)
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)


# -- a real TCP server for the failure paths --------------------------------------------------


class RawServer:
    """A threaded HTTP/1.1 server on loopback: `respond(server, request, conn)` writes raw bytes.

    `request` is ``{"method", "path", "headers", "body"}``; every request is kept in `requests`.
    Each connection serves one request and is closed after `respond` returns.
    """

    def __init__(self, respond: Callable, port: int = 0):
        self.respond = respond
        self.requests: list[dict] = []
        self.sock = socket.socket()
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.sock.bind(("127.0.0.1", port))
        self.sock.listen(16)
        self.port = self.sock.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}"
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self) -> None:
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            threading.Thread(target=self._handle, args=(conn,), daemon=True).start()

    def _handle(self, conn: socket.socket) -> None:
        with conn:
            data = b""
            while b"\r\n\r\n" not in data:
                chunk = conn.recv(65536)
                if not chunk:
                    return
                data += chunk
            head, _, body = data.partition(b"\r\n\r\n")
            lines = head.decode("latin-1").split("\r\n")
            method, path, _ = lines[0].split(" ", 2)
            headers = {k.strip().lower(): v.strip() for k, v in (line.split(":", 1) for line in lines[1:])}
            length = int(headers.get("content-length", 0))
            while len(body) < length:
                chunk = conn.recv(65536)
                if not chunk:
                    break
                body += chunk
            request = {"method": method, "path": path, "headers": headers, "body": body}
            self.requests.append(request)
            try:
                self.respond(self, request, conn)
            except OSError:
                pass

    def close(self) -> None:
        self.sock.close()


def http_response(status: int, body: bytes, content_type: str, extra: dict[str, str] | None = None, *,
                  length: int | None = None) -> bytes:
    """Response bytes with Content-Length (`length` may lie) and Connection: close."""
    reason = {200: "OK", 404: "Not Found", 422: "Unprocessable Entity", 502: "Bad Gateway",
              503: "Service Unavailable"}.get(status, "Status")
    headers = {"Content-Type": content_type, "Content-Length": str(len(body) if length is None else length),
               "Connection": "close", **(extra or {})}
    head = f"HTTP/1.1 {status} {reason}\r\n" + "".join(f"{k}: {v}\r\n" for k, v in headers.items()) + "\r\n"
    return head.encode() + body


def close_delimited(body: bytes, content_type: str) -> bytes:
    """A 200 whose body ends when the connection closes (no length, no chunks): a clean EOF."""
    return f"HTTP/1.1 200 OK\r\nContent-Type: {content_type}\r\nConnection: close\r\n\r\n".encode() + body


def chunked(parts: list[bytes], content_type: str) -> bytes:
    """A chunked 200, properly terminated, whose body is `parts`."""
    head = f"HTTP/1.1 200 OK\r\nContent-Type: {content_type}\r\nTransfer-Encoding: chunked\r\n\r\n".encode()
    return head + b"".join(b"%x\r\n%s\r\n" % (len(p), p) for p in parts if p) + b"0\r\n\r\n"


def proxy_to(base: str) -> Callable:
    """A `respond` that forwards the request to the real service and relays its answer."""

    def respond(server, request, conn):
        headers = {k: v for k, v in request["headers"].items() if k in ("content-type", "accept", "authorization")}
        answer = httpx.request(request["method"], base + request["path"], content=request["body"], headers=headers,
                               timeout=120)
        extra = {k: v for k, v in answer.headers.items() if k == "retry-after"}
        conn.sendall(http_response(answer.status_code, answer.content, answer.headers["content-type"], extra))

    return respond


@pytest.fixture
def raw_server():
    made: list[RawServer] = []

    def make(respond: Callable, port: int = 0) -> RawServer:
        s = RawServer(respond, port)
        made.append(s)
        return s

    yield make
    for s in made:
        s.close()


def recorded_sleeps(client) -> list[float]:
    """Replace the client's sleep by a recorder (no real waiting); the delays asked for."""
    delays: list[float] = []
    if isinstance(client, AsyncClient):
        async def sleep(seconds):
            delays.append(seconds)
    else:
        def sleep(seconds):
            delays.append(seconds)
    client._sleep = sleep
    return delays


def closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def real_body(server: str, fmt: str) -> tuple[bytes, str]:
    """A real stream of the service (the sheet, 4 frames) as bytes, and its content type."""
    faces, p0, p1 = sheet(4)
    body = {"faces": faces.tolist(), "pose0": p0.tolist(), "pose1": p1.tolist(), "frames": 4, "format": fmt}
    r = httpx.post(server + "/v1/meshes/morph", json=body, timeout=60)
    assert r.status_code == 200
    return r.content, r.headers["content-type"]


# -- the package's surface ---------------------------------------------------------------------


def test_one_exception_tree_and_docstrings_everywhere():
    for error in (APIError, TransportError, StreamError):
        assert issubclass(error, ShapespaceError)
    for name in shapespace_client.__all__:
        obj = getattr(shapespace_client, name)
        if inspect.isclass(obj) or inspect.isfunction(obj):
            assert inspect.getdoc(obj), name
            for attr, member in vars(obj).items():
                if not attr.startswith("_") and (inspect.isfunction(member) or isinstance(member, property)):
                    assert inspect.getdoc(member), f"{name}.{attr}"
    assert shapespace_client.__doc__
    public = lambda cls: {n for n, m in vars(cls).items() if not n.startswith("_") and inspect.isfunction(m)}
    assert public(Client) - {"close"} == public(AsyncClient) - {"aclose"}
    assert public(FrameStream) - {"close"} == public(AsyncFrameStream) - {"aclose"}


def test_idle_timeout_not_total_and_bearer_key(raw_server):
    with Client("http://127.0.0.1:1", timeout=7.0, connect_timeout=2.0) as client:
        timeout = client._http.timeout
        assert (timeout.read, timeout.connect, timeout.write) == (7.0, 2.0, 7.0)
    seen = raw_server(lambda s, req, conn: conn.sendall(http_response(200, b'{"status":"ok"}', "application/json")))
    with Client(seen.url, api_key="s3cret") as client:
        assert client.health() == {"status": "ok"}
    assert seen.requests[0]["headers"]["authorization"] == "Bearer s3cret"


def test_health_info_stats_sync_and_async(server):
    with Client(server) as client:
        assert client.health() == {"status": "ok"}
        info = client.info()
        assert "lsq" in info["methods"] and set(info["formats"]) >= {"ndjson", "f32", "glb", "gltf"}
        assert "frames_decoded" in client.stats()

    async def go():
        async with AsyncClient(server) as client:
            return await client.health(), await client.info()

    health, info_async = run(go())
    assert health == {"status": "ok"} and info_async["name"] == info["name"]


# -- round trips -------------------------------------------------------------------------------


@pytest.mark.parametrize("fmt", STREAMS)
def test_mesh_arrays_every_stream_format_sync_and_async(server, fmt):
    faces, p0, p1 = sheet()
    times = [0.0, 0.3, 0.3, 1.0, 0.5]
    expected = expected_mesh(faces, p0, p1, times)
    with Client(server) as client:
        with client.morph_mesh(faces, p0, p1, times=times, format=fmt) as frames:
            assert frames.format == fmt and frames.header["kind"] == "mesh"
            assert frames.header["faces"] == faces.tolist() and frames.header["count"] == len(p0)
            got = list(frames)
        assert frames.done and frames.closed and frames.response.is_closed
    check_frames(got, frames.header, expected, fmt)

    async def go():
        async with AsyncClient(server) as client:
            async with client.morph_mesh(faces, p0, p1, times=times, format=fmt) as stream:
                return stream.header, [f async for f in stream]

    header, got_async = run(go())
    check_frames(got_async, header, expected, fmt)


@pytest.mark.parametrize("fmt", STREAMS)
def test_skeleton_arrays_every_stream_format_sync_and_async(server, fmt):
    parents, p0, p1 = arm()
    expected = shapespace.SkeletonMorph(parents, p0, p1)(np.linspace(0, 1, 7))
    names = [f"bone{i}" for i in range(len(parents))]
    with Client(server) as client:
        stream = client.morph_skeleton(parents, p0, p1, frames=7, names=names, format=fmt)
        got = list(stream)  # no with-block: closed at the end record
        assert stream.closed and stream.done
    assert stream.header["names"] == names and stream.header["parents"] == parents.tolist()
    check_frames(got, stream.header, expected, fmt)

    async def go():
        async with AsyncClient(server) as client:
            stream = client.morph_skeleton(parents, p0, p1, frames=7, format=fmt)
            frames = [f async for f in stream]
            return stream, frames

    stream_async, got_async = run(go())
    assert stream_async.closed
    check_frames(got_async, stream_async.header, expected, fmt)


@pytest.mark.parametrize("fmt", ["ndjson", "f32"])
def test_mesh_files_sync_and_async(server, fmt):
    faces, v0, v1 = hand_pair()
    expected = expected_mesh(faces, v0, v1, np.linspace(0, 1, 5), weld=True)
    with Client(server) as client:
        with client.morph_mesh_files(HAND / "0.off", HAND / "10.off", frames=5, format=fmt) as frames:
            got = list(frames)
    assert frames.header["faces"] == faces.tolist()
    check_frames(got, frames.header, expected, fmt)

    async def go():
        async with AsyncClient(server) as client:
            source0 = ("0.off", (HAND / "0.off").read_bytes())  # in-memory upload
            async with client.morph_mesh_files(source0, HAND / "10.off", frames=5, format=fmt) as stream:
                return stream.header, await stream.collect()

    header, positions = run(go())
    assert positions.shape == (5, len(v0), 3)
    check_frames([Frame(i, t, p) for i, (t, p) in enumerate(zip(header["times"], positions))], header, expected, fmt)


def test_skeleton_files_bvh_and_skinned_gltf(server):
    clip = read_bvh(BVH.read_bytes(), filename=BVH.name)
    positions, _ = bvh_poses(clip, [0, 600])
    expected = shapespace.SkeletonMorph(clip.parents, positions[0], positions[1])(np.linspace(0, 1, 6))
    with Client(server) as client:
        for fmt in ("ndjson", "f32"):
            with client.morph_skeleton_file(BVH, frame0=0, frame1=600, frames=6, format=fmt) as frames:
                got = list(frames)
            assert frames.header["names"] == list(clip.names)
            check_frames(got, frames.header, expected, fmt)
            if frames.header.get("orientations") and fmt == "ndjson":
                assert all(f.orientations.shape == (len(clip.names), 4) for f in got)
        with client.morph_skeleton_file(CESIUM, time0=0.0, time1=1.0, frames=4) as frames:
            got = list(frames)
        assert len(got) == 4 and got[0].positions.shape == (frames.header["count"], 3)


def test_skeleton_rotations_come_back_as_orientations(server):
    parents, p0, p1 = arm()
    identity = np.tile([0.0, 0.0, 0.0, 1.0], (len(parents), 1))
    turned = np.tile([0.0, 0.0, np.sin(0.4), np.cos(0.4)], (len(parents), 1))
    with Client(server) as client:
        frames = list(client.morph_skeleton(parents, p0, p1, frames=3, rotations0=identity, rotations1=turned))
    for frame in frames:
        assert frame.orientations.shape == (len(parents), 4)
        np.testing.assert_allclose(np.linalg.norm(frame.orientations, axis=1), 1.0, atol=1e-9)


def test_auto_format_is_f32_above_5000_vertices(server):
    faces, p0, p1 = sheet(80)  # 6,561 vertices
    small_faces, s0, s1 = sheet(5)
    with Client(server) as client:
        big = client.morph_mesh(faces, p0, p1, frames=2, method="linear")
        small = client.morph_mesh(small_faces, s0, s1, frames=2)
        assert (big.format, small.format) == ("f32", "ndjson")
        assert big.collect().dtype == np.float32 and small.collect().dtype == np.float64
        assert client.morph_mesh(faces, p0, p1, frames=2, format="ndjson").format == "ndjson"
        # uploads: the vertex count is read from the file's header
        assert client.morph_mesh_files(CACTUS / "cactus0.ply", CACTUS / "cactus5.ply", frames=2).format == "f32"
        assert client.morph_mesh_files(HAND / "0.off", HAND / "10.off", frames=2).format == "ndjson"
    for path in [HAND / "0.off", CACTUS / "cactus0.ply", DATA / "meshes" / "horse-gallop" / "0001.obj"]:
        vertices, _ = read_mesh(path.read_bytes(), filename=path.name)
        assert shapespace_client.count_vertices(path.name, path.read_bytes()) == len(vertices)


@needs_node
def test_glb_and_gltf_documents_sync_and_async(server, tmp_path):
    faces, p0, p1 = sheet(6)
    parents, s0, s1 = arm()
    with Client(server) as client:
        mesh_glb = client.morph_mesh(faces, p0, p1, frames=5).download("glb")
        path = client.morph_skeleton_file(BVH, frame0=0, frame1=300, frames=8).write(tmp_path / "walk.gltf")
    assert mesh_glb[:4] == b"glTF"
    assert json.loads(path.read_bytes())["asset"]["version"] == "2.0"

    async def go():
        async with AsyncClient(server) as client:
            a = await client.morph_mesh_files(HAND / "0.off", HAND / "10.off", frames=4).download("gltf")
            b = await client.morph_skeleton(parents, s0, s1, frames=6).write(tmp_path / "arm.glb")
            return a, b

    hand_gltf, arm_path = run(go())
    for data, name in [(mesh_glb, "sheet.glb"), (path.read_bytes(), "walk.gltf"), (hand_gltf, "hand.gltf"),
                       (arm_path.read_bytes(), "arm.glb")]:
        assert_valid_gltf(data, name)


def test_encode_matches_the_core(server):
    faces, p0, p1 = sheet(4)
    parents, s0, s1 = arm()
    with Client(server) as client:
        mesh = client.encode_mesh(faces, p0, p1)
        skeleton = client.encode_skeleton(parents, s0, names=[f"j{i}" for i in range(len(parents))])
    morph = shapespace.MeshMorph(faces, p0, p1, method="linear")
    np.testing.assert_allclose(mesh["point0"]["edge_lengths"], morph.point0.edge_lengths, rtol=1e-12)
    assert skeleton["point1"] is None and skeleton["names"][0] == "j0"

    async def go():
        async with AsyncClient(server) as client:
            return await client.encode_mesh(faces, p0, p1)

    assert run(go()) == mesh


# -- errors ------------------------------------------------------------------------------------


def test_4xx_is_api_error_with_field(server):
    faces, p0, p1 = sheet(3)
    bad = faces.copy()
    bad[2, 1] = 999
    with Client(server) as client:
        with pytest.raises(APIError) as caught:
            list(client.morph_mesh(bad, p0, p1, frames=3))
        err = caught.value
        assert err.status == 422 and err.is_client_error and err.field == "faces" and err.index == 2
        assert err.slug == "index-out-of-range" and err.problem["status"] == 422 and "999" in err.detail
        with pytest.raises(APIError) as caught:
            with client.morph_mesh_files(HAND / "0.off", CACTUS / "cactus0.ply", frames=3):
                pass
        assert caught.value.field == "pose1" and caught.value.slug == "mismatched-poses"
        with pytest.raises(APIError) as caught:
            client.morph_mesh(faces, p0, p1, frames=3, method="nope").download()
        assert caught.value.field == "method"
    with Client(server + "/nowhere") as client:
        with pytest.raises(APIError) as caught:
            client.health()
        assert caught.value.status == 404

    async def go():
        async with AsyncClient(server) as client:
            async with client.morph_mesh(bad, p0, p1, frames=3):
                pass

    with pytest.raises(APIError) as caught:
        run(go())
    assert caught.value.field == "faces"


def test_a_non_problem_error_page_is_api_error_too(raw_server):
    page = raw_server(lambda s, req, conn: conn.sendall(http_response(502, b"<html>bad gateway</html>", "text/html")))
    with Client(page.url) as client:
        with pytest.raises(APIError) as caught:
            client.info()
    assert caught.value.status == 502 and caught.value.problem is None and "bad gateway" in caught.value.detail


def test_misuse_is_refused_before_sending():
    faces, p0, p1 = sheet(2)
    with Client("http://127.0.0.1:1") as client:
        with pytest.raises(ValueError, match="exactly one of frames"):
            client.morph_mesh(faces, p0, p1)
        with pytest.raises(ValueError, match="exactly one of frames"):
            client.morph_mesh(faces, p0, p1, frames=3, times=[0, 1])
        with pytest.raises(ValueError, match=r"download\('glb'\)"):
            client.morph_mesh(faces, p0, p1, frames=3, format="glb")
        broken = p0.copy()
        broken[1, 2] = np.nan
        with pytest.raises(ValueError, match=r"pose0\[1\]"):
            client.morph_mesh(faces, broken, p1, frames=3)
        stream = client.morph_mesh(faces, p0, p1, frames=3)
        with pytest.raises(RuntimeError, match="not open"):
            stream.header


# -- streams that end badly, over a real socket --------------------------------------------------


def test_cut_ndjson_stream_raises_after_the_frames_it_had(server, raw_server):
    body, media = real_body(server, "ndjson")
    lines = body.split(b"\n")
    assert json.loads(lines[-2])["type"] == "end"
    without_end = b"\n".join(lines[:3]) + b"\n"  # header and two frames, then EOF
    cut = raw_server(lambda s, req, conn: conn.sendall(close_delimited(without_end, media)))
    with Client(cut.url) as client:
        stream = client.morph_mesh(*sheet(4), frames=4, format="ndjson")
        seen = []
        with pytest.raises(StreamError, match="without its end record") as caught:
            for frame in stream:
                seen.append(frame.index)
        assert seen == [0, 1] and caught.value.frames == 2 and stream.closed
    assert len(cut.requests) == 1  # frames had been yielded: no retry

    async def go():
        async with AsyncClient(cut.url) as client:
            async with client.morph_mesh(*sheet(4), frames=4, format="ndjson") as stream:
                return [f async for f in stream]

    with pytest.raises(StreamError, match="without its end record"):
        run(go())


@pytest.mark.parametrize("case", ["mid-record", "lying-length", "chunked-no-end", "wrong-count", "error-record"])
def test_broken_f32_and_ndjson_streams(server, raw_server, case):
    f32, f32_media = real_body(server, "f32")
    ndjson, nd_media = real_body(server, "ndjson")
    (header_len,) = struct.unpack_from("<I", f32, 4)
    first_record = 8 + header_len
    if case == "mid-record":
        fmt, payload = "f32", close_delimited(f32[:first_record + 40], f32_media)
    elif case == "lying-length":  # Content-Length promises more than is sent: the connection breaks
        fmt, payload = "f32", http_response(200, f32[:-12], f32_media, length=len(f32))
    elif case == "chunked-no-end":  # a well-terminated chunked body that lacks the end record
        lines = ndjson.split(b"\n")
        fmt, payload = "ndjson", chunked([line + b"\n" for line in lines[:-2]], nd_media)
    elif case == "wrong-count":
        lines = ndjson.split(b"\n")
        fmt, payload = "ndjson", close_delimited(b"\n".join(lines[:2] + [b'{"type":"end","frames":1}', b""]),
                                                  nd_media)
    else:
        error = json.dumps({"type": "error", "status": 500, "title": "Internal Server Error",
                            "detail": "decoding failed"}).encode()
        error += b" " * (-len(error) % 4)
        fmt, payload = "f32", close_delimited(f32[:first_record] + struct.pack("<II", 3, len(error)) + error, f32_media)
    cut = raw_server(lambda s, req, conn: conn.sendall(payload))
    with Client(cut.url, retries=0) as client:
        with pytest.raises(StreamError) as caught:
            with client.morph_mesh(*sheet(4), frames=4, format=fmt) as stream:
                for _ in stream:
                    pass
        assert stream.closed
    if case == "error-record":
        assert caught.value.status == 500 and caught.value.detail == "decoding failed"

    async def go():
        async with AsyncClient(cut.url, retries=0) as client:
            return await client.morph_mesh(*sheet(4), frames=4, format=fmt).collect()

    with pytest.raises(StreamError):
        run(go())


def test_idle_timeout_cuts_a_stall_but_not_a_slow_steady_stream(server, raw_server):
    body, media = real_body(server, "ndjson")
    lines = [line + b"\n" for line in body.split(b"\n")[:-1]]

    def trickle(pause: float, stall_after: int | None):
        def respond(s, req, conn):
            conn.sendall(f"HTTP/1.1 200 OK\r\nContent-Type: {media}\r\nConnection: close\r\n\r\n".encode())
            for i, line in enumerate(lines):
                if stall_after is not None and i == stall_after:
                    time.sleep(3.0)
                conn.sendall(line)
                time.sleep(pause)
        return respond

    steady = raw_server(trickle(0.3, None))  # 6 records over ~1.8 s, never idle for 1 s
    with Client(steady.url, timeout=1.0) as client:
        started = time.monotonic()
        assert len(client.morph_mesh(*sheet(4), frames=4).collect()) == 4
        assert time.monotonic() - started > 1.2
    stalled = raw_server(trickle(0.0, 2))
    with Client(stalled.url, timeout=1.0) as client:
        with pytest.raises(StreamError, match="idle"):
            client.morph_mesh(*sheet(4), frames=4).collect()

    def slow_document(s, req, conn):  # a document's first byte comes after the whole computation
        time.sleep(1.5)
        conn.sendall(http_response(200, b"glTF" + bytes(16), "model/gltf-binary"))

    slow = raw_server(slow_document)
    with Client(slow.url, timeout=0.5, retries=0) as client:
        with pytest.raises(TransportError) as caught:
            client.morph_mesh(*sheet(2), frames=3).download("glb")
        assert isinstance(caught.value.__cause__, httpx.ReadTimeout)
        assert client.morph_mesh(*sheet(2), frames=3).download("glb", timeout=5)[:4] == b"glTF"


def test_stream_closes_its_response_when_left_early(server):
    faces, p0, p1 = sheet(6)
    with Client(server) as client:
        with client.morph_mesh(faces, p0, p1, frames=20) as stream:
            for frame in stream:
                break
        assert stream.closed and stream.response.is_closed and not stream.done
        with pytest.raises(StreamError, match="closed"):
            next(stream)
        # the pool is not leaking: many early exits in a row still work
        for _ in range(30):
            with client.morph_mesh(faces, p0, p1, frames=20) as stream:
                next(stream)
        assert client.health() == {"status": "ok"}


# -- retries -----------------------------------------------------------------------------------


def test_refused_connection_is_retried_a_bounded_number_of_times():
    port = closed_port()
    with Client(f"http://127.0.0.1:{port}", retries=3, backoff=0.01) as client:
        delays = recorded_sleeps(client)
        with pytest.raises(TransportError) as caught:
            client.morph_mesh(*sheet(2), frames=3).collect()
    assert caught.value.attempts == 4 and delays == [0.01, 0.02, 0.04]
    assert isinstance(caught.value.__cause__, httpx.ConnectError)

    async def go():
        async with AsyncClient(f"http://127.0.0.1:{port}", retries=2, backoff=0.01) as client:
            delays = recorded_sleeps(client)
            try:
                await client.health()
            except TransportError as exc:
                return exc.attempts, delays

    assert run(go()) == (3, [0.01, 0.02])


def test_a_server_that_starts_late_is_reached_by_retrying(server, raw_server):
    port = closed_port()
    started = threading.Event()

    def start_later():
        time.sleep(0.6)
        raw_server(proxy_to(server), port=port)
        started.set()

    threading.Thread(target=start_later, daemon=True).start()
    faces, p0, p1 = sheet(5)
    with Client(f"http://127.0.0.1:{port}", retries=8, backoff=0.1, max_backoff=0.4) as client:
        t0 = time.monotonic()
        with client.morph_mesh(faces, p0, p1, frames=3) as stream:
            got = stream.collect()
        assert time.monotonic() - t0 >= 0.5 and started.is_set()
    np.testing.assert_allclose(got, expected_mesh(faces, p0, p1, [0, 0.5, 1]), rtol=1e-12, atol=1e-12)


def test_503_is_retried_honouring_retry_after_up_to_the_cap(server, raw_server):
    proxy = proxy_to(server)
    busy = json.dumps({"type": "urn:shapespace:problem:overloaded", "title": "Service Unavailable", "status": 503,
                       "detail": "queue full", "errors": []}).encode()

    def twice_busy(s, req, conn):
        if len(s.requests) <= 2:
            conn.sendall(http_response(503, busy, "application/problem+json", {"Retry-After": "2"}))
        else:
            proxy(s, req, conn)

    flaky = raw_server(twice_busy)
    with Client(flaky.url, retries=3, backoff=0.01) as client:
        delays = recorded_sleeps(client)
        assert len(client.morph_mesh(*sheet(3), frames=3).collect()) == 3
    assert len(flaky.requests) == 3 and delays == [2.0, 2.0]

    always = raw_server(lambda s, req, conn: conn.sendall(
        http_response(503, busy, "application/problem+json", {"Retry-After": "3600"})))
    with Client(always.url, retries=2, max_backoff=5.0) as client:
        delays = recorded_sleeps(client)
        with pytest.raises(APIError) as caught:
            client.info()
    assert caught.value.status == 503 and caught.value.slug == "overloaded"
    assert len(always.requests) == 3 and delays == [5.0, 5.0]

    refused = raw_server(proxy)
    with Client(refused.url, retries=3) as client:
        with pytest.raises(APIError):
            client.morph_mesh(*sheet(2), frames=3, method="nope").collect()
    assert len(refused.requests) == 1  # a 4xx is never retried


def test_a_connection_broken_before_the_answer_is_retried(server, raw_server):
    """A worker killed with the request (the connection closes with no status line) is retried,
    with the backoff of a refused connection, and the real server's answer comes back."""
    proxy = proxy_to(server)

    def dies_once(s, req, conn):
        if len(s.requests) > 1:
            proxy(s, req, conn)  # else: the connection closes without an answer

    flaky = raw_server(dies_once)
    faces, p0, p1 = sheet(3)
    with Client(flaky.url, retries=2, backoff=0.01) as client:
        delays = recorded_sleeps(client)
        got = client.morph_mesh(faces, p0, p1, frames=3).collect()  # before: TransportError RemoteProtocolError
    assert len(flaky.requests) == 2 and delays == [0.01]
    np.testing.assert_allclose(got, expected_mesh(faces, p0, p1, [0, 0.5, 1]), rtol=1e-12, atol=1e-12)

    async def go():
        gone = raw_server(lambda s, req, conn: None)
        async with AsyncClient(gone.url, retries=1, backoff=0.01) as client:
            recorded_sleeps(client)
            with pytest.raises(TransportError) as caught:
                await client.health()
        return caught.value.attempts, len(gone.requests)

    assert run(go()) == (2, 2)  # bounded: retries + 1 attempts, then the error
