"""A glTF sent to the endpoint of the other kind says which one reads it.

A skinned model (CesiumMan) sent to the mesh endpoint points to the skeleton endpoint and its
times; a model with morph targets sent to the skeleton endpoint points to the mesh endpoint; a
model with neither, to the mesh endpoint with two files. `shapespace encode` of a skinned model
without times says on stderr that it encoded the mesh and how to encode the skeleton.
"""

from __future__ import annotations

import json

import numpy as np

from tests.glb import Builder, multi_mesh_glb
from tests.shapes import DATA
from tests.test_cli import shapespace

CESIUM = DATA / "gltf" / "CesiumMan.glb"


def static_glb() -> bytes:
    """One triangle, no skin, no morph targets."""
    b = Builder()
    b.doc.update(meshes=[{"primitives": [{"attributes": {"POSITION": b.floats(
        np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]]), "VEC3")}, "indices": b.accessor([0, 1, 2], 5125, "SCALAR")}]}],
        nodes=[{"mesh": 0}], scenes=[{"nodes": [0]}], scene=0)
    return b.glb()


def refusal(r) -> str:
    assert r.status_code == 422, r.text
    assert r.json()["errors"][0]["field"] == "model"
    return r.json()["detail"]


def test_a_skinned_model_at_the_mesh_endpoint_points_to_the_skeleton_endpoint(client):
    detail = refusal(client.post("/v1/meshes/morph", files={"model": ("CesiumMan.glb", CESIUM.read_bytes())},
                                 data={"frames": "2"}))
    assert "has no morph targets, but the file has a skin" in detail
    assert "/v1/skeletons/morph with time0 and time1" in detail and "--time1" in detail


def test_a_morph_target_model_at_the_skeleton_endpoint_points_to_the_mesh_endpoint(client):
    detail = refusal(client.post("/v1/skeletons/morph", files={"model": ("targets.glb", multi_mesh_glb())},
                                 data={"frames": "2", "time1": "1"}))
    assert "has no skins, but its mesh has morph targets" in detail and "/v1/meshes/morph" in detail


def test_a_static_model_at_the_skeleton_endpoint_points_to_two_mesh_files(client):
    detail = refusal(client.post("/v1/skeletons/morph", files={"model": ("static.glb", static_glb())},
                                 data={"frames": "2", "time1": "1"}))
    assert "has no skins, so no skeleton to morph" in detail and "pose0 and pose1" in detail


def test_encoding_a_skinned_model_without_times_says_what_it_encoded():
    proc = shapespace("encode", CESIUM)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["kind"] == "mesh"
    assert proc.stderr.strip() == ("shapespace encode: note: CesiumMan.glb has a skin; this is the point of its "
                                   "mesh, --time0 S gives its skeleton's at S seconds")
    proc = shapespace("encode", CESIUM, "--time0", 0.5)
    assert proc.returncode == 0 and proc.stderr == "" and json.loads(proc.stdout)["kind"] == "skeleton"
