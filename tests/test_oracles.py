"""Every path by which a file becomes a pose, checked against an independent second reader.

The references here come from tests/oracles.py (a BVH parser with forward kinematics written
out, OBJ/OFF/PLY/STL readers, a hand-made glTF accessor/node/animation reader), which shares
no code with shapespace or app.  So a one-off in the frame selection of the CLI, of the
service or of the BVH reader disagrees with the oracle instead of with itself:

* (a) the shapespace.io readers on the real files in ../shared/data;
* (b) the HTTP endpoints: the first and last frames of a morph of uploaded files are the
  oracle's poses at frame0/frame1 (time0/time1, pose0/pose1). The product promises (and does)
  that, with align on or off, frame t = 0 is pose0 and t = 1 is pose1 as given, up to rounding;
  the encode endpoints' lengths are the oracle's bone and edge lengths;
* (c) ``python -m shapespace.cli morph/encode`` as subprocesses, locally and with --server.

Every comparison also checks that the neighbouring frame (or a nearby time) is far outside the
tolerance, so an off-by-one cannot pass by being close.
"""

from __future__ import annotations

import json
import os
import struct
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from tests import oracles
from tests.conftest import parse_ndjson

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
BVH_FILES = sorted((DATA / "bvh").glob("*.bvh"))
BVH = DATA / "bvh" / "01_01.bvh"
HAND = DATA / "meshes" / "hand"
CACTUS = DATA / "meshes" / "cactus"
HORSE = DATA / "meshes" / "horse-gallop"
MESH_FILES = sorted(p for p in (DATA / "meshes").rglob("*") if p.suffix in (".obj", ".off", ".ply"))
GLTF_FILES = sorted([*(DATA / "gltf").glob("*.glb"), *(DATA / "gltf").glob("*.gltf")])
MORPH_GLTF = sorted((DATA / "gltf").glob("AnimatedMorph*/glTF/*.gltf"))
CESIUM = DATA / "gltf" / "CesiumMan.glb"
FOX = DATA / "gltf" / "Fox.glb"
SKINS = [(CESIUM, 0), (FOX, "Walk"), (FOX, "Run"), (DATA / "gltf" / "RiggedSimple.glb", 0),
         (DATA / "gltf" / "RiggedFigure.glb", 0), (DATA / "gltf" / "SimpleSkin.gltf", 0)]
F0, F1 = 10, 2000  # BVH frames of the morph tests


@pytest.fixture(scope="module")
def clip() -> oracles.BVH:
    return oracles.read_bvh(BVH)


def scale_of(points: np.ndarray) -> float:
    return float(np.abs(points).max())


def assert_pose(got, expected, neighbours=(), rel: float = 1e-9, what: str = "") -> None:
    """`got` equals `expected` within rel * scale, and every neighbour is well outside that."""
    got, expected = np.asarray(got, dtype=np.float64), np.asarray(expected, dtype=np.float64)
    assert got.shape == expected.shape, (what, got.shape, expected.shape)
    tol = rel * max(scale_of(expected), 1.0)
    err = float(np.abs(got - expected).max())
    assert err <= tol, f"{what}: off by {err:.3g} (tolerance {tol:.3g})"
    for other in neighbours:
        gap = float(np.abs(np.asarray(other) - expected).max())
        assert gap > 100 * tol, f"{what}: a neighbour is only {gap:.3g} away: the check cannot tell them apart"


def bvh_pose(clip: oracles.BVH, frame: int) -> np.ndarray:
    return clip.pose(frame)[0]


def bvh_neighbours(clip: oracles.BVH, frame: int) -> list[np.ndarray]:
    return [bvh_pose(clip, f) for f in (frame - 1, frame + 1) if 0 <= f < clip.frame_count]


def bone_lengths_by_name(names: list[str], bones, lengths) -> dict[str, float]:
    return {names[b]: float(length) for b, length in zip(bones, lengths)}


def assert_lengths(got: dict[str, float], expected: dict[str, float], rel: float = 1e-9) -> None:
    """Bone lengths by joint name (a BVH's are the same in every frame: roots and directions
    are what tell frames apart, so the callers check those too)."""
    assert set(got) == set(expected)
    scale = max(expected.values())
    err = max(abs(got[k] - expected[k]) for k in expected)
    assert err <= rel * scale, f"bone lengths off by {err:.3g}"


def rebuilt(out: dict, key: str) -> np.ndarray:
    """The joint positions an encoding describes: the root, then every bone (depth-first, so a
    parent comes before its child) as parent + length * direction."""
    point = out[key]
    n = len(out["bones"]) + 1
    pose = np.full((n, 3), np.nan)
    pose[out["root"]] = point["root"]
    for bone, parent, length, direction in zip(out["bones"], out["bone_parents"], point["lengths"],
                                               point["directions"]):
        pose[bone] = pose[parent] + length * np.asarray(direction)
    return pose


def unique_edges(faces: np.ndarray) -> np.ndarray:
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    return np.unique(np.sort(edges, axis=1), axis=0)


def pack_glb(gltf_path: Path) -> bytes:
    """The glTF JSON and its one external .bin as a GLB, by hand (spec section 'Binary glTF')."""
    doc = json.loads(gltf_path.read_text())
    assert len(doc["buffers"]) == 1
    binary = (gltf_path.parent / doc["buffers"][0].pop("uri")).read_bytes()
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\x00" * (-len(binary) % 4)
    total = 12 + 8 + len(text) + 8 + len(binary)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text
            + struct.pack("<II", len(binary), 0x004E4942) + binary)


def frames_of(data: bytes) -> tuple[dict, np.ndarray, list[dict]]:
    """(header, positions (k, n, 3), frame records) of an NDJSON morph, which must end with 'end'."""
    header, *frames, last = parse_ndjson(data)
    assert header["type"] == "header" and last == {"type": "end", "frames": len(frames)}, last
    return header, np.array([f["positions"] for f in frames], dtype=np.float64), frames


# -- (a) the readers of shapespace.io against the oracles -------------------------------------


@pytest.mark.parametrize("path", BVH_FILES, ids=lambda p: p.name)
def test_bvh_reader_and_forward_kinematics_match_the_oracle(path):
    from scipy.spatial.transform import Rotation

    from shapespace.io import bvh_poses, read_bvh

    oracle = oracles.read_bvh(path)
    clip = read_bvh(path.read_bytes(), filename=path.name)
    assert clip.names == oracle.names and clip.parents.tolist() == oracle.parents
    assert clip.frame_count == oracle.frame_count and clip.frame_time == pytest.approx(oracle.frame_time)
    np.testing.assert_array_equal(clip.offsets, oracle.offsets)
    last = oracle.frame_count - 1
    frames = sorted({0, 1, 2, last // 3, last // 2, last - 1, last})
    positions, rotations = bvh_poses(clip, frames)
    for k, frame in enumerate(frames):
        expected, matrices = oracle.pose(frame)
        assert_pose(positions[k], expected, bvh_neighbours(oracle, frame), what=f"{path.name} frame {frame}")
        np.testing.assert_allclose(Rotation.from_quat(rotations[k]).as_matrix(), matrices, atol=1e-12)


# A BVH the real clip does not cover: a root OFFSET that is not zero, position channels on only
# some axes and on a child joint, channel orders other than Z Y X, and more than one End Site.
ODD_BVH = """HIERARCHY
ROOT Hips
{
  OFFSET 1.5 -2.0 0.75
  CHANNELS 4 Yposition Xrotation Zrotation Yrotation
  JOINT Spine
  {
    OFFSET 0.0 3.0 0.5
    CHANNELS 5 Zposition Xposition Yrotation Xrotation Zrotation
    JOINT Head
    {
      OFFSET 0.2 2.0 -0.1
      CHANNELS 2 Xrotation Yrotation
      End Site
      {
        OFFSET 0.0 1.0 0.0
      }
    }
  }
  JOINT Leg
  {
    OFFSET -1.0 -0.5 0.0
    CHANNELS 3 Yrotation Zrotation Xrotation
    End Site
    {
      OFFSET 0.0 -4.0 0.3
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.04
1.0 10 20 30 0.5 0.25 40 -50 60 15 25 -35 45 55
2.0 -30 60 -90 -0.5 1.25 170 -80 10 -95 5 120 -60 30
-1.0 0 0 0 0 0 0 0 0 0 0 0 0 0
"""


def test_bvh_conventions_on_an_odd_hierarchy():
    """Position channels replace OFFSET components (only on their axes, also below the root),
    rotations are intrinsic in the listed order, End Sites are `<parent>_end`."""
    from scipy.spatial.transform import Rotation

    from shapespace.io import bvh_poses, read_bvh

    oracle = oracles.BVH(ODD_BVH)
    clip = read_bvh(ODD_BVH.encode(), filename="odd.bvh")
    assert clip.names == ["Hips", "Spine", "Head", "Head_end", "Leg", "Leg_end"] == oracle.names
    assert clip.parents.tolist() == [-1, 0, 1, 2, 0, 4] == oracle.parents
    positions, rotations = bvh_poses(clip, [0, 1, 2])
    for frame in range(3):
        expected, matrices = oracle.pose(frame)
        np.testing.assert_allclose(positions[frame], expected, atol=1e-12)
        np.testing.assert_allclose(Rotation.from_quat(rotations[frame]).as_matrix(), matrices, atol=1e-12)
    rest, _ = oracle.pose(2)  # all rotations zero: Hips at its OFFSET with y replaced by -1
    np.testing.assert_allclose(rest[0], [1.5, -1.0, 0.75])
    np.testing.assert_allclose(rest[1], rest[0] + [0.0, 3.0, 0.0])  # Spine z and x replaced by 0, y kept


@pytest.mark.parametrize("path", MESH_FILES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_mesh_reader_matches_the_oracle(path):
    from shapespace.io import read_mesh

    vertices, faces = oracles.read_mesh_file(path)
    got_vertices, got_faces = read_mesh(path.read_bytes(), filename=path.name)
    np.testing.assert_array_equal(got_vertices, vertices)
    np.testing.assert_array_equal(got_faces, faces)


def test_stl_reader_matches_the_oracle():
    from shapespace.io import read_mesh

    vertices, faces = oracles.read_off((HAND / "5.off").read_text())
    data = oracles.binary_stl(vertices, faces)
    expected, expected_faces = oracles.read_binary_stl(data)
    got, got_faces = read_mesh(data, filename="hand.stl")
    np.testing.assert_array_equal(got, expected)
    np.testing.assert_array_equal(got_faces, expected_faces)
    np.testing.assert_allclose(got[got_faces], vertices[faces], atol=1e-6)


@pytest.mark.parametrize("path", GLTF_FILES, ids=lambda p: p.name)
def test_gltf_scene_mesh_matches_the_oracle(path):
    from shapespace.io import read_mesh

    vertices, faces = oracles.read_gltf(path).scene_mesh()
    got, got_faces = read_mesh(path.read_bytes(), filename=path.name)
    np.testing.assert_allclose(got, vertices, rtol=0, atol=1e-12 * scale_of(vertices))
    np.testing.assert_array_equal(got_faces, faces)


@pytest.mark.parametrize("path", MORPH_GLTF, ids=lambda p: p.name)
def test_morph_targets_match_the_oracle(path):
    from shapespace.io import read_morph_targets

    oracle = oracles.read_gltf(path)
    for target in range(len(oracle.doc["meshes"][0]["primitives"][0]["targets"])):
        faces, base, moved = oracle.morph_target(target)
        got_faces, got0, got1, _ = read_morph_targets(path.read_bytes(), filename=path.name, target=target,
                                                      base_dir=path.parent)
        np.testing.assert_array_equal(got_faces, faces)
        np.testing.assert_array_equal(got0, base)
        np.testing.assert_array_equal(got1, moved)
        assert not np.allclose(moved, base)


@pytest.mark.parametrize("path, animation", SKINS, ids=lambda v: v.name if isinstance(v, Path) else str(v))
def test_skin_joint_poses_match_the_oracle(path, animation):
    from shapespace.io import read_skin_poses

    oracle = oracles.read_gltf(path)
    index = oracle.animation_index(animation)
    keys = np.concatenate([oracle.accessor(s["input"])[:, 0] for s in oracle.doc["animations"][index]["samplers"]])
    end = float(keys.max())
    times = (0.0, 0.37 * end, end)
    for t0, t1 in ((times[0], times[1]), (times[1], times[2])):
        poses = read_skin_poses(path.read_bytes(), filename=path.name, times=(t0, t1), animation=animation)
        for k, t in enumerate((t0, t1)):
            names, parents, expected = oracle.skin_pose(t, animation)
            assert poses.names == names and poses.parents.tolist() == parents
            assert_pose(poses.positions[k], expected, rel=1e-12, what=f"{path.name} at {t}")


# -- (b) the HTTP endpoints ---------------------------------------------------------------------


@pytest.mark.parametrize("align", ["true", "false"])
def test_bvh_upload_morph_ends_at_the_oracle_poses(client, clip, align):
    r = client.post("/v1/skeletons/morph", files={"bvh": (BVH.name, BVH.read_bytes())},
                    data={"frame0": str(F0), "frame1": str(F1), "frames": "5", "format": "ndjson", "align": align})
    assert r.status_code == 200, r.text
    header, frames, records = frames_of(r.content)
    assert header["names"] == clip.names and header["parents"] == clip.parents
    assert_pose(frames[0], bvh_pose(clip, F0), bvh_neighbours(clip, F0), what="frame 0")
    assert_pose(frames[-1], bvh_pose(clip, F1), bvh_neighbours(clip, F1), what="last frame")
    # the world orientations at both ends are the oracle's joint rotations
    for record, frame in ((records[0], F0), (records[-1], F1)):
        got = np.array([oracles.quaternion_matrix(q) for q in record["orientations"]])
        np.testing.assert_allclose(got, clip.pose(frame)[1], atol=1e-9)
    # in between, every bone keeps the oracle's length (BVH bones are rigid)
    lengths = clip.bone_lengths(F0)
    for frame in frames[1:-1]:
        got = {clip.names[j]: float(np.linalg.norm(frame[j] - frame[p])) for j, p in enumerate(clip.parents) if p >= 0}
        assert_lengths(got, lengths)


def test_bvh_upload_first_and_last_frames_of_the_clip(client, clip):
    last = clip.frame_count - 1
    r = client.post("/v1/skeletons/morph", files={"bvh": (BVH.name, BVH.read_bytes())},
                    data={"frame0": str(last), "frame1": "0", "times": "0,1", "format": "json"})
    assert r.status_code == 200, r.text
    frames = np.array([f["positions"] for f in r.json()["frames"]])
    assert_pose(frames[0], bvh_pose(clip, last), bvh_neighbours(clip, last), what="the last frame of the clip")
    assert_pose(frames[1], bvh_pose(clip, 0), bvh_neighbours(clip, 0), what="frame 0 of the clip")


def test_skinned_model_upload_morph_ends_at_the_oracle_poses(client):
    oracle = oracles.read_gltf(CESIUM)
    r = client.post("/v1/skeletons/morph", files={"model": (CESIUM.name, CESIUM.read_bytes())},
                    data={"time0": "0.25", "time1": "1.5", "frames": "3", "format": "ndjson"})
    assert r.status_code == 200, r.text
    header, frames, _ = frames_of(r.content)
    names, parents, _ = oracle.skin_pose(0.25)
    assert header["names"] == names and header["parents"] == parents
    assert_pose(frames[0], oracle.skin_pose(0.25)[2], [oracle.skin_pose(0.3)[2]], what="time0")
    assert_pose(frames[-1], oracle.skin_pose(1.5)[2], [oracle.skin_pose(1.45)[2]], what="time1")


MESH_PAIRS = [(HAND / "0.off", HAND / "10.off"), (CACTUS / "cactus0.ply", CACTUS / "cactus10.ply"),
              (HORSE / "0001.obj", HORSE / "0006.obj")]


@pytest.mark.parametrize("pair", MESH_PAIRS, ids=lambda p: p[0].suffix[1:])
def test_mesh_upload_morph_ends_at_the_oracle_poses(client, pair):
    (v0, f0), (v1, f1) = (oracles.read_mesh_file(p) for p in pair)
    np.testing.assert_array_equal(f0, f1)
    for align in ("true", "false"):
        r = client.post("/v1/meshes/morph", files={"pose0": (pair[0].name, pair[0].read_bytes()),
                                                   "pose1": (pair[1].name, pair[1].read_bytes())},
                        data={"frames": "3", "format": "ndjson", "align": align, "method": "linear"})
        assert r.status_code == 200, r.text
        header, frames, _ = frames_of(r.content)
        assert header["count"] == len(v0)
        np.testing.assert_array_equal(np.asarray(header["faces"]), f0)
        assert_pose(frames[0], v0, [v1], what=f"{pair[0].name} align={align}")
        assert_pose(frames[-1], v1, [v0], what=f"{pair[1].name} align={align}")


def test_stl_and_glb_uploads_morph_from_the_oracle_poses(client):
    (v0, f), (v1, _) = oracles.read_mesh_file(HAND / "0.off"), oracles.read_mesh_file(HAND / "20.off")
    stl0, stl1 = oracles.binary_stl(v0, f), oracles.binary_stl(v1, f)
    r = client.post("/v1/meshes/morph", files={"pose0": ("a.stl", stl0), "pose1": ("b.stl", stl1)},
                    data={"times": "0,1", "format": "ndjson", "weld": "false", "method": "linear"})
    assert r.status_code == 200, r.text
    _, frames, _ = frames_of(r.content)
    assert_pose(frames[0], oracles.read_binary_stl(stl0)[0], what="STL pose0")
    assert_pose(frames[-1], oracles.read_binary_stl(stl1)[0], what="STL pose1")
    figure = DATA / "gltf" / "RiggedFigure.glb"
    r = client.post("/v1/meshes/morph", files={"pose0": (figure.name, figure.read_bytes()),
                                               "pose1": (figure.name, figure.read_bytes())},
                    data={"times": "0,1", "format": "ndjson", "weld": "false", "method": "linear"})
    assert r.status_code == 200, r.text
    _, frames, _ = frames_of(r.content)
    assert_pose(frames[0], oracles.read_gltf(figure).scene_mesh()[0], what="GLB scene mesh")


@pytest.mark.parametrize("target", [0, 1])
def test_morph_target_upload_ends_at_the_oracle_target(client, target):
    path = next(p for p in MORPH_GLTF if "Sphere" in p.name)
    faces, base, moved = oracles.read_gltf(path).morph_target(target)
    glb = pack_glb(path)
    r = client.post("/v1/meshes/morph", files={"model": ("sphere.glb", glb)},
                    data={"frames": "3", "target": str(target), "format": "ndjson", "method": "linear"})
    assert r.status_code == 200, r.text
    header, frames, _ = frames_of(r.content)
    np.testing.assert_array_equal(np.asarray(header["faces"]), faces)
    other = oracles.read_gltf(path).morph_target(1 - target)[2]
    assert_pose(frames[0], base, [moved], what="base")
    assert_pose(frames[-1], moved, [base, other], what=f"target {target}")


def test_skeleton_encode_lengths_are_the_oracle_bone_lengths(client, clip):
    pose0, pose1 = bvh_pose(clip, F0), bvh_pose(clip, F1)
    r = client.post("/v1/skeletons/encode", json={"parents": clip.parents, "names": clip.names,
                                                   "pose0": pose0.tolist(), "pose1": pose1.tolist()})
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["names"] == clip.names and out["bone_parents"] == [clip.parents[b] for b in out["bones"]]
    for key, frame, pose in (("point0", F0, pose0), ("point1", F1, pose1)):
        got = bone_lengths_by_name(clip.names, out["bones"], out[key]["lengths"])
        assert_lengths(got, clip.bone_lengths(frame))
    assert_pose(rebuilt(out, "point0"), pose0, bvh_neighbours(clip, F0), what="encoded pose0")


def test_mesh_encode_edges_and_lengths_are_the_oracle_ones(client):
    (v0, f), (v1, _) = oracles.read_mesh_file(CACTUS / "cactus0.ply"), oracles.read_mesh_file(CACTUS / "cactus5.ply")
    r = client.post("/v1/meshes/encode", json={"faces": f.tolist(), "pose0": v0.tolist(), "pose1": v1.tolist()})
    assert r.status_code == 200, r.text
    out = r.json()
    edges = np.asarray(out["edges"])
    np.testing.assert_array_equal(np.unique(np.sort(edges, axis=1), axis=0), unique_edges(f))
    assert len(edges) == len(unique_edges(f))
    for key, pose in (("point0", v0), ("point1", v1)):
        np.testing.assert_allclose(out[key]["edge_lengths"], np.linalg.norm(pose[edges[:, 1]] - pose[edges[:, 0]],
                                                                             axis=1), rtol=1e-12, atol=1e-15)


# -- (c) the command line -----------------------------------------------------------------------


def cli_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("SHAPESPACE_")}
    paths = [str(ROOT), str(ROOT / "clients" / "python")]
    env["PYTHONPATH"] = os.pathsep.join(paths + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    return env


def run_cli(*args: object) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "shapespace.cli", *map(str, args)], cwd=ROOT, env=cli_env(),
                          capture_output=True, timeout=300, check=False)


def cli_runs(server: str) -> dict[str, tuple]:
    bvh_morph = ("morph", BVH, "--frame0", F0, "--frame1", F1, "--frames", 3, "--format", "ndjson")
    skin_morph = ("morph", CESIUM, "--time0", 0.25, "--time1", 1.5, "--times", "0,0.5,1", "--format", "ndjson")
    return {
        "bvh": bvh_morph,
        "bvh-server": (*bvh_morph, "--server", server),
        "bvh-default-frame0": ("morph", BVH, "--frame1", "LAST", "--times", "0,1", "--format", "ndjson"),
        "bvh-encode": ("encode", BVH, "--frame0", F0, "--frame1", F1),
        "bvh-encode-one": ("encode", BVH, "--frame0", F1),
        "skin": skin_morph,
        "skin-server": (*skin_morph, "--server", server),
        "skin-encode": ("encode", FOX, "--animation", "Walk", "--time0", 0.25, "--time1", 0.5),
        "mesh": ("morph", HAND / "0.off", HAND / "10.off", "--frames", 3, "--format", "ndjson"),
        "mesh-server": ("morph", CACTUS / "cactus0.ply", CACTUS / "cactus10.ply", "--frames", 2, "--format", "ndjson",
                        "--server", server, "--transport", "ndjson"),  # exact float64 text, not f32
        "mesh-encode": ("encode", HORSE / "0001.obj", HORSE / "0004.obj"),
    }


class Runs(dict):
    """The finished CLI runs by name; `runs[name]` is the stdout of a run that exited 0, silently."""

    def __getitem__(self, name: str) -> bytes:
        proc = super().__getitem__(name)
        assert proc.returncode == 0 and proc.stderr == b"", (name, proc.returncode, proc.stderr.decode()[-2000:])
        return proc.stdout


@pytest.fixture(scope="module")
def cli(server, clip) -> Runs:
    """Every CLI run of this section, started together up front (each takes seconds of imports)."""
    runs = {name: tuple(str(clip.frame_count - 1) if a == "LAST" else a for a in args)
            for name, args in cli_runs(server).items()}
    with ThreadPoolExecutor(max_workers=3) as pool:
        return Runs(zip(runs, pool.map(lambda args: run_cli(*args), runs.values())))


@pytest.mark.parametrize("run", ["bvh", "bvh-server"])
def test_cli_bvh_morph_ends_at_the_oracle_frames(cli, clip, run):
    header, frames, _ = frames_of(cli[run])
    assert header["names"] == clip.names and header["parents"] == clip.parents
    assert_pose(frames[0], bvh_pose(clip, F0), bvh_neighbours(clip, F0), what=f"{run} --frame0 {F0}")
    assert_pose(frames[-1], bvh_pose(clip, F1), bvh_neighbours(clip, F1), what=f"{run} --frame1 {F1}")


def test_cli_bvh_morph_default_frame0_and_the_last_frame(cli, clip):
    last = clip.frame_count - 1
    _, frames, _ = frames_of(cli["bvh-default-frame0"])
    assert_pose(frames[0], bvh_pose(clip, 0), bvh_neighbours(clip, 0), what="default --frame0 (0)")
    assert_pose(frames[-1], bvh_pose(clip, last), bvh_neighbours(clip, last), what=f"--frame1 {last}")


def test_cli_bvh_encode_is_the_oracle_pose(cli, clip):
    # (encode reads the file in the CLI process, --server or not: the frames are picked there)
    out = json.loads(cli["bvh-encode"])
    assert out["names"] == clip.names
    for key, frame in (("point0", F0), ("point1", F1)):
        assert_lengths(bone_lengths_by_name(clip.names, out["bones"], out[key]["lengths"]), clip.bone_lengths(frame))
    # bone lengths are the same in every frame of a BVH clip; the root and directions are not
    assert_pose(rebuilt(out, "point0"), bvh_pose(clip, F0), bvh_neighbours(clip, F0), what="encoded pose0")
    one = json.loads(cli["bvh-encode-one"])
    assert one["point1"] is None
    assert_pose(rebuilt(one, "point0"), bvh_pose(clip, F1), bvh_neighbours(clip, F1), what="encode --frame0 alone")


@pytest.mark.parametrize("run", ["skin", "skin-server"])
def test_cli_skinned_morph_ends_at_the_oracle_times(cli, run):
    oracle = oracles.read_gltf(CESIUM)
    header, frames, _ = frames_of(cli[run])
    names, parents, _ = oracle.skin_pose(0.25)
    assert header["names"] == names and header["parents"] == parents
    assert_pose(frames[0], oracle.skin_pose(0.25)[2], [oracle.skin_pose(0.3)[2], oracle.skin_pose(0.0)[2]],
                what="--time0 0.25")
    assert_pose(frames[-1], oracle.skin_pose(1.5)[2], [oracle.skin_pose(1.45)[2]], what="--time1 1.5")


def test_cli_skinned_encode_is_the_oracle_pose(cli):
    oracle = oracles.read_gltf(FOX)
    out = json.loads(cli["skin-encode"])
    names, parents, pose0 = oracle.skin_pose(0.25, "Walk")
    pose1 = oracle.skin_pose(0.5, "Walk")[2]
    assert out["names"] == names and out["bone_parents"] == [parents[b] for b in out["bones"]]
    near = [oracle.skin_pose(t, "Walk")[2] for t in (0.0, 0.3)]
    assert_pose(rebuilt(out, "point0"), pose0, near, what="--time0 0.25")
    # pose1 is encoded after the rigid alignment onto pose0: its bone lengths are pose1's
    bones = np.asarray(out["bones"])
    lengths = np.linalg.norm(pose1[bones] - pose1[np.asarray(parents)[bones]], axis=1)
    np.testing.assert_allclose(out["point1"]["lengths"], lengths, rtol=1e-9, atol=1e-9 * lengths.max())


def test_cli_mesh_morphs_end_at_the_oracle_poses(cli):
    for run, (p0, p1) in (("mesh", (HAND / "0.off", HAND / "10.off")),
                          ("mesh-server", (CACTUS / "cactus0.ply", CACTUS / "cactus10.ply"))):
        (v0, f), (v1, _) = oracles.read_mesh_file(p0), oracles.read_mesh_file(p1)
        header, frames, _ = frames_of(cli[run])
        np.testing.assert_array_equal(np.asarray(header["faces"]), f)
        assert_pose(frames[0], v0, [v1], what=f"{run} pose0")
        assert_pose(frames[-1], v1, [v0], what=f"{run} pose1")


def test_cli_mesh_encode_lengths_are_the_oracle_edge_lengths(cli):
    (v0, f), (v1, _) = oracles.read_mesh_file(HORSE / "0001.obj"), oracles.read_mesh_file(HORSE / "0004.obj")
    out = json.loads(cli["mesh-encode"])
    edges = np.asarray(out["edges"])
    np.testing.assert_array_equal(np.unique(np.sort(edges, axis=1), axis=0), unique_edges(f))
    for key, pose in (("point0", v0), ("point1", v1)):
        np.testing.assert_allclose(out[key]["edge_lengths"], np.linalg.norm(pose[edges[:, 1]] - pose[edges[:, 0]],
                                                                             axis=1), rtol=1e-12, atol=1e-15)
