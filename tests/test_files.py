"""Tests for the upload readers in ``shapespace.io``.

Three kinds of checks:

* facts about the real assets in ``../shared/data`` (counts, vertex order, joint trees, rigid
  bones, morph displacements equal to the accessor bytes, read here by an independent decoder);
* glTF features the assets do not exercise (sparse and normalized accessors, STEP and
  CUBICSPLINE sampling, matrix nodes, helper nodes between joints, several roots, several
  weight sets), on small files built in memory;
* fuzzing: every real file truncated at many points, random garbage, mutated glTF JSON and
  mutated BVH text must either load or raise ``FileFormatError``, never anything else, within a
  time limit.
"""

from __future__ import annotations

import base64
import copy
import functools
import io
import json
import random
import signal
import struct
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from shapespace.io import (
    MESH_FORMATS,
    FileFormatError,
    animation_info,
    bvh_poses,
    read_bvh,
    read_mesh,
    read_morph_targets,
    read_skin_poses,
    skin_mesh,
)

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"
GLTF = DATA / "gltf"
CUBE = GLTF / "AnimatedMorphCube" / "glTF" / "AnimatedMorphCube.gltf"
SPHERE = GLTF / "AnimatedMorphSphere" / "glTF" / "AnimatedMorphSphere.gltf"
BVH = DATA / "bvh" / "01_01.bvh"

pytestmark = pytest.mark.skipif(not DATA.is_dir(), reason="shared test data not present")


@functools.lru_cache(maxsize=None)
def load(path: Path) -> bytes:
    return path.read_bytes()


# -- an independent minimal glTF decoder for checking results ----------------------------------


def split_gltf(data: bytes, base: Path | None = None) -> tuple[dict, list[bytes]]:
    """JSON and buffers of a GLB or glTF file (GLB chunk, data: URI or file next to it)."""
    if data[:4] == b"glTF":
        json_length = struct.unpack_from("<I", data, 12)[0]
        doc = json.loads(data[20 : 20 + json_length])
        bin_start = 20 + json_length
        bin_chunk = data[bin_start + 8 : bin_start + 8 + struct.unpack_from("<I", data, bin_start)[0]]
    else:
        doc, bin_chunk = json.loads(data), None
    buffers = []
    for buffer in doc["buffers"]:
        uri = buffer.get("uri")
        if uri is None:
            buffers.append(bin_chunk)
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            buffers.append((base / uri).read_bytes())
    return doc, buffers


def plain_accessor(doc: dict, buffers: list[bytes], index: int) -> np.ndarray:
    """A float or unsigned accessor without sparse storage or normalization, as (count, n)."""
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    dtype = np.dtype({5126: "<f4", 5121: "<u1", 5123: "<u2", 5125: "<u4"}[acc["componentType"]])
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}[acc["type"]]
    stride = view.get("byteStride") or width * dtype.itemsize
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    rows = [
        np.frombuffer(buffers[view["buffer"]], dtype, width, start + i * stride) for i in range(acc["count"])
    ]
    return np.array(rows, dtype=np.float64)


# -- building small glTF files -----------------------------------------------------------------


class Builder:
    """Accumulates one binary buffer and the JSON that describes it."""

    def __init__(self) -> None:
        self.blob = bytearray()
        self.doc: dict = {"asset": {"version": "2.0"}, "buffers": [], "bufferViews": [], "accessors": []}

    def view(self, raw: bytes, stride: int | None = None) -> int:
        self.blob.extend(b"\0" * (-len(self.blob) % 4))
        entry = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(raw)}
        if stride:
            entry["byteStride"] = stride
        self.blob.extend(raw)
        self.doc["bufferViews"].append(entry)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values, component: int, kind: str, *, normalized=False, view=True, **extra) -> int:
        dtype = {5120: "<i1", 5121: "<u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}[component]
        array = np.asarray(values, dtype=dtype)
        count = len(array)
        entry = {"componentType": component, "count": count, "type": kind, **extra}
        if view:
            entry["bufferView"] = self.view(array.tobytes())
        if normalized:
            entry["normalized"] = True
        self.doc["accessors"].append(entry)
        return len(self.doc["accessors"]) - 1

    def floats(self, values, kind: str) -> int:
        return self.accessor(values, 5126, kind)

    def gltf(self) -> bytes:
        doc = copy.deepcopy(self.doc)
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.blob)).decode()
        doc["buffers"] = [{"uri": uri, "byteLength": len(self.blob)}]
        return json.dumps(doc).encode()

    def glb(self) -> bytes:
        doc = copy.deepcopy(self.doc)
        doc["buffers"] = [{"byteLength": len(self.blob)}]
        text = json.dumps(doc).encode()
        text += b" " * (-len(text) % 4)
        blob = bytes(self.blob) + b"\0" * (-len(self.blob) % 4)
        body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
        return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def glb_from(doc: dict, bin_chunk: bytes | None) -> bytes:
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if bin_chunk is not None:
        blob = bin_chunk + b"\0" * (-len(bin_chunk) % 4)
        body += struct.pack("<II", len(blob), 0x004E4942) + blob
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


# -- meshes -------------------------------------------------------------------------------------


def first_vertex_line(path: Path, prefix: str) -> list[float]:
    for line in path.read_text().splitlines():
        if line.startswith(prefix):
            return [float(x) for x in line.split()[1:4]]
    raise AssertionError("no vertex line")


def test_horse_obj_keeps_all_vertices_in_file_order():
    frames = sorted((DATA / "meshes" / "horse-gallop").glob("*.obj"))
    assert len(frames) == 12
    vertices, faces = read_mesh(load(frames[0]), filename=frames[0].name)
    assert vertices.shape == (8431, 3) and vertices.dtype == np.float64
    assert faces.shape == (16843, 3) and faces.dtype == np.int64
    lines = [line.split() for line in frames[0].read_text().splitlines()]
    listed = np.array([[float(x) for x in parts[1:4]] for parts in lines if parts and parts[0] == "v"])
    np.testing.assert_array_equal(vertices, listed)
    assert vertices[0].tolist() == first_vertex_line(frames[0], "v ")
    first_face = next(parts for parts in lines if parts and parts[0] == "f")
    assert faces[0].tolist() == [int(p.split("/")[0]) - 1 for p in first_face[1:4]]
    last_vertices, last_faces = read_mesh(load(frames[-1]), filename=frames[-1].name)
    np.testing.assert_array_equal(last_faces, faces)
    assert 0 < np.abs(last_vertices - vertices).max() < 1.0


def test_cactus_ply_and_hand_off_share_connectivity():
    cactus = [read_mesh(load(DATA / "meshes" / "cactus" / f"cactus{i}.ply"), filename=f"cactus{i}.ply") for i in (0, 5, 10)]
    for vertices, faces in cactus:
        assert vertices.shape == (5261, 3) and faces.shape == (10518, 3)
        np.testing.assert_array_equal(faces, cactus[0][1])
    path = DATA / "meshes" / "cactus" / "cactus0.ply"
    body = path.read_text().split("end_header", 1)[1].split()
    np.testing.assert_allclose(cactus[0][0][0], [float(x) for x in body[:3]])
    hands = [read_mesh(load(DATA / "meshes" / "hand" / f"{i}.off"), filename=f"{i}.off") for i in (0, 5, 10, 20)]
    for vertices, faces in hands:
        assert vertices.shape == (1515, 3) and faces.shape == (3026, 3)
        np.testing.assert_array_equal(faces, hands[0][1])
    off = (DATA / "meshes" / "hand" / "0.off").read_text().split()
    np.testing.assert_allclose(hands[0][0][0], [float(x) for x in off[4:7]])


def test_stl_keeps_three_vertices_per_face():
    import trimesh

    vertices, faces = read_mesh(load(DATA / "meshes" / "hand" / "0.off"), filename="0.off")
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    binary = trimesh.exchange.stl.export_stl(mesh)
    for data in (binary, trimesh.exchange.stl.export_stl_ascii(mesh).encode()):
        stl_vertices, stl_faces = read_mesh(data, filename="hand.stl")
        assert stl_vertices.shape == (3 * 3026, 3)
        np.testing.assert_array_equal(stl_faces, np.arange(3 * 3026).reshape(-1, 3))
        np.testing.assert_allclose(stl_vertices, vertices[faces].reshape(-1, 3), atol=1e-6)
    with pytest.raises(FileFormatError, match=r"hand.stl: binary STL header declares 3026 triangles"):
        read_mesh(binary[:-25], filename="hand.stl")


def test_obj_with_uvs_groups_polygons_and_negative_indices():
    data = b"""# test
mtllib a.mtl
o thing
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0 1.0
v 9 9 9
vt 0 0
vt 1 0
vt 1 1
vn 0 0 1
g first
usemtl red
f 1/1/1 2/2/1 3/3/1 4/1/1
g second
usemtl blue
s off
f -5//1 -4//1 -1//1
"""
    vertices, faces = read_mesh(data, filename="thing.obj")
    np.testing.assert_array_equal(vertices, [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [9, 9, 9]])
    np.testing.assert_array_equal(faces, [[0, 1, 2], [0, 2, 3], [0, 1, 4]])


def test_quads_are_fan_triangulated_in_off_and_ply():
    off = b"OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n4 0 1 2 3\n3 0 1 4\n"
    ply = (
        b"ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
        b"element face 2\nproperty list uchar int vertex_indices\nend_header\n"
        b"0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n4 0 1 2 3\n3 0 1 4\n"
    )
    for data, name in ((off, "q.off"), (ply, "q.ply")):
        vertices, faces = read_mesh(data, filename=name)
        assert len(vertices) == 5
        assert sorted(map(tuple, faces.tolist())) == [(0, 1, 2), (0, 1, 4), (2, 3, 0)]


def test_mesh_format_comes_from_file_type_or_extension():
    data = load(DATA / "meshes" / "hand" / "0.off")
    assert read_mesh(data, file_type="OFF")[0].shape == (1515, 3)
    assert read_mesh(data, filename="upload.bin", file_type="off")[0].shape == (1515, 3)
    for kwargs in ({"filename": "hand.xyz"}, {"filename": "hand"}, {}):
        with pytest.raises(FileFormatError, match="format"):
            read_mesh(data, **kwargs)
    assert set(MESH_FORMATS) == {"obj", "ply", "off", "stl", "glb", "gltf"}


@pytest.mark.parametrize(
    "name, data, pattern",
    [
        ("nan.obj", b"v 0 0 0\nv nan 0 0\nv 1 1 0\nf 1 2 3\n", r"nan\.obj: line 2: .*non-finite"),
        ("far.obj", b"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n", r"far\.obj: line 4: .*'7'"),
        ("novert.obj", b"# nothing\n", r"no vertex"),
        ("noface.obj", b"v 0 0 0\nv 1 0 0\nv 1 1 0\n", r"no faces"),
        ("text.obj", b"v 0 0 0\n3.5 4.5\n", r"line 2: not an OBJ statement"),
        ("inf.off", b"OFF\n3 1 0\n0 0 0\ninf 0 0\n1 1 0\n3 0 1 2\n", r"non-finite .*vertex 1"),
        ("far.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 9\n", r"far\.off"),
        ("short.off", b"OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n", r"short\.off"),
        (
            "short.ply",
            b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n",
            r"declares 3 vertex, 1 face but only 2 data lines",
        ),
        (
            "far.ply",
            b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n3 0 1 7\n",
            r"face 0 refers to vertex indices \[0, 1, 7\]",
        ),
        ("empty.stl", b"", r"empty"),
        ("junk.stl", b"\x00\xff" * 100, r"junk\.stl: binary STL header declares 4278255360 triangles"),
        ("tiny.stl", b"\x00" * 20, r"not an STL file"),
    ],
)
def test_bad_meshes_raise_file_format_error(name, data, pattern):
    with pytest.raises(FileFormatError, match=pattern) as info:
        read_mesh(data, filename=name)
    assert isinstance(info.value, ValueError)
    assert str(info.value).startswith(name)


def test_glb_mesh_matches_trimesh_scene():
    import trimesh

    for name in ("CesiumMan.glb", "Fox.glb", "RiggedSimple.glb"):
        data = load(GLTF / name)
        vertices, faces = read_mesh(data, filename=name)
        reference = trimesh.load(io.BytesIO(data), file_type="glb", process=False, maintain_order=True, force="mesh")
        np.testing.assert_array_equal(vertices, reference.vertices)
        np.testing.assert_array_equal(faces, reference.faces)
    vertices, faces = read_mesh(load(GLTF / "CesiumMan.glb"), filename="CesiumMan.glb")
    assert vertices.shape == (3273, 3) and faces.shape == (4672, 3)


def test_gltf_primitives_concatenate_in_order_with_node_transform():
    b = Builder()
    tri = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    p0 = b.floats(tri, "VEC3")
    p1 = b.floats(np.array(tri) + 5, "VEC3")
    strip = b.floats([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], "VEC3")
    idx = b.accessor([0, 1, 2, 3], 5123, "SCALAR")
    b.doc["meshes"] = [
        {
            "primitives": [
                {"attributes": {"POSITION": p0}},
                {"attributes": {"POSITION": p1}},
                {"attributes": {"POSITION": strip}, "indices": idx, "mode": 5},
            ]
        }
    ]
    b.doc["nodes"] = [{"mesh": 0, "translation": [0, 0, 10]}]
    b.doc["scenes"] = [{"nodes": [0]}]
    for data, name in ((b.glb(), "two.glb"), (b.gltf(), "two.gltf")):
        vertices, faces = read_mesh(data, filename=name)
        assert vertices.shape == (10, 3)
        np.testing.assert_array_equal(vertices[:3], np.array(tri) + [0, 0, 10])
        np.testing.assert_array_equal(vertices[3:6], np.array(tri) + [5, 5, 15])
        np.testing.assert_array_equal(faces, [[0, 1, 2], [3, 4, 5], [6, 7, 8], [7, 9, 8]])


def test_external_buffers_need_a_base_directory(tmp_path):
    data = load(CUBE)
    with pytest.raises(FileFormatError, match=r"buffer 0: is stored in the external file 'AnimatedMorphCube.bin'"):
        read_mesh(data, filename="AnimatedMorphCube.gltf")
    with pytest.raises(FileFormatError, match="external file"):
        read_morph_targets(data, filename="AnimatedMorphCube.gltf")
    vertices, faces = read_mesh(data, filename="AnimatedMorphCube.gltf", base_dir=CUBE.parent)
    assert vertices.shape == (24, 3) and faces.shape == (12, 3)
    escaping = json.loads(data)
    escaping["buffers"][0]["uri"] = "../glTF/AnimatedMorphCube.bin"
    with pytest.raises(FileFormatError, match="outside the base directory"):
        read_mesh(json.dumps(escaping).encode(), filename="up.gltf", base_dir=tmp_path)
    with pytest.raises(FileFormatError, match="cannot read the external file"):
        read_mesh(data, filename="AnimatedMorphCube.gltf", base_dir=tmp_path)


# -- morph targets ------------------------------------------------------------------------------


@pytest.mark.parametrize("path, names, counts", [(CUBE, ["thin", "angle"], (24, 12)), (SPHERE, ["Ship", "Blob"], (1876, 960))])
def test_morph_target_displacement_equals_accessor_data(path, names, counts):
    data = load(path)
    doc, buffers = split_gltf(data, path.parent)
    primitive = doc["meshes"][0]["primitives"][0]
    for index, name in enumerate(names):
        faces, pose0, pose1, found = read_morph_targets(data, filename=path.name, target=index, base_dir=path.parent)
        assert found == names
        assert pose0.shape == (counts[0], 3) and faces.shape == (counts[1], 3)
        np.testing.assert_array_equal(pose0, plain_accessor(doc, buffers, primitive["attributes"]["POSITION"]))
        np.testing.assert_array_equal(pose1 - pose0, plain_accessor(doc, buffers, primitive["targets"][index]["POSITION"]))
        np.testing.assert_array_equal(faces.ravel(), plain_accessor(doc, buffers, primitive["indices"]).ravel())
        by_name = read_morph_targets(data, filename=path.name, target=name, base_dir=path.parent)
        np.testing.assert_array_equal(by_name[2], pose1)
        folded = read_morph_targets(data, filename=path.name, target=name.upper(), base_dir=path.parent)
        np.testing.assert_array_equal(folded[2], pose1)
    default = read_morph_targets(data, filename=path.name, base_dir=path.parent)
    np.testing.assert_array_equal(default[2], read_morph_targets(data, filename=path.name, target=1, base_dir=path.parent)[2])


def test_missing_morph_targets_are_reported():
    data = load(CUBE)
    with pytest.raises(FileFormatError, match=r"no morph target named 'wide'; the targets are 0: 'thin', 1: 'angle'"):
        read_morph_targets(data, filename="cube.gltf", target="wide", base_dir=CUBE.parent)
    with pytest.raises(FileFormatError, match=r"mesh 0 \('Cube'\): no morph target 2"):
        read_morph_targets(data, filename="cube.gltf", target=2, base_dir=CUBE.parent)
    with pytest.raises(FileFormatError, match=r"CesiumMan.glb: mesh 0 \('Cesium_Man'\): has no morph targets"):
        read_morph_targets(load(GLTF / "CesiumMan.glb"), filename="CesiumMan.glb")
    with pytest.raises(FileFormatError, match=r"meshes\[3\]"):
        read_morph_targets(data, filename="cube.gltf", mesh=3, base_dir=CUBE.parent)


def test_sparse_normalized_and_named_targets_over_two_primitives():
    b = Builder()
    base0 = b.floats([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "VEC3")
    base1 = b.floats([[0, 0, 1], [1, 0, 1], [0, 1, 1]], "VEC3")
    sparse_indices = b.view(np.array([0, 2], "<u2").tobytes())
    sparse_values = b.view(np.array([[0, 0, 0.5], [0, 0, -0.5]], "<f4").tobytes())
    sparse = b.accessor(
        np.zeros((3, 3)), 5126, "VEC3", view=False,
        sparse={
            "count": 2,
            "indices": {"bufferView": sparse_indices, "componentType": 5123},
            "values": {"bufferView": sparse_values},
        },
    )
    quantized = b.accessor([[127, 0, 0], [-127, 0, 0], [-128, 64, 0]], 5120, "VEC3", normalized=True)
    zero0 = b.floats(np.zeros((3, 3)), "VEC3")
    zero1 = b.floats(np.zeros((3, 3)), "VEC3")
    b.doc["meshes"] = [
        {
            "primitives": [
                {"attributes": {"POSITION": base0}, "targets": [{"POSITION": zero0}, {"POSITION": sparse}]},
                {"attributes": {"POSITION": base1}, "targets": [{"POSITION": zero1}, {"POSITION": quantized}]},
            ],
            "extras": {"targetNames": ["rest", "pushed"]},
        }
    ]
    faces, pose0, pose1, names = read_morph_targets(b.glb(), filename="s.glb", target="pushed")
    assert names == ["rest", "pushed"]
    np.testing.assert_array_equal(faces, [[0, 1, 2], [3, 4, 5]])
    expected = pose0.copy()
    expected[0, 2] += 0.5
    expected[2, 2] -= 0.5
    expected[3:] += [[1, 0, 0], [-1, 0, 0], [-1, 64 / 127, 0]]
    np.testing.assert_allclose(pose1, expected, rtol=0, atol=1e-7)
    np.testing.assert_array_equal(read_morph_targets(b.glb(), filename="s.glb", target="0")[2], pose0)


def test_broken_accessors_name_the_accessor():
    b = Builder()
    base = b.floats([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "VEC3")
    target = b.floats([[0, 0, 0], [np.nan, 0, 0], [0, 0, 0]], "VEC3")
    b.doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": base}, "targets": [{"POSITION": target}]}]}]
    with pytest.raises(FileFormatError, match=r"n.glb: accessor 1: element 1 is not finite"):
        read_morph_targets(b.glb(), filename="n.glb", target=0)
    b.doc["accessors"][1]["count"] = 30
    with pytest.raises(FileFormatError, match=r"accessor 1: 30 elements .* need"):
        read_morph_targets(b.glb(), filename="n.glb", target=0)
    b.doc["accessors"][1]["count"] = "3"
    with pytest.raises(FileFormatError, match=r"accessors\[1\]\.count: expected an integer"):
        read_morph_targets(b.glb(), filename="n.glb", target=0)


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


# -- BVH ----------------------------------------------------------------------------------------


def test_cmu_bvh_structure():
    clip = read_bvh(load(BVH), filename="01_01.bvh")
    assert len(clip.names) == 38  # 31 joints and 7 end sites
    assert sum(not c for c in clip.channels) == 7
    assert clip.frame_count == 2752 and clip.motion.shape == (2752, 96)
    assert clip.frame_time == pytest.approx(1 / 120, rel=1e-3)
    assert clip.names[0] == "Hips" and clip.parents[0] == -1 and (clip.parents[1:] >= 0).all()
    assert "LeftToeBase_end" in clip.names and clip.names[clip.parents[clip.names.index("LeftToeBase_end")]] == "LeftToeBase"
    zero = [clip.names[j] for j in range(1, 38) if not np.linalg.norm(clip.offsets[j])]
    assert zero == ["LHipJoint", "RHipJoint", "LowerBack", "Neck", "LeftShoulder", "LeftFingerBase", "LThumb",
                    "RightShoulder", "RightFingerBase", "RThumb"]
    first = [float(x) for x in BVH.read_text().split("Frame Time:")[1].splitlines()[1].split()]
    np.testing.assert_array_equal(clip.motion[0], first)


def test_bvh_bone_lengths_equal_offsets_in_every_frame():
    clip = read_bvh(load(BVH), filename="01_01.bvh")
    frames = list(range(0, 2752, 25)) + [2751]
    positions, rotations = bvh_poses(clip, frames)
    assert positions.shape == (len(frames), 38, 3) and rotations.shape == (len(frames), 38, 4)
    lengths = np.linalg.norm(positions[:, 1:] - positions[:, clip.parents[1:]], axis=2)
    np.testing.assert_allclose(lengths, np.broadcast_to(np.linalg.norm(clip.offsets[1:], axis=1), lengths.shape), atol=1e-9)
    np.testing.assert_allclose(positions[:, 0], clip.motion[frames, :3])
    assert np.ptp(positions[:, 0], axis=0).max() > 1.0


def test_bvh_forward_kinematics_against_matrices():
    """Intrinsic rotations in listed order: R = Rz @ Ry @ Rx for 'Zrotation Yrotation Xrotation'."""
    clip = read_bvh(load(BVH), filename="01_01.bvh")
    frame = 1234
    positions, rotations = bvh_poses(clip, [frame])

    def axis_matrix(axis: str, degrees: float) -> np.ndarray:
        c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
        return {"X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
                "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]

    world: dict[int, np.ndarray] = {}
    for j in range(len(clip.names)):
        local = np.eye(4)
        local[:3, 3] = clip.offsets[j]
        start = clip.channel_start(j)
        for c, channel in enumerate(clip.channels[j]):
            value = clip.motion[frame, start + c]
            if channel.endswith("position"):
                local[:3, 3]["XYZ".index(channel[0])] = value
            else:
                turn = np.eye(4)
                turn[:3, :3] = axis_matrix(channel[0], value)
                local = local @ turn
        world[j] = local if clip.parents[j] < 0 else world[int(clip.parents[j])] @ local
        np.testing.assert_allclose(positions[0, j], world[j][:3, 3], atol=1e-9)
        np.testing.assert_allclose(Rotation.from_quat(rotations[0, j]).as_matrix(), world[j][:3, :3], atol=1e-9)


def test_bvh_frame_range_and_bad_files():
    clip = read_bvh(load(BVH), filename="01_01.bvh")
    for frame in (2752, -1, 1.5):
        with pytest.raises(FileFormatError, match=r"01_01.bvh: frame .* out of range: frames are numbered 0 to 2751"):
            bvh_poses(clip, [0, frame])
    text = load(BVH).decode()
    cases = {
        "nohier.bvh": (text.replace("HIERARCHY", "HIERARCHX", 1), r"line 1: not a BVH file"),
        "chan.bvh": (text.replace("Xrotation", "Wrotation", 1), r"line 5: unknown channel 'Wrotation'"),
        "offset.bvh": (text.replace("OFFSET 0 0 0", "OFFSET 0 zero 0", 1), r"line 8: OFFSET: 'zero' is not a number"),
        "frames.bvh": (
            text.replace("Frames: 2752", "Frames: 2753"),
            r"'Frames: 2753' but 2752 frame lines follow \(truncated file\?\)",
        ),
        "value.bvh": (text.replace("\n9.3722 ", "\n9.3722x ", 1), r"line 188: '9.3722x' is not a number"),
        "nan.bvh": (text.replace("\n9.3722 ", "\nnan ", 1), r"line 188: frame has non-finite values"),
        "brace.bvh": (text.replace("}", "", 1), r"is not closed before MOTION"),
        "width.bvh": (
            text.replace("\n9.3722 17.8693 ", "\n9.3722 ", 1),
            r"line 188: frame line has 95 values, the hierarchy has 96",
        ),
    }
    for name, (content, pattern) in cases.items():
        with pytest.raises(FileFormatError, match=pattern) as info:
            read_bvh(content.encode(), filename=name)
        assert str(info.value).startswith(name)


def test_bvh_position_channels_on_any_joint_and_end_sites():
    data = b"""HIERARCHY
ROOT base
{
  OFFSET 1 2 3
  CHANNELS 3 Xposition Yposition Zposition
  JOINT arm
  {
    OFFSET 0 1 0
    CHANNELS 4 Yposition Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 0 0 2
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
0 0 0 5 0 0 0
10 0 0 3 90 0 0
"""
    clip = read_bvh(data, filename="tiny.bvh")
    assert clip.names == ["base", "arm", "arm_end"]
    np.testing.assert_array_equal(clip.parents, [-1, 0, 1])
    positions, _ = bvh_poses(clip, [0, 1])
    np.testing.assert_allclose(positions[0], [[0, 0, 0], [0, 5, 0], [0, 5, 2]], atol=1e-12)
    np.testing.assert_allclose(positions[1], [[10, 0, 0], [10, 3, 0], [10, 1, 0]], atol=1e-12)


# -- fuzzing ------------------------------------------------------------------------------------


class _Hang(BaseException):
    """Raised by the alarm; a BaseException so that no reader can swallow it."""


def fails_cleanly(func, *args, seconds: float = 10.0, **kwargs) -> str:
    """Call a reader: it must succeed or raise FileFormatError (naming the file), within time."""

    def alarm(signum, frame):
        raise _Hang(f"{func.__name__} took more than {seconds} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        func(*args, **kwargs)
        return "ok"
    except FileFormatError as exc:
        name = kwargs.get("filename") or "<upload>"
        assert str(exc).startswith(name), str(exc)
        return "error"
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def cut_points(length: int, count: int, seed: int) -> list[int]:
    rng = random.Random(seed)
    fixed = [0, 1, 3, 4, 8, 12, 13, 16, 20, 21, 64, length // 2, length - 1]
    return sorted({c for c in fixed + [rng.randrange(length) for _ in range(count)] if 0 <= c < length})


MESH_FILES = [
    DATA / "meshes" / "horse-gallop" / "0001.obj",
    DATA / "meshes" / "cactus" / "cactus0.ply",
    DATA / "meshes" / "hand" / "0.off",
]
GLTF_FILES = [GLTF / n for n in ("CesiumMan.glb", "RiggedFigure.glb", "RiggedSimple.glb", "Fox.glb", "SimpleSkin.gltf")]


def test_truncated_meshes_never_raise_anything_else():
    import trimesh

    vertices, faces = read_mesh(load(MESH_FILES[2]), filename="0.off")
    stl = trimesh.exchange.stl.export_stl(trimesh.Trimesh(vertices, faces, process=False))
    sources = [(load(p), p.name) for p in MESH_FILES] + [(stl, "hand.stl")]
    for data, name in sources:
        outcomes = {fails_cleanly(read_mesh, data[:cut], filename=name) for cut in cut_points(len(data), 25, 1)}
        assert "error" in outcomes


def test_truncated_gltf_never_raise_anything_else():
    for path in GLTF_FILES + [CUBE]:
        data = load(path)
        base = path.parent if path == CUBE else None
        for cut in cut_points(len(data), 20, 2):
            piece = data[:cut]
            assert fails_cleanly(animation_info, piece, filename=path.name, base_dir=base) == "error"
            fails_cleanly(read_mesh, piece, filename=path.name, base_dir=base)
            fails_cleanly(read_skin_poses, piece, filename=path.name, times=(0.0, 0.5), base_dir=base)
        truncated_bin = data[: len(data) - 100]
        fails_cleanly(skin_mesh, truncated_bin, filename=path.name, times=(0.0,), base_dir=base)
        fails_cleanly(read_morph_targets, truncated_bin, filename=path.name, base_dir=base)
    truncated = load(GLTF / "Fox.glb")[:-1000]
    pattern = r"Fox.glb: GLB header: the GLB header declares 162852 bytes but the file has 161852"
    with pytest.raises(FileFormatError, match=pattern):
        skin_mesh(truncated, filename="Fox.glb", times=(0.0,))


def test_truncated_bvh_never_raises_anything_else():
    data = load(BVH)
    for cut in cut_points(len(data), 30, 3):
        outcome = fails_cleanly(read_bvh, data[:cut], filename="01_01.bvh")
        assert outcome == "error" or cut == len(data) - 1  # only the final newline lost


def test_garbage_never_raises_anything_else():
    rng = random.Random(4)
    prefixes = [
        b"",
        b"glTF",
        b"glTF\x02\x00\x00\x00",
        b'{"asset": {"version": "2.0"}, ',
        b"ply\n",
        b"ply\nformat ascii 1.0\n",
        b"OFF\n",
        b"solid x\n",
        b"v 1 2 3\n",
        b"HIERARCHY\nROOT a\n{\n",
        b"\x00" * 80,
    ]
    for size in (1, 7, 100, 3000):
        noise = bytes(rng.getrandbits(8) for _ in range(size))
        vocabulary = ["v", "f", "{", "}", "1", "-2", "0.5", "nan", "OFFSET", "JOINT", "x"]
        text = " ".join(rng.choice(vocabulary) for _ in range(size)).encode()
        for prefix in prefixes:
            for junk in (prefix + noise, prefix + text):
                for fmt in MESH_FORMATS:
                    fails_cleanly(read_mesh, junk, filename=f"junk.{fmt}")
                fails_cleanly(read_bvh, junk, filename="junk.bvh")
                fails_cleanly(read_skin_poses, junk, filename="junk.glb", times=(0, 1))
                fails_cleanly(read_morph_targets, junk, filename="junk.gltf")
                fails_cleanly(animation_info, junk, filename="junk.glb")


JUNK_VALUES = [-1, 0, 1, 3, 2**31, 10**12, 1.5, "x", "", None, [], {}, [0], [1, 2, 3], True, 5126, 5121,
               "VEC4", "MAT4", "SCALAR", "CUBICSPLINE", "STEP", "rotation", "data:;base64,AAAA", "../x.bin"]


def json_paths(value, prefix=()):
    yield prefix
    if isinstance(value, dict):
        for key, item in value.items():
            yield from json_paths(item, prefix + (key,))
    elif isinstance(value, list):
        for i, item in enumerate(value[:40]):
            yield from json_paths(item, prefix + (i,))


@pytest.mark.parametrize(
    "name, trials",
    [("CesiumMan.glb", 20), ("RiggedSimple.glb", 80), ("Fox.glb", 40), ("SimpleSkin.gltf", 120), ("cube", 80)],
)
def test_mutated_gltf_json_never_raises_anything_else(name, trials):
    path = CUBE if name == "cube" else GLTF / name
    data = load(path)
    base = path.parent if name == "cube" else None
    if data[:4] == b"glTF":
        length = struct.unpack_from("<I", data, 12)[0]
        doc = json.loads(data[20 : 20 + length])
        bin_chunk = data[20 + length + 8 :]
    else:
        doc, bin_chunk = json.loads(data), None
    paths = [p for p in json_paths(doc) if p]
    rng = random.Random(name)
    for _ in range(trials):
        mutated = copy.deepcopy(doc)
        for _ in range(rng.choice((1, 1, 2, 3))):
            target = mutated
            where = rng.choice(paths)
            try:
                for key in where[:-1]:
                    target = target[key]
                target[where[-1]] = copy.deepcopy(rng.choice(JUNK_VALUES))
            except (KeyError, IndexError, TypeError):
                continue
        blob = bin_chunk
        if blob is not None and rng.random() < 0.3:
            flipped = bytearray(blob)
            for _ in range(20):
                flipped[rng.randrange(len(flipped))] = rng.getrandbits(8)
            blob = bytes(flipped)
        upload = glb_from(mutated, blob) if blob is not None else json.dumps(mutated).encode()
        fails_cleanly(read_mesh, upload, filename=path.name, base_dir=base)
        if name == "cube":
            fails_cleanly(read_morph_targets, upload, filename=path.name, target=0, base_dir=base)
        else:
            fails_cleanly(skin_mesh, upload, filename=path.name, times=(0.0, 0.3))
            fails_cleanly(read_skin_poses, upload, filename=path.name, times=(0.0, 0.3))


def test_mutated_bvh_never_raises_anything_else():
    lines = load(BVH).decode().splitlines()
    hierarchy_end = next(i for i, line in enumerate(lines) if line.startswith("MOTION")) + 4
    rng = random.Random(5)
    words = ["{", "}", "JOINT", "End", "Site", "ROOT", "OFFSET", "CHANNELS", "7", "-3", "1e400", "Xrotation", "MOTION", "Frames:", ""]
    for _ in range(80):
        mutated = lines[: hierarchy_end + 20]
        for _ in range(rng.choice((1, 2, 4))):
            i = rng.randrange(len(mutated))
            action = rng.random()
            if action < 0.3:
                del mutated[i]
            elif action < 0.5:
                mutated.insert(i, mutated[rng.randrange(len(mutated))])
            else:
                parts = mutated[i].split() or [""]
                parts[rng.randrange(len(parts))] = rng.choice(words)
                mutated[i] = " ".join(parts)
        text = "\n".join(mutated).replace("Frames: 2752", "Frames: 20")
        if fails_cleanly(read_bvh, text.encode(), filename="m.bvh") == "ok":
            clip = read_bvh(text.encode(), filename="m.bvh")
            assert fails_cleanly(bvh_poses, clip, [0, clip.frame_count - 1], filename="m.bvh") == "ok"
            assert fails_cleanly(bvh_poses, clip, [clip.frame_count], filename="m.bvh") == "error"
