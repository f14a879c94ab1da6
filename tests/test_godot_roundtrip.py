"""Godot as a real consumer of glb output: Godot 3's own glTF importer (Debian's `godot3-server`,
headless, the editor's importer built in) imports one GLB of every kind shapespace writes, Godot's
AnimationPlayer seeks the morph's animation to sample times, and what Godot then holds must be the
frames of the NDJSON of the same morph, within 1e-5 of the morph's size.

The kinds: a mesh morph of two mesh files (the hand), a glTF morph-target round trip
(AnimatedMorphCube, its own two targets kept), a skinned glTF round trip (CesiumMan), a skeleton
from a BVH clip and a skeleton from a JSON body (named joints with orientations, posted to the app),
each with STEP and LINEAR interpolation. GLB and NDJSON come from the same command (`shapespace
morph ... -o x.glb` and `-o x.ndjson`) or the same JSON body (`format` glb and ndjson).

The oracle is the NDJSON frames (glTF and Godot are both Y-up, right-handed, metres: no axis
change; a mesh's frames are its vertices, placed in the scene by its node's transform, which the
test reads from the input glTF and Godot reports for its MeshInstance) on the clip of docs/api.md:
key i at i / fps, a closing key at k / fps holding frame k - 1. What Godot must show at time t is
`expected_at`: under STEP frame floor(t * fps), under LINEAR the blend of the two frames around t.
Sample times: STEP clips the middle of every frame, (i + 0.5) / fps, and the closing key; LINEAR
clips every key and, for meshes, the middle of every frame too (mesh positions are linear in the
weights; a skeleton's are not, so its LINEAR clip is checked on the keys only).

What Godot 3.2.3 does, and how tests/godot/project.godot answers it: the importer bakes bone tracks
into transform keys at `animation/fps` (default 15), blends linearly between them whatever the
glTF's interpolation, and thins them; so the project bakes at twice the clip's fps with the
optimizer off (and mesh compression off, which packs normals into 8 bits). A STEP bone track then
has a baked key in the middle of every frame, holding that frame, and blends between those keys
(its key-time arithmetic in float32 can also fall short of a key, so sampling exactly at a key may
show the previous frame): STEP skeletons are checked mid-frame only. Weights tracks are not baked:
STEP becomes Godot's NEAREST (which holds the earlier key), LINEAR stays LINEAR. Godot stores blend
shapes absolute (the mode NORMALIZED), so a vertex is base * (1 - sum w) + sum w_j * shape_j, as
its renderer computes it. Bone names are Godot's (`LeftUpLeg` -> `left_up_leg`): matched by name
without case and underscores. Skinned vertices are skinned on the GPU, which the headless server
does not have: a skin is checked by its bones.

One Godot run imports every GLB (`--export-pack`, the only headless way to run the importer and
exit), one more plays them all (tests/godot/dump.gd). Godot is `$SHAPESPACE_GODOT`, else
`godot3-server` on PATH (.ci/run installs it with apt-get); without it the tests skip, unless
SHAPESPACE_REQUIRE_GODOT=1 (as in .ci/run), which makes that a failure.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from fastapi.testclient import TestClient
from scipy.spatial.transform import Rotation

from app.main import create_app
from app.settings import Settings
from shapespace.cli import main as shapespace
from tests.glb import glb_json
from tests.shapes import DATA

PROJECT = Path(__file__).resolve().parent / "godot"
FPS = 24
FRAMES = 6
TOLERANCE = 1e-5
"""of the morph's size (the largest extent of its frames' bounding box)"""

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(not DATA.is_dir(), reason="../shared/data is not there")]


@dataclass(frozen=True)
class Case:
    kind: str
    files: tuple[str, ...] = ()
    flags: tuple[str, ...] = ()


KINDS = {
    "hand": Case("mesh", ("meshes/hand/0.off", "meshes/hand/10.off")),
    "cube": Case("mesh", ("gltf/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",), ("--target", "1")),
    "CesiumMan": Case("skeleton", ("gltf/CesiumMan.glb",), ("--time0", "0", "--time1", "1")),
    "bvh": Case("skeleton", ("bvh/01_01.bvh",), ("--frame0", "0", "--frame1", "600")),
    "json": Case("skeleton"),
}
CASES = {f"{name}-{interpolation}": (case, interpolation)
         for name, case in KINDS.items() for interpolation in ("STEP", "LINEAR")}

# a figure 1.8 units tall as JSON (named joints, CamelCase as in most rigs), raising its arms and
# turning, with joint orientations so that the bones' local frames are not the identity
JOINTS = [("Hips", None), ("Spine", "Hips"), ("Head", "Spine"), ("LeftArm", "Spine"), ("LeftForeArm", "LeftArm"),
          ("RightArm", "Spine"), ("RightForeArm", "RightArm"), ("LeftUpLeg", "Hips"), ("LeftLeg", "LeftUpLeg")]
POSE0 = [[0, 1, 0], [0, 1.4, 0], [0, 1.8, 0], [0.2, 1.4, 0], [0.5, 1.4, 0], [-0.2, 1.4, 0], [-0.5, 1.4, 0.1],
         [0.1, 0.9, 0], [0.1, 0.5, 0]]
POSE1 = [[0.1, 1, 0.2], [0.1, 1.4, 0.25], [0.15, 1.8, 0.3], [0.3, 1.45, 0.2], [0.4, 1.7, 0.3], [-0.1, 1.4, 0.3],
         [-0.3, 1.2, 0.5], [0.2, 0.9, 0.2], [0.2, 0.5, 0.5]]


def quaternions(seed: int) -> list[list[float]]:
    q = np.random.default_rng(seed).normal(size=(len(JOINTS), 4))
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).tolist()


LOOPING = "json-LINEAR"
"""the case whose clip is named to loop in Godot (a name that begins or ends with loop or cycle)"""


def json_body(interpolation: str, fmt: str) -> dict:
    return {"joints": [{"name": n, "parent": p} for n, p in JOINTS], "pose0": POSE0, "pose1": POSE1,
            "rotations0": quaternions(0), "rotations1": quaternions(1), "frames": FRAMES, "fps": FPS,
            "interpolation": interpolation, "format": fmt,
            **({"name": "idle-loop"} if f"json-{interpolation}" == LOOPING else {})}


def godot() -> tuple[str | None, str]:
    """The Godot 3 server binary, or None and why there is none."""
    given = os.environ.get("SHAPESPACE_GODOT")
    binary = shutil.which(given or "godot3-server")
    if binary is None:
        if given:
            return None, f"SHAPESPACE_GODOT={given} is not an executable"
        return None, "no godot3-server on PATH (apt-get install godot3-server, or set SHAPESPACE_GODOT)"
    probe = subprocess.run([binary, "--version"], capture_output=True, text=True, timeout=60)
    if not probe.stdout.startswith("3."):  # (Godot 3.2 exits with 255 after printing its version)
        return None, f"{binary} --version did not answer a Godot 3 version: {probe.stdout}{probe.stderr}"[:500]
    return binary, ""


def godot_env(home: Path) -> dict[str, str]:
    """Godot's environment: a UTF-8 locale (else it complains of locale 'C'), its settings in `home`."""
    return {**os.environ, "LANG": "en_US.UTF-8", "HOME": str(home), "XDG_CONFIG_HOME": str(home / "config"),
            "XDG_DATA_HOME": str(home / "data"), "XDG_CACHE_HOME": str(home / "cache")}


def write_morphs(folder: Path) -> None:
    """Every case's GLB and NDJSON into `folder`."""
    with TestClient(create_app(Settings())) as client:
        for name, (case, interpolation) in CASES.items():
            if case.files:
                args = [*(str(DATA / f) for f in case.files), *case.flags, "--interpolation", interpolation,
                        "--frames", str(FRAMES), "--fps", str(FPS), "--quiet"]
                for fmt in ("glb", "ndjson"):
                    assert shapespace(["morph", *args, "-o", str(folder / f"{name}.{fmt}")]) == 0
            else:
                for fmt in ("glb", "ndjson"):
                    r = client.post("/v1/skeletons/morph", json=json_body(interpolation, fmt))
                    assert r.status_code == 200, r.text
                    (folder / f"{name}.{fmt}").write_bytes(r.content)


def sample_times(kind: str, interpolation: str, fps: float, k: int) -> list[float]:
    """Seconds at which Godot is asked what it shows (see the module docstring)."""
    middles = [(i + 0.5) / fps for i in range(k)]
    keys = [i / fps for i in range(k)]
    if interpolation == "STEP":
        return middles + [k / fps]
    return keys + [k / fps] + (middles if kind == "mesh" else [])


@dataclass
class Played:
    """One case: the NDJSON header and frames (k, n, 3), the 4x4 transform that places them in the
    scene, the times sampled and Godot's answer."""

    kind: str
    header: dict
    frames: np.ndarray
    to_scene: np.ndarray
    times: list[float]
    answer: dict
    glb: bytes = b""


def node_matrix(node: dict) -> np.ndarray:
    """A glTF node's local transform (4x4), from its matrix (column-major) or its T * R * S."""
    if "matrix" in node:
        return np.asarray(node["matrix"], dtype=np.float64).reshape(4, 4).T
    out = np.eye(4)
    rotation = Rotation.from_quat(node.get("rotation", [0, 0, 0, 1])).as_matrix()
    out[:3, :3] = rotation * np.asarray(node.get("scale", [1, 1, 1]))  # R @ diag(scale)
    out[:3, 3] = node.get("translation", [0, 0, 0])
    return out


def mesh_to_scene(case: Case) -> np.ndarray:
    """Where a mesh morph's vertices sit in the scene: a mesh file's at the origin, a glTF's where the
    input's node of the mesh (mesh 0, the one with the morph targets) and its ancestors put them.
    Skeleton frames are in the scene already."""
    if case.kind == "skeleton" or not case.files[0].endswith(".gltf"):
        return np.eye(4)
    doc = json.loads((DATA / case.files[0]).read_text())
    parent = {child: i for i, node in enumerate(doc["nodes"]) for child in node.get("children", [])}
    (at,) = [i for i, node in enumerate(doc["nodes"]) if node.get("mesh") == 0]
    out = np.eye(4)
    while at is not None:
        out = node_matrix(doc["nodes"][at]) @ out
        at = parent.get(at)
    return out


def placed(to_scene: np.ndarray, points: np.ndarray) -> np.ndarray:
    return points @ to_scene[:3, :3].T + to_scene[:3, 3]


@pytest.fixture(scope="module")
def played(tmp_path_factory) -> dict[str, Played]:
    binary, reason = godot()
    if binary is None:
        if os.environ.get("SHAPESPACE_REQUIRE_GODOT") == "1":
            pytest.fail(f"SHAPESPACE_REQUIRE_GODOT=1 but {reason}")
        pytest.skip(reason)
    scratch = tmp_path_factory.mktemp("godot")
    project = scratch / "project"
    shutil.copytree(PROJECT, project)
    write_morphs(project)
    env = godot_env(scratch / "home")
    started = time.monotonic()
    run = subprocess.run([binary, "--path", str(project), "--export-pack", "pack", str(scratch / "morphs.pck")],
                         capture_output=True, text=True, timeout=300, env=env, stdin=subprocess.DEVNULL)
    imported = time.monotonic() - started
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    missing = [name for name in CASES if not (project / f"{name}.glb.import").exists()]
    assert not missing, f"Godot did not import {missing}: {run.stdout[-3000:]}"
    requests, out = [], {}
    for name, (case, interpolation) in CASES.items():
        header, *records = [json.loads(line) for line in (project / f"{name}.ndjson").read_text().splitlines()]
        assert records[-1] == {"type": "end", "frames": FRAMES}
        frames = np.asarray([r["positions"] for r in records[:-1]], dtype=np.float64)
        times = sample_times(case.kind, interpolation, header["fps"], header["frames"])
        out[name] = Played(case.kind, header, frames, mesh_to_scene(case), times, {},
                           (project / f"{name}.glb").read_bytes())
        requests.append({"scene": f"res://{name}.glb", "animation": header["name"], "times": times})
    (scratch / "requests.json").write_text(json.dumps(requests))
    started = time.monotonic()
    run = subprocess.run([binary, "--path", str(project), "--script", "dump.gd",
                          str(scratch / "requests.json"), str(scratch / "answers.json")],
                         capture_output=True, text=True, timeout=300, env=env, stdin=subprocess.DEVNULL)
    dumped = time.monotonic() - started
    assert run.returncode == 0 and (scratch / "answers.json").exists(), run.stdout[-3000:] + run.stderr[-3000:]
    print(f"Godot: import {imported:.1f} s, play {dumped:.1f} s, {len(CASES)} GLBs")
    for played_case, answer in zip(out.values(), json.loads((scratch / "answers.json").read_text())):
        assert "error" not in answer, answer
        played_case.answer = answer
    return out


def expected_at(frames: np.ndarray, fps: float, interpolation: str, times: list[float]) -> np.ndarray:
    """What a player of the clip shows at each time (len(times), n, 3): keys 0..k at i / fps, the
    closing key k holding frame k - 1; STEP holds each key, LINEAR blends two keys."""
    keys = np.concatenate([frames, frames[-1:]])
    out = []
    for t in times:
        u = min(max(t * fps, 0.0), len(frames))
        i = min(int(math.floor(u)), len(frames))
        if interpolation == "STEP" or i == len(frames):
            out.append(keys[i])
        else:
            out.append(keys[i] + (u - i) * (keys[i + 1] - keys[i]))
    return np.asarray(out)


def normalised(name: str) -> str:
    """A bone name as Godot's importer and the morph both spell it (Godot: `left_up_leg`)."""
    return re.sub(r"[^0-9a-z]", "", name.lower())


def shown(played: Played) -> np.ndarray:
    """What Godot shows at each sample time (times, n, 3), in the scene: the blended mesh placed by
    its MeshInstance's global transform, or the joints."""
    answer = played.answer
    if played.kind == "mesh":
        (mesh,) = answer["meshes"]
        assert mesh["mode"] == 0, "Godot's glTF meshes store blend shapes absolute (BLEND_SHAPE_MODE_NORMALIZED)"
        (surface,) = mesh["surfaces"]
        base = np.asarray(surface["base"]["vertices"])
        shapes = np.asarray([s["vertices"] for s in surface["shapes"]])
        weights = np.asarray([s["weights"][0] for s in answer["samples"]])
        x, y, z, origin = np.asarray(mesh["transform"])
        to_scene = np.eye(4)
        to_scene[:3, :3], to_scene[:3, 3] = np.stack([x, y, z], axis=1), origin
        local = base * (1 - weights.sum(axis=1))[:, None, None] + np.einsum("sj,jnd->snd", weights, shapes)
        return placed(to_scene, local)
    bones = {normalised(b): i for i, b in enumerate(answer["bones"])}
    assert len(bones) == len(answer["bones"]), answer["bones"]
    names = played.header["names"]
    assert sorted(bones) == sorted(normalised(n) for n in names), (answer["bones"], names)
    order = [bones[normalised(n)] for n in names]
    return np.asarray([s["bones"] for s in answer["samples"]])[:, order]


def check(played: Played) -> None:
    """AssertionError unless every frame Godot shows at the sample times is within TOLERANCE of the
    size of what the NDJSON's frames say the clip shows then."""
    header, frames = played.header, placed(played.to_scene, played.frames)
    fps = header["fps"]
    size = float(np.ptp(frames.reshape(-1, 3), axis=0).max())
    expected = expected_at(frames, fps, header["interpolation"], played.times)
    got = shown(played)
    assert got.shape == expected.shape, (got.shape, expected.shape)
    error = np.abs(got - expected).max(axis=(1, 2)) / size
    assert (error <= TOLERANCE).all(), {t: f"{e:.2e}" for t, e in zip(played.times, error) if e > TOLERANCE}


@pytest.mark.parametrize("name", CASES)
def test_godot_plays_every_frame_as_the_ndjson_says(played, name):
    p = played[name]
    header, frames = p.header, p.frames
    np.testing.assert_allclose(header["key_times"], np.arange(FRAMES) / FPS, rtol=0, atol=1e-12)
    # the clip's length, k / fps, in float32 as Godot keeps key times
    assert abs(p.answer["length"] - header["duration"]) <= 1e-6 and header["duration"] == FRAMES / FPS
    check(p)
    # the frames really move, by more than the tolerance could hide
    assert np.abs(frames[-1] - frames[0]).max() > 1000 * TOLERANCE * np.ptp(frames.reshape(-1, 3), axis=0).max()


@pytest.mark.parametrize("name", CASES)
def test_godot_keeps_the_interpolation(played, name):
    """Weights tracks: STEP is Godot's NEAREST (0), LINEAR its LINEAR (1), a key per frame and the
    closing key. Bone tracks: baked to LINEAR transform keys at the project's animation/fps."""
    case, interpolation = CASES[name]
    tracks = played[name].answer["tracks"]
    assert tracks
    k = FRAMES
    if case.kind == "mesh":
        assert {t["type"] for t in tracks} == {0}  # TYPE_VALUE: blend_shapes/<name>
        assert all("blend_shapes/" in t["path"] for t in tracks)
        assert {t["interpolation"] for t in tracks} == {0 if interpolation == "STEP" else 1}
        assert {t["keys"] for t in tracks} == {k + 1}
    else:
        bake = int(re.search(r'"animation/fps": (\d+)', (PROJECT / "project.godot").read_text()).group(1))
        assert bake == 2 * FPS
        assert {t["type"] for t in tracks} == {1} and {t["interpolation"] for t in tracks} == {1}
        assert {t["keys"] for t in tracks} == {k * bake // FPS + 1}


@pytest.mark.parametrize("name", CASES)
def test_godot_keeps_the_names_of_the_nodes(played, name):
    """Every node of the GLB but the skins' joints (which become bones of a Skeleton) is a node of
    the same name in Godot: Godot makes the names of the scene and of the nodes unique among
    themselves, so a node named like the scene would be renamed ("hand-morph 2")."""
    doc = glb_json(played[name].glb)
    joints = {j for skin in doc.get("skins", []) for j in skin["joints"]}
    expected = {node["name"] for i, node in enumerate(doc["nodes"]) if i not in joints and "name" in node}
    assert expected and expected <= set(played[name].answer["nodes"]), (expected, played[name].answer["nodes"])


def area_weighted_normals(pose: np.ndarray, faces: np.ndarray) -> np.ndarray:
    cross = np.cross(pose[faces[:, 1]] - pose[faces[:, 0]], pose[faces[:, 2]] - pose[faces[:, 0]])
    normals = np.zeros_like(pose)
    for corner in range(3):
        np.add.at(normals, faces[:, corner], cross)
    return normals / np.linalg.norm(normals, axis=1, keepdims=True)


@pytest.mark.parametrize("name", ["hand-STEP", "hand-LINEAR"])
def test_godot_blends_the_normals_of_every_frame(played, name):
    """A mesh file's morph carries smooth normals per frame (NORMAL deltas in every target), which
    Godot applies (Blender's importer does not): its blend shape j holds frame j's area-weighted
    normals, its base frame 0's."""
    p = played[name]
    faces = np.asarray(p.header["faces"])
    (surface,) = p.answer["meshes"][0]["surfaces"]
    np.testing.assert_allclose(surface["base"]["normals"], area_weighted_normals(p.frames[0], faces), rtol=0, atol=1e-6)
    assert len(surface["shapes"]) == FRAMES
    for j, shape in enumerate(surface["shapes"]):
        np.testing.assert_allclose(shape["normals"], area_weighted_normals(p.frames[j], faces), rtol=0, atol=1e-6)


def flipped(frames: np.ndarray) -> np.ndarray:
    """Y-up read as Z-up: (x, y, z) -> (x, -z, y)."""
    return np.stack([frames[..., 0], -frames[..., 2], frames[..., 1]], axis=-1)


CORRUPTIONS = {
    "axis": lambda p: Played(p.kind, p.header, flipped(p.frames), p.to_scene, p.times, p.answer),
    "frame offset": lambda p: Played(p.kind, p.header, np.concatenate([p.frames[:1], p.frames[:-1]]), p.to_scene,
                                     p.times, p.answer),
    "fps": lambda p: Played(p.kind, {**p.header, "fps": 30.0, "key_times": (np.arange(FRAMES) / 30).tolist()},
                            p.frames, p.to_scene, p.times, p.answer),
}


@pytest.mark.parametrize("corruption", CORRUPTIONS)
@pytest.mark.parametrize("name", CASES)
def test_the_comparison_fails_on_a_wrong_expectation(played, name, corruption):
    """`check` is not blind: the same Godot answer against the frames turned Z-up, delayed by a
    frame, or on a 30 fps clip fails."""
    with pytest.raises(AssertionError):
        check(CORRUPTIONS[corruption](played[name]))


def test_godot_loops_a_clip_whose_name_says_so(played):
    """Godot's importer loops an animation whose name begins or ends with "loop" or "cycle"
    (`name`: "idle-loop") and no other; looping, the clip still shows its last frame at k / fps."""
    assert {name: p.answer["loop"] for name, p in played.items()} == {name: name == LOOPING for name in CASES}
    assert played[LOOPING].header["name"] == "idle-loop"
