"""The OBJ sequence output (format ``obj``, ``model/obj``): one object per frame, read back by a
parser written here, equal to the JSON frames of the same morph."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

from tests.shapes import DATA

ROOT = Path(__file__).resolve().parents[1]
BVH = DATA / "bvh" / "01_01.bvh"
SHEET = {"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
         "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]], "frames": 5}


def objects(text: str) -> tuple[dict, list[dict]]:
    """The header comment's JSON and, per ``o`` object, its t, vertices, normals and 0-based f/l vertex
    indices, with the f corners' 0-based vt (None where absent) and vn indices; and the file's vt lines
    under the key "vt" of every object (OBJ indices are 1-based and global over the file)."""
    lines = text.splitlines()
    assert lines[0].startswith("# shapespace ")
    header = json.loads(lines[0][len("# shapespace "):])
    found: list[dict] = []
    vertices: list[list[float]] = []
    normals: list[list[float]] = []
    texcoords: list[list[float]] = []
    for line in lines[1:]:
        word, _, rest = line.partition(" ")
        if word == "o":
            found.append({"name": rest, "v": [], "vn": [], "f": [], "ft": [], "fn": [], "l": [], "vt": texcoords,
                          "first": len(vertices), "first_normal": len(normals)})
        elif line.startswith("# t "):
            found[-1]["t"] = float(line[4:])
        elif word == "v":
            point = [float(x) for x in rest.split()]
            vertices.append(point)
            found[-1]["v"].append(point)
        elif word == "vn":
            normals.append([float(x) for x in rest.split()])
            found[-1]["vn"].append(normals[-1])
        elif word == "vt":
            texcoords.append([float(x) for x in rest.split()])
        elif word == "l":
            found[-1]["l"].append([int(i) - 1 - found[-1]["first"] for i in rest.split()])
        elif word == "f":
            corners = [token.split("/") for token in rest.split()]
            found[-1]["f"].append([int(c[0]) - 1 - found[-1]["first"] for c in corners])
            found[-1]["ft"].append([int(c[1]) - 1 if len(c) > 1 and c[1] else None for c in corners])
            found[-1]["fn"].append([int(c[2]) - 1 - found[-1]["first_normal"] for c in corners])
    assert lines[-1] == f"# end {len(found)} frames"
    return header, found


def area_weighted_normals(faces, points) -> np.ndarray:
    """Smooth vertex normals, a face at a time: each face's cross product (twice its area, by its
    winding) added to its three corners, then normalised (the oracle of the vn lines)."""
    points = np.asarray(points, dtype=float)
    total = np.zeros_like(points)
    for a, b, c in faces:
        n = np.cross(points[b] - points[a], points[c] - points[a])
        for v in (a, b, c):
            total[v] += n
    return total / np.linalg.norm(total, axis=1, keepdims=True)


def test_mesh_obj_stream_equals_the_json_frames(client):
    text = client.post("/v1/meshes/morph", json={**SHEET, "format": "obj"})
    assert text.status_code == 200 and text.headers["content-type"].startswith("model/obj")
    frames = client.post("/v1/meshes/morph", json={**SHEET, "format": "json"}).json()["frames"]
    header, found = objects(text.text)
    assert header["kind"] == "mesh" and header["frames"] == 5 and "faces" not in header
    assert [o["name"] for o in found] == [f"frame_{i}" for i in range(5)]
    for obj, frame in zip(found, frames):
        assert obj["t"] == frame["t"]
        np.testing.assert_array_equal(obj["v"], frame["positions"])  # float64 repr round-trips exactly
        assert obj["f"] == SHEET["faces"] and obj["fn"] == SHEET["faces"] and obj["ft"] == [[None] * 3] * 2
        np.testing.assert_allclose(obj["vn"], area_weighted_normals(SHEET["faces"], frame["positions"]), atol=1e-8)
    # by hand: the folded-up corner (0, 0, 1) has one face, (0,0,0) (1,1,0) (0,0,1), normal (1, -1, 0) / sqrt 2
    np.testing.assert_allclose(found[-1]["vn"][3], [0.5 ** 0.5, -0.5 ** 0.5, 0.0], atol=1e-8)
    by_accept = client.post("/v1/meshes/morph", json=SHEET, headers={"Accept": "model/obj"})
    uncached = re.compile(r'"cache":"[a-z]+"')  # the first of these requests may miss the topology cache
    assert uncached.sub("", by_accept.text) == uncached.sub("", text.text)


def test_skeleton_obj_has_bone_lines(client):
    body = {"parents": [-1, 0, 1], "pose0": [[0, 0, 0], [1, 0, 0], [2, 0, 0]],
            "pose1": [[0, 0, 0], [0, 1, 0], [0, 2, 0]], "frames": 3, "format": "obj"}
    _, found = objects(client.post("/v1/skeletons/morph", json=body).text)
    assert [o["l"] for o in found] == [[[0, 1], [1, 2]]] * 3
    np.testing.assert_allclose(found[-1]["v"], body["pose1"], atol=1e-12)


def test_the_command_line_writes_the_same_obj_text(client, tmp_path):
    proc = subprocess.run([sys.executable, "-m", "shapespace.cli", "morph", BVH, "--frame1", "60", "--frames", "3",
                           "-o", tmp_path / "walk.obj"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    header, found = objects((tmp_path / "walk.obj").read_text())
    assert header["kind"] == "skeleton" and len(found) == 3 and len(found[0]["v"]) == header["count"]
