"""glTF in, glTF out: the input document with the morph added as one animation,
valid for the Khronos validator, read back by the repository's own glTF reader, and played by three.js
(item 6: GLTFLoader + AnimationMixer with LoopRepeat, frame k at k / fps, the last frame included)."""

from __future__ import annotations

import ast
import json
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

from shapespace.io.gltf import read_morph_targets, read_skin_poses
from shapespace.io.inputs import Upload, read_input
from shapespace.jobs import mesh_job, skeleton_job
from shapespace.specs import Limits, Timing
from tests import gltf_validator
from tests.glb import accessor, glb_parts, plain_accessor, split_gltf

DATA = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "gltf"
NODE_DIR = Path(__file__).resolve().parent / "node"
needs_node = pytest.mark.skipif(not gltf_validator.node_available(), reason="node is not installed")
needs_data = pytest.mark.skipif(not DATA.is_dir(), reason="../shared/data/gltf is not there")

SKINS = {"CesiumMan.glb": 1.0, "Fox.glb": 0.5, "RiggedFigure.glb": 0.5, "RiggedSimple.glb": 0.5}
TARGETS = {"AnimatedMorphCube/glTF/AnimatedMorphCube.gltf": "0", "AnimatedMorphSphere/glTF/AnimatedMorphSphere.gltf": "1"}
KEPT = ("meshes", "skins", "materials", "textures", "images", "samplers", "cameras")


def document(data: bytes) -> dict:
    if data[:4] == b"glTF":
        return json.loads(data[20:20 + struct.unpack_from("<I", data, 12)[0]])
    return json.loads(data)


def morph(kind: str, relative: str, params: dict, timing: Timing, fmt: str = "glb"):
    path = DATA / relative
    files = {"model": Upload("model", path.name, path.read_bytes(), path.parent)}
    spec = read_input(kind, files, params, Limits())
    job = (mesh_job if kind == "mesh" else skeleton_job)(spec, timing, fmt)
    frames = np.concatenate([b.positions for b in job.batches()])
    return path, job, frames, job.render()


def assert_valid_as_input(data: bytes, name: str, source: bytes) -> None:
    """No errors, and no warning the input did not have already."""
    report = gltf_validator.validate(data, name=name)
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)
    before = {m["code"] for m in gltf_validator.messages(gltf_validator.validate(source, name=name), "warning")}
    after = {m["code"] for m in gltf_validator.messages(report, "warning")}
    assert after <= before, gltf_validator.summary(report)


def assert_keeps_the_input(out: dict, src: dict, name: str) -> None:
    for key in KEPT:
        assert len(out.get(key, [])) == len(src.get(key, [])), key
    for key in ("materials", "textures", "samplers", "skins"):
        assert out.get(key, []) == src.get(key, []), key
    assert [n.get("name") for n in out["nodes"]] == [n.get("name") for n in src["nodes"]]
    assert [m.get("name") for m in out["meshes"]] == [m.get("name") for m in src["meshes"]]
    assert out.get("extensionsUsed") == src.get("extensionsUsed")
    for mesh_out, mesh_src in zip(out["meshes"], src["meshes"]):
        for p_out, p_src in zip(mesh_out["primitives"], mesh_src["primitives"]):
            assert p_out["attributes"] == p_src["attributes"] and p_out.get("material") == p_src.get("material")
    assert [a.get("name") for a in out["animations"]] == [a.get("name") for a in src.get("animations", [])] + [name]
    assert len(out["buffers"]) == 1


@needs_node
@needs_data
@pytest.mark.parametrize("fmt", ["glb", "gltf"])
@pytest.mark.parametrize("relative", list(SKINS))
def test_a_skinned_asset_comes_back_with_its_joints_playing_the_morph(relative, fmt):
    timing = Timing(frames=6, fps=12.0, name="in-between")
    path, job, frames, data = morph("skeleton", relative, {"time0": 0.0, "time1": SKINS[relative]}, timing, fmt)
    source = path.read_bytes()
    assert_valid_as_input(data, f"{path.stem}.{fmt}", source)
    out, src = document(data), document(source)
    assert_keeps_the_input(out, src, "in-between")
    animation = out["animations"][-1]
    joints = src["skins"][0]["joints"]
    assert sorted({c["target"]["node"] for c in animation["channels"]}) == sorted(joints)
    assert {c["target"]["path"] for c in animation["channels"]} == {"translation", "rotation"}
    # the repository's reader samples the new animation: the joints are the morph's frames, the last included
    seconds, _ = job.key_times()
    poses = read_skin_poses(data, filename=f"x.{fmt}", times=tuple(seconds[[0, -1]]), animation="in-between")
    np.testing.assert_allclose(poses.positions, frames[[0, -1]], rtol=0, atol=2e-5 * max(1.0, np.abs(frames).max()))
    inner = read_skin_poses(data, filename=f"x.{fmt}", times=(seconds[2], seconds[3]), animation="in-between")
    np.testing.assert_allclose(inner.positions, frames[[2, 3]], rtol=0, atol=2e-5 * max(1.0, np.abs(frames).max()))


@needs_node
@needs_data
@pytest.mark.parametrize("fmt", ["glb", "gltf"])
@pytest.mark.parametrize("relative", list(TARGETS))
def test_a_morph_target_asset_comes_back_with_a_target_per_frame(relative, fmt):
    timing = Timing(frames=5, fps=10.0)
    path, job, frames, data = morph("mesh", relative, {"target": TARGETS[relative]}, timing, fmt)
    source = path.read_bytes()
    assert_valid_as_input(data, f"{path.stem}.{fmt}", (path.parent / path.name).read_bytes())
    out, src = document(data), document(source)
    assert_keeps_the_input(out, src, "shapespace-morph")
    primitive, original = out["meshes"][0]["primitives"][0], src["meshes"][0]["primitives"][0]
    old = len(original["targets"])
    assert len(primitive["targets"]) == old + 5
    has = {name for name in ("NORMAL", "TANGENT") if name in original["attributes"]}
    assert has and all(set(t) == {"POSITION"} | has for t in primitive["targets"][old:])
    for f in range(5):
        _, base, pose, _ = read_morph_targets(data, filename=f"x.{fmt}", target=old + f)
        np.testing.assert_allclose(pose, frames[f], rtol=0, atol=1e-5)
    # the input's own weights animation still has a weight per target, zero for the new ones
    assert out["animations"][0]["channels"] == src["animations"][0]["channels"]


@needs_data
def test_normal_deltas_turn_the_authored_normals_with_the_surface():
    path, job, frames, data = morph("mesh", list(TARGETS)[1], {"target": "1"}, Timing(frames=3))
    out = document(data)
    blob = data[20 + struct.unpack_from("<I", data, 12)[0] + 8:]
    primitive = out["meshes"][0]["primitives"][0]
    normals = accessor(out, blob, primitive["attributes"]["NORMAL"]).astype(np.float64)
    old = len(document(path.read_bytes())["meshes"][0]["primitives"][0]["targets"])
    first = accessor(out, blob, primitive["targets"][old]["NORMAL"])
    np.testing.assert_allclose(first, 0.0, atol=1e-6)  # frame 0 is pose 0: the authored normals as they are
    last = normals + accessor(out, blob, primitive["targets"][old + 2]["NORMAL"])
    np.testing.assert_allclose(np.linalg.norm(last, axis=1), 1.0, atol=1e-4)
    assert np.abs(last - normals).max() > 1e-2  # the target bends the sphere: its normals move


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def degrees_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angles (n,) in degrees between the rows of (n, 3) vectors, accurate at 0 and 180."""
    a, b = unit(a), unit(b)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1)))


def surface_normals(faces: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Unit area-weighted vertex normals (n, 3) of `positions` (n, 3): the sum of each vertex's faces'
    cross products (twice their area, right-hand normal), normalised."""
    a, b, c = (positions[faces[:, i]] for i in range(3))
    summed = np.zeros_like(positions)
    for i in range(3):
        np.add.at(summed, faces[:, i], np.cross(b - a, c - a))
    return unit(summed)


@needs_data
def test_every_frame_normal_and_tangent_follow_that_frames_surface():
    """AnimatedMorphSphere, target 1: in each frame written, base + delta NORMAL is the frame's surface
    normal (area-weighted, from the positions read back) within 1 degree, and base + delta TANGENT
    stays perpendicular to it. The asset's tangents are all +X (not perpendicular to its normals), so
    the test gives it tangents that are: each normal's +X (+Y near X) made perpendicular to it. The
    asset's own normals are its faces' (shading is flat) except at 18 copies of the poles, where they
    are the axis, 1.1 degrees off the fan's area-weighted normal: there the normal keeps that offset."""
    path = DATA / list(TARGETS)[1]
    doc, buffers = split_gltf(path.read_bytes(), path.parent)
    attributes = doc["meshes"][0]["primitives"][0]["attributes"]
    normals = plain_accessor(doc, buffers, attributes["NORMAL"])
    other = np.where(np.abs(normals[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    tangents = unit(other - np.sum(other * normals, axis=1, keepdims=True) * normals)
    tangent = doc["accessors"][attributes["TANGENT"]]
    view = doc["bufferViews"][tangent["bufferView"]]
    assert view.get("byteStride") in (None, 16) and doc["buffers"][0]["uri"] == "AnimatedMorphSphere.bin"
    start = view.get("byteOffset", 0) + tangent.get("byteOffset", 0)
    rewritten = bytearray(buffers[0])
    rewritten[start:start + 16 * tangent["count"]] = np.c_[tangents, np.ones(len(tangents))].astype("<f4").tobytes()
    files = {"model": Upload("model", path.name, path.read_bytes(), resources={"AnimatedMorphSphere.bin":
                                                                                bytes(rewritten)})}
    k = 5
    job = mesh_job(read_input("mesh", files, {"target": "1"}, Limits()), Timing(frames=k), "glb")
    out, blob = glb_parts(job.render())
    primitive = out["meshes"][0]["primitives"][0]
    faces = np.asarray(job.morph.faces, dtype=np.int64)
    base = {name: accessor(out, blob, primitive["attributes"][name]).astype(np.float64)[:, :3]
            for name in ("POSITION", "NORMAL", "TANGENT")}
    offset = degrees_between(base["NORMAL"], surface_normals(faces, base["POSITION"]))
    assert np.count_nonzero(offset > 1.0) == 18 and offset.max() < 1.11
    assert np.abs(degrees_between(base["NORMAL"], base["TANGENT"]) - 90.0).max() < 1e-4
    turned = []
    for target in primitive["targets"][-k:]:
        frame = {name: base[name] + accessor(out, blob, target[name]).astype(np.float64) for name in base}
        surface = surface_normals(faces, frame["POSITION"])
        turned.append(degrees_between(surface_normals(faces, base["POSITION"]), surface).max())
        # each normal's angle to its surface normal is pose 0's: zero (to float32) but at the poles
        assert np.abs(degrees_between(frame["NORMAL"], surface) - offset).max() < 1e-3  # 1.9e-5 measured
        assert np.abs(degrees_between(frame["NORMAL"], frame["TANGENT"]) - 90.0).max() < 1e-3  # 2e-5 measured
    assert max(turned) > 45.0  # the target bends the surface far (56 degrees at the last frame)


def three(kind: str, data: bytes, times, clip: str) -> dict:
    proc = subprocess.run([shutil.which("node"), str(NODE_DIR / "three_roundtrip.mjs"), kind, clip,
                           *map(repr, times)], input=data, capture_output=True, timeout=120, check=False,
                          cwd=NODE_DIR)
    assert proc.returncode == 0, proc.stderr.decode()
    return json.loads(proc.stdout)


@needs_node
@needs_data
@pytest.mark.skipif(not (NODE_DIR / "node_modules" / "three").is_dir(), reason="three is not installed")
@pytest.mark.parametrize("case", ["CesiumMan.glb", list(TARGETS)[0]])
@pytest.mark.parametrize("interpolation", ["STEP", "LINEAR"])
def test_three_js_loops_every_frame_of_the_round_trip(case, interpolation):
    k, fps = 7, 24.0
    timing = Timing(frames=k, fps=fps, interpolation=interpolation, name="loop")
    if case in SKINS:
        path, job, frames, data = morph("skeleton", case, {"time0": 0.0, "time1": 1.0}, timing)
        kind = "skeleton"
    else:
        path, job, frames, data = morph("mesh", case, {"target": "0"}, timing)
        kind = "mesh"
    times = [i / fps for i in range(k)] + [k / fps]  # k / fps: the loop wraps back to frame 0
    played = three(kind, data, times, "loop")
    shown = np.asarray(played["frames"])
    scale = max(1.0, float(np.abs(frames).max()))
    np.testing.assert_allclose(shown[:k], frames, rtol=0, atol=1e-4 * scale)
    np.testing.assert_allclose(shown[k], frames[0], rtol=0, atol=1e-4 * scale)
    src = document(path.read_bytes())
    assert played["materials"] == sorted(m.get("name", "") for m in src.get("materials", []))
    assert played["images"] == len(src.get("images", [])) and played["clips"] == len(src.get("animations", [])) + 1


@needs_data
def test_the_service_answers_an_upload_with_its_own_document(client):
    source = (DATA / "CesiumMan.glb").read_bytes()
    r = client.post("/v1/skeletons/morph", files={"model": ("CesiumMan.glb", source)},
                    data={"time0": "0", "time1": "1", "frames": "4", "format": "glb", "name": "served"})
    assert r.status_code == 200, r.text
    out, src = document(r.content), document(source)
    assert_keeps_the_input(out, src, "served")
    assert len(r.content) > len(source)
    r = client.post("/v1/skeletons/morph", files={"model": ("CesiumMan.glb", source)},
                    data={"time0": "0", "time1": "1", "frames": "4", "format": "ndjson"})
    assert r.status_code == 200 and b'"name":"shapespace-morph"' in r.content.splitlines()[0]


def test_the_document_writers_import_each_other_in_one_direction_only():
    """documents (the glb and gltf outputs) imports gltf_roundtrip at the top and gives it the clip, as it
    gives the other glTF writers; the round trip imports neither documents nor anything inside a function."""
    io = Path(__file__).resolve().parents[1] / "shapespace" / "io"
    imported = {}
    for name in ("documents", "gltf_roundtrip"):
        tree = ast.parse((io / f"{name}.py").read_text())
        nested = [node.lineno for fn in ast.walk(tree) if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef))
                  for node in ast.walk(fn) if isinstance(node, (ast.Import, ast.ImportFrom))]
        assert nested == [], (name, nested)
        imported[name] = {node.module for node in tree.body if isinstance(node, ast.ImportFrom) and node.level == 1}
    assert "gltf_roundtrip" in imported["documents"]
    assert "documents" not in imported["gltf_roundtrip"]
