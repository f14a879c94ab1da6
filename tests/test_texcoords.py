"""UVs as mesh files have them: OBJ vt per face corner with UV seams, PLY s/t.

The oracles are written out by hand: a square whose corner vertex has two vt (a seam), its expected
split (one written vertex per (v, vt) pair, faces re-indexed), PLY files written here in ASCII and
binary with known s/t. The outputs are read back by independent readers (tests/oracles.py's glTF
reader, the OBJ parser of tests/test_obj_stream.py, three.js) and the glTFs by the Khronos validator;
the CLI and the service are both run.
"""

from __future__ import annotations

import json
import re
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from shapespace.io.errors import FileFormatError
from shapespace.io.inputs import Upload, read_input
from shapespace.io.meshes import read_textured_mesh
from shapespace.io.texcoords import split_seams
from shapespace.jobs import mesh_job
from shapespace.specs import Limits, Timing
from tests import gltf_validator
from tests.oracles import GLTF
from tests.test_obj_stream import area_weighted_normals, objects

ROOT = Path(__file__).resolve().parents[1]
NODE_DIR = ROOT / "tests" / "node"
needs_node = pytest.mark.skipif(not gltf_validator.node_available(), reason="node is not on PATH")

# A unit square, two triangles; vertex 1 (0-based 0) has vt 1 in the first face and vt 5 in the second.
SQUARE = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
TEXCOORDS = [[0, 0], [1, 0], [1, 1], [0, 1], [0.25, 0.25]]
SEAM_FACES = "f 1/1 2/2 3/3\nf 1/5 3/3 4/4\n"
# by hand: the written mesh keeps vertices 0..3 (UV of each one's first corner) and adds vertex 4, a copy
# of vertex 0 with vt 5; the second face's first corner is that copy.
SPLIT_SOURCE = [0, 1, 2, 3, 0]
SPLIT_FACES = [[0, 1, 2], [4, 2, 3]]
SPLIT_UVS = [[0, 0], [1, 0], [1, 1], [0, 1], [0.25, 0.25]]
GEOMETRIC_FACES = [[0, 1, 2], [0, 2, 3]]


def seam_obj(lift: float) -> bytes:
    """The square with vertex 4 (0-based 3) lifted by `lift` in z, so the normals change."""
    points = [p[:2] + [lift if i == 3 else 0] for i, p in enumerate(SQUARE)]
    lines = [f"v {x} {y} {z}" for x, y, z in points] + [f"vt {u} {v}" for u, v in TEXCOORDS]
    return ("\n".join(lines) + "\n" + SEAM_FACES).encode()


def test_obj_corner_uvs_and_polygons_by_hand():
    _, faces, corners = read_textured_mesh(seam_obj(0.0), filename="s.obj")
    assert faces.tolist() == GEOMETRIC_FACES
    assert corners.tolist() == [[[0, 0], [1, 0], [1, 1]], [[0.25, 0.25], [1, 1], [0, 1]]]
    quad = b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n"
    _, faces, corners = read_textured_mesh(quad, filename="q.obj")  # fanned as the faces: (1 2 3) (1 3 4)
    assert faces.tolist() == GEOMETRIC_FACES
    assert corners.tolist() == [[[0, 0], [1, 0], [1, 1]], [[0, 0], [1, 1], [0, 1]]]
    relative = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf -3/-3 -2/-2 -1/-1\n"
    assert read_textured_mesh(relative, filename="r.obj")[2].tolist() == [[[0, 0], [1, 0], [0, 1]]]
    partial = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3\n"  # a corner without vt: no UVs at all
    assert read_textured_mesh(partial, filename="p.obj")[2] is None


def test_split_seams_by_hand():
    split = split_seams(np.array(GEOMETRIC_FACES), read_textured_mesh(seam_obj(0.0), filename="s.obj")[2], 4)
    assert split.source.tolist() == SPLIT_SOURCE and split.faces.tolist() == SPLIT_FACES
    assert split.uvs.tolist() == SPLIT_UVS and split.added == 1
    # a vertex with three UVs, an unused vertex (4), and equal values from different vt lines (no split)
    faces = np.array([[0, 1, 2], [2, 1, 3], [0, 2, 3]])
    corners = np.array([[[0, 0], [1, 0], [0, 1]], [[0.5, 0.5], [1, 0], [1, 1]], [[0.2, 0.2], [0, 1], [1, 1]]])
    split = split_seams(faces, corners, 5)
    assert split.source.tolist() == [0, 1, 2, 3, 4, 2, 0]
    assert split.faces.tolist() == [[0, 1, 2], [5, 1, 3], [6, 2, 3]]
    assert split.uvs.tolist() == [[0, 0], [1, 0], [0, 1], [1, 1], [0, 0], [0.5, 0.5], [0.2, 0.2]]
    same = split_seams(faces, np.array([[[0, 0], [1, 0], [0, 1]], [[0, 1], [1, 0], [1, 1]],
                                         [[0, 0], [0, 1], [1, 1.0]]]), 4)
    assert same.added == 0 and same.faces.tolist() == faces.tolist()


def test_bad_vt_references_say_which_line():
    with pytest.raises(FileFormatError, match=r"line 5.*'2/2' refers to a texture coordinate not defined yet "
                                              r"\(1 so far\)"):
        read_textured_mesh(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", filename="b.obj")
    with pytest.raises(FileFormatError, match=r"line 4.*texture coordinates are not numbers"):
        read_textured_mesh(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt zero 0\nf 1/1 2/1 3/1\n", filename="b.obj")


# -- the written mesh -----------------------------------------------------------------------------


def assert_split_glb(data: bytes, frames: np.ndarray) -> None:
    """The glb of the seam square: five written vertices drawn from the four geometric ones, each copy
    with its vertex's position and normal in every frame, the UVs and faces of the hand-made split."""
    gltf = GLTF(data)
    primitive = gltf.doc["meshes"][0]["primitives"][0]
    attributes = primitive["attributes"]
    assert gltf.accessor(primitive["indices"]).reshape(-1, 3).tolist() == SPLIT_FACES
    np.testing.assert_allclose(gltf.accessor(attributes["TEXCOORD_0"]), SPLIT_UVS)
    base = gltf.accessor(attributes["POSITION"])
    base_normal = gltf.accessor(attributes["NORMAL"])
    assert len(primitive["targets"]) == len(frames)
    for f, target in enumerate(primitive["targets"]):
        positions = base + gltf.accessor(target["POSITION"])
        normals = base_normal + gltf.accessor(target["NORMAL"])
        np.testing.assert_allclose(positions, frames[f][SPLIT_SOURCE], atol=1e-6)
        np.testing.assert_allclose(normals, area_weighted_normals(GEOMETRIC_FACES, frames[f])[SPLIT_SOURCE],
                                   atol=1e-6)
    assert np.abs(gltf.accessor(primitive["targets"][-1]["NORMAL"])).max() > 0.1  # the lift tilts them


def assert_textured_obj(text: str, frames: np.ndarray) -> None:
    """The obj of the seam square: the four geometric vertices per frame (the JSON frames), the file's
    distinct UVs once, each corner's vt the one of the input, vn the smooth normals."""
    header, found = objects(text)
    assert header["count"] == 4 and "uvs" not in header
    assert len(found) == len(frames)
    expected = [[[0, 0], [1, 0], [1, 1]], [[0.25, 0.25], [1, 1], [0, 1]]]
    for obj, frame in zip(found, frames):
        np.testing.assert_allclose(obj["v"], frame, atol=1e-12)
        assert obj["f"] == GEOMETRIC_FACES and obj["fn"] == GEOMETRIC_FACES
        assert [[obj["vt"][t] for t in corner] for corner in obj["ft"]] == expected
        np.testing.assert_allclose(obj["vn"], area_weighted_normals(GEOMETRIC_FACES, frame), atol=1e-8)
    assert sorted(map(tuple, found[0]["vt"])) == sorted(map(tuple, TEXCOORDS))


def job_of(pose0: bytes, pose1: bytes, fmt: str, names=("a.obj", "b.obj"), frames: int = 3):
    files = {"pose0": Upload("pose0", names[0], pose0), "pose1": Upload("pose1", names[1], pose1)}
    job = mesh_job(read_input("mesh", files, {}, Limits()), Timing(frames=frames, name="lift"), fmt)
    return job, np.concatenate([b.positions for b in job.batches()])


@needs_node
@pytest.mark.parametrize("fmt", ["glb", "gltf"])
def test_the_library_splits_the_seam_and_the_validator_agrees(fmt):
    job, frames = job_of(seam_obj(0.0), seam_obj(0.8), fmt)
    data = job.document(frames)
    assert_split_glb(data, frames)
    report = gltf_validator.validate(data, name=f"seam.{fmt}")
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)


def test_the_obj_output_indexes_the_uvs():
    from shapespace.io.obj_stream import OBJEncoder

    job, frames = job_of(seam_obj(0.0), seam_obj(0.8), "obj")
    encoder = OBJEncoder()
    text = encoder.header(job.header()) + b"".join(encoder.frame(i, float(t), frames[i]) for i, t in
                                                   enumerate(job.times)) + encoder.end(len(frames))
    assert_textured_obj(text.decode(), frames)


def test_the_service_answers_the_files_with_the_split(client):
    files = {"pose0": ("a.obj", seam_obj(0.0)), "pose1": ("b.obj", seam_obj(0.8))}
    frames = np.array([f["positions"] for f in client.post("/v1/meshes/morph", files=files,
                                                           data={"frames": "4", "format": "json"}).json()["frames"]])
    assert frames.shape == (4, 4, 3)  # the streams stay per geometric vertex
    glb = client.post("/v1/meshes/morph", files=files, data={"frames": "4", "format": "glb"})
    assert glb.status_code == 200, glb.text
    assert_split_glb(glb.content, frames)
    obj = client.post("/v1/meshes/morph", files=files, data={"frames": "4", "format": "obj"})
    assert obj.status_code == 200, obj.text
    assert_textured_obj(obj.text, frames)
    bad = client.post("/v1/meshes/morph", files={"pose0": ("a.obj", seam_obj(0.0).replace(b"f 1/5", b"f 1/9")),
                                                 "pose1": ("b.obj", seam_obj(0.8))}, data={"format": "glb"})
    assert bad.status_code == 422 and bad.headers["content-type"].startswith("application/problem+json")
    assert "a.obj" in bad.json()["detail"] and "line 11" in bad.json()["detail"]


def cli(*args) -> None:
    proc = subprocess.run([sys.executable, "-m", "shapespace.cli", "morph", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr


@needs_node
def test_the_command_line_writes_the_split_glb_and_the_textured_obj(tmp_path, server):
    (tmp_path / "a.obj").write_bytes(seam_obj(0.0))
    (tmp_path / "b.obj").write_bytes(seam_obj(0.8))
    cli(tmp_path / "a.obj", tmp_path / "b.obj", "--frames", 3, "--format", "glb", "-o", tmp_path / "out.glb")
    cli(tmp_path / "a.obj", tmp_path / "b.obj", "--frames", 3, "-o", tmp_path / "out.ndjson")
    cli(tmp_path / "a.obj", tmp_path / "b.obj", "--frames", 3, "-o", tmp_path / "out.obj")
    cli(tmp_path / "a.obj", tmp_path / "b.obj", "--frames", 3, "--format", "obj", "-o", tmp_path / "frames")
    lines = (tmp_path / "out.ndjson").read_text().splitlines()
    frames = np.array([json.loads(line)["positions"] for line in lines[1:-1]])
    data = (tmp_path / "out.glb").read_bytes()
    assert_split_glb(data, frames)
    report = gltf_validator.validate(data, name="out.glb")
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)
    assert_textured_obj((tmp_path / "out.obj").read_text(), frames)
    cli(tmp_path / "a.obj", tmp_path / "b.obj", "--frames", 3, "-o", tmp_path / "served.obj", "--server", server)
    uncached = re.compile(r'"cache":"[a-z]+"')  # the server's topology cache may be warm or cold
    assert uncached.sub("", (tmp_path / "served.obj").read_text()) == uncached.sub("", (tmp_path / "out.obj")
                                                                                   .read_text())
    for i, path in enumerate(sorted((tmp_path / "frames").glob("*.obj"))):  # each file stands alone
        text = path.read_text()
        assert text.count("\nvt ") + text.startswith("vt ") == len(TEXCOORDS) and "f 1/1/1 " in text
        np.testing.assert_allclose([[float(x) for x in line.split()[1:]] for line in text.splitlines()
                                    if line.startswith("v ")], frames[i], atol=1e-12)


@needs_node
@pytest.mark.skipif(not (NODE_DIR / "node_modules" / "three").is_dir(), reason="three is not installed")
def test_three_js_draws_the_seam_copies_with_their_vertices():
    job, frames = job_of(seam_obj(0.0), seam_obj(0.8), "glb", frames=4)
    times = [i / job.fps for i in range(4)]
    proc = subprocess.run([shutil.which("node"), str(NODE_DIR / "three_roundtrip.mjs"), "mesh", "lift",
                           *map(repr, times)], input=job.document(frames), capture_output=True, timeout=120,
                          check=False, cwd=NODE_DIR)
    assert proc.returncode == 0, proc.stderr.decode()
    played = json.loads(proc.stdout)
    np.testing.assert_allclose(played["frames"], frames[:, SPLIT_SOURCE], atol=1e-5)
    np.testing.assert_allclose(played["uvs"], SPLIT_UVS, atol=1e-7)


# -- PLY ------------------------------------------------------------------------------------------

PLY_POINTS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.5]])
PLY_UVS = np.array([[0.125, 0.25], [0.75, 0.25], [0.75, 0.875], [0.125, 0.875]])  # exact in float32
PLY_FACES = [[0, 1, 2], [0, 2, 3]]


def ply(fmt: str, names=("s", "t"), points=PLY_POINTS) -> bytes:
    """A PLY of the square: float x y z and the two UV properties `names` per vertex, uchar-int lists."""
    header = (f"ply\nformat {fmt} 1.0\nelement vertex {len(points)}\nproperty float x\nproperty float y\n"
              f"property float z\nproperty float {names[0]}\nproperty float {names[1]}\nelement face 2\n"
              "property list uchar int vertex_indices\nend_header\n").encode()
    if fmt == "ascii":
        body = "".join(f"{x} {y} {z} {u} {v}\n" for (x, y, z), (u, v) in zip(points.tolist(), PLY_UVS.tolist()))
        return header + (body + "".join(f"3 {a} {b} {c}\n" for a, b, c in PLY_FACES)).encode()
    order = "<" if fmt == "binary_little_endian" else ">"
    body = b"".join(struct.pack(f"{order}5f", *p, *uv) for p, uv in zip(points.tolist(), PLY_UVS.tolist()))
    return header + body + b"".join(struct.pack(f"{order}B3i", 3, *face) for face in PLY_FACES)


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
@pytest.mark.parametrize("names", [("s", "t"), ("u", "v"), ("texture_u", "texture_v")])
def test_ply_vertex_uvs_ascii_and_binary(fmt, names):
    vertices, faces, corners = read_textured_mesh(ply(fmt, names), filename="square.ply")
    np.testing.assert_array_equal(vertices, PLY_POINTS)
    assert faces.tolist() == PLY_FACES
    np.testing.assert_array_equal(corners, PLY_UVS[PLY_FACES])


def test_ply_face_texcoords_keep_their_seam():
    text = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 2\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"
            "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
            "3 0 1 2 6 0 0 1 0 1 1\n3 0 2 3 6 0.25 0.25 1 1 0 1\n")
    vertices, faces, corners = read_textured_mesh(text.encode(), filename="seam.ply")
    assert len(vertices) == 4 and faces.tolist() == GEOMETRIC_FACES  # not split on reading
    assert corners.tolist() == [[[0, 0], [1, 0], [1, 1]], [[0.25, 0.25], [1, 1], [0, 1]]]


def test_a_ply_without_uvs_has_none():
    text = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" \
           b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    assert read_textured_mesh(text, filename="t.ply")[2] is None


@needs_node
def test_ply_uvs_reach_the_glb_through_the_service(client):
    lifted = PLY_POINTS + [[0, 0, 0], [0, 0, 0], [0, 0, 0.5], [0, 0, 0]]
    files = {"pose0": ("a.ply", ply("binary_little_endian")), "pose1": ("b.ply", ply("ascii", points=lifted))}
    r = client.post("/v1/meshes/morph", files=files, data={"frames": "3", "format": "glb"})
    assert r.status_code == 200, r.text
    gltf = GLTF(r.content)
    attributes = gltf.doc["meshes"][0]["primitives"][0]["attributes"]
    np.testing.assert_array_equal(gltf.accessor(attributes["TEXCOORD_0"]), PLY_UVS)
    report = gltf_validator.validate(r.content, name="ply.glb")
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)
