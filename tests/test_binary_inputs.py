"""Binary pose arrays in multipart uploads (input `mesh-arrays`): .npy and raw little-endian
parts morph exactly as the same numbers sent as JSON, are refused with a 422 naming the part when
their shape, type or size is wrong, and are read in milliseconds at 166k vertices."""

from __future__ import annotations

import io
import time

import numpy as np
import pytest

from shapespace.io.arrays import read_array
from tests.shapes import grid_sheet, fold

VERTS, FACES = grid_sheet(20, 20)
POSE0 = np.asarray(VERTS, dtype=np.float64)
POSE1 = np.asarray(fold(VERTS, 0.5, 1.0), dtype=np.float64)
FACES = np.asarray(FACES, dtype=np.int64)


def npy(array: np.ndarray) -> bytes:
    out = io.BytesIO()
    np.save(out, array)
    return out.getvalue()


def json_frames(client, faces, pose0, pose1) -> np.ndarray:
    r = client.post("/v1/meshes/morph", json={"faces": faces.tolist(), "pose0": pose0.tolist(),
                                              "pose1": pose1.tolist(), "frames": 3, "format": "json"})
    assert r.status_code == 200, r.text
    return np.array([f["positions"] for f in r.json()["frames"]])


def upload_frames(client, files) -> np.ndarray:
    r = client.post("/v1/meshes/morph", files=files, data={"frames": "3", "format": "json"})
    assert r.status_code == 200, r.text
    return np.array([f["positions"] for f in r.json()["frames"]])


def test_npy_float32_poses_morph_as_their_json(client):
    p0, p1 = POSE0.astype(np.float32), POSE1.astype(np.float32)
    files = {"faces": ("faces.npy", npy(FACES.astype(np.int32))), "pose0": ("a.npy", npy(p0)),
             "pose1": ("b.npy", npy(p1))}
    np.testing.assert_array_equal(upload_frames(client, files),
                                  json_frames(client, FACES, p0.astype(np.float64), p1.astype(np.float64)))


def test_raw_float64_poses_morph_as_their_json(client):
    files = {"faces": ("faces.i64", FACES.astype("<i8").tobytes()), "pose0": ("a.f64", POSE0.astype("<f8").tobytes()),
             "pose1": ("b.f64", POSE1.astype("<f8").tobytes())}
    np.testing.assert_array_equal(upload_frames(client, files), json_frames(client, FACES, POSE0, POSE1))


def test_large_parts_stay_in_memory_and_never_roll_over_to_disk(client, monkeypatch):
    """The body is read whole before the form is parsed, so a part past Starlette's default spool
    size of 1 MB is not written to a temporary file and read back (app.routes.bodies sets the spool size)."""
    import tempfile

    def no_disk(self):
        raise AssertionError("a multipart part rolled over to a temporary file on disk")

    monkeypatch.setattr(tempfile.SpooledTemporaryFile, "rollover", no_disk)
    verts, faces = grid_sheet(300, 300)  # 90,000 vertices: a 2.1 MB float64 pose part
    pose0 = np.asarray(verts, dtype=np.float64)
    pose1 = np.asarray(fold(verts, 0.5, 1.0), dtype=np.float64)
    assert pose0.nbytes > 2 * (1 << 20)
    files = {"faces": ("faces.npy", npy(np.asarray(faces, dtype=np.int32))), "pose0": ("a.npy", npy(pose0)),
             "pose1": ("b.npy", npy(pose1))}
    r = client.post("/v1/meshes/morph", files=files, data={"frames": "2", "format": "f32"})
    assert r.status_code == 200, r.text[:500]


@pytest.mark.parametrize("part, data, words", [
    ("pose0", ("a.f32", b"\x00" * 10), "not whole rows"),
    ("pose0", ("a.npy", npy(np.zeros((4, 2)))), "shape (rows, 3)"),
    ("pose0", ("a.npy", npy(np.zeros((4, 3), dtype=">f8"))), "little-endian floats"),
    ("faces", ("faces.npy", npy(np.zeros((4, 3)))), "little-endian integers"),
    ("pose0", ("a.txt", b"1 2 3"), "this field takes"),
])
def test_bad_parts_are_422_or_415_naming_the_part(client, part, data, words):
    files = {"faces": ("faces.npy", npy(FACES)), "pose0": ("a.npy", npy(POSE0)), "pose1": ("b.npy", npy(POSE1))}
    files[part] = data
    r = client.post("/v1/meshes/morph", files=files, data={"frames": "3"})
    assert r.status_code in (415, 422), r.text
    problem = r.json()
    assert words in problem["detail"] and problem["errors"][0]["field"] == part, problem


def test_mismatched_poses_and_the_vertex_limit(make_client):
    files = {"faces": ("faces.npy", npy(FACES)), "pose0": ("a.npy", npy(POSE0)), "pose1": ("b.npy", npy(POSE1[:-1]))}
    c = make_client()
    r = c.post("/v1/meshes/morph", files=files, data={"frames": "3"})
    assert r.status_code == 422 and r.json()["type"].endswith(":mismatched-poses"), r.text
    small = make_client(max_vertices=100)
    r = small.post("/v1/meshes/morph", files={**files, "pose1": ("b.npy", npy(POSE1))}, data={"frames": "3"})
    assert r.status_code == 422 and "more than the 100 allowed" in r.json()["detail"], r.text


def test_a_166k_vertex_upload_is_read_in_milliseconds():
    n = 166_000
    rng = np.random.default_rng(0)
    pose = rng.normal(size=(n, 3)).astype("<f4")
    faces = rng.integers(0, n, size=(2 * n, 3)).astype("<i4")
    parts = (pose.tobytes(), npy(pose), faces.tobytes())
    best = float("inf")
    for _ in range(5):
        start = time.perf_counter()
        read_array(parts[0], filename="a.f32", what="points", max_rows=n)
        read_array(parts[1], filename="b.npy", what="points", max_rows=n)
        read_array(parts[2], filename="f.i32", what="faces", max_rows=2 * n)
        best = min(best, time.perf_counter() - start)
    print(f"\n166,000 vertices: two poses and 332,000 faces read in {best * 1e3:.1f} ms")
    assert best < 0.1
