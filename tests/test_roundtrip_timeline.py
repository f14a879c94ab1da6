"""The clip: every frame held for 1 / fps, the clip k / fps long, timeline uniform or times, STEP or
LINEAR, the animation's name and fps in the header of every format."""

from __future__ import annotations

import json

import numpy as np
import pytest

from shapespace.errors import ChoiceError
from shapespace.jobs import mesh_job, skeleton_job
from shapespace.specs import MeshSpec, SkeletonSpec, Timing
from tests import gltf_validator
from tests.glb import accessor, glb_parts

needs_node = pytest.mark.skipif(not gltf_validator.node_available(), reason="node is not installed")

FACES = np.array([[0, 1, 2], [0, 2, 3]])
FLAT = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]])
FOLDED = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1.0]])
ARM0 = np.array([[0, 0, 0], [0, 1, 0], [0, 2, 0.0]])
ARM1 = np.array([[0, 0, 0], [0, 1, 0], [1, 1, 0.0]])






def render(kind: str, timing: Timing, fmt: str = "glb") -> bytes:
    if kind == "mesh":
        return mesh_job(MeshSpec(FACES, FLAT, FOLDED), timing, fmt).render()
    return skeleton_job(SkeletonSpec(np.array([-1, 0, 1]), ["a", "b", "c"], ARM0, ARM1), timing, fmt).render()


@pytest.mark.parametrize("kind", ["mesh", "skeleton"])
def test_uniform_clip_holds_the_last_frame_for_one_frame(kind):
    k, fps = 5, 24.0
    doc, blob = glb_parts(render(kind, Timing(frames=k, fps=fps)))
    (animation,) = doc["animations"]
    assert animation["name"] == "shapespace-morph"
    assert animation["extras"]["shapespace"]["fps"] == fps and animation["extras"]["shapespace"]["frames"] == k
    sampler = animation["samplers"][0]
    assert sampler["interpolation"] == ("STEP" if kind == "mesh" else "LINEAR")
    keys = accessor(doc, blob, sampler["input"])[:, 0].astype(np.float64)
    wanted = np.arange(k + 1) / fps
    assert keys.shape == (k + 1,) and (keys <= wanted).all() and np.allclose(keys, wanted, rtol=0, atol=1e-7)
    values = accessor(doc, blob, sampler["output"])
    if kind == "mesh":
        weights = values.reshape(k + 1, k)
        np.testing.assert_array_equal(weights[:k], np.eye(k))
        np.testing.assert_array_equal(weights[k], weights[k - 1])
    else:
        assert values.shape[0] == k + 1
        np.testing.assert_array_equal(values[k], values[k - 1])


def test_times_timeline_places_the_frames_at_their_times_and_linear_blends():
    times = (0.0, 0.1, 0.25, 1.0)
    fps = 10.0
    data = render("mesh", Timing(times=times, fps=fps, timeline="times", interpolation="LINEAR", name="fold"))
    doc, blob = glb_parts(data)
    (animation,) = doc["animations"]
    assert animation["name"] == "fold" and animation["samplers"][0]["interpolation"] == "LINEAR"
    keys = accessor(doc, blob, animation["samplers"][0]["input"])[:, 0]
    np.testing.assert_allclose(keys, [0.0, 0.03, 0.075, 0.3, 0.4], rtol=0, atol=1e-7)
    # uniform times on the times timeline are the uniform clip
    uniform = render("mesh", Timing(frames=4, fps=fps))
    placed = render("mesh", Timing(times=tuple(np.linspace(0, 1, 4)), fps=fps, timeline="times"))
    doc_u, blob_u = glb_parts(uniform)
    doc_p, blob_p = glb_parts(placed)
    np.testing.assert_array_equal(accessor(doc_u, blob_u, doc_u["animations"][0]["samplers"][0]["input"]),
                                  accessor(doc_p, blob_p, doc_p["animations"][0]["samplers"][0]["input"]))


def test_times_timeline_refuses_unordered_times_and_unknown_choices():
    with pytest.raises(ChoiceError, match="strictly increasing"):
        render("mesh", Timing(times=(0.0, 0.5, 0.5, 1.0), timeline="times"))
    with pytest.raises(ChoiceError) as info:
        render("mesh", Timing(frames=3, timeline="backwards"))
    assert info.value.field == "timeline"
    with pytest.raises(ChoiceError) as info:
        render("skeleton", Timing(frames=3, interpolation="CUBICSPLINE"))
    assert info.value.field == "interpolation"


@pytest.mark.parametrize("fmt", ["json", "ndjson", "sse", "f32", "obj"])
def test_every_format_has_the_clip_in_its_header(fmt):
    timing = Timing(times=(0.0, 0.5, 1.0), fps=12.0, timeline="times", name="walk-in")
    head = mesh_job(MeshSpec(FACES, FLAT, FOLDED), timing, fmt).header()
    assert head["name"] == "walk-in" and head["fps"] == 12.0 and head["timeline"] == "times"
    assert head["interpolation"] == "STEP" and head["duration"] == pytest.approx(3 / 12)
    np.testing.assert_allclose(head["key_times"], [0.0, 1 / 12, 2 / 12])
    from shapespace.io.registry import OUTPUTS
    encoded = OUTPUTS[fmt].encoder().header(head)
    assert b'"name":"walk-in"' in encoded and b'"fps":12.0' in encoded


@needs_node
@pytest.mark.parametrize("kind", ["mesh", "skeleton"])
@pytest.mark.parametrize("interpolation", ["STEP", "LINEAR"])
def test_the_clips_are_valid_gltf(kind, interpolation):
    data = render(kind, Timing(frames=6, fps=30.0, interpolation=interpolation))
    report = gltf_validator.validate(data, name=f"{kind}.glb")
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)


def test_the_service_takes_the_clip_fields(client):
    body = {"faces": FACES.tolist(), "pose0": FLAT.tolist(), "pose1": FOLDED.tolist(), "frames": 3,
            "format": "ndjson", "name": "fold", "timeline": "times", "interpolation": "LINEAR", "fps": 10}
    r = client.post("/v1/meshes/morph", json=body)
    assert r.status_code == 200, r.text
    head = json.loads(r.content.splitlines()[0])
    assert (head["name"], head["timeline"], head["interpolation"], head["duration"]) == ("fold", "times", "LINEAR",
                                                                                         0.3)
    r = client.post("/v1/meshes/morph", json={**body, "timeline": "sideways"})
    assert r.status_code == 422 and "timeline" in r.text
    r = client.post("/v1/meshes/morph", json={**body, "times": [0, 0.5, 0.5], "frames": None})
    assert r.status_code in (400, 422) and "strictly increasing" in r.text
    files = {"pose0": ("0.obj", b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"),
             "pose1": ("1.obj", b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\n")}
    r = client.post("/v1/meshes/morph", files=files, data={"frames": "3", "format": "glb", "name": "form-clip",
                                                           "interpolation": "LINEAR"})
    assert r.status_code == 200, r.text
    doc, _ = glb_parts(r.content)
    assert doc["animations"][0]["name"] == "form-clip"
    assert doc["animations"][0]["samplers"][0]["interpolation"] == "LINEAR"
