"""POST /v1/meshes/morph and /v1/meshes/encode in process: every format, JSON and uploads.

Frames are compared with the core run locally on the same input, and for a triangle strip
(method 'polygon', exactly isometric) every edge length with its lengths in the two poses, lerped
(computed here, `tests.oracles`).
"""

from __future__ import annotations

import io
import json
import struct

import numpy as np
import pytest
import trimesh

import shapespace
from shapespace.io.gltf_writer import mesh_animation
from tests import oracles
from tests.shapes import DATA, fold, grid_sheet, strip

MEDIA = {"json": "application/json", "ndjson": "application/x-ndjson", "sse": "text/event-stream",
         "f32": "application/octet-stream"}
HAND = DATA / "meshes" / "hand"


def strip_poses(n: int = 12) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    faces = strip(n)
    x = np.arange(n) // 2
    flat = np.stack([x + 0.5 * (np.arange(n) % 2), (np.arange(n) % 2).astype(float), np.zeros(n)], axis=1)
    angle = 0.25 * x
    bent = np.stack([np.sin(angle) * 3.0, flat[:, 1], 3.0 - np.cos(angle) * 3.0], axis=1)
    bent[:, 0] += 0.5 * (np.arange(n) % 2) * np.cos(angle)
    return faces, flat, bent


def body(faces, pose0, pose1, **extra) -> dict:
    return {"faces": np.asarray(faces).tolist(), "pose0": np.asarray(pose0).tolist(),
            "pose1": np.asarray(pose1).tolist(), **extra}


@pytest.mark.parametrize("fmt", MEDIA)
def test_strip_is_isometric_in_every_stream_format(client, decode_stream, fmt):
    faces, p0, p1 = strip_poses()
    r = client.post("/v1/meshes/morph", json=body(faces, p0, p1, frames=5, method="polygon", format=fmt))
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].split(";")[0] == MEDIA[fmt]
    header, frames, end = decode_stream(r.content, fmt)
    assert end == {"type": "end", "frames": 5}
    assert header["kind"] == "mesh" and header["count"] == len(p0) and header["frames"] == 5
    assert header["times"] == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert header["method"] == "polygon" and header["faces"] == faces.tolist()
    assert header["diagnostics"]["method"] == "polygon" and header["diagnostics"]["vertices"] == len(p0)
    morph = shapespace.MeshMorph(faces, p0, p1, method="polygon")
    edges = oracles.mesh_edges(faces)
    tol = 1e-5 if fmt == "f32" else 1e-12
    # measured: lengths 1.0e-15 from the two poses' own lengths lerped (2.0e-7 as float32, where the
    # poses' lengths differ by up to 0.31), frames 0 from the core's (1.6e-7 as float32)
    length_tol, frame_tol = (5e-6, 1e-6) if fmt == "f32" else (5e-14, 0.0)
    for t, frame in zip(header["times"], frames):
        np.testing.assert_allclose(oracles.lengths_of(frame, edges), oracles.lerped_lengths(p0, p1, edges, t),
                                   rtol=0, atol=length_tol)
        np.testing.assert_allclose(frame, morph(t), rtol=0, atol=frame_tol)
    np.testing.assert_allclose(frames[0], p0, atol=tol)
    np.testing.assert_allclose(frames[-1], p1, atol=tol * 10)


def test_formats_agree_and_accept_negotiates(client, decode_stream):
    verts, faces = grid_sheet(4, 4)
    folded = fold(verts, 0.5, 1.2)
    request = body(faces, verts, folded, times=[0.0, 0.3, 0.3, 1.0])
    results = []
    for fmt, accept in (("json", None), ("ndjson", "application/x-ndjson"), ("ndjson", "application/jsonl"),
                        ("sse", "text/event-stream"), ("f32", "application/octet-stream"),
                        ("json", "text/html, */*;q=0.8"), ("sse", "application/json;q=0.5, text/event-stream")):
        headers = {"accept": accept} if accept else {}
        r = client.post("/v1/meshes/morph", json=request, headers=headers)
        assert r.status_code == 200, r.text
        assert r.headers["content-type"].split(";")[0] == MEDIA[fmt]
        results.append((fmt, decode_stream(r.content, fmt)))
    reference = shapespace.MeshMorph(faces, verts, folded)(np.array([0.0, 0.3, 0.3, 1.0]))
    for fmt, (header, frames, end) in results:
        assert header["times"] == [0.0, 0.3, 0.3, 1.0] and end["frames"] == 4
        tol = 1e-6 if fmt == "f32" else 0
        np.testing.assert_allclose(frames, reference, atol=tol, rtol=tol)


def test_explicit_format_beats_accept(client, decode_stream):
    faces, p0, p1 = strip_poses(6)
    r = client.post("/v1/meshes/morph", json=body(faces, p0, p1, frames=2, format="ndjson"),
                    headers={"accept": "application/json"})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "application/x-ndjson"
    lines = r.content.split(b"\n")
    assert lines[-1] == b"" and [json.loads(line)["type"] for line in lines[:-1]] == ["header", "frame", "frame", "end"]
    header, frames, end = decode_stream(r.content, "ndjson")  # NDJSON records, not one JSON document
    assert end == {"type": "end", "frames": 2} and header["times"] == [0.0, 1.0]
    np.testing.assert_allclose(frames[0], p0, atol=1e-12)
    np.testing.assert_allclose(frames[-1], p1, atol=1e-12)
    with pytest.raises(json.JSONDecodeError):
        json.loads(r.content)


@pytest.mark.parametrize("fmt", ["glb", "gltf"])
def test_gltf_document_holds_every_frame(client, fmt):
    faces, p0, p1 = strip_poses(8)
    r = client.post("/v1/meshes/morph", json=body(faces, p0, p1, frames=4, fps=24, format=fmt))
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == {"glb": "model/gltf-binary", "gltf": "model/gltf+json"}[fmt]
    assert r.headers["content-disposition"] == f'attachment; filename="mesh-morph.{fmt}"'
    scene = trimesh.load(io.BytesIO(r.content), file_type=fmt, process=False, maintain_order=True, force="mesh")
    np.testing.assert_allclose(scene.vertices, p0, atol=1e-6)
    doc = json.loads(r.content[20:20 + struct.unpack_from("<I", r.content, 12)[0]]) if fmt == "glb" else r.json()
    assert len(doc["meshes"][0]["primitives"][0]["targets"]) == 4
    times = doc["accessors"][doc["animations"][0]["samplers"][0]["input"]]
    assert times["max"] == pytest.approx([4 / 24])  # the closing key: frame 3 held for 1 / fps


def test_weld_and_candidates_reach_the_core(client, decode_stream):
    verts, faces = grid_sheet(3, 3)
    seam = np.concatenate([verts, verts[:2]])
    seam_faces = faces.copy()
    seam_faces[0] = [len(verts), len(verts) + 1, faces[0, 2]]
    folded = fold(seam, 0.5, 0.8)
    for weld, welded in ((False, 0), (True, 2), (1e-6, 2)):
        r = client.post("/v1/meshes/morph", json=body(seam_faces, seam, folded, frames=3, weld=weld,
                                                      method="averaging", candidates=2, format="ndjson"))
        assert r.status_code == 200, r.text
        header, frames, _ = decode_stream(r.content, "ndjson")
        assert header["diagnostics"]["welded_vertices"] == welded
        local = shapespace.MeshMorph(seam_faces, seam, folded, weld=weld, method="averaging", candidates=2)
        np.testing.assert_array_equal(frames, local(np.linspace(0, 1, 3)))


def test_every_core_method_is_accepted(client):
    faces, p0, p1 = strip_poses(8)
    for method in shapespace.methods.METHODS:
        r = client.post("/v1/meshes/morph", json=body(faces, p0, p1, frames=3, method=method))
        assert r.status_code == 200, (method, r.text)
        assert r.headers["content-type"] == "application/json"
        local = shapespace.MeshMorph(faces, p0, p1, method=method)
        doc = r.json()
        assert doc["header"]["method"] == local.method and "error" not in doc
        frames = np.array([f["positions"] for f in doc["frames"]])
        assert frames.shape == (3, len(p0), 3)
        np.testing.assert_array_equal(frames, local(np.linspace(0, 1, 3)))  # that method's frames, not another's
        np.testing.assert_allclose(frames[0], p0, atol=1e-9)
        np.testing.assert_allclose(frames[-1], p1, atol=1e-9)


def test_diagnostics_report_repairs(client):
    verts, faces = grid_sheet(3, 3)
    messy = np.concatenate([faces, faces[:2], [[0, 0, 1]]])
    r = client.post("/v1/meshes/morph", json=body(messy, verts, fold(verts, 0.5, 0.5), frames=2))
    assert r.status_code == 200, r.text
    diagnostics = r.json()["header"]["diagnostics"]
    assert diagnostics["duplicate_faces"] == 2 and diagnostics["degenerate_faces"] == 1


def test_encode_matches_the_core_in_caller_indices(client):
    verts, faces = grid_sheet(3, 2)
    folded = fold(verts, 0.5, 0.9)
    r = client.post("/v1/meshes/encode", json=body(faces, verts, folded))
    assert r.status_code == 200, r.text
    out = r.json()
    morph = shapespace.MeshMorph(faces, verts, folded)
    np.testing.assert_array_equal(out["edges"], morph.space.edges)
    for key, point in (("point0", morph.point0), ("point1", morph.point1)):
        np.testing.assert_allclose(out[key]["edge_lengths"], point.edge_lengths)
        np.testing.assert_allclose(out[key]["normals"], point.normals)
        np.testing.assert_allclose(out[key]["first_vertices"], point.first_vertices)
        np.testing.assert_allclose(out[key]["spherical_normals"], point.spherical_normals)
        np.testing.assert_allclose(out[key]["spherical_directions"], point.spherical_directions)
    lengths = np.linalg.norm(verts[out["edges"]][:, 1] - verts[out["edges"]][:, 0], axis=1)
    np.testing.assert_allclose(out["point0"]["edge_lengths"], lengths)
    assert out["first_edges"] == [[int(morph.space.root_u[0]), int(morph.space.root_w[0])]]
    np.testing.assert_allclose(out["alignment"]["rotation"], morph.alignment.rotation.as_quat())
    assert "method" not in out["diagnostics"] and out["diagnostics"]["faces"] == len(faces)

    only0 = client.post("/v1/meshes/encode", json={"faces": faces.tolist(), "pose0": verts.tolist()}).json()
    assert only0["point1"] is None and only0["alignment"] is None
    assert only0["point0"] == out["point0"]


def test_encode_edges_map_back_through_the_weld(client):
    verts, faces = grid_sheet(2, 2)
    seam = np.concatenate([verts, verts[4:5]])
    seam_faces = np.where(faces == 4, len(verts), faces)
    seam_faces[0] = faces[0]
    out = client.post("/v1/meshes/encode", json={"faces": seam_faces.tolist(), "pose0": seam.tolist(),
                                                 "weld": True}).json()
    assert out["diagnostics"]["welded_vertices"] == 1
    edges = np.asarray(out["edges"])
    assert edges.max() < len(verts)
    lengths = np.linalg.norm(seam[edges[:, 1]] - seam[edges[:, 0]], axis=1)
    np.testing.assert_allclose(out["point0"]["edge_lengths"], lengths)


def test_upload_two_off_files(client, decode_stream):
    a, b = (HAND / "0.off").read_bytes(), (HAND / "10.off").read_bytes()
    r = client.post("/v1/meshes/morph", files={"pose0": ("0.off", a), "pose1": ("10.off", b)},
                    data={"frames": "3", "format": "ndjson"})
    assert r.status_code == 200, r.text
    header, frames, end = decode_stream(r.content, "ndjson")
    v0 = trimesh.load(HAND / "0.off", process=False, maintain_order=True)
    v1 = trimesh.load(HAND / "10.off", process=False, maintain_order=True)
    assert header["count"] == len(v0.vertices) == 1515 and end["frames"] == 3
    local = shapespace.MeshMorph(v0.faces, v0.vertices, v1.vertices, weld=True)
    assert header["diagnostics"] == local.diagnostics
    np.testing.assert_array_equal(frames, local(np.linspace(0, 1, 3)))
    # and against a reader that shares nothing with the service (trimesh is its OFF reader)
    (o0, faces0), (o1, _) = oracles.read_off(a.decode()), oracles.read_off(b.decode())
    np.testing.assert_array_equal(np.asarray(header["faces"]), faces0)
    np.testing.assert_allclose(frames[0], o0, atol=1e-12)
    np.testing.assert_allclose(frames[-1], o1, atol=1e-12)


@pytest.mark.parametrize("ext", ["obj", "ply", "stl", "glb"])
def test_upload_other_formats_and_file_type(client, decode_stream, ext):
    verts, faces = grid_sheet(3, 3)
    folded = fold(verts, 0.5, 0.7)
    blobs = [trimesh.Trimesh(v, faces, process=False).export(file_type=ext) for v in (verts, folded)]
    blobs = [b if isinstance(b, bytes) else b.encode() for b in blobs]
    r = client.post("/v1/meshes/morph", files={"pose0": (f"a.{ext}", blobs[0]), "pose1": (f"b.{ext}", blobs[1])},
                    data={"times": "0, 0.5,1", "format": "ndjson", "weld": "false"})
    assert r.status_code == 200, r.text
    header, frames, _ = decode_stream(r.content, "ndjson")
    assert header["times"] == [0.0, 0.5, 1.0]
    for frame, blob in ((frames[0], blobs[0]), (frames[-1], blobs[1])):
        expected = trimesh.load(io.BytesIO(blob), file_type=ext, process=False, maintain_order=True,
                                force="mesh").vertices
        np.testing.assert_allclose(frame, expected, atol=1e-6)
    if ext != "stl":  # STL has no shared vertices; every other format keeps ours, in order
        np.testing.assert_allclose(frames[0], verts, atol=1e-6)
        np.testing.assert_allclose(frames[-1], folded, atol=1e-6)
    no_names = client.post("/v1/meshes/morph", files={"pose0": ("x", blobs[0]), "pose1": ("y", blobs[1])},
                           data={"times": "[0, 0.5, 1]", "format": "ndjson", "weld": "false", "file_type": ext})
    assert no_names.status_code == 200, no_names.text
    np.testing.assert_array_equal(decode_stream(no_names.content, "ndjson")[1], frames)


def test_upload_glb_morph_target(client, decode_stream):
    verts, faces = grid_sheet(3, 3)
    targets = np.stack([verts, fold(verts, 0.5, 0.4), fold(verts, 0.5, 1.1)])
    glb = mesh_animation(faces, verts, targets)
    for target in ("2", "target2"):
        r = client.post("/v1/meshes/morph", files={"model": ("anim.glb", glb)},
                        data={"frames": "2", "target": target, "format": "ndjson", "align": "false"})
        assert r.status_code == 200, r.text
        _, frames, _ = decode_stream(r.content, "ndjson")
        np.testing.assert_allclose(frames[-1], targets[2], atol=1e-6)
    missing = client.post("/v1/meshes/morph", files={"model": ("anim.glb", glb)}, data={"frames": "2", "target": "7"})
    assert missing.status_code == 422 and "no morph target 7" in missing.json()["detail"]
    glb_out = client.post("/v1/meshes/morph", files={"model": ("anim.glb", glb)},
                          data={"frames": "3", "target": "2", "format": "glb", "align": "false"})
    assert glb_out.status_code == 200, glb_out.text
    assert glb_out.headers["content-type"] == "model/gltf-binary"
    assert glb_out.headers["content-disposition"] == 'attachment; filename="anim-morph.glb"'
    out = oracles.GLTF(glb_out.content)  # read by hand: base POSITION plus one morph target per frame
    primitive = out.doc["meshes"][0]["primitives"][0]
    np.testing.assert_array_equal(out.triangles(primitive, len(verts)), faces)
    np.testing.assert_allclose(out.accessor(primitive["attributes"]["POSITION"]), verts, atol=1e-6)
    assert len(primitive["targets"]) == 3 + 3  # the input's own three targets, then one per frame
    np.testing.assert_allclose(out.morph_target(3 + 0)[2], verts, atol=1e-6)
    np.testing.assert_allclose(out.morph_target(3 + 2)[2], targets[2], atol=1e-6)


def test_upload_mismatched_counts_name_both(client):
    verts, faces = grid_sheet(3, 3)
    small, small_faces = grid_sheet(2, 2)
    a = trimesh.Trimesh(verts, faces, process=False).export(file_type="obj").encode()
    b = trimesh.Trimesh(small, small_faces, process=False).export(file_type="obj").encode()
    r = client.post("/v1/meshes/morph", files={"pose0": ("big.obj", a), "pose1": ("small.obj", b)},
                    data={"frames": "2"})
    assert r.status_code == 422
    detail = r.json()["detail"]
    assert "big.obj" in detail and "small.obj" in detail and "16" in detail and "9" in detail
    other = trimesh.Trimesh(verts, faces[::-1], process=False).export(file_type="obj").encode()
    r = client.post("/v1/meshes/morph", files={"pose0": ("a.obj", a), "pose1": ("b.obj", other)},
                    data={"frames": "2"})
    assert r.status_code == 422 and "different faces" in r.json()["detail"]
    assert r.json()["errors"][0]["index"] == 0


@pytest.mark.parametrize("name, data, status, words", [
    ("a.obj", b"\x00\x01garbage\xff", 422, "pose0"),
    ("a.off", b"OFF\n4 2 0\n0 0 0\n1 0 0\n", 422, "pose0"),
    ("a.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n", 422, "pose0"),
    ("a.stl", b"solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0", 422, "pose0"),
    ("a.glb", b"glTF\x02\x00\x00\x00\xff\xff\x00\x00", 422, "pose0"),
    ("a.xyz", b"0 0 0\n", 415, "'xyz'"),
    ("noext", b"0 0 0\n", 415, "extension"),
])
def test_garbage_truncated_and_unknown_files(client, name, data, status, words):
    good = (HAND / "0.off").read_bytes()
    r = client.post("/v1/meshes/morph", files={"pose0": (name, data), "pose1": ("b.off", good)}, data={"frames": "2"})
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == "application/problem+json"
    problem = r.json()
    assert words in problem["detail"] and problem["errors"][0]["field"] == "pose0"


def test_upload_field_errors(client):
    good = (HAND / "0.off").read_bytes()
    pair = {"pose0": ("a.off", good), "pose1": ("b.off", good)}
    cases = [
        ({"pose0": ("a.off", good)}, {"frames": "2"}, "pose0 and pose1"),
        ({**pair, "model": ("m.glb", b"glTF")}, {"frames": "2"}, "pose0 and pose1"),
        (pair, {"frames": "2", "frame": "3"}, "frame: is not a field"),
        (pair, {"frames": "two"}, "frames"),
        (pair, {"frames": "2", "weld": "maybe"}, "weld"),
        (pair, {"times": "0,nan"}, "times[1]"),
        (pair, {"times": "0,1.5"}, "times[1]"),
        (pair, {"frames": "2", "method": "magic"}, "method"),
        ({"pose0": ("a.off", good), "pose1": ("b.off", good), "extra": ("c.off", good)}, {"frames": "2"}, "extra"),
    ]
    for upload, fields, words in cases:
        r = client.post("/v1/meshes/morph", files=upload, data=fields)
        assert r.status_code == 422, (fields, r.text)
        assert words in r.json()["detail"] or any(words in e["message"] for e in r.json()["errors"]), r.json()
    text_pose = client.post("/v1/meshes/morph", files={"pose1": ("b.off", good)}, data={"pose0": "x", "frames": "2"})
    assert text_pose.status_code == 422 and "must be a file upload" in text_pose.json()["detail"]


def test_external_buffer_gltf_is_refused_clearly(client):
    folder = DATA / "gltf" / "AnimatedMorphCube" / "glTF"
    gltf = next(folder.glob("*.gltf"))
    r = client.post("/v1/meshes/morph", files={"model": (gltf.name, gltf.read_bytes())}, data={"frames": "2"})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "model"
