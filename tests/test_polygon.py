"""Theorem 1: triangulated 3D polygons morph with exactly interpolated edge lengths."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from shapespace import MeshMorph, TopologyError
from shapespace.metrics import edge_lengths

from .shapes import fan, glued_polygon, grid_sheet, strip, well_shaped

KINDS = {"strip": lambda n, rng: strip(n), "fan": lambda n, rng: fan(n), "glued": glued_polygon}


def polygon_case(kind, n, seed):
    rng = np.random.default_rng(seed)
    faces = KINDS[kind](n, rng)
    pose0 = rng.normal(size=(n, 3))
    pose1 = rng.normal(size=(n, 3)) * 1.5 + 2.0
    return faces, pose0, pose1


@settings(max_examples=80, deadline=None)
@given(kind=st.sampled_from(sorted(KINDS)), n=st.integers(3, 80), seed=st.integers(0, 2**31), align=st.booleans())
def test_theorem1_every_edge_length_interpolates_exactly(kind, n, seed, align):
    faces, pose0, pose1 = polygon_case(kind, n, seed)
    assume(well_shaped(faces, pose0) and well_shaped(faces, pose1))
    m = MeshMorph(faces, pose0, pose1, align=align)
    assert m.method == "polygon"
    t = np.linspace(0, 1, 9)
    frames = m(t)
    edges = m.space.edges
    for tk, frame in zip(t, frames):
        np.testing.assert_allclose(edge_lengths(frame, edges), m.target_lengths(tk), rtol=1e-9)
    np.testing.assert_allclose(frames[0], pose0, atol=1e-9)
    np.testing.assert_allclose(frames[-1], pose1, atol=1e-9)


@settings(max_examples=30, deadline=None)
@given(kind=st.sampled_from(sorted(KINDS)), n=st.integers(3, 40), seed=st.integers(0, 2**31))
def test_polygon_frames_continuous_in_t(kind, n, seed):
    faces, pose0, pose1 = polygon_case(kind, n, seed)
    assume(well_shaped(faces, pose0, 0.1) and well_shaped(faces, pose1, 0.1))
    m = MeshMorph(faces, pose0, pose1)
    t = np.random.default_rng(seed).uniform(0, 1 - 1e-6, size=6)
    assert np.abs(m(t + 1e-8) - m(t)).max() < 1e-3


def test_each_face_keeps_its_orientation():
    """A placed face's normal is its target normal projected perpendicular to the shared
    edge: never flipped, and equal to the target at the endpoints."""
    from shapespace.topology import face_normals

    faces, pose0, pose1 = polygon_case("glued", 30, 7)
    m = MeshMorph(faces, pose0, pose1, align=False)
    for t in np.linspace(0, 1, 11):
        normals, _ = face_normals(m.faces, m(t))
        assert (np.einsum("ij,ij->i", normals, m.target_normals(t)) > 0).all()
    np.testing.assert_allclose(face_normals(m.faces, m(1.0))[0], m.target_normals(1.0), atol=1e-9)


def test_isometric_fold_of_a_strip_is_isometric():
    verts, _ = grid_sheet(10, 1)
    faces = strip(verts.shape[0])
    order = np.lexsort((verts[:, 1], verts[:, 0]))
    verts = verts[order]
    angle = np.linspace(0, 2.5, verts.shape[0] // 2).repeat(2)
    folded = verts.copy()
    folded[:, 0] = np.cumsum(np.r_[0, np.diff(verts[:, 0])] * np.cos(angle))
    folded[:, 2] = np.cumsum(np.r_[0, np.diff(verts[:, 0])] * np.sin(angle))
    m0 = MeshMorph(faces, verts, folded)
    l0 = edge_lengths(verts, m0.space.edges)
    np.testing.assert_allclose(edge_lengths(folded, m0.space.edges), l0, rtol=1e-12)
    assert m0.method == "polygon"
    for frame in m0(np.linspace(0, 1, 7)):
        np.testing.assert_allclose(edge_lengths(frame, m0.space.edges), l0, rtol=1e-9)


def test_outer_planarity_detection():
    from shapespace.mesh import MeshSpace

    verts, faces = grid_sheet(3, 3)  # interior vertices: not a polygon
    assert not MeshSpace(faces, (verts,)).is_polygon
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(12, 3))
    for f in (strip(12), fan(12), glued_polygon(12, rng)):
        assert MeshSpace(f, (pts,)).is_polygon
    two = np.concatenate([strip(6), strip(6) + 6])  # two polygons: not one
    assert not MeshSpace(two, (rng.normal(size=(12, 3)),)).is_polygon


def test_polygon_method_refused_on_a_closed_mesh():
    from .shapes import icosphere

    v, f = icosphere(1)
    with pytest.raises(TopologyError, match=r"method 'polygon' needs a triangulated polygon .*use 'averaging' or 'auto'") as info:
        MeshMorph(f, v, v, method="polygon")
    assert info.value.field == "method" and info.value.index is None
