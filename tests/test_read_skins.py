"""glTF skins and animations read by `shapespace.io`: the assets' joint trees and rigid bones,
sampling (STEP, LINEAR, CUBICSPLINE), matrix and helper nodes, several roots and weight sets, on
the assets and on small files built in memory."""

from __future__ import annotations

import struct

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from shapespace.io import FileFormatError, animation_info, read_mesh, read_skin_poses, skin_mesh
from tests.glb import Builder, plain_accessor, split_gltf
from tests.shapes import DATA, load

GLTF = DATA / "gltf"
CUBE = GLTF / "AnimatedMorphCube" / "glTF" / "AnimatedMorphCube.gltf"

pytestmark = pytest.mark.skipif(not DATA.is_dir(), reason="shared test data not present")


# -- skins and animations -----------------------------------------------------------------------


def test_animation_info_of_the_assets():
    fox = animation_info(load(GLTF / "Fox.glb"), filename="Fox.glb")
    assert [a["name"] for a in fox] == ["Survey", "Walk", "Run"]
    assert [a["channel_count"] for a in fox] == [21, 21, 21]
    assert fox[1]["duration"] == pytest.approx(0.7083, abs=1e-4)
    cesium = animation_info(load(GLTF / "CesiumMan.glb"), filename="CesiumMan.glb")
    assert cesium == [{"index": 0, "name": None, "duration": pytest.approx(2.0), "channel_count": 57}]
    cube = animation_info(load(CUBE), filename="cube.gltf", base_dir=CUBE.parent)
    assert cube[0]["name"] == "Square" and cube[0]["duration"] == pytest.approx(4.2, abs=1e-4)


@pytest.mark.parametrize(
    "name, joints, root",
    [
        ("CesiumMan.glb", 19, "Skeleton_torso_joint_1"),
        ("RiggedFigure.glb", 19, "torso_joint_1"),
        ("RiggedSimple.glb", 4, "Root"),
        ("Fox.glb", 24, "_rootJoint"),
        ("SimpleSkin.gltf", 2, "node1"),
    ],
)
def test_skeletons_have_one_root_and_rigid_bones(name, joints, root):
    data = load(GLTF / name)
    duration = animation_info(data, filename=name)[0]["duration"]
    poses = [read_skin_poses(data, filename=name, times=(0.0, t)) for t in np.linspace(0, duration, 5)]
    skeleton = poses[0]
    assert len(skeleton.names) == joints and skeleton.parents.shape == (joints,)
    assert skeleton.positions.shape == (2, joints, 3) and skeleton.rotations.shape == (2, joints, 4)
    assert [skeleton.names[j] for j in np.flatnonzero(skeleton.parents < 0)] == [root]
    np.testing.assert_allclose(np.linalg.norm(skeleton.rotations, axis=2), 1.0, atol=1e-9)
    child = np.flatnonzero(skeleton.parents >= 0)
    lengths = np.array(
        [np.linalg.norm(p.positions[1, child] - p.positions[1, p.parents[child]], axis=1) for p in poses]
    )
    if name == "Fox.glb":
        moving = [skeleton.names[c] for c in child[np.abs(lengths - lengths[0]).max(axis=0) > 1e-3]]
        assert moving == ["b_Hip_01"]
        assert skeleton.names[child[lengths[0] == 0][0]] == "b_Root_00"
    else:
        np.testing.assert_allclose(lengths, np.broadcast_to(lengths[0], lengths.shape), atol=1e-5)
    assert any(not np.allclose(poses[0].rotations[1], p.rotations[1]) for p in poses[1:])


def test_rigidly_bound_vertices_follow_their_joint_at_keyframes():
    """Skinning at keyframe times moves a vertex weighted fully to one joint rigidly with it:
    its coordinates in the joint's frame (from read_skin_poses) do not change."""
    data = load(GLTF / "CesiumMan.glb")
    doc, buffers = split_gltf(data)
    attributes = doc["meshes"][0]["primitives"][0]["attributes"]
    weights = plain_accessor(doc, buffers, attributes["WEIGHTS_0"])
    joints = plain_accessor(doc, buffers, attributes["JOINTS_0"]).astype(int)
    keys = plain_accessor(doc, buffers, doc["animations"][0]["samplers"][0]["input"]).ravel()
    times = (float(keys[0]), float(keys[17]), float(keys[40]))
    rigid = np.flatnonzero(weights.max(axis=1) == 1.0)
    assert len(rigid) > 100
    joint_of = joints[rigid, weights[rigid].argmax(axis=1)]
    _, poses = skin_mesh(data, filename="CesiumMan.glb", times=times)
    local = []
    for k, t in enumerate(times):
        skeleton = read_skin_poses(data, filename="CesiumMan.glb", times=(t, t))
        rotation = Rotation.from_quat(skeleton.rotations[0, joint_of])
        local.append(rotation.inv().apply(poses[k, rigid] - skeleton.positions[0, joint_of]))
    assert np.abs(poses[0, rigid] - poses[2, rigid]).max() > 0.05
    np.testing.assert_allclose(local[1], local[0], atol=1e-5)
    np.testing.assert_allclose(local[2], local[0], atol=1e-5)


def test_simple_skin_matches_the_specification_example():
    data = load(GLTF / "SimpleSkin.gltf")
    base, faces = read_mesh(data, filename="SimpleSkin.gltf")
    skinned_faces, poses = skin_mesh(data, filename="SimpleSkin.gltf", times=(0.0, 1.0))
    np.testing.assert_array_equal(skinned_faces, faces)
    np.testing.assert_allclose(poses[0], base - [0.5, 0, 0], atol=1e-7)
    # at 1 s the second joint is turned 90 degrees about z; the top row (weights 1 to it) turns with it
    top = np.flatnonzero(base[:, 1] == 2.0)
    pivot = np.array([0.0, 1.0, 0.0])
    expected = Rotation.from_euler("z", 90, degrees=True).apply(base[top] - [0.5, 0, 0] - pivot) + pivot
    np.testing.assert_allclose(poses[1, top], expected, atol=2e-3)


def test_fox_animation_by_name_equals_by_index():
    data = load(GLTF / "Fox.glb")
    walk = read_skin_poses(data, filename="Fox.glb", times=(0.1, 0.4), animation="Walk")
    by_index = read_skin_poses(data, filename="Fox.glb", times=(0.1, 0.4), animation=1)
    np.testing.assert_array_equal(walk.positions, by_index.positions)
    faces, poses = skin_mesh(data, filename="Fox.glb", times=(0.0, 0.2, 0.4), animation="Walk")
    assert faces.shape == (576, 3) and poses.shape == (3, 1728, 3) and np.isfinite(poses).all()


def test_bad_animation_requests_raise():
    data = load(GLTF / "Fox.glb")
    with pytest.raises(FileFormatError, match=r"Fox.glb: animation 1 \('Walk'\): time 5.0 s is outside the animation \(0 to 0.708"):
        read_skin_poses(data, filename="Fox.glb", times=(0.0, 5.0), animation="Walk")
    with pytest.raises(FileFormatError, match=r"no animation named 'Trot'; the file has 0: 'Survey', 1: 'Walk', 2: 'Run'"):
        read_skin_poses(data, filename="Fox.glb", times=(0.0, 0.1), animation="Trot")
    with pytest.raises(FileFormatError, match=r"need exactly 2 times"):
        read_skin_poses(data, filename="Fox.glb", times=(0.0,))
    with pytest.raises(FileFormatError, match=r"skins\[1\]"):
        read_skin_poses(data, filename="Fox.glb", times=(0.0, 0.1), skin=1)
    with pytest.raises(FileFormatError, match="outside the animation"):
        skin_mesh(data, filename="Fox.glb", times=(-0.5,))
    with pytest.raises(FileFormatError, match=r"has no skins"):
        read_skin_poses(load(CUBE), filename="cube.gltf", times=(0, 1), base_dir=CUBE.parent)


def rig(*, joints: list[int], cubic: bool = True) -> Builder:
    """Scene root R (matrix, not a joint) > A (joint) > H (helper) > B (joint) > C (joint), and a
    skinned mesh node S (whose own transform must be ignored)."""
    b = Builder()
    b.doc["nodes"] = [
        {"name": "R", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1], "children": [1, 5]},
        {"name": "A", "children": [2]},
        {"name": "H", "translation": [0, 1, 0], "children": [3]},
        {"name": "B", "translation": [0, 1, 0], "children": [4]},
        {"name": "C", "translation": [1, 0, 0]},
        {"name": "S", "mesh": 0, "skin": 0, "translation": [100, 100, 100]},
    ]
    b.doc["scenes"] = [{"nodes": [0]}]
    half = np.sin(np.pi / 4)
    samplers = [
        {"input": b.floats([0.0, 1.0], "SCALAR"), "output": b.floats([[0, 0, 0, 1], [0, 0, half, half]], "VEC4")},
        {
            "input": b.floats([0.5, 1.0, 2.0], "SCALAR"),
            "output": b.floats([[1, 0, 0], [2, 0, 0], [3, 0, 0]], "VEC3"),
            "interpolation": "STEP",
        },
    ]
    channels = [
        {"sampler": 0, "target": {"node": 1, "path": "rotation"}},
        {"sampler": 1, "target": {"node": 4, "path": "translation"}},
    ]
    if cubic:
        # in-tangent, value, out-tangent per key
        keys = [[0, 0, 0], [0, 1, 0], [0, 2, 0], [0, -1, 0], [0, 3, 0], [0, 0, 0]]
        cubic_sampler = {"input": b.floats([0.0, 2.0], "SCALAR"), "output": b.floats(keys, "VEC3")}
        samplers.append({**cubic_sampler, "interpolation": "CUBICSPLINE"})
        channels.append({"sampler": 2, "target": {"node": 3, "path": "translation"}})
    b.doc["animations"] = [{"name": "bend", "samplers": samplers, "channels": channels}]
    b.doc["skins"] = [{"joints": joints}]
    return b


def test_sampling_modes_and_hierarchy_with_helper_nodes():
    b = rig(joints=[1, 3, 4])
    b.doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": b.floats([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "VEC3")}}]}]
    skeleton = read_skin_poses(b.glb(), filename="rig.glb", times=(0.25, 1.0), animation="bend")
    assert skeleton.names == ["A", "B", "C"]
    np.testing.assert_array_equal(skeleton.parents, [-1, 0, 1])
    for k, t in enumerate((0.25, 1.0)):
        turn = Rotation.from_euler("z", 90 * min(t, 1.0), degrees=True)  # LINEAR slerp
        s = t / 2.0  # CUBICSPLINE on keys 0 and 2 s
        span = 2.0
        b_translation = (
            (2 * s**3 - 3 * s**2 + 1) * np.array([0, 1, 0])
            + (s**3 - 2 * s**2 + s) * span * np.array([0, 2, 0])
            + (-2 * s**3 + 3 * s**2) * np.array([0, 3, 0])
            + (s**3 - s**2) * span * np.array([0, -1, 0])
        )
        c_translation = np.array([1, 0, 0]) if t < 1.0 else np.array([2, 0, 0])  # STEP, clamped before 0.5 s
        a = np.array([10.0, 0, 0])
        bpos = a + turn.apply([0, 1, 0]) + turn.apply(b_translation)
        cpos = bpos + turn.apply(c_translation)
        np.testing.assert_allclose(skeleton.positions[k], [a, bpos, cpos], atol=1e-6)
        for j in range(3):
            assert abs(abs(np.dot(skeleton.rotations[k, j], turn.as_quat())) - 1) < 1e-9


def test_several_root_joints_are_refused():
    b = rig(joints=[1, 3, 4], cubic=False)
    b.doc["nodes"][1].pop("children")
    b.doc["nodes"][0]["children"] = [1, 5, 2]
    pattern = r"rig.glb: skin 0: the joints form 2 separate trees with roots 'A' \(node 1\), 'B' \(node 3\)"
    with pytest.raises(FileFormatError, match=pattern):
        read_skin_poses(b.glb(), filename="rig.glb", times=(0, 1))


def translation(x: float, y: float, z: float) -> np.ndarray:
    matrix = np.eye(4)
    matrix[:3, 3] = [x, y, z]
    return matrix


def test_skin_mesh_blends_normalized_weights_and_ignores_the_mesh_node_transform():
    b = rig(joints=[1, 3])
    positions = np.array([[0.0, 2, 0], [1, 2, 0], [0, 3, 0]])
    ibm = [translation(-10, 0, 0), translation(-10, -2, 0)]
    b.doc["meshes"] = [
        {
            "primitives": [
                {
                    "attributes": {
                        "POSITION": b.floats(positions, "VEC3"),
                        "JOINTS_0": b.accessor([[0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 0]], 5121, "VEC4"),
                        "WEIGHTS_0": b.accessor([[255, 255, 0, 0], [255, 0, 0, 0], [0, 0, 0, 0]], 5121, "VEC4", normalized=True),
                        "JOINTS_1": b.accessor([[0, 0, 0, 0], [0, 0, 0, 0], [1, 0, 0, 0]], 5121, "VEC4"),
                        "WEIGHTS_1": b.floats([[0, 0, 0, 0], [0, 0, 0, 0], [2, 0, 0, 0]], "VEC4"),
                    }
                }
            ]
        }
    ]
    b.doc["skins"][0]["inverseBindMatrices"] = b.floats([m.T.ravel() for m in ibm], "MAT4")
    faces, poses = skin_mesh(b.glb(), filename="rig.glb", times=(0.0, 1.0), animation=0)
    np.testing.assert_array_equal(faces, [[0, 1, 2]])
    np.testing.assert_allclose(poses[0], positions, atol=1e-6)
    turn = np.eye(4)
    turn[:3, :3] = Rotation.from_euler("z", 90, degrees=True).as_matrix()
    s = 0.5  # CUBICSPLINE translation of B, keys at 0 and 2 s, as in rig()
    b_at_1 = (2 * s**3 - 3 * s**2 + 1) * np.array([0, 1, 0]) + (s**3 - 2 * s**2 + s) * 2 * np.array([0, 2, 0])
    b_at_1 = b_at_1 + (-2 * s**3 + 3 * s**2) * np.array([0, 3, 0]) + (s**3 - s**2) * 2 * np.array([0, -1, 0])
    world_a = translation(10, 0, 0) @ turn
    world_b = world_a @ translation(0, 1, 0) @ translation(*b_at_1)
    joint_a, joint_b = world_a @ ibm[0], world_b @ ibm[1]
    homogeneous = np.hstack([positions, np.ones((3, 1))])
    expected = [
        0.5 * (joint_a @ homogeneous[0]) + 0.5 * (joint_b @ homogeneous[0]),
        joint_b @ homogeneous[1],
        joint_b @ homogeneous[2],
    ]
    np.testing.assert_allclose(poses[1], np.array(expected)[:, :3], atol=1e-6)
    assert np.abs(poses[1, 0] - (joint_a @ homogeneous[0])[:3]).max() > 0.1
    b.doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_1"] = b.floats(np.zeros((3, 4)), "VEC4")
    with pytest.raises(FileFormatError, match=r"mesh 0 primitive 0: vertex 2 has all skin weights zero"):
        skin_mesh(b.glb(), filename="rig.glb", times=(0.0,))


def test_adversarial_gltf_structures_are_reported():
    def simple() -> Builder:
        b = rig(joints=[1, 3, 4], cubic=False)
        b.doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": b.floats([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "VEC3")}}]}]
        return b

    cases = []
    b = simple()
    b.doc["nodes"][4]["children"] = [1]
    cases.append((b.glb(), r"node 4 children: node 1 has more than one parent"))
    b = simple()
    b.doc["nodes"][0]["children"] = [1, 5]
    b.doc["nodes"][4]["children"] = [0]
    cases.append((b.glb(), r"the node hierarchy has a cycle through nodes \[0, 1, 2, 3, 4, 5\]"))
    b = simple()
    b.doc["accessors"].append({"componentType": 5126, "count": 10**9, "type": "VEC3"})
    b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = len(b.doc["accessors"]) - 1
    cases.append((b.glb(), r"count 1000000000 is too large for an accessor without a bufferView"))
    b = simple()
    del b.doc["accessors"][0]["count"]
    cases.append((b.glb(), r"accessors\[0\]: the required property 'count' is missing"))
    b = simple()
    b.doc["nodes"][1]["rotation"] = [0, 0, 0, 0]
    cases.append((b.glb(), r"node 1 \('A'\): rotation quaternion \[0.0, 0.0, 0.0, 0.0\] has zero length"))
    b = simple()
    cases.append((b.gltf().replace(b"base64,", b"base64,@@", 1), r"buffer 0: the data: URI is not valid base64"))
    cases.append((b'{"asset": {"version": "2.0"}, "nodes": ' + b"[" * 100000 + b"]" * 100000 + b"}", r"adv.glb: not a glTF file: the JSON is nested too deeply"))
    cases.append((b'{"asset": {"version": "1.0"}}', r"not a glTF 2.0 file"))
    b = simple()
    b.doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    cases.append((b.glb(), r"compressed with KHR_draco_mesh_compression"))
    glb = simple().glb()
    two_bins = glb + struct.pack("<II", 4, 0x004E4942) + b"\0" * 4
    two_bins = two_bins[:8] + struct.pack("<I", len(two_bins)) + two_bins[12:]
    cases.append((two_bins, r"2 binary chunks"))
    for data, pattern in cases:
        with pytest.raises(FileFormatError, match=pattern):
            read_mesh(data, filename="adv.glb")
