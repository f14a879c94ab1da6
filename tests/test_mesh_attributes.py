"""Mesh outputs from plain mesh files: smooth per-frame NORMALs and the file's UVs (TEXCOORD_0).

The glb is read back by the independent glTF reader of tests/oracles.py: the base NORMAL plus each
target's NORMAL delta must be frame i's area-weighted vertex normals (computed here, from the decoded
frames), TEXCOORD_0 the OBJ's vt; the Khronos validator must report no errors.
"""

from __future__ import annotations


import numpy as np
import pytest

from shapespace.io.inputs import Upload, read_input
from shapespace.io.meshes import read_mesh, read_textured_mesh
from shapespace.jobs import mesh_job
from shapespace.normals import vertex_normals
from shapespace.specs import Limits, Timing
from tests import gltf_validator
from tests.shapes import DATA
from tests.glb import accessor, glb_parts

needs_node = pytest.mark.skipif(not gltf_validator.node_available(), reason="node is not on PATH")


def grid_obj(z: float, seam: bool = False) -> bytes:
    """A 3x3 vertex grid bent by z, with one vt per vertex (or a seam: vertex 5 with two vt)."""
    lines = [f"v {x} {y} {z * (x - 1) ** 2}" for y in range(3) for x in range(3)]
    lines += [f"vt {x / 2} {y / 2}" for y in range(3) for x in range(3)]
    lines.append("vt 0.9 0.9")
    faces = []
    for y in range(2):
        for x in range(2):
            a, b, c, d = y * 3 + x + 1, y * 3 + x + 2, y * 3 + x + 5, y * 3 + x + 4
            faces += [(a, b, c), (a, c, d)]
    for i, (a, b, c) in enumerate(faces):
        ta = 10 if seam and i == len(faces) - 1 else a  # vertex 5 again, with another vt
        lines.append(f"f {a}/{ta} {b}/{b} {c}/{c}")
    return ("\n".join(lines) + "\n").encode()






def test_read_textured_mesh_reads_each_corners_vt():
    data = grid_obj(0.5)
    v, f, uvs = read_textured_mesh(data, filename="g.obj")
    assert uvs.shape == (len(f), 3, 2) and uvs.dtype == np.float64
    np.testing.assert_array_equal(uvs, v[f][..., :2] / 2)  # the grid's vt are its x, y halved
    _, _, seam = read_textured_mesh(grid_obj(0.5, seam=True), filename="g.obj")
    np.testing.assert_array_equal(seam[:-1], uvs[:-1])
    assert seam[-1].tolist() == [[0.9, 0.9], [1.0, 1.0], [0.5, 1.0]]  # vertex 5 with its second vt, 9 and 8
    assert read_textured_mesh(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", filename="t.obj")[2] is None
    off = (DATA / "meshes" / "hand" / "10.off")
    assert read_textured_mesh(off.read_bytes(), filename=off.name)[2] is None


def test_vertex_normals_are_area_weighted_and_unit():
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    p = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 1.0], [5, 5, 5]])  # vertex 4 is in no face
    n = vertex_normals(faces, p)
    big, small = np.array([0, 0, 1.0]) * 4, np.array([1.0, 0, 0]) * 2  # twice the areas, right-hand rule
    np.testing.assert_allclose(n[0], (big + small) / np.linalg.norm(big + small))
    np.testing.assert_allclose(n[1], [0, 0, 1.0])
    np.testing.assert_allclose(n[4], [0, 0, 1.0])  # the fallback keeps every normal a unit vector
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0)
    many = vertex_normals(faces, np.stack([p, 2 * p]))
    np.testing.assert_allclose(many[1], n)


def morph_glb(pose0: bytes, pose1: bytes, fmt: str = "glb", frames: int = 4):
    files = {"pose0": Upload("pose0", "a.obj", pose0), "pose1": Upload("pose1", "b.obj", pose1)}
    spec = read_input("mesh", files, {}, Limits())
    job = mesh_job(spec, Timing(frames=frames), fmt)
    batches = list(job.batches())
    positions = np.concatenate([b.positions for b in batches])
    return spec, job, positions, job.document(positions)


def test_glb_carries_normals_per_frame_and_uvs():
    spec, job, positions, data = morph_glb(grid_obj(0.2), grid_obj(1.5))
    assert spec.corner_uvs is not None
    doc, blob = glb_parts(data)
    primitive = doc["meshes"][0]["primitives"][0]
    base = accessor(doc, blob, primitive["attributes"]["NORMAL"])
    np.testing.assert_allclose(accessor(doc, blob, primitive["attributes"]["TEXCOORD_0"]), spec.pose0[:, :2] / 2,
                               atol=1e-7)
    faces = np.asarray(job.morph.faces)
    np.testing.assert_allclose(base, vertex_normals(faces, spec.pose0), atol=1e-6)
    assert len(primitive["targets"]) == positions.shape[0]
    for i, target in enumerate(primitive["targets"]):
        normal = base + accessor(doc, blob, target["NORMAL"])
        np.testing.assert_allclose(normal, vertex_normals(faces, positions[i]), atol=1e-6)
    # the last frame is bent more than the first: the normals really change
    assert np.abs(accessor(doc, blob, primitive["targets"][-1]["NORMAL"])).max() > 0.1


def test_no_uvs_no_texcoord():
    hand = (DATA / "meshes" / "hand" / "10.off").read_bytes()
    files = {"pose0": Upload("pose0", "10.off", hand), "pose1": Upload("pose1", "10.off", hand)}
    spec = read_input("mesh", files, {}, Limits())
    assert spec.corner_uvs is None
    job = mesh_job(spec, Timing(frames=2), "glb")
    doc, _ = glb_parts(job.render())
    attributes = doc["meshes"][0]["primitives"][0]["attributes"]
    assert "TEXCOORD_0" not in attributes and "NORMAL" in attributes


@needs_node
@pytest.mark.parametrize("fmt", ["glb", "gltf"])
def test_the_validator_accepts_normals_and_uvs(fmt):
    _, _, _, data = morph_glb(grid_obj(0.2), grid_obj(1.5), fmt=fmt)
    report = gltf_validator.validate(data, name=f"grid.{fmt}")
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)
    hand0, hand1 = (DATA / "meshes" / "hand" / "10.off").read_bytes(), (DATA / "meshes" / "hand" / "11.off")
    if hand1.exists():
        files = {"pose0": Upload("pose0", "10.off", hand0), "pose1": Upload("pose1", "11.off", hand1.read_bytes())}
        job = mesh_job(read_input("mesh", files, {}, Limits()), Timing(frames=3), fmt)
        report = gltf_validator.validate(job.render(), name=f"hand.{fmt}")
        assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)
