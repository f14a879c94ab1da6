"""Blender as a real consumer of glb output: Blender's own glTF importer (PyPI
``bpy``, in its own virtual environment) loads what ``shapespace morph ... -o x.glb`` wrote, the
scene steps to each frame's time, and what Blender evaluates must be the frames of the same
command with ``-o x.json``, at float32 tolerance.

The oracle is the JSON document (the morph's frames as numbers), mapped into Blender's axes the way
its importer maps glTF's: glTF (x, y, z) is Blender (x, -z, y). Frame i of the clip is at
i / fps seconds and the closing key at k / fps holds the last frame (docs/api.md, The clip); the
scene runs at the header's fps, so frame i is Blender frame i.

mesh morphs: the evaluated vertices (shape keys applied) of two mesh files (STEP: the half-frame
between two keys still shows the earlier frame) and of a glTF with morph targets (LINEAR: the
half-frame is the mean of its two frames, since positions are linear in the weights), and the
normals Blender imported against the area-weighted normals of frame 0. skeleton morphs: the world
position of every pose bone's head against the JSON joints, for two textured skinned characters
(the input's materials and images must arrive too, the images at the pixel size their own PNG/JPEG
header states) and a BVH clip.

All GLBs go to one Blender process (tests/blender/check_glb.py). The interpreter is
$SHAPESPACE_BLENDER_PYTHON, else .venv-blender/bin/python of this checkout (made by .ci/run from
tests/blender/requirements.txt); without one that imports bpy the tests skip, unless
SHAPESPACE_REQUIRE_BLENDER=1 (as in .ci/run), which makes that a failure.
"""

from __future__ import annotations

import json
import os
import struct
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from shapespace.cli import main as shapespace
from tests.glb import glb_json, glb_parts

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / ".." / "shared" / "data"
CHECK = Path(__file__).resolve().parent / "blender" / "check_glb.py"
FPS = 24

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(not DATA.is_dir(), reason="../shared/data is not there")]


@dataclass(frozen=True)
class Case:
    kind: str
    files: tuple[str, ...]
    flags: tuple[str, ...] = ()
    frames: int = 6


CASES = {
    "hand": Case("mesh", ("meshes/hand/0.off", "meshes/hand/10.off")),
    "sphere": Case("mesh", ("gltf/AnimatedMorphSphere/glTF/AnimatedMorphSphere.gltf",),
                   ("--target", "1", "--interpolation", "LINEAR")),
    "CesiumMan": Case("skeleton", ("gltf/CesiumMan.glb",), ("--time0", "0", "--time1", "1")),
    "Fox": Case("skeleton", ("gltf/Fox.glb",), ("--time0", "0", "--time1", "0.5", "--animation", "Walk")),
    "bvh": Case("skeleton", ("bvh/01_01.bvh",), ("--frame0", "0", "--frame1", "600")),
}
TEXTURED = ("CesiumMan", "Fox")


def blender_python() -> tuple[str | None, str]:
    """The Blender interpreter, or None and why there is none."""
    given = os.environ.get("SHAPESPACE_BLENDER_PYTHON")
    python = Path(given) if given else ROOT / ".venv-blender" / "bin" / "python"
    if not python.exists():
        return None, f"no Blender interpreter at {python} (set SHAPESPACE_BLENDER_PYTHON or run .ci/run)"
    probe = subprocess.run([str(python), "-c", "import bpy"], capture_output=True, text=True, timeout=120)
    if probe.returncode != 0:
        return None, f"{python} cannot import bpy: {probe.stderr.strip()[-500:]}"
    return str(python), ""


def to_blender(points: np.ndarray) -> np.ndarray:
    """glTF's Y-up (x, y, z) as Blender's importer turns it: Z-up (x, -z, y)."""
    return np.stack([points[..., 0], -points[..., 2], points[..., 1]], axis=-1)


def times(case: Case, header: dict) -> list[float]:
    """Seconds to sample: every key, the closing key, and for meshes the half-frame after each key."""
    keys = list(header["key_times"])
    halves = [(i + 0.5) / header["fps"] for i in range(len(keys) - 1)] if case.kind == "mesh" else []
    return keys + [header["duration"]] + halves


@pytest.fixture(scope="module")
def played(tmp_path_factory) -> dict[str, tuple[dict, np.ndarray, dict]]:
    """Per case: the JSON header, its frames (k, n, 3) and what Blender answered, one Blender run."""
    python, reason = blender_python()
    if python is None:
        if os.environ.get("SHAPESPACE_REQUIRE_BLENDER") == "1":
            pytest.fail(f"SHAPESPACE_REQUIRE_BLENDER=1 but {reason}")
        pytest.skip(reason)
    folder = tmp_path_factory.mktemp("blender")
    documents, requests = {}, []
    for name, case in CASES.items():
        args = [*(str(DATA / f) for f in case.files), *case.flags,
                "--frames", str(case.frames), "--fps", str(FPS), "--quiet"]
        for fmt in ("glb", "json"):
            assert shapespace(["morph", *args, "-o", str(folder / f"{name}.{fmt}")]) == 0
        document = json.loads((folder / f"{name}.json").read_bytes())
        documents[name] = document
        requests.append({"path": str(folder / f"{name}.glb"), "kind": case.kind, "fps": FPS,
                         "animation": document["header"]["name"], "times": times(case, document["header"])})
    (folder / "requests.json").write_text(json.dumps(requests))
    run = subprocess.run([python, str(CHECK), str(folder / "requests.json"), str(folder / "answers.json")],
                         capture_output=True, text=True, timeout=300, cwd=folder)
    assert run.returncode == 0, run.stderr[-4000:]
    answers = json.loads((folder / "answers.json").read_text())
    out = {}
    for (name, document), answer in zip(documents.items(), answers):
        frames = np.asarray([f["positions"] for f in document["frames"]], dtype=np.float64)
        out[name] = (document["header"], frames, answer)
    return out


def tolerance(frames: np.ndarray) -> float:
    """float32 tolerance: a few ulps of the largest coordinate (glTF stores float32)."""
    return 1e-6 * max(1.0, float(np.abs(frames).max()))


def assert_keys_on_frames(answer: dict, k: int) -> None:
    """The played action keys frames 0..k (Blender frame = seconds * fps): key i at most frame i,
    so setting the scene to frame i shows frame i under STEP too."""
    keys = np.asarray(answer["keys"])
    np.testing.assert_allclose(keys, np.arange(k + 1), rtol=0, atol=1e-5)
    assert (keys <= np.arange(k + 1)).all(), keys


@pytest.mark.parametrize("name", [n for n, c in CASES.items() if c.kind == "mesh"])
def test_blender_shows_every_mesh_frame(played, name):
    header, frames, answer = played[name]
    k = len(frames)
    assert_keys_on_frames(answer, k)
    assert answer["interpolations"] == ["CONSTANT" if header["interpolation"] == "STEP" else "LINEAR"]
    shown = np.asarray(answer["frames"])
    expected = to_blender(frames)
    atol = tolerance(frames)
    np.testing.assert_allclose(shown[:k], expected, rtol=0, atol=atol)
    np.testing.assert_allclose(shown[k], expected[-1], rtol=0, atol=atol)  # the closing key holds the last frame
    halves = expected[:-1] if header["interpolation"] == "STEP" else (expected[:-1] + expected[1:]) / 2
    np.testing.assert_allclose(shown[k + 1:], halves, rtol=0, atol=atol)
    assert np.abs(expected[-1] - expected[0]).max() > 100 * atol  # the frames really differ
    # a shape key per morph target (the input's own, then one per frame) after the basis
    targets = glb_json(Path(answer["path"]).read_bytes())["meshes"][0]["primitives"][0]["targets"]
    assert len(targets) >= k and answer["shape_keys"][0] == "Basis" and len(answer["shape_keys"]) == len(targets) + 1


def test_blender_reads_the_normals_of_a_mesh_file(played):
    header, frames, answer = played["hand"]
    pose = frames[0]
    faces = np.asarray(header["faces"])
    cross = np.cross(pose[faces[:, 1]] - pose[faces[:, 0]], pose[faces[:, 2]] - pose[faces[:, 0]])
    normals = np.zeros_like(pose)
    for corner in range(3):
        np.add.at(normals, faces[:, corner], cross)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    corners = np.asarray(answer["corner_vertices"])
    shown = np.asarray(answer["corner_normals"])
    assert len(corners) == 3 * len(faces)
    # Blender packs custom normals into two int16 per corner: a few 1e-4 off the float32 ones
    np.testing.assert_allclose(shown, to_blender(normals)[corners], rtol=0, atol=2e-3)


@pytest.mark.parametrize("name", [n for n, c in CASES.items() if c.kind == "skeleton"])
def test_blender_moves_every_bone_with_the_skeleton_frames(played, name):
    header, frames, answer = played[name]
    k = len(frames)
    assert_keys_on_frames(answer, k)
    assert answer["interpolations"] == ["LINEAR"]
    assert sorted(answer["bones"]) == sorted(header["names"])
    shown = np.stack([np.asarray(answer["bones"][joint]) for joint in header["names"]], axis=1)  # (times, n, 3)
    expected = to_blender(frames)
    atol = tolerance(frames)
    np.testing.assert_allclose(shown[:k], expected, rtol=0, atol=atol)
    np.testing.assert_allclose(shown[k], expected[-1], rtol=0, atol=atol)
    assert np.abs(expected[-1] - expected[0]).max() > 100 * atol




def materials_and_image_sizes(glb: bytes) -> tuple[list[str], list[tuple[int, int]]]:
    """Material names and each image's (width, height) from its own PNG IHDR or JPEG SOF marker."""
    doc, blob = glb_parts(glb)
    sizes = []
    for image in doc.get("images", []):
        view = doc["bufferViews"][image["bufferView"]]
        data = blob[view.get("byteOffset", 0):view.get("byteOffset", 0) + view["byteLength"]]
        if data[:8] == b"\x89PNG\r\n\x1a\n":
            sizes.append(struct.unpack(">II", data[16:24]))
            continue
        assert data[:2] == b"\xff\xd8", "neither PNG nor JPEG"
        at = 2
        while data[at + 1] not in (0xC0, 0xC1, 0xC2):
            at += 2 + struct.unpack(">H", data[at + 2:at + 4])[0]
        height, width = struct.unpack(">HH", data[at + 5:at + 9])
        sizes.append((width, height))
    return sorted(m["name"] for m in doc.get("materials", [])), sizes


@pytest.mark.parametrize("name", TEXTURED)
def test_the_characters_materials_and_textures_arrive_in_blender(played, name):
    header, _, answer = played[name]
    materials, sizes = materials_and_image_sizes((DATA / CASES[name].files[0]).read_bytes())
    assert materials and sizes
    assert answer["materials"] == materials
    assert sorted(tuple(i["size"]) for i in answer["images"]) == sorted(sizes)
    assert all(i["packed"] and i["sampled"] for i in answer["images"]), answer["images"]
    # the input's own clips are there beside the morph
    assert header["name"] in answer["actions"] and len(answer["actions"]) >= 2
