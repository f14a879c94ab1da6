"""Real, messy assets from ../shared/data morph: skinned glTF characters (UV seams, many
parts, non-manifold edges) and CMU motion capture (zero-length bones)."""

import numpy as np
import pytest

from shapespace.io import bvh, gltf
from shapespace import MeshMorph, SkeletonMorph
from shapespace.metrics import frame_report

from .shapes import DATA


# gain: how many times lower lsq's Q at t = 0.5 must be than linear interpolation's, a factor
# 2.6-3 below the measured ratio (CesiumMan 29.6, Fox 48.3, RiggedSimple 42,100, RiggedFigure 65.7).
@pytest.mark.parametrize("name, times, gain", [("CesiumMan.glb", (0.0, 1.0), 10), ("Fox.glb", (0.0, 0.5), 16),
                                               ("RiggedSimple.glb", (0.0, 1.0), 15_000),
                                               ("RiggedFigure.glb", (0.0, 0.8), 25)])
def test_skinned_characters_morph_after_welding(name, times, gain):
    data = (DATA / "gltf" / name).read_bytes()
    faces, poses = gltf.skin_mesh(data, filename=name, times=times)
    raw = MeshMorph(faces, poses[0], poses[1], weld=False)
    welded = MeshMorph(faces, poses[0], poses[1], weld=True)
    d = welded.diagnostics
    assert d["welded_vertices"] > 0
    assert d["components"] < raw.diagnostics["components"]
    t = np.linspace(0, 1, 5)
    frames = welded(t)
    assert frames.shape == (5,) + poses[0].shape and np.isfinite(frames).all()
    np.testing.assert_allclose(frames[0], poses[0], atol=1e-9 * np.ptp(poses))
    np.testing.assert_allclose(frames[-1], poses[1], atol=1e-9 * np.ptp(poses))
    linear = MeshMorph(faces, poses[0], poses[1], weld=True, method="linear")
    assert welded.method == "lsq"
    q, q_linear = frame_report(welded, 0.5, frames[2])["Q"], frame_report(linear, 0.5, linear(0.5))["Q"]
    assert q * gain < q_linear, (q, q_linear, q_linear / q)


def test_repairs_are_counted_on_a_real_character():
    data = (DATA / "gltf" / "Fox.glb").read_bytes()
    faces, poses = gltf.skin_mesh(data, filename="Fox.glb", times=(0.0, 1.0))
    d = MeshMorph(faces, poses[0], poses[1], weld=True).diagnostics
    assert d["vertices"] == 1728 and d["vertices"] - d["welded_vertices"] == 290
    assert set(d) >= {"duplicate_faces", "degenerate_faces", "nonmanifold_edges", "components", "unplaced_vertices"}


def test_motion_capture_with_zero_length_bones():
    clip = bvh.read_bvh((DATA / "bvh" / "01_01.bvh").read_bytes(), filename="01_01.bvh")
    positions, rotations = bvh.bvh_poses(clip, [0, 1200])
    m = SkeletonMorph(clip.parents, positions[0], positions[1], rotations0=rotations[0], rotations1=rotations[1])
    assert m.diagnostics["zero_length_bones"] >= 10
    t = np.linspace(0, 1, 31)
    frames = m(t)
    assert np.isfinite(frames).all()
    b = m.topology.bones
    got = np.linalg.norm(frames[:, b] - frames[:, clip.parents[b]], axis=-1)
    l0 = np.linalg.norm(positions[0][b] - positions[0][clip.parents[b]], axis=-1)
    l1 = np.linalg.norm(positions[1][b] - positions[1][clip.parents[b]], axis=-1)
    np.testing.assert_allclose(got, (1 - t)[:, None] * l0 + t[:, None] * l1, rtol=1e-9, atol=1e-9)
    o = m.orientations(t)
    assert np.isfinite(o).all()
    np.testing.assert_allclose(np.linalg.norm(o, axis=-1), 1.0, atol=1e-12)


def test_mesh_sequences_share_connectivity_and_morph_to_captured_frames():
    from .shapes import load_mesh

    v1, f = load_mesh(DATA / "meshes/horse-gallop/0001.obj")
    v2, _ = load_mesh(DATA / "meshes/horse-gallop/0002.obj")
    v3, _ = load_mesh(DATA / "meshes/horse-gallop/0003.obj")
    from shapespace.alignment import RigidAlignment

    mean_edge = MeshMorph(f, v1, v3, method="linear").point0.edge_lengths.mean()
    dist = {}
    for method in ("lsq", "averaging", "linear"):
        frame = MeshMorph(f, v1, v3, method=method)(0.5)
        fit = RigidAlignment.fit(v2, frame).apply(frame)
        dist[method] = np.sqrt(np.mean(np.sum((fit - v2) ** 2, axis=1))) / mean_edge
    assert dist["lsq"] < dist["averaging"] < dist["linear"]
