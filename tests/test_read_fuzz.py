"""Fuzzing the readers: every real file truncated at many points, random garbage, mutated glTF JSON
and mutated BVH text must either load or raise `FileFormatError`, never anything else, within a
time limit."""

from __future__ import annotations

import copy
import json
import random
import signal
import struct

import pytest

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
from tests.glb import glb_from
from tests.shapes import DATA, load

GLTF = DATA / "gltf"
CUBE = GLTF / "AnimatedMorphCube" / "glTF" / "AnimatedMorphCube.gltf"
BVH = DATA / "bvh" / "01_01.bvh"

pytestmark = pytest.mark.skipif(not DATA.is_dir(), reason="shared test data not present")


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
