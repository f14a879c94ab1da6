"""No pops: a morph is continuous in t, also where a face turns by up to a half turn.

The property: over 41 frames the largest step between consecutive frames (the largest
vertex displacement) is at most 3 times the median step. The seed's Figure 6 (a ribbon along
y = sin x morphed to y = -sin x, every edge length exact) is reproduced: with alignment every
face normal of the aligned target is antipodal to its start, which no normal SLERP can turn
consistently; turned with their faces about the shared edges, half way the ribbon lies flat.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.distance import pdist
from scipy.spatial.transform import Rotation

from shapespace import MeshMorph

from . import oracles
from .shapes import DATA, fold, grid_sheet, load_mesh, strip

TIMES = np.linspace(0.0, 1.0, 41)


def step_ratio(frames: np.ndarray) -> float:
    """Largest over median of the largest vertex displacement between consecutive frames (T, n, 3)."""
    steps = np.linalg.norm(np.diff(frames, axis=0), axis=-1).max(axis=1)
    return float(steps.max() / np.median(steps))


def ribbon(n: int = 60, sign: float = 1.0, width: float = 0.3) -> tuple[np.ndarray, np.ndarray]:
    """Figure 6: the curve y = sign sin x, x in [0, 2 pi], sampled at n points and given a
    thickness `width` along z, as a triangle strip: (faces (2n - 2, 3), vertices (2n, 3))."""
    x = np.linspace(0.0, 2.0 * np.pi, n)
    bottom = np.stack([x, sign * np.sin(x), np.zeros(n)], axis=1)
    verts = np.empty((2 * n, 3))
    verts[0::2], verts[1::2] = bottom, bottom + [0.0, 0.0, width]
    return strip(2 * n), verts


@pytest.mark.parametrize("align", [True, False])
@pytest.mark.parametrize("method", ["polygon", "lsq", "averaging"])
def test_figure6_ribbon_is_continuous(method, align):
    faces, p0 = ribbon()
    _, p1 = ribbon(sign=-1.0)
    m = MeshMorph(faces, p0, p1, method=method, align=align)
    frames = m(TIMES)
    assert step_ratio(frames) <= 3.0
    np.testing.assert_allclose(frames[[0, -1]], [p0, p1], atol=1e-9)


@pytest.mark.parametrize("align", [True, False])
def test_figure6_polygon_keeps_every_edge_length_and_lies_flat_half_way(align):
    faces, p0 = ribbon()
    _, p1 = ribbon(sign=-1.0)
    m = MeshMorph(faces, p0, p1, align=align)
    assert m.method == "polygon"
    frames = m(TIMES)
    scale = float(m.point0.edge_lengths.max())
    edges = oracles.mesh_edges(faces)
    for t, frame in zip(TIMES, frames):
        # each edge's lengths in the two mirrored poses, lerped (equal here): 1.9e-15 off measured
        np.testing.assert_allclose(oracles.lengths_of(frame, edges), oracles.lerped_lengths(p0, p1, edges, t),
                                   rtol=0, atol=1e-13)
    if align:
        # the aligned target is the start turned inside out: half way every hinge is flat
        mid = frames[20] - frames[20].mean(axis=0)
        assert np.linalg.svd(mid, compute_uv=False)[-1] < 1e-9 * scale


def fold_sheet(angle: float, hinge: float):
    verts, faces = grid_sheet(8, 6)
    return faces, verts, fold(verts, hinge, angle)


def twisted_strip(angle: float, n: int = 30) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A flat strip along x (a triangulated polygon) and the same strip twisted about its
    centre line by `angle` from one end to the other: (faces, pose0, pose1)."""
    x = np.repeat(np.linspace(0.0, 3.0, n), 2)
    y = np.tile([-0.2, 0.2], n)
    flat = np.stack([x, y, np.zeros_like(x)], axis=1)
    a = angle * x / 3.0
    twisted = np.stack([x, y * np.cos(a), y * np.sin(a)], axis=1)
    return strip(2 * n), flat, twisted


def twisted_tube(angle: float, around: int = 12, along: int = 24) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed tube along z whose far half twists about its axis by up to `angle` and bends
    (a tail): (faces, pose0, pose1)."""
    th = np.linspace(0.0, 2.0 * np.pi, around, endpoint=False)
    z = np.linspace(0.0, 2.0, along)
    tt, zz = np.meshgrid(th, z, indexing="ij")
    pose0 = np.stack([0.15 * np.cos(tt).ravel(), 0.15 * np.sin(tt).ravel(), zz.ravel()], axis=1)
    share = np.clip(zz - 1.0, 0.0, 1.0).ravel()
    spin = tt.ravel() + angle * share
    pose1 = np.stack([0.15 * np.cos(spin), 0.15 * np.sin(spin), zz.ravel()], axis=1)
    bend = Rotation.from_rotvec(np.outer(0.8 * share, [1.0, 0.0, 0.0]))
    pose1 = bend.apply(pose1 - [0.0, 0.0, 1.0]) + [0.0, 0.0, 1.0]
    idx = np.arange(around * along).reshape(around, along)
    nxt = np.roll(idx, -1, axis=0)
    a, b, c, d = idx[:, :-1].ravel(), nxt[:, :-1].ravel(), nxt[:, 1:].ravel(), idx[:, 1:].ravel()
    return np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]), pose0, pose1


@settings(max_examples=30, deadline=None)
@given(angle=st.floats(0.1, np.pi), hinge=st.floats(0.3, 0.7), method=st.sampled_from(["lsq", "averaging"]),
       align=st.booleans())
def test_folds_up_to_a_half_turn_are_continuous(angle, hinge, method, align):
    faces, p0, p1 = fold_sheet(angle, hinge)
    frames = MeshMorph(faces, p0, p1, method=method, align=align)(TIMES)
    assert step_ratio(frames) <= 3.0


@settings(max_examples=30, deadline=None)
@given(angle=st.floats(0.1, np.pi), method=st.sampled_from(["auto", "lsq", "averaging"]), align=st.booleans())
def test_twists_up_to_a_half_turn_are_continuous(angle, method, align):
    faces, p0, p1 = twisted_strip(angle)
    m = MeshMorph(faces, p0, p1, method=method, align=align)
    assert step_ratio(m(TIMES)) <= 3.0


@settings(max_examples=15, deadline=None)
@given(angle=st.floats(0.1, np.pi), align=st.booleans())
def test_twisting_tails_are_continuous(angle, align):
    faces, p0, p1 = twisted_tube(angle)
    assert step_ratio(MeshMorph(faces, p0, p1, align=align)(TIMES)) <= 3.0


def test_a_fold_by_exactly_a_half_turn_is_a_fold():
    """Every hinge arc of a sheet folded flat onto itself is ambiguous; all turn the same way,
    so the polygon-like strip of faces crossing the hinge stays one rigid fold."""
    faces, p0, p1 = fold_sheet(np.pi, 0.5)
    m = MeshMorph(faces, p0, p1, align=False)
    frame = m(0.5)
    edges = oracles.mesh_edges(faces)
    # measured 2.7e-15 from the poses' own lengths, and 6.7e-15 from the distances between every two
    # vertices of the sheet folded by a quarter turn (0.29 from the flat sheet's)
    np.testing.assert_allclose(oracles.lengths_of(frame, edges), oracles.lerped_lengths(p0, p1, edges, 0.5),
                               rtol=0, atol=1e-13)
    np.testing.assert_allclose(pdist(frame), pdist(fold(p0, 0.5, np.pi / 2)), rtol=0, atol=2e-13)


REAL = [("horse-gallop/0001.obj", "horse-gallop/0006.obj"), ("cactus/cactus0.ply", "cactus/cactus10.ply"),
        ("hand/0.off", "hand/20.off"), ("hand/0.off", "hand/10.off")]


@pytest.mark.parametrize("pair", REAL, ids=[f"{a}->{b}" for a, b in REAL])
def test_real_pairs_are_continuous(pair):
    v0, faces = load_mesh(DATA / "meshes" / pair[0])
    v1, _ = load_mesh(DATA / "meshes" / pair[1])
    assert step_ratio(MeshMorph(faces, v0, v1)(TIMES)) <= 3.0
