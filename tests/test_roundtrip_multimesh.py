"""glTF in, glTF out with several meshes: the morph goes into the mesh it was read from.

The asset is built here: mesh 0 "plain" has no morph targets, mesh 1 "second" one, mesh 2 "third" two;
each is drawn by its own node. `mesh` auto takes mesh 1 (the first with targets), a name or an index
another; the output must add the frames' targets to that mesh only, read back by the independent glTF
reader of tests/oracles.py, valid for the Khronos validator, through the library, the service and the CLI.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from shapespace.io.inputs import Upload, read_input
from shapespace.jobs import mesh_job
from shapespace.specs import Limits, Timing
from tests import gltf_validator
from tests.glb import multi_mesh_glb
from tests.oracles import GLTF

ROOT = Path(__file__).resolve().parents[1]
needs_node = pytest.mark.skipif(not gltf_validator.node_available(), reason="node is not on PATH")

def morphed(data: bytes, params: dict, k: int = 4) -> tuple[np.ndarray, bytes]:
    files = {"model": Upload("model", "multi.glb", data)}
    job = mesh_job(read_input("mesh", files, params, Limits()), Timing(frames=k, name="pick"), "glb")
    frames = np.concatenate([b.positions for b in job.batches()])
    return frames, job.document(frames)


def assert_added_to(out: bytes, source: bytes, chosen: int, target: int, frames: np.ndarray) -> None:
    """The output has the frames as new targets of mesh `chosen` only, played on its node; its first and
    last frame are the chosen mesh's base and base plus input target `target` (as the oracle reads them)."""
    before, after = GLTF(source), GLTF(out)
    k = len(frames)
    _, base, pose1 = before.morph_target(target, mesh=chosen)
    np.testing.assert_allclose(frames[0], base, atol=1e-6)
    np.testing.assert_allclose(frames[-1], pose1, atol=1e-5)
    for m, mesh in enumerate(after.doc["meshes"]):
        old = len(before.doc["meshes"][m]["primitives"][0].get("targets", []))
        new = len(mesh["primitives"][0].get("targets", []))
        assert new == old + (k if m == chosen else 0), (m, old, new)
    old = len(before.doc["meshes"][chosen]["primitives"][0]["targets"])
    for f in range(k):
        np.testing.assert_allclose(after.morph_target(old + f, mesh=chosen)[2], frames[f], atol=1e-5)
    assert after.doc["meshes"][chosen]["extras"]["targetNames"][old:] == [f"pick_{f}" for f in range(k)]
    channels = after.doc["animations"][-1]["channels"]
    assert [c["target"] for c in channels] == [{"node": chosen, "path": "weights"}]
    report = gltf_validator.validate(out, name="multi.glb")
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)


@needs_node
@pytest.mark.parametrize("params, chosen, target", [
    ({"target": "0"}, 1, 0),  # auto: mesh 1, the first with morph targets (mesh 0 has none)
    ({"target": "up", "mesh": "second"}, 1, 0),
    ({"target": "fold", "mesh": "third"}, 2, 1),
    ({"target": "0", "mesh": "2"}, 2, 0),
    ({"target": "fold", "mesh": "auto", }, None, None),
])
def test_the_round_trip_follows_the_chosen_mesh(params, chosen, target):
    source = multi_mesh_glb()
    if chosen is None:  # auto is mesh 1, which has no target "fold": refused, naming the targets
        with pytest.raises(Exception, match=r"no morph target named 'fold'.*'up'"):
            morphed(source, params)
        return
    frames, out = morphed(source, params)
    assert_added_to(out, source, chosen, target, frames)


@needs_node
def test_the_service_and_the_command_line_take_the_mesh_by_name(client, tmp_path):
    source = multi_mesh_glb()
    r = client.post("/v1/meshes/morph", files={"model": ("multi.glb", source)},
                    data={"mesh": "third", "target": "fold", "frames": "4", "format": "glb", "name": "pick"})
    assert r.status_code == 200, r.text
    frames = np.array([f["positions"] for f in client.post(
        "/v1/meshes/morph", files={"model": ("multi.glb", source)},
        data={"mesh": "third", "target": "fold", "frames": "4", "format": "json"}).json()["frames"]])
    assert_added_to(r.content, source, 2, 1, frames)
    (tmp_path / "multi.glb").write_bytes(source)
    proc = subprocess.run([sys.executable, "-m", "shapespace.cli", "morph", str(tmp_path / "multi.glb"), "--mesh",
                           "third", "--target", "fold", "--frames", "4", "--name", "pick", "-o",
                           str(tmp_path / "out.glb")], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert_added_to((tmp_path / "out.glb").read_bytes(), source, 2, 1, frames)
    wrong = client.post("/v1/meshes/morph", files={"model": ("multi.glb", source)},
                        data={"mesh": "fourth", "target": "0", "format": "glb"})
    assert wrong.status_code == 422 and "no mesh named 'fourth'" in wrong.json()["detail"]


def test_the_command_line_sends_the_mesh_to_the_service(server, tmp_path):
    """`--mesh` reaches the service: with --server the command morphs the mesh it morphs locally
    (the third's first target), not the first mesh that has targets."""
    (tmp_path / "multi.glb").write_bytes(multi_mesh_glb())
    outputs = []
    for extra in ((), ("--server", server)):
        out = tmp_path / f"out{len(outputs)}.json"
        proc = subprocess.run([sys.executable, "-m", "shapespace.cli", "morph", str(tmp_path / "multi.glb"), "--mesh",
                               "third", "--target", "0", "--frames", "3", "-o", str(out), "-q", *extra], cwd=ROOT,
                              capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, proc.stderr
        outputs.append(np.array([f["positions"] for f in json.loads(out.read_text())["frames"]]))
    local, remote = outputs
    assert local.shape == (3, 4, 3)  # the third mesh is a quad
    np.testing.assert_array_equal(remote, local)
