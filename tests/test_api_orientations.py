"""Joint orientations through POST /v1/skeletons/morph: JSON rotations, BVH and glTF skins.

A JSON request with `rotations0` and `rotations1` (and every BVH or skinned-glTF upload) has
orientations: json, ndjson and sse frames carry `"orientations"` (unit quaternions xyzw per
joint, from the core's swing-twist interpolation), the header says `"orientations": true`,
f32 frames stay positions only (the conftest decoder checks the record length), and glb/gltf
joints rotate. Frames are compared with the core's `SkeletonMorph` on the same inputs.
"""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import shapespace
from app import translate
from shapespace.io import bvh_poses, read_bvh, read_skin_poses
from app.settings import Settings
from shapespace.io.registry import output
from tests import gltf_validator
from tests.conftest import PARSERS
from tests.shapes import DATA, random_tree
from tests.glb import accessor, glb_parts

BVH = DATA / "bvh" / "01_01.bvh"
CESIUM = DATA / "gltf" / "CesiumMan.glb"

needs_node = pytest.mark.skipif(shutil.which("node") is None, reason="node is not on PATH")

# A straight arm along +x; the elbow (joint 1) rolls its forearm 90 degrees about +x in pose 1.
ARM = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.5, 0.0, 0.0]]
IDENTITY = [[0.0, 0.0, 0.0, 1.0]] * 4
ROLLED = [IDENTITY[0], Rotation.from_rotvec([np.pi / 2, 0, 0]).as_quat().tolist(), IDENTITY[2], IDENTITY[3]]
TWIST = {"parents": [-1, 0, 1, 2], "pose0": ARM, "pose1": ARM, "rotations0": IDENTITY, "rotations1": ROLLED}


def records(data: bytes, fmt: str) -> tuple[dict, list[dict], dict]:
    """(header, frame records, last record) of any stream format."""
    header, *frames, last = PARSERS[fmt](data)
    assert header["type"] == "header" and last["type"] == "end", last
    assert [f["type"] for f in frames] == ["frame"] * len(frames)
    return header, frames, last


def orientations(frames: list[dict]) -> np.ndarray:
    return np.array([f["orientations"] for f in frames], dtype=np.float64)


def same_rotation(a: np.ndarray, b: np.ndarray, atol: float) -> None:
    """Quaternions a and b (..., 4) are the same rotations: equal up to sign."""
    np.testing.assert_allclose(np.abs(np.einsum("...i,...i->...", a, b)), 1.0, atol=atol)


# -- JSON requests ----------------------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["json", "ndjson", "sse"])
def test_pure_twist_rolls_the_forearm(client, fmt):
    r = client.post("/v1/skeletons/morph", json={**TWIST, "frames": 11, "format": fmt})
    assert r.status_code == 200, r.text
    header, frames, end = records(r.content, fmt)
    assert header["orientations"] is True and end == {"type": "end", "frames": 11}
    t = np.array(header["times"])
    np.testing.assert_allclose(np.array([f["positions"] for f in frames]), np.broadcast_to(ARM, (11, 4, 3)),
                               atol=1e-12)
    o = orientations(frames)
    assert o.shape == (11, 4, 4)
    np.testing.assert_allclose(np.linalg.norm(o, axis=-1), 1.0, atol=1e-12)
    roll = Rotation.from_quat(o[:, 1]).as_rotvec()
    np.testing.assert_allclose(roll[:, 0], t * np.pi / 2, atol=1e-9)
    np.testing.assert_allclose(roll[:, 1:], 0.0, atol=1e-9)
    np.testing.assert_allclose(np.abs(o[:, [0, 2, 3], 3]), 1.0, atol=1e-9)  # the other joints do not turn
    assert (np.einsum("tij,tij->ti", o[1:], o[:-1]) > 0).all()


def test_twist_frames_match_the_core_with_alignment(client):
    rng = np.random.default_rng(5)
    parents = random_tree(20, rng)
    p0, p1 = rng.normal(size=(20, 3)), rng.normal(size=(20, 3))
    q0, q1 = Rotation.random(20, random_state=1).as_quat(), Rotation.random(20, random_state=2).as_quat()
    r = client.post("/v1/skeletons/morph", json={"parents": parents.tolist(), "pose0": p0.tolist(),
                                                  "pose1": p1.tolist(), "rotations0": q0.tolist(),
                                                  "rotations1": q1.tolist(), "frames": 9, "format": "ndjson"})
    assert r.status_code == 200, r.text
    _, frames, _ = records(r.content, "ndjson")
    morph = shapespace.SkeletonMorph(parents, p0, p1, rotations0=q0, rotations1=q1)
    times = np.linspace(0, 1, 9)
    np.testing.assert_allclose(np.array([f["positions"] for f in frames]), morph(times), atol=1e-12)
    o = orientations(frames)
    same_rotation(o, morph.orientations(times), atol=1e-12)
    same_rotation(o[0], q0, atol=1e-9)
    same_rotation(o[-1], q1, atol=1e-9)


def test_signs_stay_continuous_across_decoding_batches(client):
    n = 500  # 40 frames per decoding step, so 120 frames take 3 steps
    rng = np.random.default_rng(11)
    parents = random_tree(n, rng)
    p0, p1 = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    q0 = Rotation.random(n, random_state=3).as_quat() * np.where(rng.random(n) < 0.5, -1, 1)[:, None]
    q1 = Rotation.random(n, random_state=4).as_quat()
    r = client.post("/v1/skeletons/morph", json={"parents": parents.tolist(), "pose0": p0.tolist(),
                                                  "pose1": p1.tolist(), "rotations0": q0.tolist(),
                                                  "rotations1": q1.tolist(), "frames": 120, "format": "ndjson"})
    assert r.status_code == 200, r.text
    _, frames, _ = records(r.content, "ndjson")
    o = orientations(frames)
    np.testing.assert_allclose(np.linalg.norm(o, axis=-1), 1.0, atol=1e-12)
    assert (np.einsum("tij,tij->ti", o[1:], o[:-1]) > 0).all()
    same_rotation(o, shapespace.SkeletonMorph(parents, p0, p1, rotations0=q0, rotations1=q1).orientations(
        np.linspace(0, 1, 120)), atol=1e-12)


def test_decode_follows_the_previous_batch_sign():
    job = translate.skeleton_job_from_json(json.dumps({**TWIST, "frames": 4}).encode(), None, Settings())
    assert job.orientations
    positions, first = job.decode(np.array([0.0, 0.5]))
    np.testing.assert_allclose(positions, job.morph(np.array([0.0, 0.5])))
    _, plain = job.decode(np.array([0.75, 1.0]), first[-1])
    previous = first[-1].copy()
    previous[1] *= -1.0  # as if the batch before had ended with the other sign of joint 1
    _, follow = job.decode(np.array([0.75, 1.0]), previous)
    np.testing.assert_array_equal(follow[:, 1], -plain[:, 1])
    np.testing.assert_array_equal(follow[:, [0, 2, 3]], plain[:, [0, 2, 3]])
    assert (np.einsum("ij,ij->i", follow[0], previous) > 0).all()
    no_rotations = {k: v for k, v in TWIST.items() if not k.startswith("rotations")}
    job = translate.skeleton_job_from_json(json.dumps({**no_rotations, "frames": 2}).encode(), None, Settings())
    assert not job.orientations and job.decode(np.array([0.5]))[1] is None


def test_without_rotations_the_header_says_false(client, decode_stream):
    plain = {k: v for k, v in TWIST.items() if not k.startswith("rotations")}
    for fmt in ("json", "ndjson", "sse", "f32"):
        r = client.post("/v1/skeletons/morph", json={**plain, "frames": 3, "format": fmt})
        assert r.status_code == 200, r.text
        header, _, _ = decode_stream(r.content, fmt)
        assert header["orientations"] is False
        assert b'"orientations":[' not in r.content


def test_f32_carries_positions_only(client, decode_stream):
    """The header says the morph has orientations; the frame records keep the positions-only
    layout (payload 16 + 12 * count bytes, checked by the conftest decoder)."""
    r = client.post("/v1/skeletons/morph", json={**TWIST, "frames": 5, "format": "f32"})
    assert r.status_code == 200, r.text
    header, frames, end = decode_stream(r.content, "f32")
    assert header["orientations"] is True and end == {"type": "end", "frames": 5}
    np.testing.assert_allclose(frames, np.broadcast_to(ARM, (5, 4, 3)), atol=1e-6)


def test_text_output_estimate_counts_the_orientations(make_client):
    k, n = 3, 4
    plain, rotated = (output("ndjson").estimate("skeleton", n, k, 0, o) for o in (False, True))
    assert rotated > plain
    c = make_client(max_output_bytes=(plain + rotated) // 2)
    ok = c.post("/v1/skeletons/morph", json={**{k_: v for k_, v in TWIST.items() if not k_.startswith("rot")},
                                             "frames": k, "format": "ndjson"})
    assert ok.status_code == 200, ok.text
    big = c.post("/v1/skeletons/morph", json={**TWIST, "frames": k, "format": "ndjson"})
    assert big.status_code == 422 and big.json()["type"].endswith("output-too-large")
    assert c.post("/v1/skeletons/morph", json={**TWIST, "frames": k, "format": "f32"}).status_code == 200


# -- errors -----------------------------------------------------------------------------------


def _with(change: dict) -> dict:
    return {k: v for k, v in {**TWIST, "frames": 3, **change}.items() if v is not None}


@pytest.mark.parametrize("change, status_type, field, index, words", [
    ({"rotations1": None}, "invalid-request", "rotations1", None, "rotations1 is missing"),
    ({"rotations0": None}, "invalid-request", "rotations0", None, "rotations0 is missing"),
    ({"rotations0": IDENTITY[:3]}, "invalid-shape", "rotations0", None, "(4, 4)"),
    ({"rotations1": ROLLED + [IDENTITY[0]]}, "invalid-shape", "rotations1", None, "got (5, 4)"),
    ({"rotations1": []}, "invalid-shape", "rotations1", None, "(4, 4)"),
    ({"rotations1": ROLLED[:2] + [[0, 0, 0, 0]] + ROLLED[3:]}, "non-finite", "rotations1", 2, "rotations1[2]"),
    ({"rotations0": [[1e-9, 0, 0, 0]] + IDENTITY[1:]}, "non-finite", "rotations0", 0, "non-zero quaternion"),
    ({"rotations0": IDENTITY[:1] + [[0, 0, False, 1]] + IDENTITY[2:]}, "invalid-request", "rotations0", 1,
     "rotations0[1][2]: expected a number, got false"),
    ({"rotations0": IDENTITY[:1] + [[0, 0, "1", 1]] + IDENTITY[2:]}, "invalid-request", "rotations0", 1,
     'got "1"'),
    ({"rotations1": [[0, 0, 1]] + ROLLED[1:]}, "invalid-request", "rotations1", 0, "at least 4 items"),
    ({"rotations1": [[0, 0, 0, 1, 0]] + ROLLED[1:]}, "invalid-request", "rotations1", 0, "too many items"),
    ({"rotations1": [1, 2, 3, 4]}, "invalid-request", "rotations1", 0, "expected a list"),
    ({"rotations1": [[0, 0, 1e16, 1]] + ROLLED[1:]}, "invalid-request", "rotations1", 0, "less than or equal"),
])
def test_rotation_errors(client, change, status_type, field, index, words):
    r = client.post("/v1/skeletons/morph", json=_with(change))
    assert r.status_code == 422, r.text
    assert r.headers["content-type"] == "application/problem+json"
    problem = r.json()
    assert problem["type"] == "urn:shapespace:problem:" + status_type, problem
    assert words in problem["detail"], problem["detail"]
    assert problem["errors"][0]["field"] == field and problem["errors"][0]["index"] == index, problem["errors"]


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity", "1e999"])
def test_non_finite_quaternion_tokens_are_refused(client, token):
    rotations1 = ROLLED[:1] + [[0.5, "TOKEN", 0.0, 0.5]] + ROLLED[2:]
    body = json.dumps(_with({"rotations1": rotations1})).replace('"TOKEN"', token)
    r = client.post("/v1/skeletons/morph", content=body.encode(), headers={"content-type": "application/json"})
    assert r.status_code == 422, r.text
    error = r.json()["errors"][0]
    assert error["field"] == "rotations1" and error["index"] == 1 and "finite number" in error["message"]


def test_encode_takes_no_rotations(client):
    r = client.post("/v1/skeletons/encode", json={"parents": [-1, 0, 1, 2], "pose0": ARM,
                                                   "rotations0": IDENTITY})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "rotations0"


# -- uploads ----------------------------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["json", "sse"])
def test_bvh_upload_has_orientations(client, fmt):
    data = BVH.read_bytes()
    r = client.post("/v1/skeletons/morph", files={"bvh": ("01_01.bvh", data)},
                    data={"frame0": "0", "frame1": "600", "times": "0,0.25,0.5,1", "format": fmt})
    assert r.status_code == 200, r.text
    header, frames, _ = records(r.content, fmt)
    assert header["orientations"] is True
    clip = read_bvh(data, filename="01_01.bvh")
    positions, rotations = bvh_poses(clip, [0, 600])
    o = orientations(frames)
    assert o.shape == (4, len(clip.names), 4)
    np.testing.assert_allclose(np.linalg.norm(o, axis=-1), 1.0, atol=1e-12)
    same_rotation(o[0], rotations[0], atol=1e-9)
    same_rotation(o[-1], rotations[1], atol=1e-9)
    morph = shapespace.SkeletonMorph(clip.parents, positions[0], positions[1], rotations0=rotations[0],
                                     rotations1=rotations[1])
    same_rotation(o, morph.orientations(np.array([0, 0.25, 0.5, 1])), atol=1e-12)


def test_bvh_upload_as_f32_says_orientations(client, decode_stream):
    r = client.post("/v1/skeletons/morph", files={"bvh": ("01_01.bvh", BVH.read_bytes())},
                    data={"frame0": "0", "frame1": "600", "frames": "3", "format": "f32"})
    assert r.status_code == 200, r.text
    header, frames, _ = decode_stream(r.content, "f32")
    assert header["orientations"] is True and frames.shape == (3, header["count"], 3)


def test_skinned_gltf_upload_has_orientations(client):
    data = CESIUM.read_bytes()
    r = client.post("/v1/skeletons/morph", files={"model": ("CesiumMan.glb", data)},
                    data={"time0": "0", "time1": "1", "frames": "5", "format": "ndjson"})
    assert r.status_code == 200, r.text
    header, frames, _ = records(r.content, "ndjson")
    assert header["orientations"] is True
    poses = read_skin_poses(data, filename="CesiumMan.glb", times=(0.0, 1.0))
    o = orientations(frames)
    np.testing.assert_allclose(np.linalg.norm(o, axis=-1), 1.0, atol=1e-12)
    same_rotation(o[0], poses.rotations[0], atol=1e-9)
    same_rotation(o[-1], poses.rotations[1], atol=1e-9)


# -- glTF output ------------------------------------------------------------------------------






def rotation_keys(doc: dict, blob: bytes, n: int) -> np.ndarray:
    """The local rotation keys (k, n, 4) of joint nodes 0 .. n-1 from the first animation."""
    animation = doc["animations"][0]
    keys: dict[int, np.ndarray] = {}
    for channel in animation["channels"]:
        if channel["target"]["path"] == "rotation":
            sampler = animation["samplers"][channel["sampler"]]
            keys[channel["target"]["node"]] = accessor(doc, blob, sampler["output"])
    assert sorted(keys) == list(range(n))
    return np.stack([keys[j] for j in range(n)], axis=1).astype(np.float64)


def world_from_local(local: np.ndarray, parents: list[int]) -> np.ndarray:
    """World orientations (k, n, 4) by chaining local rotations down the hierarchy."""
    world: dict[int, Rotation] = {}

    def of(j: int) -> Rotation:
        if j not in world:
            here = Rotation.from_quat(local[:, j])
            world[j] = here if parents[j] < 0 else of(parents[j]) * here
        return world[j]

    return np.stack([of(j).as_quat() for j in range(len(parents))], axis=1)


def assert_valid(data: bytes, name: str) -> None:
    report = gltf_validator.validate(data, name=name)
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)


@needs_node
def test_skinned_gltf_upload_as_glb_rotates_its_joints(client):
    data = CESIUM.read_bytes()
    fields = {"time0": "0", "time1": "1", "frames": "6"}
    r = client.post("/v1/skeletons/morph", files={"model": ("CesiumMan.glb", data)},
                    data={**fields, "format": "glb"})
    assert r.status_code == 200 and r.headers["content-type"] == "model/gltf-binary", r.text
    assert_valid(r.content, "CesiumMan-morph.glb")
    doc, blob = glb_parts(r.content)
    stream = client.post("/v1/skeletons/morph", files={"model": ("CesiumMan.glb", data)},
                         data={**fields, "format": "ndjson"})
    header, frames, _ = records(stream.content, "ndjson")
    # the output is CesiumMan itself with the morph on its own joint nodes (under its
    # non-joint ancestors), so the joints' world orientations are read back by the glTF reader
    from shapespace.io.gltf import read_skin_poses
    seconds = header["key_times"]
    poses = read_skin_poses(r.content, filename="out.glb", times=(seconds[1], seconds[4]), animation=header["name"])
    assert np.abs(poses.rotations[0] - poses.rotations[1]).max() > 0.1  # the joints really rotate
    same_rotation(poses.rotations, orientations(frames)[[1, 4]], atol=1e-5)


@needs_node
@pytest.mark.parametrize("fmt", ["glb", "gltf"])
def test_twist_glb_rolls_the_elbow_node(client, fmt):
    r = client.post("/v1/skeletons/morph", json={**TWIST, "frames": 5, "format": fmt})
    assert r.status_code == 200, r.text
    assert_valid(r.content, f"skeleton-morph.{fmt}")
    if fmt == "gltf":
        return
    doc, blob = glb_parts(r.content)
    local = rotation_keys(doc, blob, 4)[:5]  # the sixth key closes the clip, holding the last frame
    roll = Rotation.from_quat(local[:, 1]).as_rotvec()
    np.testing.assert_allclose(roll[:, 0], np.linspace(0, 1, 5) * np.pi / 2, atol=1e-6)
    np.testing.assert_allclose(roll[:, 1:], 0.0, atol=1e-6)
    # the forearm's own node turns back by the elbow's roll: its world orientation is the identity
    same_rotation(world_from_local(local, [-1, 0, 1, 2])[:, 2], np.broadcast_to([0, 0, 0, 1.0], (5, 4)), 1e-6)


@pytest.mark.parametrize("fmt", ["json", "ndjson", "sse", "f32", "glb", "gltf"])
def test_output_estimate_bounds_the_size_with_orientations(client, fmt):
    rng = np.random.default_rng(2)
    n, k = 300, 30
    request = {"parents": random_tree(n, rng).tolist(), "pose0": rng.normal(size=(n, 3)).tolist(),
               "pose1": rng.normal(size=(n, 3)).tolist(),
               "rotations0": Rotation.random(n, random_state=5).as_quat().tolist(),
               "rotations1": Rotation.random(n, random_state=6).as_quat().tolist(), "frames": k, "format": fmt}
    r = client.post("/v1/skeletons/morph", json=request)
    assert r.status_code == 200, r.text
    assert len(r.content) <= output(fmt).estimate("skeleton", n, k, 0, True)
