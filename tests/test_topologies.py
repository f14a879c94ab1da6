"""Faces by topology id (shapespace/topologies.py, PUT /v1/meshes/topologies, the `topology` field).

The id is checked against hashlib directly (SHA-256 of the faces as little-endian int64); a
morph or encode that names stored faces answers what the same request with the faces answers;
an unknown or evicted id is a 404 that says to send the faces again; the store is LRU by bytes;
bodies meet the same limits, admission and API keys as the other routes.
"""

from __future__ import annotations

import hashlib
import io

import numpy as np
import pytest

from shapespace.errors import IndexRangeError, InputShapeError, LimitExceededError
from shapespace.topologies import FaceStore, check_faces, process_store, topology_id
from tests.shapes import fold, grid_sheet

VERTS, FACES = grid_sheet(6, 6)
POSE0 = np.asarray(VERTS, dtype=np.float64)
POSE1 = np.asarray(fold(VERTS, 0.5, 1.0), dtype=np.float64)
FACES = np.asarray(FACES, dtype=np.int64)
TOPOLOGIES = "/v1/meshes/topologies"


def sha(faces) -> str:
    return "sha256:" + hashlib.sha256(np.asarray(faces, dtype="<i8").tobytes()).hexdigest()


def npy(array: np.ndarray) -> bytes:
    out = io.BytesIO()
    np.save(out, array)
    return out.getvalue()


def morph_body(**fields) -> dict:
    return {"pose0": POSE0.tolist(), "pose1": POSE1.tolist(), "frames": 4, "format": "json", **fields}


def frames_of(response) -> np.ndarray:
    assert response.status_code == 200, response.text
    return np.array([f["positions"] for f in response.json()["frames"]])


@pytest.fixture(autouse=True)
def empty_store():
    process_store().clear()
    yield
    process_store().clear()


# -- core -------------------------------------------------------------------------------------


def test_the_id_is_sha256_of_little_endian_int64_rows():
    assert topology_id(FACES) == sha(FACES)
    assert topology_id(FACES.astype(np.int32)) == topology_id(FACES.tolist()) == sha(FACES)
    assert topology_id(FACES[::-1]) != topology_id(FACES)
    assert len(topology_id(FACES)) == len("sha256:") + 64
    with pytest.raises(InputShapeError):
        topology_id(FACES.reshape(-1))


def test_store_is_lru_by_bytes_and_counts():
    a, b, c = FACES[:10], FACES[:20], FACES[10:30]
    store = FaceStore(12 * 30)  # 30 triangles as int32
    assert store.put(a) == (sha(a), True)
    assert store.put(b) == (sha(b), True) and store.bytes == 12 * 30
    assert store.put(a) == (sha(a), False)  # refreshed: b is now the oldest
    assert store.put(c) == (sha(c), True)
    assert sha(b) not in store and sha(a) in store and sha(c) in store
    got = store.get(sha(a))
    np.testing.assert_array_equal(got, a)
    assert got.dtype == np.int64
    assert store.get(sha(b)) is None
    assert store.put(FACES[:31]) == (sha(FACES[:31]), None)  # over the whole bound: not kept
    assert store.counts == {"stored": 3, "hit": 1, "miss": 1, "evict": 1}
    store.resize(12 * 20)  # a (10) is the newest, c (20) the oldest: c goes
    assert sha(a) in store and sha(c) not in store and store.bytes == 12 * 10
    store.resize(0)
    assert len(store) == 0 and store.put(a)[1] is None


@pytest.mark.parametrize("faces, error, words", [
    (np.zeros((0, 3), dtype=int), InputShapeError, "m >= 1"),
    (np.zeros((4, 2), dtype=int), InputShapeError, "shape (m, 3)"),
    (np.zeros((4, 3)), InputShapeError, "integers"),
    (np.array([[0, 1, 2], [0, -1, 2]]), IndexRangeError, "faces[1]"),
    (np.array([[0, 1, 2], [0, 1, 100]]), IndexRangeError, "outside [0, 100)"),
    (np.zeros((801, 3), dtype=int), LimitExceededError, "801 triangles"),
])
def test_check_faces_refuses_bad_faces(faces, error, words):
    with pytest.raises(error, match=None) as info:
        check_faces(faces, max_vertices=100, max_faces=800)
    assert words in str(info.value) and info.value.field == "faces"


# -- service ----------------------------------------------------------------------------------


def test_put_json_then_morph_and_encode_by_id_equal_the_faces(client):
    r = client.put(TOPOLOGIES, json={"faces": FACES.tolist()})
    assert r.status_code == 201, r.text
    assert r.json() == {"id": sha(FACES), "face_count": len(FACES)}
    assert r.headers["location"] == f"{TOPOLOGIES}/{sha(FACES)}"
    again = client.put(TOPOLOGIES, json={"faces": FACES.tolist()})
    assert again.status_code == 200 and again.json() == r.json()
    got = client.get(r.headers["location"])
    assert got.status_code == 200 and got.json() == {"id": sha(FACES), "face_count": len(FACES)}
    by_id = frames_of(client.post("/v1/meshes/morph", json=morph_body(topology=sha(FACES))))
    by_faces = frames_of(client.post("/v1/meshes/morph", json=morph_body(faces=FACES.tolist())))
    np.testing.assert_array_equal(by_id, by_faces)
    assert np.abs(by_id[0] - POSE0).max() < 1e-9
    encode = {"pose0": POSE0.tolist(), "pose1": POSE1.tolist()}
    e1 = client.post("/v1/meshes/encode", json={**encode, "topology": sha(FACES)})
    e2 = client.post("/v1/meshes/encode", json={**encode, "faces": FACES.tolist()})
    assert e1.status_code == 200 and e1.json() == e2.json()


@pytest.mark.parametrize("part", [("faces.npy", npy(FACES.astype(np.int32))),
                                  ("faces.i64", FACES.astype("<i8").tobytes()),
                                  ("faces.u32", FACES.astype("<u4").tobytes())])
def test_put_binary_parts_give_the_same_id(client, part):
    r = client.put(TOPOLOGIES, files={"faces": part})
    assert r.status_code == 201 and r.json()["id"] == sha(FACES), r.text
    files = {"pose0": ("a.npy", npy(POSE0)), "pose1": ("b.f64", POSE1.astype("<f8").tobytes())}
    upload = client.post("/v1/meshes/morph", files=files, data={"topology": sha(FACES), "frames": "4",
                                                                "format": "json"})
    np.testing.assert_array_equal(frames_of(upload),
                                  frames_of(client.post("/v1/meshes/morph", json=morph_body(faces=FACES.tolist()))))


def test_a_morph_with_faces_stores_them_for_later_requests(client):
    assert client.get(f"{TOPOLOGIES}/{sha(FACES)}").status_code == 404
    first = frames_of(client.post("/v1/meshes/morph", json=morph_body(faces=FACES.tolist())))
    assert client.get(f"{TOPOLOGIES}/{sha(FACES)}").json()["face_count"] == len(FACES)
    np.testing.assert_array_equal(frames_of(client.post("/v1/meshes/morph", json=morph_body(topology=sha(FACES)))),
                                  first)
    # faces a morph refused are not stored
    bad = FACES.copy()
    bad[0, 0] = len(POSE0) + 5
    assert client.post("/v1/meshes/morph", json=morph_body(faces=bad.tolist())).status_code == 422
    assert client.get(f"{TOPOLOGIES}/{sha(bad)}").status_code == 404


def test_unknown_id_is_a_404_saying_to_send_the_faces_again(client):
    unknown = "sha256:" + "ab" * 32
    for r in (client.post("/v1/meshes/morph", json=morph_body(topology=unknown)),
              client.post("/v1/meshes/encode", json={"pose0": POSE0.tolist(), "topology": unknown}),
              client.post("/v1/meshes/morph", files={"pose0": ("a.npy", npy(POSE0)), "pose1": ("b.npy", npy(POSE1))},
                          data={"topology": unknown, "frames": "3"}),
              client.get(f"{TOPOLOGIES}/{unknown}")):
        assert r.status_code == 404, r.text
        problem = r.json()
        assert r.headers["content-type"].startswith("application/problem+json")
        assert problem["type"].endswith(":unknown-topology") and problem["errors"][0]["field"] == "topology"
        assert "send the faces again" in problem["detail"] and "PUT /v1/meshes/topologies" in problem["detail"]


@pytest.mark.parametrize("value", ["sha256:" + "AB" * 32, "sha256:abc", "md5:" + "0" * 32, 12])
def test_a_malformed_id_is_a_422(client, value):
    r = client.post("/v1/meshes/morph", json=morph_body(topology=value))
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "topology", r.text


def test_faces_and_topology_together_must_agree(client):
    agree = client.post("/v1/meshes/morph", json=morph_body(faces=FACES.tolist(), topology=sha(FACES)))
    assert agree.status_code == 200
    other = np.ascontiguousarray(FACES[:, [0, 2, 1]])
    r = client.post("/v1/meshes/morph", json=morph_body(faces=other.tolist(), topology=sha(FACES)))
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "topology"
    assert sha(other) in r.json()["detail"]
    files = {"faces": ("f.npy", npy(other)), "pose0": ("a.npy", npy(POSE0)), "pose1": ("b.npy", npy(POSE1))}
    r = client.post("/v1/meshes/morph", files=files, data={"topology": sha(FACES), "frames": "3"})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "topology", r.text
    neither = client.post("/v1/meshes/morph", json=morph_body())
    assert neither.status_code == 422 and {e["field"] for e in neither.json()["errors"]} >= {"faces"}


def test_a_topology_with_mesh_files_or_models_is_refused(client, tmp_path):
    client.put(TOPOLOGIES, json={"faces": FACES.tolist()})
    obj = "".join(f"v {x} {y} {z}\n" for x, y, z in POSE0).encode()
    r = client.post("/v1/meshes/morph", files={"pose0": ("a.obj", obj), "pose1": ("b.obj", obj)},
                    data={"topology": sha(FACES), "frames": "3"})
    assert r.status_code in (415, 422) and r.json()["errors"][0]["field"] in ("pose0", "topology"), r.text
    r = client.post("/v1/meshes/morph", files={"model": ("m.glb", b"glTF")}, data={"topology": sha(FACES)})
    assert r.status_code == 422 and "topology goes with binary array poses" in r.json()["detail"], r.text


def test_an_evicted_id_is_a_404_and_the_counters_say_so(make_client):
    small = make_client(topology_store_bytes=12 * len(FACES))  # one mesh's faces
    assert small.put(TOPOLOGIES, json={"faces": FACES.tolist()}).status_code == 201
    other = np.ascontiguousarray(FACES[:, [1, 2, 0]])
    assert small.put(TOPOLOGIES, json={"faces": other.tolist()}).status_code == 201
    assert small.post("/v1/meshes/morph", json=morph_body(topology=sha(FACES))).status_code == 404
    assert small.post("/v1/meshes/morph", json=morph_body(topology=sha(other))).status_code == 200
    too_big = small.put(TOPOLOGIES, json={"faces": np.vstack([FACES, FACES]).tolist()})
    assert too_big.status_code == 422 and "topology_store_bytes" in too_big.json()["detail"]
    metrics = {line.split()[0]: float(line.split()[1]) for line in small.get("/metrics").text.splitlines()
               if line.startswith("shapespace_topology_store_total")}
    assert metrics['shapespace_topology_store_total{event="stored"}'] >= 2
    assert metrics['shapespace_topology_store_total{event="evict"}'] >= 1
    assert metrics['shapespace_topology_store_total{event="miss"}'] >= 1
    assert metrics['shapespace_topology_store_total{event="hit"}'] >= 1
    process_store(64 * 1024 * 1024)


def test_put_bodies_meet_the_limits(make_client):
    limited = make_client(max_vertices=30)
    many = np.tile(FACES, (20, 1))  # 6,000 commas: more than faces of 30 vertices can need
    r = limited.put(TOPOLOGIES, content=b'{"faces": ' + str(many.tolist()).encode() + b"}",
                    headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "faces", r.text
    r = limited.put(TOPOLOGIES, json={"faces": FACES.tolist()})  # indices up to 48 >= 30
    assert r.status_code == 422 and r.json()["type"].endswith(":index-out-of-range"), r.text
    tiny = make_client(max_body_bytes=400)
    r = tiny.put(TOPOLOGIES, json={"faces": FACES.tolist()})
    assert r.status_code == 413, r.text
    r = tiny.put(TOPOLOGIES, content=b"faces", headers={"content-type": "text/plain"})
    assert r.status_code == 415
    r = limited.put(TOPOLOGIES, files={"pose0": ("a.npy", npy(POSE0))})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "pose0", r.text
    r = limited.put(TOPOLOGIES, files={"faces": ("f.npy", npy(POSE0))})
    assert r.status_code == 422 and "integers" in r.json()["detail"], r.text


def test_the_topology_routes_need_the_api_key(make_client):
    keyed = make_client(api_keys=["k1"])
    assert keyed.put(TOPOLOGIES, json={"faces": FACES.tolist()}).status_code == 401
    assert keyed.get(f"{TOPOLOGIES}/{sha(FACES)}").status_code == 401
    r = keyed.put(TOPOLOGIES, json={"faces": FACES.tolist()}, headers={"Authorization": "Bearer k1"})
    assert r.status_code == 201
