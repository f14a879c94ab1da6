"""glTF morph targets read by `shapespace.io.read_morph_targets`: displacements equal to the
accessor bytes read by an independent decoder (tests/glb.py), sparse, normalised and named targets
on small files built in memory, and broken or adversarial files refused."""

from __future__ import annotations


import numpy as np
import pytest

from shapespace.io import FileFormatError, read_morph_targets
from tests.glb import Builder, plain_accessor, split_gltf
from tests.shapes import DATA, load

GLTF = DATA / "gltf"
CUBE = GLTF / "AnimatedMorphCube" / "glTF" / "AnimatedMorphCube.gltf"
SPHERE = GLTF / "AnimatedMorphSphere" / "glTF" / "AnimatedMorphSphere.gltf"

pytestmark = pytest.mark.skipif(not DATA.is_dir(), reason="shared test data not present")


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
