"""The mesh readers of `shapespace.io` (OBJ, PLY, OFF, STL, a glTF scene's mesh): facts about
the real assets in ../shared/data (counts, vertex order, connectivity, UVs) checked against trimesh
and the files' own text, and bad files refused with `FileFormatError`."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pytest

from shapespace.io import MESH_FORMATS, FileFormatError, read_mesh, read_morph_targets
from tests.glb import Builder
from tests.shapes import DATA, load

GLTF = DATA / "gltf"
CUBE = GLTF / "AnimatedMorphCube" / "glTF" / "AnimatedMorphCube.gltf"

pytestmark = pytest.mark.skipif(not DATA.is_dir(), reason="shared test data not present")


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
