"""The bvh output: a skeleton morph written as BVH, read back by two readers.

The written file is read by the independent parser and FK of tests/oracles.py and by
shapespace.io.bvh; the joint world positions of every frame must equal the frames the job decodes
(the json output's frames), the input BVH's hierarchy, channel order and offsets must be kept,
and a JSON skeleton must come back from its BVH where the morph put it.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from shapespace.errors import ChoiceError
from shapespace.io.bvh import bvh_poses, read_bvh
from shapespace.io.inputs import Upload, read_input
from shapespace.io.registry import media_types, output
from shapespace.jobs import mesh_job, skeleton_job
from shapespace.specs import Limits, MeshSpec, SkeletonSpec, Timing
from tests import oracles
from tests.shapes import DATA

BVH = DATA / "bvh" / "01_01.bvh"
TOLERANCE = 5e-14  # of the size; the readers pose the written frames to 8e-16 (01_01, a JSON chain)


def frames_of(job) -> tuple[np.ndarray, np.ndarray | None]:
    batches = list(job.batches())
    positions = np.concatenate([b.positions for b in batches])
    rotations = np.concatenate([b.rotations for b in batches]) if job.orientations else None
    return positions, rotations


def assert_same_positions(text: bytes, names: list[str], expected: np.ndarray) -> tuple[oracles.BVH, object]:
    """Both readers pose every frame of `text` where `expected` (k, n, 3) has the joints named `names`."""
    oracle = oracles.BVH(text.decode("utf-8"))
    clip = read_bvh(text, filename="out.bvh")
    assert oracle.frame_count == clip.frame_count == expected.shape[0]
    scale = float(np.ptp(expected.reshape(-1, 3), axis=0).max())
    index = [names.index(name) for name in oracle.names]
    assert clip.names == oracle.names
    mine, _ = bvh_poses(clip, list(range(clip.frame_count)))
    for f in range(expected.shape[0]):
        theirs, _ = oracle.pose(f)
        assert np.abs(theirs - expected[f][index]).max() <= TOLERANCE * scale, f
        assert np.abs(mine[f] - expected[f][index]).max() <= TOLERANCE * scale, f
    return oracle, clip


def bvh_spec(frame0: int = 0, frame1: int = 300) -> SkeletonSpec:
    data = BVH.read_bytes()
    return read_input("skeleton", {"bvh": Upload("bvh", BVH.name, data)}, {"frame0": frame0, "frame1": frame1},
                      Limits())


def test_bvh_morph_keeps_the_input_hierarchy_and_poses_every_frame():
    spec = bvh_spec(0, 300)
    job = skeleton_job(spec, Timing(frames=7, fps=24), "bvh")
    text = job.render()
    positions, rotations = frames_of(job)
    oracle, clip = assert_same_positions(text, spec.names, positions)
    source = oracles.read_bvh(BVH)
    assert oracle.names == source.names and oracle.parents == source.parents
    assert oracle.channels == source.channels  # the input's channel order, root position channels included
    assert np.array_equal(np.asarray(oracle.offsets), np.asarray(source.offsets))  # offsets as given
    assert oracle.frame_time == pytest.approx(1 / 24, rel=1e-15)
    assert text.decode().splitlines()[-9] == "Frames: 7"
    # the end frames are the input's frames 0 and 300: same world rotations as the input's FK
    for frame, source_frame in ((0, 0), (6, 300)):
        _, written = oracle.pose(frame)
        _, given = source.pose(source_frame)
        joints = [j for j, c in enumerate(source.channels) if c]
        assert np.abs(written[joints] - given[joints]).max() < 1e-9, frame
    # and every frame's world rotations are the morph's orientations (the twist is kept, not only the bones)
    for frame in range(7):
        _, written = oracle.pose(frame)
        morph = Rotation.from_quat(rotations[frame]).as_matrix()
        joints = [j for j, c in enumerate(source.channels) if c]
        assert np.abs(written[joints] - morph[joints]).max() < 1e-6, frame


def test_bvh_is_a_document_output_with_its_media_type():
    entry = output("bvh")
    assert entry.document and entry.suffixes == (".bvh",) and entry.media_type == "text/plain"
    table = media_types()
    assert table["text/plain"] == "bvh" and table["application/octet-stream"] == "f32"


def chain_with_branch(seed: int = 3, rigid: bool = False) -> tuple[np.ndarray, list[str], np.ndarray, np.ndarray]:
    """A rigid skeleton (same bone lengths in both poses) whose joints 0 and 2 have two non-zero
    children; with `rigid`, each joint's children turn by one rotation between the poses (a pelvis,
    a chest)."""
    rng = np.random.default_rng(seed)
    parents = np.array([-1, 0, 1, 2, 3, 2, 5, 0])
    names = ["hips", "spine", "chest", "arm_l", "hand_l", "arm_r", "hand_r", "leg"]
    bones = rng.normal(size=(len(parents), 3))

    def pose(turns: Rotation, root: np.ndarray) -> np.ndarray:
        p = np.zeros((len(parents), 3))
        p[0] = root
        for j in range(1, len(parents)):
            p[j] = p[parents[j]] + turns[j].apply(bones[j])
        return p

    pose0 = pose(Rotation.identity(len(parents)), np.zeros(3))
    turns = rng.normal(scale=0.8, size=(len(parents), 3))
    if rigid:
        turns[5], turns[7] = turns[3], turns[1]  # arm_r with arm_l, leg with spine
    pose1 = pose(Rotation.from_rotvec(turns), np.array([1.0, 0.5, -2.0]))
    return parents, names, pose0, pose1


def test_json_skeleton_round_trips_through_bvh():
    parents, names, pose0, pose1 = chain_with_branch()
    spec = SkeletonSpec(parents, names, pose0, pose1)
    job = skeleton_job(spec, Timing(frames=9, fps=30), "bvh")
    text = job.render()
    positions, _ = frames_of(job)
    oracle, clip = assert_same_positions(text, names, positions)
    channels = dict(zip(oracle.names, oracle.channels))
    assert channels["hips"] == ["Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation", "Xrotation"]
    assert channels["spine"] == channels["arm_l"] == channels["hand_l"] == ["Zrotation", "Yrotation", "Xrotation"]
    # arm_r is chest's second non-zero bone: the morph moves it on its own, so it carries position channels
    assert channels["arm_r"][:3] == ["Xposition", "Yposition", "Zposition"]
    # offsets are the first frame's bones
    offsets = dict(zip(oracle.names, np.asarray(oracle.offsets)))
    np.testing.assert_allclose(offsets["hand_l"], pose0[4] - pose0[3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(offsets["hips"], pose0[0], rtol=0, atol=1e-12)


def test_json_skeleton_whose_branches_move_rigidly_needs_no_position_channels():
    """The morph turns a rigid chest and pelvis as one part, so the BVH carries them by their joints'
    rotations alone, as a rig does, and still poses every frame where the morph has it (to the
    rounding of an Euler round trip)."""
    parents, names, pose0, pose1 = chain_with_branch(rigid=True)
    job = skeleton_job(SkeletonSpec(parents, names, pose0, pose1), Timing(frames=9, fps=30), "bvh")
    text = job.render()
    positions, _ = frames_of(job)
    clip = read_bvh(text, filename="out.bvh")
    channels = dict(zip(clip.names, clip.channels))
    assert all(len(channels[name]) == 3 for name in names[1:]), channels
    mine, _ = bvh_poses(clip, list(range(clip.frame_count)))
    theirs = np.stack([oracles.BVH(text.decode("utf-8")).pose(f)[0] for f in range(clip.frame_count)])
    scale = float(np.ptp(positions.reshape(-1, 3), axis=0).max())
    index = [names.index(name) for name in clip.names]
    assert np.abs(mine - positions[:, index]).max() <= 1e-14 * scale  # 2.4e-16 measured
    assert np.abs(theirs - positions[:, index]).max() <= 1e-14 * scale  # measured 2.4e-16


def test_json_skeleton_with_stretching_bones_and_rotations():
    rng = np.random.default_rng(5)
    parents = np.array([-1, 0, 1, 2, 1])
    pose0, pose1 = rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    q0, q1 = Rotation.random(5, random_state=1).as_quat(), Rotation.random(5, random_state=2).as_quat()
    spec = SkeletonSpec(parents, ["r", "a", "b", "c", "d"], pose0, pose1, q0, q1)
    job = skeleton_job(spec, Timing(frames=6, fps=12), "bvh")
    text = job.render()
    positions, rotations = frames_of(job)
    oracle, _ = assert_same_positions(text, spec.names, positions)
    # frame 0: the offsets are in the parent's frame of the first frame, so the world rotations are the morph's
    _, written = oracle.pose(0)
    np.testing.assert_allclose(written, Rotation.from_quat(rotations[0]).as_matrix(), atol=1e-9)


def test_a_bone_turned_half_round_poses_every_frame_and_turns_its_joint_about_a_fixed_perpendicular():
    """Pose 1 reverses the bone a -> b (exactly: the coordinates are dyadic): in the last frame joint a's
    rotation carries its child's OFFSET onto the opposite direction, for which any axis perpendicular to
    it would do; the file turns it half round about u x X normalised (u the OFFSET's direction, not
    within 26 degrees of X), as it always has, and both readers still pose every frame."""
    parents = np.array([-1, 0, 1, 2])
    names = ["r", "a", "b", "c"]
    pose0 = np.array([[0.0, 0, 0], [0.5, 0.25, 0], [1.0, 1.0, 0.25], [1.25, 1.5, 0.75]])
    pose1 = pose0.copy()
    pose1[2] = pose0[1] - (pose0[2] - pose0[1])
    pose1[3] = pose1[2] + (pose0[3] - pose0[2])
    job = skeleton_job(SkeletonSpec(parents, names, pose0, pose1), Timing(frames=5, fps=30), "bvh")
    text = job.render()
    positions, _ = frames_of(job)
    oracle, _ = assert_same_positions(text, names, positions)
    np.testing.assert_allclose(positions[-1], pose1, rtol=0, atol=1e-12)
    u = (pose0[2] - pose0[1]) / np.linalg.norm(pose0[2] - pose0[1])
    axis = np.cross(u, [1.0, 0.0, 0.0])
    axis /= np.linalg.norm(axis)
    _, world = oracle.pose(4)
    half_turn = 2.0 * np.outer(axis, axis) - np.eye(3)  # pi about the axis
    np.testing.assert_allclose(world[oracle.names.index("a")], half_turn, rtol=0, atol=1e-9)


def test_a_rotation_channel_that_crosses_180_degrees_does_not_jump():
    """The whole figure turns about z from 170 to -170 degrees the short way, through 180: each rotation
    channel is unwrapped over the frames, so the hips' Zrotation reads 170, 175, 180, 185, 190 (not
    180, -175: a player interpolating between frames would spin 355 degrees), no channel changes by more
    than 180 degrees from one frame to the next, and both readers pose every frame."""
    parents = np.array([-1, 0, 1])
    names = ["hips", "spine", "head"]
    bones = np.array([[0.0, 0, 0], [1.0, 0, 0], [1.0, 0.5, 0]])
    turn0, turn1 = Rotation.from_euler("z", 170, degrees=True), Rotation.from_euler("z", -170, degrees=True)
    pose0, pose1 = np.cumsum(turn0.apply(bones), axis=0), np.cumsum(turn1.apply(bones), axis=0) + [0, 0, 1.0]
    q0, q1 = np.repeat(turn0.as_quat()[None], 3, axis=0), np.repeat(turn1.as_quat()[None], 3, axis=0)
    job = skeleton_job(SkeletonSpec(parents, names, pose0, pose1, q0, q1), Timing(frames=5), "bvh")
    text = job.render()
    positions, _ = frames_of(job)
    oracle, _ = assert_same_positions(text, names, positions)
    hips = oracle.columns[0] + oracle.channels[0].index("Zrotation")
    np.testing.assert_allclose(oracle.motion[:, hips], [170.0, 175.0, 180.0, 185.0, 190.0], rtol=0,
                               atol=1e-12)  # 2.8e-14 measured
    rotations = [oracle.columns[j] + i for j, listed in enumerate(oracle.channels)
                 for i, channel in enumerate(listed) if channel.endswith("rotation")]
    assert np.abs(np.diff(oracle.motion[:, rotations], axis=0)).max() <= 180.0


def test_names_a_bvh_reader_takes_back():
    parents, _, pose0, pose1 = chain_with_branch()
    names = ["my hips", "spine", "spine", "{x}", "", "arm_r", "hand_r", "leg"]
    job = skeleton_job(SkeletonSpec(parents, names, pose0, pose1), Timing(frames=3), "bvh")
    clip = read_bvh(job.render())
    assert len(set(clip.names)) == len(parents) and all(" " not in n and "{" not in n for n in clip.names)


def test_a_mesh_morph_cannot_be_bvh():
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    p0 = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]])
    with pytest.raises(ChoiceError, match="skeletons") as caught:
        mesh_job(MeshSpec(faces, p0, p0 + [0, 0, 1.0]), Timing(frames=3), "bvh")
    assert caught.value.field == "format"


def test_http_bvh_upload_and_negotiation(client):
    data = BVH.read_bytes()
    r = client.post("/v1/skeletons/morph", files={"bvh": ("01_01.bvh", data)},
                    data={"frame0": "0", "frame1": "120", "frames": "4", "format": "bvh"})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "text/plain; charset=utf-8"
    oracle = oracles.BVH(r.text)
    assert oracle.channels == oracles.read_bvh(BVH).channels and oracle.frame_count == 4
    parents, names, pose0, pose1 = chain_with_branch()
    body = {"parents": parents.tolist(), "names": names, "pose0": pose0.tolist(), "pose1": pose1.tolist(), "frames": 5}
    by_accept = client.post("/v1/skeletons/morph", json=body, headers={"Accept": "text/plain"})
    assert by_accept.status_code == 200 and by_accept.headers["content-type"].startswith("text/plain")
    frames = client.post("/v1/skeletons/morph", json={**body, "format": "json"}).json()["frames"]
    expected = np.array([f["positions"] for f in frames])
    assert_same_positions(by_accept.content, names, expected)
    f32 = client.post("/v1/skeletons/morph", json=body, headers={"Accept": "application/octet-stream"})
    assert f32.status_code == 200 and f32.headers["content-type"] == "application/octet-stream"
    mesh = {"faces": [[0, 1, 2]], "pose0": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "pose1": [[0, 0, 0], [1, 0, 0], [0, 0, 1]],
            "frames": 3, "format": "bvh"}
    refused = client.post("/v1/meshes/morph", json=mesh)
    assert refused.status_code == 422 and refused.headers["content-type"] == "application/problem+json"
    problem = json.loads(refused.content)
    assert "skeletons" in problem["detail"] and problem["errors"][0]["field"] == "format"
