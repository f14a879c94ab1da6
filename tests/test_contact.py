"""Self-intersections (`shapespace.contact`) against a brute force written here: every pair of
faces that shares no vertex, each edge of one tested against the other by the segment-triangle
test of Möller and Trumbore, on small random and folded meshes; and hand cases."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from shapespace.contact import intersecting_pairs, new_pairs

from .shapes import fold, grid_sheet


def segment_crosses_triangle(p, q, a, b, c) -> bool:
    """Möller-Trumbore: the closed segment p-q meets the triangle a, b, c (not parallel to it)."""
    d, e1, e2 = q - p, b - a, c - a
    h = np.cross(d, e2)
    det = e1 @ h
    if abs(det) < 1e-14:
        return False
    s = p - a
    u = (s @ h) / det
    k = np.cross(s, e1)
    v = (d @ k) / det
    t = (e2 @ k) / det
    return 0.0 <= u <= 1.0 and 0.0 <= v and u + v <= 1.0 and 0.0 <= t <= 1.0


def brute_force(faces: np.ndarray, vertices: np.ndarray) -> set[tuple[int, int]]:
    found = set()
    for f, g in itertools.combinations(range(len(faces)), 2):
        if set(faces[f]) & set(faces[g]):
            continue
        for one, other in ((f, g), (g, f)):
            a, b, c = vertices[faces[other]]
            if any(segment_crosses_triangle(vertices[faces[one][i]], vertices[faces[one][(i + 1) % 3]], a, b, c)
                   for i in range(3)):
                found.add((f, g))
    return found


def brute_force_vectorised(faces: np.ndarray, vertices: np.ndarray) -> set[tuple[int, int]]:
    """`brute_force` over every face pair at once: the same segment-triangle test in numpy."""
    faces = np.asarray(faces)
    f, g = np.triu_indices(len(faces), 1)
    apart = ~(faces[f][:, :, None] == faces[g][:, None, :]).any(axis=(1, 2))
    f, g = f[apart], g[apart]
    hit = np.zeros(len(f), dtype=bool)
    for one, other in ((f, g), (g, f)):
        a, b, c = (vertices[faces[other][:, k]] for k in range(3))
        for i in range(3):
            p, q = vertices[faces[one][:, i]], vertices[faces[one][:, (i + 1) % 3]]
            d, e1, e2 = q - p, b - a, c - a
            h = np.cross(d, e2)
            det = np.einsum("ij,ij->i", e1, h)
            ok = np.abs(det) >= 1e-14
            safe = np.where(ok, det, 1.0)
            s_ = p - a
            u = np.einsum("ij,ij->i", s_, h) / safe
            k = np.cross(s_, e1)
            v = np.einsum("ij,ij->i", d, k) / safe
            t = np.einsum("ij,ij->i", e2, k) / safe
            hit |= ok & (u >= 0) & (u <= 1) & (v >= 0) & (u + v <= 1) & (t >= 0) & (t <= 1)
    return {(int(x), int(y)) for x, y in zip(f[hit], g[hit])}


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(2, 14))
def test_the_vectorised_brute_force_is_the_brute_force(seed, m):
    rng = np.random.default_rng(seed)
    vertices = rng.normal(size=(3 * m, 3))
    faces = rng.permutation(3 * m).reshape(m, 3)
    verts, sheet = grid_sheet(4, 3)
    folded = fold(verts, 0.5, 3.3) + rng.normal(scale=0.05, size=verts.shape)
    assert brute_force_vectorised(faces, vertices) == brute_force(faces, vertices)
    assert brute_force_vectorised(sheet, folded) == brute_force(sheet, folded)


def test_two_triangles_through_each_other_and_apart():
    faces = np.array([[0, 1, 2], [3, 4, 5]])
    crossing = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0.5, 0.5, -1], [0.5, 0.5, 1], [3, 3, 0.2]], dtype=float)
    assert intersecting_pairs(faces, crossing).tolist() == [[0, 1]]
    apart = crossing + np.array([[0, 0, 0]] * 3 + [[5, 0, 0]] * 3)
    assert intersecting_pairs(faces, apart).tolist() == []


def test_faces_that_share_a_vertex_or_an_edge_are_not_intersecting():
    verts, faces = grid_sheet(4, 4)
    folded = fold(verts, 0.5, 3.1)  # folded flat onto itself along a line: every face meets its neighbours
    assert not {(int(f), int(g)) for f, g in intersecting_pairs(faces, folded)} & {
        (f, g) for f, g in itertools.combinations(range(len(faces)), 2) if set(faces[f]) & set(faces[g])}


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(2, 14))
def test_random_triangle_soups_agree_with_the_brute_force(seed, m):
    rng = np.random.default_rng(seed)
    vertices = rng.normal(size=(3 * m, 3))
    faces = rng.permutation(3 * m).reshape(m, 3)
    assert {tuple(p) for p in intersecting_pairs(faces, vertices).tolist()} == brute_force(faces, vertices)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), angle=st.floats(2.0, 3.3))
def test_folded_and_shaken_sheets_agree_with_the_brute_force(seed, angle):
    verts, faces = grid_sheet(5, 5)
    rng = np.random.default_rng(seed)
    shaken = fold(verts, 0.5, angle) + rng.normal(scale=0.05, size=verts.shape)
    assert {tuple(p) for p in intersecting_pairs(faces, shaken).tolist()} == brute_force(faces, shaken)


def test_new_pairs_are_those_neither_end_has():
    pairs = np.array([[0, 5], [1, 7], [2, 3]])
    assert new_pairs(pairs, np.array([[0, 5]]), np.array([[2, 3], [4, 6]])).tolist() == [[1, 7]]
    assert new_pairs(np.zeros((0, 2), dtype=np.int64), pairs).shape == (0, 2)



def predicate_brute_force(faces: np.ndarray, vertices: np.ndarray) -> set[tuple[int, int]]:
    """Every pair of faces sharing no vertex, each edge of one put to ipctk's predicate against
    the other (a face with no plane, corners on one line, is crossed by no edge): no broad phase,
    no filter."""
    import ipctk

    found = set()
    for f, g in itertools.combinations(range(len(faces)), 2):
        if set(faces[f]) & set(faces[g]):
            continue
        for one, other in ((f, g), (g, f)):
            p, q, r = vertices[faces[other]]
            if not np.cross(q - p, r - p).any():
                continue
            for i in range(3):
                a, b = sorted((faces[one][i], faces[one][(i + 1) % 3]))
                if ipctk.is_edge_intersecting_triangle(vertices[a], vertices[b], p, q, r):
                    found.add((f, g))
    return found


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(2, 10), power=st.sampled_from([-30, 0, 30]))
def test_degenerate_soups_lose_no_pair_to_the_broad_phase_or_the_sign_filter(seed, m, power):
    """Distinct corners on a small integer grid, scaled by a power of two (exactly): edges through
    other faces' corners and edges, in their planes, faces with no plane, boxes that only touch,
    where rounding decides; the candidates the LBVH and the sign filter drop must be none that
    the exact predicate keeps."""
    rng = np.random.default_rng(seed)
    grid = rng.integers(-3, 4, size=(3 * m, 3))
    assume(len(np.unique(grid, axis=0)) == 3 * m)
    vertices = grid.astype(float) * 2.0**power
    faces = rng.permutation(3 * m).reshape(m, 3)
    assert {tuple(p) for p in intersecting_pairs(faces, vertices).tolist()} == predicate_brute_force(faces, vertices)


def test_a_frame_too_tangled_to_check_is_refused_before_the_broad_phase_holds_it():
    """A surface collapsed to a blob (linear interpolation half way through a half turn does this)
    has every edge's box over every face: the guard estimates that from a few edges and refuses,
    naming the option, instead of letting ipctk hand over millions of candidates."""
    from shapespace.contact import CANDIDATE_LIMIT, SelfIntersections, _estimated_overlaps
    from shapespace.errors import LimitExceededError
    from tests.shapes import icosphere

    verts, faces = icosphere(5)  # 10,242 vertices, 20,480 faces
    blob = np.random.default_rng(1).normal(scale=1e-6, size=verts.shape)
    check = SelfIntersections(faces)
    assert _estimated_overlaps(check.edges, faces, blob) > CANDIDATE_LIMIT
    with pytest.raises(LimitExceededError) as refused:
        check(blob)
    assert refused.value.field == "intersections" and "too tangled" in str(refused.value)
    # the sphere itself: a few neighbours' boxes each, far below the limit, and no pair
    assert _estimated_overlaps(check.edges, faces, verts) < 0.01 * CANDIDATE_LIMIT
    assert check(verts).shape == (0, 2)


def test_the_estimate_follows_the_broad_phase_on_a_folded_sheet():
    """Against ipctk's own count of the candidates that share no vertex, on a sheet folded onto
    itself (many overlaps, all of them real): within a factor of two."""
    import ipctk

    from shapespace.contact import SelfIntersections, _estimated_overlaps

    verts, faces = grid_sheet(40, 40)
    folded = fold(verts, 0.5, 3.14)
    check = SelfIntersections(faces)
    broad = ipctk.LBVH()
    broad.build(np.asfortranarray(folded), check._edges32, check._faces32)
    found = [(c.edge_id, c.face_id) for c in broad.detect_edge_face_candidates()]
    apart = sum(1 for e, g in found if not set(check.edges[e]) & set(faces[g]))
    estimate = _estimated_overlaps(check.edges, faces, folded)
    assert apart / 2 <= estimate <= 2 * apart, (estimate, apart)
