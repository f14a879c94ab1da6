"""POST /v1/skeletons/morph and /v1/skeletons/encode in process: JSON, BVH and skinned glTF.

Frames are compared with the core's `SkeletonMorph` on the same poses; bone lengths at every
frame are checked against the interpolated lengths (Theorem 2: exact up to rounding).
"""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest

import shapespace
from scipy.spatial.transform import Rotation

from shapespace.io import read_skin_poses
from tests import oracles
from tests.shapes import DATA, random_tree

BVH = DATA / "bvh" / "01_01.bvh"
CESIUM = DATA / "gltf" / "CesiumMan.glb"
FOX = DATA / "gltf" / "Fox.glb"


def random_skeleton(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    return random_tree(n, rng), rng.normal(size=(n, 3)), rng.normal(size=(n, 3))


def bone_lengths(frames: np.ndarray, parents: np.ndarray) -> np.ndarray:
    child = np.flatnonzero(parents >= 0)
    return np.linalg.norm(frames[:, child] - frames[:, parents[child]], axis=-1)


@pytest.mark.parametrize("fmt", ["json", "ndjson", "sse", "f32"])
def test_skeleton_stream_matches_core(client, decode_stream, fmt):
    parents, p0, p1 = random_skeleton(150)
    r = client.post("/v1/skeletons/morph", json={"parents": parents.tolist(), "pose0": p0.tolist(),
                                                  "pose1": p1.tolist(), "frames": 200, "format": fmt})
    assert r.status_code == 200, r.text
    header, frames, end = decode_stream(r.content, fmt)
    assert end == {"type": "end", "frames": 200}
    assert header["kind"] == "skeleton" and header["count"] == 150 and header["method"] is None
    assert header["parents"] == parents.tolist() and header["names"] == [f"joint_{i}" for i in range(150)]
    assert header["diagnostics"] == {"joints": 150, "zero_length_bones": 0, "rigid_parts": 0, "alignment": "best_fit"}
    assert header["orientations"] is False  # no rotations given: frames carry positions only
    assert b'"orientations":[' not in r.content
    times = np.linspace(0, 1, 200)
    morph = shapespace.SkeletonMorph(parents, p0, p1)
    tol = 1e-5 if fmt == "f32" else 1e-12
    np.testing.assert_allclose(frames, morph(times), atol=tol, rtol=tol)
    l0, l1 = bone_lengths(p0[None], parents)[0], bone_lengths(p1[None], parents)[0]
    np.testing.assert_allclose(bone_lengths(frames, parents), (1 - times)[:, None] * l0 + times[:, None] * l1,
                               rtol=tol * 10, atol=tol * 10)


def test_named_joints_and_glb(client):
    joints = [{"name": "hips", "parent": None}, {"name": "spine", "parent": "hips"},
              {"name": "head", "parent": "spine"}, {"name": "arm", "parent": "spine"}]
    p0 = [[0, 0, 0], [0, 1, 0], [0, 2, 0], [1, 1, 0]]
    p1 = [[0, 0, 0], [0, 1, 0], [0.5, 1.8, 0], [0.7, 1.7, 0]]
    r = client.post("/v1/skeletons/morph", json={"joints": joints, "pose0": p0, "pose1": p1, "frames": 3,
                                                  "format": "ndjson"})
    assert r.status_code == 200, r.text
    header = json.loads(r.text.splitlines()[0])
    assert header["names"] == ["hips", "spine", "head", "arm"] and header["parents"] == [-1, 0, 1, 1]
    glb = client.post("/v1/skeletons/morph", json={"joints": joints, "pose0": p0, "pose1": p1, "frames": 3,
                                                    "format": "glb"})
    assert glb.status_code == 200 and glb.headers["content-type"] == "model/gltf-binary"
    assert glb.headers["content-disposition"] == 'attachment; filename="skeleton-morph.glb"'
    doc = json.loads(glb.content[20:20 + struct.unpack_from("<I", glb.content, 12)[0]])
    assert [node["name"] for node in doc["nodes"][:4]] == ["hips", "spine", "head", "arm"]
    assert doc["skins"][0]["joints"] == [0, 1, 2, 3]


def test_names_with_parents(client):
    two = {"parents": [-1, 0], "pose0": [[0, 0, 0], [1, 0, 0]], "pose1": [[0, 0, 0], [0, 1, 0]], "frames": 2}
    r = client.post("/v1/skeletons/morph", json={**two, "names": ["a", "b"]})
    assert r.json()["header"]["names"] == ["a", "b"]
    r = client.post("/v1/skeletons/morph", json={**two, "names": ["a"]})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "names"


@pytest.mark.parametrize("skeleton, field, index, words", [
    ({"parents": [-1, 2, 1]}, "parents", 1, "cycle"),
    ({"parents": [-1, -1, 0]}, "parents", 1, "one root"),
    ({"parents": [-1, 0, 5]}, "parents", 2, "outside"),
    ({"parents": [-1, 0, 2**64]}, "parents", 2, "less than or equal to 2147483647"),
    ({"joints": [{"name": "a"}, {"name": "b", "parent": "c"}, {"name": "c", "parent": "b"}]}, "joints", 1, "cycle"),
    ({"joints": [{"name": "a"}, {"name": "b", "parent": "x"}, {"name": "c", "parent": "a"}]}, "joints", 1, "'x'"),
    ({"joints": [{"name": "a"}, {"name": "a", "parent": "a"}, {"name": "c", "parent": "a"}]}, "joints", 1, "twice"),
    ({"parents": [-1, 0, 1], "joints": [{"name": "a"}]}, "parents", None, "exactly one"),
    ({"joints": [{"name": "a"}, {"name": "b", "parent": "a"}, {"name": "c", "parent": "a"}], "names": ["x"] * 3},
     "names", None, "names go with parents"),
])
def test_hierarchy_errors(client, skeleton, field, index, words):
    pose = [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
    r = client.post("/v1/skeletons/morph", json={**skeleton, "pose0": pose, "pose1": pose, "frames": 2})
    assert r.status_code == 422, r.text
    problem = r.json()
    assert words in problem["detail"]
    assert problem["errors"][0]["field"] == field and problem["errors"][0]["index"] == index


def test_pose_count_must_match(client):
    r = client.post("/v1/skeletons/morph", json={"parents": [-1, 0, 1], "pose0": [[0, 0, 0]] * 2,
                                                  "pose1": [[0, 0, 0]] * 3, "frames": 2})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "pose0"


def test_encode(client):
    parents, p0, p1 = random_skeleton(12, seed=3)
    r = client.post("/v1/skeletons/encode", json={"parents": parents.tolist(), "pose0": p0.tolist(),
                                                   "pose1": p1.tolist()})
    assert r.status_code == 200, r.text
    out = r.json()
    morph = shapespace.SkeletonMorph(parents, p0, p1)
    assert out["root"] == morph.topology.root and out["bones"] == morph.topology.bones.tolist()
    assert out["bone_parents"] == parents[morph.topology.bones].tolist()
    for key, point in (("point0", morph.point0), ("point1", morph.point1)):
        np.testing.assert_allclose(out[key]["root"], point.root)
        np.testing.assert_allclose(out[key]["lengths"], point.lengths)
        np.testing.assert_allclose(out[key]["directions"], point.directions)
        np.testing.assert_allclose(out[key]["spherical"], point.spherical)
    bones = np.asarray(out["bones"])
    np.testing.assert_allclose(out["point0"]["lengths"], np.linalg.norm(p0[bones] - p0[parents[bones]], axis=1))
    np.testing.assert_allclose(out["alignment"]["center1"], p1[morph.topology.root])  # alignment turns about the root
    only0 = client.post("/v1/skeletons/encode", json={"parents": parents.tolist(), "pose0": p0.tolist()}).json()
    assert only0["point1"] is None and only0["point0"] == out["point0"]


def test_bvh_upload(client, decode_stream):
    data = BVH.read_bytes()
    r = client.post("/v1/skeletons/morph", files={"bvh": ("01_01.bvh", data)},
                    data={"frame0": "0", "frame1": "600", "frames": "4", "format": "f32"})
    assert r.status_code == 200, r.text
    header, frames, _ = decode_stream(r.content, "f32")  # f32: positions only, even with orientations
    # the reference poses come from the independent BVH reader of tests/oracles.py, not bvh_poses
    clip = oracles.read_bvh(BVH)
    (p0, m0), (p1, m1) = clip.pose(0), clip.pose(600)
    assert header["names"] == clip.names and header["parents"] == clip.parents
    assert header["orientations"] is True
    local = shapespace.SkeletonMorph(clip.parents, p0, p1, rotations0=Rotation.from_matrix(m0).as_quat(),
                                     rotations1=Rotation.from_matrix(m1).as_quat())(np.linspace(0, 1, 4))
    np.testing.assert_allclose(frames, local, rtol=1e-6, atol=1e-4)
    np.testing.assert_allclose(frames[0], p0, atol=1e-4)
    np.testing.assert_allclose(frames[-1], p1, atol=1e-4)
    assert np.abs(clip.pose(1)[0] - p0).max() > 1e-2 and np.abs(clip.pose(601)[0] - p1).max() > 1e-2

    missing = client.post("/v1/skeletons/morph", files={"bvh": ("01_01.bvh", data)}, data={"frames": "2"})
    assert missing.status_code == 422 and "missing: frame1" in missing.json()["detail"]
    assert [e["field"] for e in missing.json()["errors"]] == ["frame1"]
    default = client.post("/v1/skeletons/morph", files={"bvh": ("01_01.bvh", data)},
                          data={"frame1": "600", "frames": "4", "format": "f32"})
    assert default.status_code == 200, default.text  # frame0 defaults to 0, as on the command line
    assert decode_stream(default.content, "f32")[1].tolist() == frames.tolist()
    beyond = client.post("/v1/skeletons/morph", files={"bvh": ("01_01.bvh", data)},
                         data={"frame0": "0", "frame1": "9999", "frames": "2"})
    assert beyond.status_code == 422 and "2751" in beyond.json()["detail"]
    truncated = client.post("/v1/skeletons/morph", files={"bvh": ("cut.bvh", data[: len(data) // 3])},
                            data={"frame0": "0", "frame1": "1", "frames": "2"})
    assert truncated.status_code == 422 and "cut.bvh" in truncated.json()["detail"]
    wrong = client.post("/v1/skeletons/morph", files={"bvh": ("clip.txt", data)},
                        data={"frame0": "0", "frame1": "1", "frames": "2"})
    assert wrong.status_code == 415


def test_skinned_gltf_upload(client, decode_stream):
    data = CESIUM.read_bytes()
    r = client.post("/v1/skeletons/morph", files={"model": ("CesiumMan.glb", data)},
                    data={"time0": "0.25", "time1": "1.5", "times": "0,0.5,1", "format": "ndjson"})
    assert r.status_code == 200, r.text
    header, frames, _ = decode_stream(r.content, "ndjson")
    poses = read_skin_poses(data, filename="CesiumMan.glb", times=(0.25, 1.5))
    assert header["count"] == len(poses.names) == 19 and header["orientations"] is True
    local = shapespace.SkeletonMorph(poses.parents, poses.positions[0], poses.positions[1],
                                     rotations0=poses.rotations[0], rotations1=poses.rotations[1])
    times = np.array([0, 0.5, 1])
    np.testing.assert_allclose(frames, local(times), rtol=1e-12, atol=1e-12)
    model = oracles.read_gltf(CESIUM)  # the ends against the independent glTF reader
    np.testing.assert_allclose(frames[0], model.skin_pose(0.25)[2], atol=1e-9)
    np.testing.assert_allclose(frames[-1], model.skin_pose(1.5)[2], atol=1e-9)
    got = np.array([json.loads(line)["orientations"] for line in r.text.splitlines()[1:-1]])
    np.testing.assert_allclose(np.abs(np.einsum("tij,tij->ti", got, local.orientations(times))), 1.0, atol=1e-12)
    late = client.post("/v1/skeletons/morph", files={"model": ("CesiumMan.glb", data)},
                       data={"time0": "0", "time1": "9", "frames": "2"})
    assert late.status_code == 422 and "outside the animation" in late.json()["detail"]


def test_gltf_animation_by_name(client, decode_stream):
    data = FOX.read_bytes()
    r = client.post("/v1/skeletons/morph", files={"model": ("Fox.glb", data)},
                    data={"time0": "0", "time1": "0.5", "animation": "Walk", "frames": "2", "format": "ndjson"})
    assert r.status_code == 200, r.text
    _, frames, _ = decode_stream(r.content, "ndjson")
    poses = read_skin_poses(data, filename="Fox.glb", times=(0.0, 0.5), animation="Walk")
    np.testing.assert_allclose(frames[0], poses.positions[0], atol=1e-9 * np.abs(poses.positions).max())
    walk = oracles.read_gltf(FOX)  # by name: the Walk clip, not animation 0 (Survey)
    for frame, t in ((frames[0], 0.0), (frames[-1], 0.5)):
        np.testing.assert_allclose(frame, walk.skin_pose(t, "Walk")[2], atol=1e-9 * np.abs(poses.positions).max())
    assert np.abs(walk.skin_pose(0.5, "Survey")[2] - walk.skin_pose(0.5, "Walk")[2]).max() > 1.0
    unknown = client.post("/v1/skeletons/morph", files={"model": ("Fox.glb", data)},
                          data={"time0": "0", "time1": "0.5", "animation": "Dance", "frames": "2"})
    assert unknown.status_code == 422 and "Walk" in unknown.json()["detail"]


def test_upload_needs_exactly_one_file(client):
    r = client.post("/v1/skeletons/morph", data={"frames": "2"}, files={"other": ("x.bvh", b"HIERARCHY")})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "other"
    both = client.post("/v1/skeletons/morph", data={"frames": "2", "frame0": "0", "frame1": "1"},
                       files={"bvh": ("a.bvh", BVH.read_bytes()), "model": ("m.glb", CESIUM.read_bytes())})
    assert both.status_code == 422 and "exactly one input" in both.json()["detail"]
    assert [e["field"] for e in both.json()["errors"]] == ["bvh", "model"]
