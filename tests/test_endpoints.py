"""A mesh morph passes through its inputs: at t = 0 and t = 1 it answers pose0 and pose1 as given,
for every method, with welding, alignment, several first edges and the refinement. On these
meshes decoding the ends gives the same poses to rounding (every face a rigid copy of itself);
on large meshes the walks of averaging and exponential can drift from them (`MeshMorph.input_at`)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from shapespace import MeshMorph

from .shapes import DATA, fold, icosphere, load_mesh, strip

HAND = DATA / "meshes" / "hand"


def _decoded(morph: MeshMorph, t: float) -> np.ndarray:
    """The frame at an end decoded as at any other t (what `MeshMorph.input_at` stands for)."""
    return morph.caller_order(morph.alignment.unalign(morph.decoder.decode(t)[None], np.array([t])))[0]


def _bumpy_pair(seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    verts, faces = icosphere(2)
    rng = np.random.default_rng(seed)
    pose0 = verts * (1.0 + 0.1 * rng.random((verts.shape[0], 1)))
    pose1 = Rotation.random(random_state=seed).apply(pose0 * 1.3) + rng.normal(size=3) + 0.05 * rng.random(pose0.shape)
    return faces, pose0, pose1


def _seamed(faces, pose0, pose1):
    """The mesh with every vertex of its first face split off into a copy (a UV seam): the weld
    merges them back."""
    n = pose0.shape[0]
    first = faces[0].copy()
    faces = faces.copy()
    faces[0] = np.arange(n, n + 3)
    return faces, np.vstack([pose0, pose0[first]]), np.vstack([pose1, pose1[first]])


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 2**31), method=st.sampled_from(["lsq", "averaging", "linear"]),
       align=st.booleans(), seam=st.booleans(), first_edges=st.sampled_from([1, 3]), iterations=st.sampled_from([0, 2]))
def test_every_end_is_its_pose_and_decodes_to_it(seed, method, align, seam, first_edges, iterations):
    faces, pose0, pose1 = _bumpy_pair(seed)
    if seam:
        faces, pose0, pose1 = _seamed(faces, pose0, pose1)
    options = {"iterations": iterations} if method == "lsq" else {}
    morph = MeshMorph(faces, pose0, pose1, method=method, align=align, first_edges=first_edges, **options)
    assert morph.diagnostics["welded_vertices"] == (3 if seam else 0)
    scale = float(np.ptp(np.vstack([pose0, pose1]), axis=0).max())
    for t, pose in ((0.0, pose0), (1.0, pose1)):
        np.testing.assert_array_equal(morph(t), pose)
        np.testing.assert_allclose(_decoded(morph, t), pose, rtol=0, atol=1e-9 * scale)
    frames = list(morph.frames(np.array([0.0, 0.5, 1.0])))
    np.testing.assert_array_equal(frames[0], pose0)
    np.testing.assert_array_equal(frames[2], pose1)
    np.testing.assert_array_equal(frames[1], morph(0.5))


@pytest.mark.parametrize("method", ["polygon", "exponential", "averaging", "lsq"])
def test_the_ends_of_a_folded_strip_decode_to_its_poses(method):
    verts = np.array([[i // 2, i % 2, 0.0] for i in range(10)]) * [0.2, 1.0, 1.0]
    faces = strip(10)
    folded = fold(verts, 0.5, 2.5)
    morph = MeshMorph(faces, verts, folded, method=method)
    for t, pose in ((0.0, verts), (1.0, folded)):
        np.testing.assert_array_equal(morph(t), pose)
        np.testing.assert_allclose(_decoded(morph, t), pose, rtol=0, atol=1e-12)


def test_the_ends_of_a_real_scan_decode_to_its_poses():
    """A real pair with its repairs (the hand: duplicate-free, but with what the reader found)."""
    pose0, faces = load_mesh(HAND / "0.off")
    pose1, _ = load_mesh(HAND / "20.off")
    morph = MeshMorph(faces, pose0, pose1)
    scale = float(np.ptp(pose0, axis=0).max())
    for t, pose in ((0.0, pose0), (1.0, pose1)):
        np.testing.assert_array_equal(morph(t), pose)
        np.testing.assert_allclose(_decoded(morph, t), pose, rtol=0, atol=1e-9 * scale)
    inner = morph(np.array([1e-9, 1 - 1e-9]))
    np.testing.assert_allclose(inner[0], pose0, rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(inner[1], pose1, rtol=0, atol=1e-6 * scale)


def test_the_ends_are_copies_the_caller_may_change():
    faces, pose0, pose1 = _bumpy_pair(3)
    morph = MeshMorph(faces, pose0, pose1)
    morph(0.0)[:] = 7.0
    next(morph.frames(np.array([1.0])))[:] = 7.0
    np.testing.assert_array_equal(morph(np.array([0.0, 1.0])), np.stack([pose0, pose1]))
