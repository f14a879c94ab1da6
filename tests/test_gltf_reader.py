"""The parts of the glTF reader, each on its own contract: the container, the
external files, the accessors, the meshes, the scene graph, the animations and the document that
composes them.

Every file here is built by hand in the test (bytes packed with ``struct``, JSON written out),
and every expected value comes from the glTF 2.0 specification worked by hand, not from the
reader.
"""

from __future__ import annotations

import base64
import doctest
import importlib
import json
import math
import pkgutil
import struct

import numpy as np
import pytest

import shapespace.io.gltf
from shapespace.errors import LimitExceededError
from shapespace.io.errors import FileFormatError
from shapespace.io.gltf.accessors import Accessors
from shapespace.io.gltf.animation import Animations
from shapespace.io.gltf.container import MAX_NODES, Container
from shapespace.io.gltf.document import Document
from shapespace.io.gltf.meshes import Meshes, triangles
from shapespace.io.gltf.nodes import Nodes
from shapespace.io.gltf.resources import ExternalFiles, resource_name
from tests import oracles

ASSET = {"version": "2.0"}


def data_uri(payload: bytes) -> str:
    return "data:application/octet-stream;base64," + base64.b64encode(payload).decode()


def gltf(payload: bytes = b"", **collections) -> bytes:
    """A .gltf whose buffer 0 (if ``payload``) is a data: URI of ``payload``."""
    doc = {"asset": ASSET, **collections}
    if payload:
        doc["buffers"] = [{"byteLength": len(payload), "uri": data_uri(payload)}]
    return json.dumps(doc).encode()


def glb(document: dict, binary: bytes | None) -> bytes:
    """A GLB: the 12-byte header, the JSON chunk (space padded) and a BIN chunk (zero padded)."""
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if binary is not None:
        binary += b"\0" * (-len(binary) % 4)
        body += struct.pack("<II", len(binary), 0x004E4942) + binary
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


# -- the names other modules import ----------------------------------------------------------


def test_every_name_the_house_imports_is_still_in_shapespace_io_gltf():
    for name in ("read_scene_mesh", "SkinPoses", "animation_info", "read_morph_targets", "read_skin_poses",
                 "skin_mesh", "FIRST_MORPHED", "read_source", "resource_name", "SourceDocument", "MAX_NODES"):
        assert hasattr(shapespace.io.gltf, name), name
    assert shapespace.io.gltf.__all__ == ["SkinPoses", "read_morph_targets", "read_skin_poses", "skin_mesh",
                                          "animation_info", "read_scene_mesh"]
    assert repr(shapespace.io.gltf.FIRST_MORPHED) == "FIRST_MORPHED"


@pytest.mark.parametrize("name", sorted(f"shapespace.io.gltf.{m.name}" for m in pkgutil.iter_modules(
    shapespace.io.gltf.__path__)))
def test_the_examples_in_the_parts_docstrings(name):
    """tests/test_doctests.py runs the modules of shapespace and shapespace.io, not of this package."""
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0


# -- the container ---------------------------------------------------------------------------


def test_a_glb_is_split_into_its_json_and_binary_chunk():
    binary = bytes(range(8))
    doc = {"asset": ASSET, "buffers": [{"byteLength": 6}], "bufferViews": [{"buffer": 0, "byteOffset": 2,
                                                                             "byteLength": 4}]}
    file = Container(glb(doc, binary), "a.glb", None)
    assert file.raw == doc
    assert bytes(file.buffer(0, "here")) == binary[:6]  # byteLength, not the chunk's padded size
    view, stride = file.buffer_view(0, "here")
    assert (bytes(view), stride) == (bytes([2, 3, 4, 5]), None)


def test_the_glb_header_and_chunks_are_checked():
    good = glb({"asset": ASSET}, b"1234")
    with pytest.raises(FileFormatError, match=f"declares {len(good)} bytes but the file has {len(good) - 4}"):
        Container(good[:-4], "a.glb", None)
    two_bins = good + struct.pack("<II", 4, 0x004E4942) + b"5678"
    two_bins = two_bins[:8] + struct.pack("<I", len(two_bins)) + two_bins[12:]
    with pytest.raises(FileFormatError, match="2 binary chunks; a GLB has at most one"):
        Container(two_bins, "a.glb", None)
    with pytest.raises(FileFormatError, match=r"not a glTF 2.0 file \(asset.version is '1.0'\)"):
        Container(json.dumps({"asset": {"version": "1.0"}}).encode(), "a.gltf", None)


def test_json_types_are_checked_with_their_path():
    text = json.dumps({"asset": ASSET, "accessors": [{"componentType": 5126, "count": "3", "type": "VEC3"}]})
    with pytest.raises(FileFormatError) as err:
        Container(text.encode(), "a.gltf", None)
    assert (err.value.where, err.value.problem) == ("accessors[0].count", 'expected an integer, got "3"')


def test_more_nodes_than_the_limit_are_refused_before_decoding():
    text = json.dumps({"asset": ASSET, "nodes": [{}] * (MAX_NODES + 1)})
    with pytest.raises(LimitExceededError, match=f"a.gltf has {MAX_NODES + 1:,} nodes, the limit is {MAX_NODES:,}"):
        Container(text.encode(), "a.gltf", None)


def test_data_uris_plain_and_base64():
    doc = {"asset": ASSET, "buffers": [{"byteLength": 3, "uri": "data:,a%20b"},
                                       {"byteLength": 2, "uri": "data:application/gltf-buffer;base64,AAE="}]}
    file = Container(json.dumps(doc).encode(), "a.gltf", None)
    assert bytes(file.buffer(0, "here")) == b"a b"
    assert bytes(file.buffer(1, "here")) == b"\x00\x01"


def test_indices_into_collections_are_checked():
    file = Container(gltf(meshes=[{"primitives": [{"attributes": {}}]}]), "a.gltf", None)
    assert file.index(0, "meshes", "here") == 0
    for bad in (1, -1, True, "0"):
        with pytest.raises(FileFormatError, match=r"refers to meshes\[.*\] but the file has 1 meshes"):
            file.index(bad, "meshes", "here")


# -- external files --------------------------------------------------------------------------


def test_resource_names_are_normalised_relative_paths():
    assert resource_name(r"a\b/./c.bin") == "a/b/c.bin"
    for bad, why in (("/etc/passwd", "is absolute"), ("C:/x", "is absolute"), ("a/../b", "contains '..'"),
                     ("./", "names no file")):
        with pytest.raises(ValueError, match=why):
            resource_name(bad)


def test_uploaded_resources_are_found_by_path_then_by_unique_file_name():
    def error(problem, where=None):
        return FileFormatError(problem, filename="a.gltf", where=where)

    files = ExternalFiles({"bin/a.bin": b"A", "b.bin": b"B"}, error)
    assert files.readable
    assert files.read("bin/a.bin", "buffer 0") == b"A"
    assert files.read("elsewhere/b.bin", "buffer 0") == b"B"  # a browser sends the base name only
    assert files.read("bin%2Fa.bin", "buffer 0") == b"A"  # URIs are percent-decoded
    with pytest.raises(FileFormatError, match="'c.bin', which was not uploaded"):
        files.read("c.bin", "buffer 0")
    with pytest.raises(FileFormatError, match="refers to the remote resource"):
        files.read("https://example.com/a.bin", "buffer 0")
    assert not ExternalFiles(None, error).readable


def test_a_base_directory_is_not_left(tmp_path):
    (tmp_path / "inside.bin").write_bytes(b"in")
    (tmp_path.parent / "outside.bin").write_bytes(b"out")

    def error(problem, where=None):
        return FileFormatError(problem, where=where)

    files = ExternalFiles(tmp_path, error)
    assert files.read("inside.bin", "buffer 0") == b"in"
    with pytest.raises(FileFormatError, match="lies outside the base directory"):
        files.read("../outside.bin", "buffer 0")


# -- accessors -------------------------------------------------------------------------------


def accessors_of(payload: bytes, views: list[dict], accessors: list[dict], max_vertices=None) -> Accessors:
    file = Container(gltf(payload, bufferViews=views, accessors=accessors), "a.gltf", None)
    return Accessors(file, max_vertices)


def test_interleaved_elements_follow_the_byte_stride():
    # two VEC2 floats per 12-byte element: x, y, then 4 bytes of another attribute
    payload = struct.pack("<3f3f", 1.0, 2.0, 99.0, 3.0, 4.0, 99.0)
    acc = accessors_of(payload, [{"buffer": 0, "byteLength": 24, "byteStride": 12}],
                       [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC2"}])
    values = acc.read(0, "here")
    assert values.dtype == np.float64 and not values.flags.writeable
    assert values.tolist() == [[1.0, 2.0], [3.0, 4.0]]
    assert acc.read(0, "again") is values  # decoded once


def test_matrix_columns_are_padded_to_four_bytes():
    # a MAT2 of unsigned bytes: each 2-byte column is followed by 2 padding bytes (spec 3.6.2.4)
    payload = bytes([1, 2, 0xEE, 0xEE, 3, 4, 0xEE, 0xEE])
    acc = accessors_of(payload, [{"buffer": 0, "byteLength": 8}],
                       [{"bufferView": 0, "componentType": 5121, "count": 1, "type": "MAT2"}])
    assert acc.read(0, "here").tolist() == [[1, 2, 3, 4]]


def test_normalized_integers_become_fractions():
    payload = struct.pack("<4b", 127, -127, -128, 0) + struct.pack("<2H", 65535, 0)
    acc = accessors_of(payload, [{"buffer": 0, "byteLength": 4}, {"buffer": 0, "byteOffset": 4, "byteLength": 4}],
                       [{"bufferView": 0, "componentType": 5120, "count": 1, "type": "VEC4", "normalized": True},
                        {"bufferView": 1, "componentType": 5123, "count": 2, "type": "SCALAR", "normalized": True}])
    # signed: max(c / 127, -1) (spec 3.11); unsigned: c / 65535
    assert acc.read(0, "here").tolist() == [[1.0, -1.0, -1.0, 0.0]]
    assert acc.read(1, "here").tolist() == [[1.0], [0.0]]


def test_sparse_values_replace_the_base_and_zeros():
    indices = struct.pack("<2H", 1, 3)
    values = struct.pack("<2f", 7.0, 8.0)
    acc = accessors_of(indices + values, [{"buffer": 0, "byteLength": 4}, {"buffer": 0, "byteOffset": 4,
                                                                             "byteLength": 8}],
                       [{"componentType": 5126, "count": 4, "type": "SCALAR",
                         "sparse": {"count": 2, "indices": {"bufferView": 0, "componentType": 5123},
                                    "values": {"bufferView": 1}}}])
    assert acc.read(0, "here")[:, 0].tolist() == [0.0, 7.0, 0.0, 8.0]


def test_zero_filled_accessors_are_capped_by_the_vertex_limit():
    accessor = {"componentType": 5126, "count": 100, "type": "VEC3"}
    assert accessors_of(b"", [], [accessor], max_vertices=100).read(0, "here").shape == (100, 3)
    with pytest.raises(FileFormatError, match="count 100 is too large for an accessor without a bufferView"):
        accessors_of(b"", [], [accessor], max_vertices=10).read(0, "here")  # 300 values > 16 per vertex


def test_typed_reads_check_the_type_and_component_type():
    acc = accessors_of(struct.pack("<3f", 1, 2, 3), [{"buffer": 0, "byteLength": 12}],
                       [{"bufferView": 0, "componentType": 5126, "count": 1, "type": "VEC3"}])
    assert acc.typed(0, "POSITION", types=("VEC3",), floats=True).tolist() == [[1.0, 2.0, 3.0]]
    with pytest.raises(FileFormatError, match="has type VEC3, expected VEC4"):
        acc.typed(0, "TANGENT", types=("VEC4",), floats=True)
    with pytest.raises(FileFormatError, match=r"componentType 5126 is not one of \[5121, 5123\] \(unnormalized\)"):
        acc.typed(0, "JOINTS_0", types=("VEC3",), floats=False, integers=(5121, 5123))


# -- meshes ----------------------------------------------------------------------------------


def test_strips_and_fans_make_the_triangles_of_the_specification():
    corners = np.array([10, 11, 12, 13, 14])
    # spec 3.7.2.1: strip triangle i is (p_i, p_{i+(1+i%2)}, p_{i+(2-i%2)}); fan i is (p_{i+1}, p_{i+2}, p_0)
    assert triangles(corners, 5).tolist() == [[10, 11, 12], [11, 13, 12], [12, 13, 14]]
    spec_fan = [[11, 12, 10], [12, 13, 10], [13, 14, 10]]  # the same triangles, the same winding
    for got, want in zip(triangles(corners, 6).tolist(), spec_fan, strict=True):
        assert got in (want, want[1:] + want[:1], want[2:] + want[:2])
    assert triangles(corners[:4], 4) is None
    assert triangles(corners[:2], 5) is None


def quad(**primitive) -> bytes:
    """A unit square: 4 float positions and 6 unsigned-short indices."""
    positions = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0)
    indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    return gltf(positions + indices,
                bufferViews=[{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
                accessors=[{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                           {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
                meshes=[{"name": "Quad", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, **primitive}]}])


def test_a_primitive_reads_as_positions_and_triangles():
    doc = Document(quad(), "q.gltf", None)
    assert doc.meshes.label(0) == "mesh 0 ('Quad')"
    vertices, faces = doc.meshes.geometry(0, 0)
    assert vertices.tolist() == [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    assert faces.dtype == np.int64 and faces.tolist() == [[0, 1, 2], [0, 2, 3]]
    with pytest.raises(FileFormatError, match="mode LINES is not a triangle mode"):
        Document(quad(mode=1), "q.gltf", None).meshes.geometry(0, 0)


def test_the_vertex_limit_is_held_from_the_declared_counts():
    file = Container(quad(), "q.gltf", None)
    meshes = Meshes(file, Accessors(file), max_vertices=3)
    with pytest.raises(LimitExceededError, match=r"accessor 0 has 4 vertices, the limit is 3 \(max_vertices\)"):
        meshes.check_vertex_total([0], "the scene")
    assert 0 not in meshes._accessors._decoded  # refused before the accessor was read


# -- the scene graph -------------------------------------------------------------------------


def quaternion(axis: str, degrees: float) -> list[float]:
    half = math.radians(degrees) / 2
    xyz = {"X": [1, 0, 0], "Y": [0, 1, 0], "Z": [0, 0, 1]}[axis]
    return [math.sin(half) * c for c in xyz] + [math.cos(half)]


def chain() -> bytes:
    """Node 0 (root, translated) -> node 1 (rotated 90 about Z) -> node 2 (translated, scaled);
    node 3 a second root.  Children are listed after their parents' siblings, as files do."""
    return gltf(nodes=[{"name": "root", "children": [1], "translation": [1, 0, 0]},
                       {"children": [2], "rotation": quaternion("Z", 90)},
                       {"translation": [2, 0, 0], "scale": [3, 3, 3]},
                       {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]}])


def test_the_hierarchy_lists_parents_before_children():
    nodes = Document(chain(), "c.gltf", None).nodes
    parents, order = nodes.hierarchy()
    assert parents.tolist() == [-1, 0, 1, -1]
    assert order.index(0) < order.index(1) < order.index(2) and sorted(order) == [0, 1, 2, 3]
    assert (nodes.label(0), nodes.label(1), nodes.name(0), nodes.name(1)) == ("node 0 ('root')", "node 1", "root",
                                                                              "node1")


def test_world_matrices_compose_parent_times_child():
    world = Document(chain(), "c.gltf", None).nodes.world_matrices({})
    rz = oracles.axis_rotation("Z", 90)
    # node 2 = T(1,0,0) R_z(90) T(2,0,0) S(3): its origin lands at (1,0,0) + R_z (2,0,0) = (1,2,0)
    np.testing.assert_allclose(world[2][:3, 3], [1, 2, 0], atol=1e-15)
    np.testing.assert_allclose(world[2][:3, :3], 3 * rz, atol=1e-15)
    np.testing.assert_allclose(world[3][:3, 3], [5, 6, 7])  # a column-major matrix: translation last
    animated = Document(chain(), "c.gltf", None).nodes.world_matrices({0: {"translation": np.array([0.0, 0, 0])}})
    np.testing.assert_allclose(animated[2][:3, 3], [0, 2, 0], atol=1e-15)


def test_a_cycle_or_a_shared_child_is_refused():
    with pytest.raises(FileFormatError, match="node 1 has more than one parent"):
        Document(gltf(nodes=[{"children": [1]}, {}, {"children": [1]}]), "c.gltf", None).nodes.hierarchy()
    with pytest.raises(FileFormatError, match=r"the node hierarchy has a cycle through nodes \[0, 1\]"):
        Document(gltf(nodes=[{"children": [1]}, {"children": [0]}]), "c.gltf", None).nodes.hierarchy()


def test_the_default_scene_is_walked_depth_first():
    text = gltf(scene=1, scenes=[{"nodes": [0]}, {"nodes": [3, 0]}],
                nodes=[{"children": [2, 1]}, {}, {"children": [4]}, {}, {}])
    assert Document(text, "s.gltf", None).nodes.drawn_by_scene() == [3, 0, 2, 4, 1]
    no_scenes = gltf(nodes=[{"children": [2]}, {}, {}])
    assert Document(no_scenes, "s.gltf", None).nodes.drawn_by_scene() == [0, 2, 1]


def test_a_joint_hangs_from_its_nearest_joint_ancestor():
    # node 1 is not a joint: joint 2 (node 2) hangs from joint 0 (node 0) through it
    text = gltf(skins=[{"joints": [0, 2, 3]}], nodes=[{"children": [1]}, {"children": [2]}, {"children": [3]}, {}])
    nodes = Document(text, "s.gltf", None).nodes
    skin, joints = nodes.skin(0)
    assert (skin, joints) == (0, [0, 2, 3])
    assert nodes.joint_parents(skin, joints).tolist() == [-1, 0, 1]
    np.testing.assert_array_equal(nodes.inverse_bind_matrices(0, 3), np.broadcast_to(np.eye(4), (3, 4, 4)))
    two_trees = gltf(skins=[{"joints": [0, 1]}], nodes=[{}, {}])
    nodes = Document(two_trees, "s.gltf", None).nodes
    with pytest.raises(FileFormatError, match="the joints form 2 separate trees"):
        nodes.joint_parents(*nodes.skin(0))


# -- animations ------------------------------------------------------------------------------


def animated(interpolation: str, path: str, keys: list[float], outputs: list[list[float]]) -> Document:
    """One node animated by one channel; ``outputs`` are the sampler's output elements."""
    width = len(outputs[0])
    payload = struct.pack(f"<{len(keys)}f", *keys) + struct.pack(f"<{len(outputs) * width}f",
                                                                  *[v for row in outputs for v in row])
    kind = {3: "VEC3", 4: "VEC4"}[width]
    text = gltf(payload, nodes=[{}],
                bufferViews=[{"buffer": 0, "byteLength": 4 * len(keys)},
                             {"buffer": 0, "byteOffset": 4 * len(keys), "byteLength": 4 * width * len(outputs)}],
                accessors=[{"bufferView": 0, "componentType": 5126, "count": len(keys), "type": "SCALAR"},
                           {"bufferView": 1, "componentType": 5126, "count": len(outputs), "type": kind}],
                animations=[{"name": "Move", "samplers": [{"input": 0, "output": 1, "interpolation": interpolation}],
                             "channels": [{"sampler": 0, "target": {"node": 0, "path": path}}]}])
    return Document(text, "a.gltf", None)


def values(doc: Document, time: float) -> list[float]:
    anim, label = doc.animations.find("Move")
    return doc.animations.values_at(doc.animations.channels(anim, label), time)[0].popitem()[1].tolist()


def test_linear_and_step_sampling_clamp_outside_the_keys():
    doc = animated("LINEAR", "translation", [1.0, 3.0], [[0, 0, 0], [4, 2, 0]])
    assert doc.animations.find(0) == (0, "animation 0 ('Move')")
    assert doc.animations.duration(0, "animation 0") == 3.0
    assert values(doc, 2.0) == [2.0, 1.0, 0.0]
    assert values(doc, 0.0) == [0.0, 0.0, 0.0] and values(doc, 9.0) == [4.0, 2.0, 0.0]
    step = animated("STEP", "scale", [0.0, 1.0], [[1, 1, 1], [2, 2, 2]])
    assert values(step, 0.999) == [1.0, 1.0, 1.0] and values(step, 1.0) == [2.0, 2.0, 2.0]


def test_cubic_splines_use_the_scaled_tangents():
    # keys at 0 and 2 s, values 0 and 1, out-tangent of key 0 = 1/s, in-tangent of key 1 = 0
    doc = animated("CUBICSPLINE", "translation", [0.0, 2.0],
                   [[9, 9, 9], [0, 0, 0], [1, 0, 0], [0, 0, 0], [1, 0, 0], [9, 9, 9]])
    s, span = 0.5, 2.0  # halfway: p = (2s^3-3s^2+1) v0 + (s^3-2s^2+s) span b0 + (-2s^3+3s^2) v1 + (s^3-s^2) span a1
    expected = (s**3 - 2 * s**2 + s) * span * 1 + (-2 * s**3 + 3 * s**2) * 1
    assert values(doc, 1.0) == pytest.approx([expected, 0.0, 0.0], abs=1e-7)
    assert values(doc, 2.0) == [1.0, 0.0, 0.0]


def test_rotations_are_interpolated_on_the_sphere():
    doc = animated("LINEAR", "rotation", [0.0, 1.0], [quaternion("Z", 0), quaternion("Z", 90)])
    np.testing.assert_allclose(values(doc, 0.5), quaternion("Z", 45), atol=1e-7)
    np.testing.assert_allclose(values(doc, 0.25), oracles.slerp(quaternion("Z", 0), quaternion("Z", 90), 0.25),
                               atol=1e-7)


def test_times_are_checked_against_the_animation():
    doc = animated("LINEAR", "translation", [0.0, 2.0], [[0, 0, 0], [1, 0, 0]])
    assert doc.animations.check_times([0, 2.0000005], 2.0, "anim", exact=2) == (0.0, 2.0000005)
    with pytest.raises(FileFormatError, match=r"time 2.1 s is outside the animation \(0 to 2 s\)"):
        doc.animations.check_times([0, 2.1], 2.0, "anim", exact=2)
    with pytest.raises(FileFormatError, match="need exactly 2 times, got 1"):
        doc.animations.check_times([1], 2.0, "anim", exact=2)


def test_a_second_channel_on_the_same_node_and_path_is_refused():
    doc = animated("LINEAR", "translation", [0.0, 1.0], [[0, 0, 0], [1, 0, 0]])
    doc.file.items("animations")[0].channels.append(doc.file.items("animations")[0].channels[0])
    with pytest.raises(FileFormatError, match="a second channel animates translation of node 0"):
        doc.animations.channels(0, "animation 0")


# -- the document ----------------------------------------------------------------------------


def test_the_document_parts_share_one_container_and_one_accessor_cache():
    doc = Document(quad(), "q.gltf", None, max_vertices=10)
    assert isinstance(doc.nodes, Nodes) and isinstance(doc.animations, Animations)
    assert doc.meshes._file is doc.file and doc.nodes._file is doc.file and doc.animations._file is doc.file
    assert doc.meshes._accessors is doc.accessors and doc.nodes._accessors is doc.accessors
    assert doc.meshes.max_vertices == 10
    vertices, _ = doc.meshes.geometry(0, 0)
    assert doc.accessors.read(0, "POSITION") is vertices
    with pytest.raises(FileFormatError) as err:
        doc.file.index(5, "accessors", "mesh 0 primitive 0 POSITION")
    assert str(err.value) == "q.gltf: mesh 0 primitive 0 POSITION: refers to accessors[5] but the file has 2 accessors"
