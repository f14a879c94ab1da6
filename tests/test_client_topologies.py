"""The Python client sends a mesh's faces once (topology ids) and sends the clip fields.

Against real uvicorn servers: the session's (default settings) and one whose store of faces
holds a single small mesh (`SHAPESPACE_TOPOLOGY_STORE_BYTES`), so that ids are evicted. What
went over the wire is read from the requests themselves (an httpx event hook), and the id is
checked against hashlib; frames are compared with those of a request that carried the faces.
"""

from __future__ import annotations

import asyncio
import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import serve
from tests.shapes import fold, grid_sheet

ROOT = Path(__file__).resolve().parents[1]
try:
    import shapespace_client
except ImportError:  # not installed: use the checkout
    sys.path.insert(0, str(ROOT / "clients" / "python"))
    import shapespace_client

from shapespace_client import TOPOLOGY_HEADER, AsyncClient, Client, topology_id  # noqa: E402
from tests.glb import glb_json

VERTS, FACES = grid_sheet(8, 8)
FACES = np.asarray(FACES, dtype=np.int64)
POSE0 = np.asarray(VERTS, dtype=np.float64)
POSE1 = np.asarray(fold(VERTS, 0.5, 1.0), dtype=np.float64)
OTHER = np.ascontiguousarray(FACES[:, [1, 2, 0]])  # the same triangles, another id
STORE_BYTES = 12 * len(FACES)  # the store keeps one of them (int32 (m, 3))


def sha(faces) -> str:
    return "sha256:" + hashlib.sha256(np.asarray(faces, dtype="<i8").tobytes()).hexdigest()


class Recorder:
    """The requests a client sent: method, path, JSON body (None for others), header, size."""

    def __init__(self) -> None:
        self.sent: list[dict] = []

    def __call__(self, request) -> None:
        content = request.content if request.headers.get("content-type") == "application/json" else b""
        self.sent.append({"method": request.method, "path": request.url.path, "bytes": len(content),
                          "body": json.loads(content) if content else None,
                          "topology": request.headers.get(TOPOLOGY_HEADER)})

    async def hook(self, request) -> None:
        self(request)

    def faces_sent(self) -> list[bool]:
        return [r["body"] is not None and "faces" in r["body"] for r in self.sent]


def recorded(client) -> Recorder:
    recorder = Recorder()
    hook = recorder.hook if isinstance(client, AsyncClient) else recorder
    client._http.event_hooks = {"request": [hook], "response": []}
    return recorder


@pytest.fixture(scope="module")
def small_store():
    with serve({"SHAPESPACE_TOPOLOGY_STORE_BYTES": str(STORE_BYTES)}) as base:
        yield base


def test_the_client_id_is_the_service_id():
    assert topology_id(FACES) == topology_id(FACES.astype(np.int32).tolist()) == sha(FACES)


def test_second_morph_sends_the_id_not_the_faces_and_gives_the_same_frames(server):
    with Client(server) as client:
        sent = recorded(client)
        first = client.morph_mesh(FACES, POSE0, POSE1, frames=4, format="ndjson").collect()
        second = client.morph_mesh(FACES, POSE0, POSE1, frames=4, format="ndjson").collect()
    np.testing.assert_array_equal(first, second)
    assert np.abs(first[0] - POSE0).max() < 1e-9 and np.abs(first[-1] - POSE1).max() < 1e-9
    assert sent.faces_sent() == [True, False]
    assert sent.sent[1]["body"]["topology"] == sha(FACES)
    assert [r["topology"] for r in sent.sent] == [sha(FACES)] * 2
    faces_json = len(json.dumps(FACES.tolist(), separators=(",", ":")))
    assert sent.sent[1]["bytes"] <= sent.sent[0]["bytes"] - faces_json + len('"topology":"",') + 71


def test_async_twin_and_encode_and_documents_reuse_the_id(server):
    async def go():
        async with AsyncClient(server) as client:
            sent = recorded(client)
            a = await client.encode_mesh(OTHER, POSE0, POSE1)
            b = await client.encode_mesh(OTHER, POSE0, POSE1)
            frames = await client.morph_mesh(OTHER, POSE0, POSE1, frames=3, format="f32").collect()
            glb = await client.morph_mesh(OTHER, POSE0, POSE1, frames=3).download("glb")
            return sent, a, b, frames, glb

    sent, a, b, frames, glb = asyncio.run(go())
    assert a == b and frames.shape == (3, len(POSE0), 3) and glb[:4] == b"glTF"
    assert sent.faces_sent() == [True, False, False, False]
    assert all(r["topology"] == sha(OTHER) for r in sent.sent)


def test_put_topology_then_no_faces_at_all(server):
    faces = np.ascontiguousarray(FACES[::-1])
    with Client(server) as client:
        sent = recorded(client)
        assert client.put_topology(faces) == {"id": sha(faces), "face_count": len(faces)}
        frames = client.morph_mesh(faces, POSE0, POSE1, frames=3).collect()
    assert [r["method"] for r in sent.sent] == ["PUT", "POST"] and sent.faces_sent() == [True, False]
    assert frames.shape == (3, len(POSE0), 3)


def test_reuse_off_sends_the_faces_every_time_with_the_header(server):
    with Client(server, reuse_topologies=False) as client:
        sent = recorded(client)
        for _ in range(2):
            client.morph_mesh(FACES, POSE0, POSE1, frames=3).collect()
    assert sent.faces_sent() == [True, True] and {r["topology"] for r in sent.sent} == {sha(FACES)}


def test_an_evicted_id_is_sent_again_with_its_faces_once(small_store):
    with Client(small_store) as client:
        sent = recorded(client)
        first = client.morph_mesh(FACES, POSE0, POSE1, frames=4).collect()
        client.morph_mesh(OTHER, POSE0, POSE1, frames=4).collect()  # evicts FACES on the service
        again = client.morph_mesh(FACES, POSE0, POSE1, frames=4).collect()
    np.testing.assert_array_equal(first, again)
    # faces, faces, the id (404 unknown-topology), the faces once more
    assert sent.faces_sent() == [True, True, False, True]
    assert sent.sent[2]["body"]["topology"] == sha(FACES)


def test_async_recovers_too_and_gives_up_on_ids_the_service_cannot_keep(small_store):
    big = np.vstack([FACES, OTHER])  # larger than the whole store: never kept

    async def go():
        async with AsyncClient(small_store) as client:
            sent = recorded(client)
            for _ in range(2 + shapespace_client._base.MAX_TOPOLOGY_MISSES):
                await client.morph_mesh(big, POSE0, POSE1, frames=3).collect()
            return sent

    sent = asyncio.run(go())
    misses = shapespace_client._base.MAX_TOPOLOGY_MISSES
    # faces; then per morph the id (404) and the faces, until the misses are used up; then faces only
    assert sent.faces_sent() == [True] + [False, True] * misses + [True]


# -- timeline, interpolation, name --------------------------------------------------------------




def test_clip_fields_reach_the_header_and_the_document(server):
    times = [0.0, 0.1, 1.0]
    with Client(server) as client:
        with client.morph_mesh(FACES, POSE0, POSE1, times=times, fps=10.0, timeline="times",
                               interpolation="LINEAR", name="fold-walk") as stream:
            stream.collect()
            header = stream.header
        glb = client.morph_mesh(FACES, POSE0, POSE1, times=times, fps=10.0, timeline="times",
                                interpolation="LINEAR", name="fold-walk").download("glb")
        plain = client.morph_mesh(FACES, POSE0, POSE1, times=times, fps=10.0)
        with plain:
            plain.collect()
            default = plain.header
    assert header["name"] == "fold-walk" and header["interpolation"] == "LINEAR" and header["timeline"] == "times"
    # times timeline: frame i at times[i] * (k - 1) / fps seconds
    np.testing.assert_allclose(header["key_times"], [t * 2 / 10.0 for t in times])
    assert default["name"] == "shapespace-morph" and default["timeline"] == "uniform"
    np.testing.assert_allclose(default["key_times"], [0.0, 0.1, 0.2])
    doc = glb_json(glb)
    (animation,) = doc["animations"]
    assert animation["name"] == "fold-walk"
    assert {s["interpolation"] for s in animation["samplers"]} == {"LINEAR"}


def test_clip_fields_on_skeletons_and_files(server, tmp_path):
    parents = [-1, 0, 1]
    p0 = [[0, 0, 0], [0, 1, 0], [0, 2, 0]]
    p1 = [[0, 0, 0], [0, 1, 0], [1, 1.5, 0]]
    obj0, obj1 = tmp_path / "a.obj", tmp_path / "b.obj"
    for path, pose in ((obj0, POSE0), (obj1, POSE1)):
        path.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in pose)
                        + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in FACES))

    async def go():
        async with AsyncClient(server) as client:
            s = client.morph_skeleton(parents, p0, p1, frames=3, interpolation="STEP", name="arm")
            async with s:
                await s.collect()
            f = client.morph_mesh_files(obj0, obj1, times=[0, 0.5, 1], timeline="times", name="from-files")
            async with f:
                await f.collect()
            return s.header, f.header

    skeleton, files = asyncio.run(go())
    assert skeleton["name"] == "arm" and skeleton["interpolation"] == "STEP"
    assert files["name"] == "from-files" and files["timeline"] == "times"
    with pytest.raises(TypeError):
        Client(server).morph_mesh(FACES, POSE0, POSE1, frames=3, name=5)
