"""Tests for shapespace/io/gltf_writer.py: Khronos-valid output that decodes back to the input motion.

Files are decoded here with struct/numpy rather than with the writer's own code, so a
layout mistake cannot cancel itself out; gltflib reading them back is checked separately.
"""

from __future__ import annotations

import base64
import io
import json
import shutil
import struct

import numpy as np
import pytest
from gltflib import GLTF
from scipy.spatial.transform import Rotation

from shapespace.io.gltf_writer import mesh_animation, skeleton_animation
from tests import gltf_validator

needs_node = pytest.mark.skipif(shutil.which("node") is None, reason="node is not on PATH")

DTYPES = {5121: np.dtype("u1"), 5123: np.dtype("<u2"), 5125: np.dtype("<u4"), 5126: np.dtype("<f4")}
WIDTHS = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963

# Information-level findings that are expected for some inputs; errors and warnings never are.
# UNUSED_OBJECT on /skins/0: with bone_mesh=False the skin is still written (it records the
# bind pose for whoever attaches a mesh) but no node in the file uses it.
EXPECTED_INFOS = {("UNUSED_OBJECT", "/skins/0")}


def _reject_constant(token: str):
    raise AssertionError(f"non-standard JSON constant {token}")


def decode(data: bytes) -> tuple[dict, bytes]:
    """Split GLB or embedded glTF bytes into the JSON document and the binary buffer."""
    if data[:4] == b"glTF":
        _, version, length = struct.unpack_from("<4sII", data, 0)
        assert (version, length) == (2, len(data))
        json_length, json_type = struct.unpack_from("<II", data, 12)
        assert json_type == 0x4E4F534A and json_length % 4 == 0
        doc = json.loads(data[20 : 20 + json_length].decode("utf-8"), parse_constant=_reject_constant)
        bin_length, bin_type = struct.unpack_from("<II", data, 20 + json_length)
        assert bin_type == 0x004E4942
        blob = data[28 + json_length : 28 + json_length + bin_length]
        assert 28 + json_length + bin_length == len(data)
        assert "uri" not in doc["buffers"][0]
    else:
        doc = json.loads(data.decode("utf-8"), parse_constant=_reject_constant)
        prefix = "data:application/octet-stream;base64,"
        uri = doc["buffers"][0]["uri"]
        assert uri.startswith(prefix)
        blob = base64.b64decode(uri[len(prefix) :])
    assert len(doc["buffers"]) == 1 and doc["buffers"][0]["byteLength"] == len(blob)
    return doc, blob


def read_accessor(doc: dict, blob: bytes, index: int) -> np.ndarray:
    """Values of one accessor: (count,) for SCALAR, (count, c) for VECc, (count, 4, 4) row-major for MAT4."""
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    assert "byteStride" not in view
    dtype = DTYPES[acc["componentType"]]
    width = WIDTHS[acc["type"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    assert start % 4 == 0
    assert acc.get("byteOffset", 0) + acc["count"] * width * dtype.itemsize <= view["byteLength"]
    values = np.frombuffer(blob, dtype=dtype, count=acc["count"] * width, offset=start)
    if acc["type"] == "SCALAR":
        return values.copy()
    if acc["type"] == "MAT4":
        return values.reshape(-1, 4, 4).transpose(0, 2, 1).copy()
    return values.reshape(-1, width).copy()


def assert_bounds_match_data(doc: dict, blob: bytes) -> None:
    for index, acc in enumerate(doc["accessors"]):
        raw = read_accessor(doc, blob, index)
        if acc["type"] == "MAT4":
            raw = raw.transpose(0, 2, 1)
        rows = raw.reshape(acc["count"], -1)
        assert acc["min"] == rows.min(axis=0).tolist(), f"accessor {index} min"
        assert acc["max"] == rows.max(axis=0).tolist(), f"accessor {index} max"


def assert_valid(data: bytes, name: str) -> dict:
    report = gltf_validator.validate(data, name=name)
    issues = report["issues"]
    details = gltf_validator.summary(report)
    assert issues["numErrors"] == 0, details
    assert issues["numWarnings"] == 0, details
    infos = {(m["code"], m.get("pointer")) for m in gltf_validator.messages(report, "info")}
    assert infos <= EXPECTED_INFOS, details
    return report


def grid_mesh(rows: int, cols: int) -> tuple[np.ndarray, np.ndarray]:
    x, y = np.meshgrid(np.linspace(0.0, 1.0, cols), np.linspace(0.0, 1.0, rows))
    base = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    ids = np.arange(rows * cols).reshape(rows, cols)
    a, b, c, d = ids[:-1, :-1].ravel(), ids[:-1, 1:].ravel(), ids[1:, :-1].ravel(), ids[1:, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, d], axis=1), np.stack([a, d, c], axis=1)])
    return faces, base


def mesh_case(size: str):
    if size == "small":
        faces = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2]])
        base = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
        k = 4
    else:
        faces, base = grid_mesh(50, 60)
        k = 8
    t = np.arange(k)[:, None, None]
    frames = base[None] + 0.1 * np.sin(t + 6.0 * base[None]) + 0.05 * t
    return faces, base, frames


def random_tree(n: int, rng: np.random.Generator) -> np.ndarray:
    return np.array([-1] + [int(rng.integers(0, i)) for i in range(1, n)])


def skeleton_case(size: str, with_rotations: bool, k: int = 5):
    rng = np.random.default_rng(7)
    n = 5 if size == "small" else 2000
    parents = np.array([-1, 0, 1, 1, 3]) if size == "small" else random_tree(n, rng)
    positions = np.zeros((k, n, 3))
    offsets = 0.1 * rng.normal(size=(k, n, 3))
    for j in range(1, n):
        positions[:, j] = positions[:, parents[j]] + offsets[:, j]
    positions += rng.normal(size=(k, 1, 3))
    rotations = None
    if with_rotations:
        rotations = Rotation.random(k * n, random_state=3).as_quat().reshape(k, n, 4)
    return parents, positions, rotations


def joint_keys(doc: dict, blob: bytes, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Key times and per-joint local translations (k,n,3) and rotations (k,n,4) from the animation."""
    (animation,) = doc["animations"]
    times = None
    translations: dict[int, np.ndarray] = {}
    rotations: dict[int, np.ndarray] = {}
    for channel in animation["channels"]:
        sampler = animation["samplers"][channel["sampler"]]
        assert sampler.get("interpolation", "LINEAR") == "LINEAR"
        key_times = read_accessor(doc, blob, sampler["input"])
        times = key_times if times is None else times
        np.testing.assert_array_equal(key_times, times)
        target = channel["target"]
        store = {"translation": translations, "rotation": rotations}[target["path"]]
        assert target["node"] not in store
        store[target["node"]] = read_accessor(doc, blob, sampler["output"])
    assert sorted(translations) == sorted(rotations) == list(range(n))
    return (
        times,
        np.stack([translations[j] for j in range(n)], axis=1),
        np.stack([rotations[j] for j in range(n)], axis=1),
    )


def world_from_local(parents_of: list[int], t_local: np.ndarray, q_local: np.ndarray):
    """World positions and rotations per key by walking the node hierarchy from the root."""
    k, n, _ = t_local.shape
    world_p = np.zeros((k, n, 3))
    world_r: list[Rotation | None] = [None] * n
    done = [False] * n

    def solve(j: int) -> None:
        if done[j]:
            return
        local = Rotation.from_quat(q_local[:, j].astype(np.float64))
        p = parents_of[j]
        if p < 0:
            world_r[j] = local
            world_p[:, j] = t_local[:, j]
        else:
            solve(p)
            world_r[j] = world_r[p] * local
            world_p[:, j] = world_p[:, p] + world_r[p].apply(t_local[:, j].astype(np.float64))
        done[j] = True

    for j in range(n):
        solve(j)
    return world_p, np.stack([r.as_quat() for r in world_r], axis=1)


def node_parents(doc: dict, n: int) -> list[int]:
    parent_of = [-1] * n
    for index, node in enumerate(doc["nodes"]):
        for child in node.get("children", []):
            assert parent_of[child] == -1
            parent_of[child] = index
    return parent_of


def assert_same_rotations(actual: np.ndarray, expected: np.ndarray, atol: float) -> None:
    dots = np.abs(np.einsum("...i,...i->...", actual, expected / np.linalg.norm(expected, axis=-1, keepdims=True)))
    np.testing.assert_allclose(dots, 1.0, atol=atol)


# ---------------------------------------------------------------- mesh animation


@needs_node
@pytest.mark.parametrize("binary", [True, False], ids=["glb", "gltf"])
@pytest.mark.parametrize("size", ["small", "large"])
def test_mesh_animation_is_valid_and_round_trips(size, binary):
    faces, base, frames = mesh_case(size)
    k, n, _ = frames.shape
    data = mesh_animation(faces, base, frames, fps=24.0, binary=binary, name="wave")
    assert_valid(data, f"mesh_{size}.{'glb' if binary else 'gltf'}")
    doc, blob = decode(data)
    assert doc["asset"]["version"] == "2.0"
    assert_bounds_match_data(doc, blob)

    (mesh,) = doc["meshes"]
    (primitive,) = mesh["primitives"]
    assert mesh["weights"] == [0.0] * k
    assert set(primitive["attributes"]) == {"POSITION"}
    positions = read_accessor(doc, blob, primitive["attributes"]["POSITION"])
    np.testing.assert_array_equal(positions, base.astype(np.float32))
    index_accessor = doc["accessors"][primitive["indices"]]
    assert index_accessor["componentType"] == (5121 if n < 255 else 5123)
    np.testing.assert_array_equal(read_accessor(doc, blob, primitive["indices"]).reshape(-1, 3), faces)

    assert len(primitive["targets"]) == k
    tolerance = 4 * np.finfo(np.float32).eps * np.abs(frames).max()
    for i, target in enumerate(primitive["targets"]):
        assert set(target) == {"POSITION"}
        displacement = read_accessor(doc, blob, target["POSITION"])
        assert displacement.dtype == np.float32
        np.testing.assert_allclose(positions + displacement, frames[i], rtol=0, atol=tolerance)

    assert all(view.get("byteOffset", 0) % 4 == 0 for view in doc["bufferViews"])
    vertex_accessors = [primitive["attributes"]["POSITION"]] + [t["POSITION"] for t in primitive["targets"]]
    for a in vertex_accessors:
        assert doc["bufferViews"][doc["accessors"][a]["bufferView"]]["target"] == ARRAY_BUFFER
    assert doc["bufferViews"][index_accessor["bufferView"]]["target"] == ELEMENT_ARRAY_BUFFER

    (animation,) = doc["animations"]
    (channel,) = animation["channels"]
    sampler = animation["samplers"][channel["sampler"]]
    assert channel["target"] == {"node": 0, "path": "weights"}
    assert doc["nodes"][0]["mesh"] == 0 and doc["scenes"][doc["scene"]]["nodes"] == [0]
    assert sampler["interpolation"] == "STEP"
    times = read_accessor(doc, blob, sampler["input"])
    np.testing.assert_array_equal(times, (np.arange(k) / 24.0).astype(np.float32))
    weights = read_accessor(doc, blob, sampler["output"]).reshape(k, k)
    np.testing.assert_array_equal(weights, np.eye(k))
    for v in (doc["accessors"][sampler["input"]]["bufferView"], doc["accessors"][sampler["output"]]["bufferView"]):
        assert "target" not in doc["bufferViews"][v]


@needs_node
def test_mesh_animation_uses_unsigned_int_indices_past_65535_vertices():
    faces, base = grid_mesh(300, 220)
    frames = base[None] + np.array([[[0.0, 0.0, 0.0]], [[0.0, 0.0, 0.5]]])
    data = mesh_animation(faces, base, frames)
    assert_valid(data, "mesh_uint.glb")
    doc, blob = decode(data)
    primitive = doc["meshes"][0]["primitives"][0]
    assert doc["accessors"][primitive["indices"]]["componentType"] == 5125
    np.testing.assert_array_equal(read_accessor(doc, blob, primitive["indices"]).reshape(-1, 3), faces)


@needs_node
@pytest.mark.parametrize("binary", [True, False], ids=["glb", "gltf"])
def test_mesh_animation_accepts_numpy_scalars_and_explicit_times(binary):
    faces, base, frames = mesh_case("small")
    times = np.array([0.0, 0.5, 0.75, 2.0], dtype=np.float32)
    data = mesh_animation(
        faces.astype(np.int64), base.astype(np.float32), frames, times=times, binary=binary, name=np.str_("numpy")
    )
    assert_valid(data, "mesh_times.glb" if binary else "mesh_times.gltf")
    doc, blob = decode(data)
    sampler = doc["animations"][0]["samplers"][0]
    np.testing.assert_array_equal(read_accessor(doc, blob, sampler["input"]), times)
    assert doc["accessors"][sampler["input"]]["min"] == [0.0]
    assert doc["accessors"][sampler["input"]]["max"] == [2.0]

    data = mesh_animation(np.array(faces, dtype=np.int64), base, frames, fps=np.float32(29.97))
    doc, blob = decode(data)
    sampler = doc["animations"][0]["samplers"][0]
    expected = (np.arange(4) / float(np.float32(29.97))).astype(np.float32)
    np.testing.assert_array_equal(read_accessor(doc, blob, sampler["input"]), expected)


def test_mesh_animation_single_frame_and_gltflib_round_trip():
    faces, base, frames = mesh_case("small")
    for binary in (True, False):
        data = mesh_animation(faces, base, frames[:1], binary=binary)
        stream = io.BytesIO(data)
        gltf = GLTF.read_glb(stream) if binary else GLTF.read_gltf(stream)
        assert gltf.model.asset.version == "2.0"
        assert len(gltf.model.meshes[0].primitives[0].targets) == 1
        assert gltf.model.animations[0].samplers[0].interpolation == "STEP"


@pytest.mark.parametrize(
    ("field", "bad"),
    [("base", np.nan), ("frames", np.inf), ("frames", -np.inf), ("times", np.nan)],
)
def test_mesh_animation_rejects_non_finite_input_naming_the_array(field, bad):
    faces, base, frames = mesh_case("small")
    arrays = {"base": base.copy(), "frames": frames.copy(), "times": np.arange(4, dtype=float)}
    arrays[field].flat[1] = bad
    with pytest.raises(ValueError, match=field):
        mesh_animation(faces, arrays["base"], arrays["frames"], times=arrays["times"])


def test_mesh_animation_rejects_values_beyond_float32():
    faces, base, frames = mesh_case("small")
    frames = frames.copy()
    frames[2, 1, 0] = 1e39
    with pytest.raises(ValueError, match="float32"):
        mesh_animation(faces, base, frames)


@pytest.mark.parametrize(
    "change",
    ["times_not_increasing", "times_negative", "times_wrong_length", "fps_zero", "fps_nan",
     "faces_out_of_range", "faces_float", "faces_wrong_shape", "frames_wrong_shape", "no_frames"],
)
def test_mesh_animation_rejects_bad_arguments(change):
    faces, base, frames = mesh_case("small")
    kwargs = {}
    if change == "times_not_increasing":
        kwargs["times"] = [0.0, 1.0, 1.0, 2.0]
    elif change == "times_negative":
        kwargs["times"] = [-1.0, 0.0, 1.0, 2.0]
    elif change == "times_wrong_length":
        kwargs["times"] = [0.0, 1.0]
    elif change == "fps_zero":
        kwargs["fps"] = 0
    elif change == "fps_nan":
        kwargs["fps"] = float("nan")
    elif change == "faces_out_of_range":
        faces = faces.copy()
        faces[0, 0] = 4
    elif change == "faces_float":
        faces = faces.astype(float)
    elif change == "faces_wrong_shape":
        faces = faces[:, :2]
    elif change == "frames_wrong_shape":
        frames = frames[:, :3]
    elif change == "no_frames":
        frames = frames[:0]
    with pytest.raises(ValueError):
        mesh_animation(faces, base, frames, **kwargs)


# ---------------------------------------------------------------- skeleton animation


def check_skeleton(data: bytes, parents, positions, rotations, *, bone_mesh: bool = True) -> None:
    k, n, _ = positions.shape
    doc, blob = decode(data)
    assert doc["asset"]["version"] == "2.0"
    assert_bounds_match_data(doc, blob)

    root = int(np.flatnonzero(np.asarray(parents) == -1)[0])
    assert node_parents(doc, len(doc["nodes"]))[:n] == [int(p) for p in parents]
    times, t_local, q_local = joint_keys(doc, blob, n)
    np.testing.assert_array_equal(times, (np.arange(k) / 30.0).astype(np.float32))

    norms = np.linalg.norm(q_local.astype(np.float64), axis=-1)
    np.testing.assert_allclose(norms, 1.0, rtol=0, atol=1e-6)
    assert (np.einsum("tji,tji->tj", q_local[1:], q_local[:-1]) >= 0).all(), "quaternion keys flip hemisphere"
    if rotations is None:
        np.testing.assert_array_equal(q_local, np.broadcast_to([0, 0, 0, 1], q_local.shape))

    for j in range(n):
        node = doc["nodes"][j]
        assert node["translation"] == t_local[0, j].tolist()
        assert node["rotation"] == q_local[0, j].tolist()
        assert "matrix" not in node and "scale" not in node

    world_p, world_q = world_from_local(node_parents(doc, n), t_local, q_local)
    np.testing.assert_allclose(world_p, positions, rtol=0, atol=1e-5)
    if rotations is not None:
        assert_same_rotations(world_q, rotations, atol=1e-5)

    (skin,) = doc["skins"]
    assert skin["joints"] == list(range(n)) and skin["skeleton"] == root
    ibm = read_accessor(doc, blob, skin["inverseBindMatrices"]).astype(np.float64)
    np.testing.assert_array_equal(ibm[:, 3], np.broadcast_to([0, 0, 0, 1], (n, 4)))
    bind = np.zeros((n, 4, 4))
    bind[:, :3, :3] = Rotation.from_quat(world_q[0]).as_matrix()
    bind[:, :3, 3] = world_p[0]
    bind[:, 3, 3] = 1.0
    np.testing.assert_allclose(bind @ ibm, np.broadcast_to(np.eye(4), (n, 4, 4)), rtol=0, atol=1e-5)
    assert "target" not in doc["bufferViews"][doc["accessors"][skin["inverseBindMatrices"]]["bufferView"]]
    for sampler in doc["animations"][0]["samplers"]:
        for acc in (sampler["input"], sampler["output"]):
            assert "target" not in doc["bufferViews"][doc["accessors"][acc]["bufferView"]]

    scene = doc["scenes"][doc["scene"]]
    if not bone_mesh:
        assert "meshes" not in doc and scene["nodes"] == [root] and len(doc["nodes"]) == n
        return
    assert scene["nodes"] == [root, n] and len(doc["nodes"]) == n + 1
    mesh_node = doc["nodes"][n]
    assert mesh_node["mesh"] == 0 and mesh_node["skin"] == 0
    assert not {"translation", "rotation", "scale", "matrix", "children"} & set(mesh_node)
    (primitive,) = doc["meshes"][0]["primitives"]
    attributes = primitive["attributes"]
    vertices = read_accessor(doc, blob, attributes["POSITION"])
    joints = read_accessor(doc, blob, attributes["JOINTS_0"])
    weights = read_accessor(doc, blob, attributes["WEIGHTS_0"])
    assert np.isfinite(vertices).all()
    assert doc["accessors"][attributes["JOINTS_0"]]["componentType"] == (5121 if n <= 256 else 5123)
    assert doc["accessors"][attributes["WEIGHTS_0"]]["componentType"] == 5126
    np.testing.assert_array_equal(weights, np.broadcast_to([1, 0, 0, 0], weights.shape))
    assert (joints[:, 1:] == 0).all() and joints[:, 0].max() < n
    bones = len(vertices) // 6
    assert bones == max(n - 1, 1)
    triangles = read_accessor(doc, blob, primitive["indices"]).reshape(-1, 3)
    assert len(triangles) == 8 * bones and triangles.max() < len(vertices)
    for name in ("POSITION", "JOINTS_0", "WEIGHTS_0"):
        assert doc["bufferViews"][doc["accessors"][attributes[name]]["bufferView"]]["target"] == ARRAY_BUFFER
    assert doc["bufferViews"][doc["accessors"][primitive["indices"]]["bufferView"]]["target"] == ELEMENT_ARRAY_BUFFER

    # Skinning the bind-pose bone mesh with the frame-0 joints leaves it in place.
    skinned = np.einsum("vij,vj->vi", (bind @ ibm)[joints[:, 0]], np.c_[vertices, np.ones(len(vertices))])
    np.testing.assert_allclose(skinned[:, :3], vertices, rtol=0, atol=1e-5)


@needs_node
@pytest.mark.parametrize("binary", [True, False], ids=["glb", "gltf"])
@pytest.mark.parametrize("with_rotations", [False, True], ids=["positions", "rotations"])
@pytest.mark.parametrize("size", ["small", "large"])
def test_skeleton_animation_is_valid_and_round_trips(size, with_rotations, binary):
    parents, positions, rotations = skeleton_case(size, with_rotations)
    data = skeleton_animation(parents, None, positions, rotations, binary=binary)
    assert_valid(data, f"skeleton_{size}.{'glb' if binary else 'gltf'}")
    check_skeleton(data, parents, positions, rotations)
    doc, _ = decode(data)
    assert [node["name"] for node in doc["nodes"][: len(parents)]] == [f"joint_{i}" for i in range(len(parents))]


@needs_node
def test_skeleton_animation_parent_after_child_and_names():
    parents = np.array([2, 2, -1, 1], dtype=np.int32)
    rng = np.random.default_rng(11)
    positions = rng.normal(size=(3, 4, 3))
    rotations = Rotation.random(12, random_state=5).as_quat().reshape(3, 4, 4)
    names = ["hip", np.str_("knee"), None, "toe"]
    data = skeleton_animation(parents, names, positions, rotations, fps=np.float32(30.0), binary=False)
    assert_valid(data, "skeleton_order.gltf")
    check_skeleton(data, parents, positions, rotations)
    doc, _ = decode(data)
    assert [node["name"] for node in doc["nodes"][:4]] == ["hip", "knee", "joint_2", "toe"]


@needs_node
def test_skeleton_animation_keeps_quaternions_continuous_and_unit():
    k = 10
    angles = np.radians(50.0) * np.arange(k)
    spin = Rotation.from_rotvec(np.outer(angles, [0.0, 0.0, 1.0])).as_quat()
    sign = np.where(np.arange(k) % 2 == 0, 1.0, -1.0)[:, None]
    rotations = np.stack([spin * sign, np.tile([0.0, 0.6, 0.0, 0.8], (k, 1)) * -sign], axis=1)
    rotations[:, 0] *= 3.0
    positions = np.zeros((k, 2, 3))
    positions[:, 1] = Rotation.from_quat(spin).apply([1.0, 0.0, 0.0])
    data = skeleton_animation([-1, 0], ["a", "b"], positions, rotations)
    assert_valid(data, "skeleton_spin.glb")
    check_skeleton(data, [-1, 0], positions, rotations)
    doc, blob = decode(data)
    _, _, q_local = joint_keys(doc, blob, 2)
    assert (q_local[..., 3] < 0).any(), "continuity should carry the root past the w = 0 boundary"


@needs_node
@pytest.mark.parametrize("binary", [True, False], ids=["glb", "gltf"])
def test_skeleton_animation_single_joint(binary):
    positions = np.array([[[0.5, 1.0, -2.0]], [[0.5, 1.5, -2.0]]])
    data = skeleton_animation(np.array([-1], dtype=np.int64), ["only"], positions, binary=binary)
    assert_valid(data, "skeleton_single.glb" if binary else "skeleton_single.gltf")
    check_skeleton(data, [-1], positions, None)


@needs_node
@pytest.mark.parametrize("with_rotations", [False, True], ids=["positions", "rotations"])
def test_skeleton_animation_zero_length_bones(with_rotations):
    positions = np.zeros((3, 4, 3))
    positions[:, 3] = [0.0, 1.0, 0.0]
    positions[1, 2] = [0.0, 1.0, 0.0]
    rotations = Rotation.random(12, random_state=9).as_quat().reshape(3, 4, 4) if with_rotations else None
    parents = [-1, 0, 1, 0]
    data = skeleton_animation(parents, None, positions, rotations)
    assert_valid(data, "skeleton_zero.glb")
    check_skeleton(data, parents, positions, rotations)

    data = skeleton_animation([-1, 0], None, np.zeros((2, 2, 3)), binary=False)
    assert_valid(data, "skeleton_all_zero.gltf")
    check_skeleton(data, [-1, 0], np.zeros((2, 2, 3)), None)


@needs_node
def test_skeleton_animation_without_bone_mesh():
    parents, positions, rotations = skeleton_case("small", True)
    data = skeleton_animation(parents, None, positions, rotations, bone_mesh=False)
    report = assert_valid(data, "skeleton_no_mesh.glb")
    assert {m["code"] for m in gltf_validator.messages(report, "info")} == {"UNUSED_OBJECT"}
    check_skeleton(data, parents, positions, rotations, bone_mesh=False)


def test_skeleton_animation_gltflib_round_trip():
    parents, positions, rotations = skeleton_case("small", True)
    for binary in (True, False):
        data = skeleton_animation(parents, None, positions, rotations, binary=binary)
        stream = io.BytesIO(data)
        gltf = GLTF.read_glb(stream) if binary else GLTF.read_gltf(stream)
        assert len(gltf.model.nodes) == len(parents) + 1
        assert gltf.model.skins[0].joints == list(range(len(parents)))


@pytest.mark.parametrize(
    ("field", "bad"),
    [("frames_positions", np.nan), ("frames_positions", np.inf), ("frames_rotations", np.nan)],
)
def test_skeleton_animation_rejects_non_finite_input_naming_the_array(field, bad):
    parents, positions, rotations = skeleton_case("small", True)
    arrays = {"frames_positions": positions.copy(), "frames_rotations": rotations.copy()}
    arrays[field][1, 2, 0] = bad
    with pytest.raises(ValueError, match=field):
        skeleton_animation(parents, None, arrays["frames_positions"], arrays["frames_rotations"])


@pytest.mark.parametrize(
    "parents",
    [[-1, 0, -1], [0, 1, 2], [-1, 2, 1], [-1, 5, 0], [-1, 1, 0], [[-1, 0, 1]], [-1.0, 0.0, 1.0]],
    ids=["two_roots", "no_root", "cycle", "out_of_range", "self_parent", "not_1d", "float"],
)
def test_skeleton_animation_rejects_bad_hierarchy(parents):
    with pytest.raises(ValueError):
        skeleton_animation(parents, None, np.zeros((2, 3, 3)))


@pytest.mark.parametrize("change", ["names_length", "names_string", "zero_quaternion", "rotations_shape", "no_frames"])
def test_skeleton_animation_rejects_bad_arguments(change):
    parents, positions, rotations = skeleton_case("small", True)
    names = None
    if change == "names_length":
        names = ["a", "b"]
    elif change == "names_string":
        names = "abcde"
    elif change == "zero_quaternion":
        rotations[1, 1] = 0.0
    elif change == "rotations_shape":
        rotations = rotations[:, :3]
    elif change == "no_frames":
        positions, rotations = positions[:0], None
    with pytest.raises(ValueError):
        skeleton_animation(parents, names, positions, rotations)


# ---------------------------------------------------------------- validator helper


def test_validator_helper_explains_missing_node_modules(monkeypatch, tmp_path):
    if shutil.which("node") is None:
        pytest.skip("node is not on PATH")
    monkeypatch.setattr(gltf_validator, "PACKAGE", tmp_path / "node_modules" / "gltf-validator")
    with pytest.raises(RuntimeError, match=r"npm ci --prefix tests/node"):
        gltf_validator.validate(b"{}", name="empty.gltf")


@needs_node
def test_validator_helper_reports_errors():
    report = gltf_validator.validate(b'{"asset": {"version": "2.0"}, "nodes": [{"mesh": 3}]}', name="bad.gltf")
    assert report["issues"]["numErrors"] >= 1
    assert "UNRESOLVED_REFERENCE" in {m["code"] for m in gltf_validator.messages(report, "error")}
