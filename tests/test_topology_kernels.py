"""The compiled topology kernels (unique edges, dual graph, duplicate faces) against the numpy
code they replaced, copied here as the oracle: the same arrays, dtypes and order, on small
random meshes with repeated indices, duplicate faces, non-manifold edges and sparse ids, on a
closed tube, and on a fan around one vertex (one long bucket in each counting sort)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from bench.cases import tube
from shapespace import topology


def oracle_unique_edges(faces):
    m = faces.shape[0]
    half = np.stack([faces[:, [1, 2]], faces[:, [2, 0]], faces[:, [0, 1]]], axis=1).reshape(-1, 2)
    half = np.sort(half, axis=1)
    n = int(half.max()) + 1 if half.size else 1
    keys, inverse = np.unique(half[:, 0] * n + half[:, 1], return_inverse=True)
    edges = np.stack([keys // n, keys % n], axis=1)
    return edges, inverse.reshape(m, 3)


def oracle_repair_faces(faces, poses, rel_area=1e-12):
    key = np.sort(faces, axis=1)
    n = int(key.max()) + 1
    if n < 2_000_000:
        _, first = np.unique((key[:, 0] * n + key[:, 1]) * n + key[:, 2], return_index=True)
    else:
        _, first = np.unique(key, axis=0, return_index=True)
    duplicate = np.ones(faces.shape[0], dtype=bool)
    duplicate[first] = False
    repeated = (key[:, 0] == key[:, 1]) | (key[:, 1] == key[:, 2])
    degenerate = repeated.copy()
    for pose in poses:
        _, area2 = topology.face_normals(faces, pose)
        scale = float(((pose[faces[:, [1, 2, 0]]] - pose[faces]) ** 2).sum()) / max(faces.shape[0] * 3, 1)
        degenerate |= area2 <= rel_area * max(scale, 1e-300)
    return duplicate, degenerate & ~duplicate


def oracle_dual_graph(face_edges, valid, n_edges):
    fids = np.flatnonzero(valid)
    fe = face_edges[fids].ravel()
    ff = np.repeat(fids, 3)
    count = np.bincount(fe, minlength=n_edges)
    order = np.argsort(fe, kind="stable")
    fe_sorted, ff_sorted = fe[order], ff[order]
    two = count[fe_sorted] == 2
    fe2, ff2 = fe_sorted[two], ff_sorted[two]
    arcs = np.stack([ff2[0::2], ff2[1::2]], axis=1)
    keep = arcs[:, 0] != arcs[:, 1]
    return arcs[keep], fe2[0::2][keep], int((count > 2).sum())


@st.composite
def meshes(draw):
    """(faces (m, 3) int64, n): random triangles over n vertices (repeated indices and
    isolated faces among them), copies of some faces with their corners permuted, a fan of
    faces on one edge (non-manifold from three), all in a shuffled order; possibly none."""
    n = draw(st.integers(3, 12))
    index = st.integers(0, n - 1)
    rows = draw(st.lists(st.tuples(index, index, index), max_size=30))
    for i, perm in draw(st.lists(st.tuples(st.integers(0, 29), st.permutations([0, 1, 2])), max_size=6)):
        if rows:
            rows.append(tuple(rows[i % len(rows)][p] for p in perm))
    a, b = draw(index), draw(index)
    rows += [(a, b, draw(index)) for _ in range(draw(st.integers(0, 4)))]
    order = draw(st.permutations(range(len(rows))))
    return np.array([rows[i] for i in order], dtype=np.int64).reshape(-1, 3), n


def fan(n_faces: int, seed: int = 0) -> np.ndarray:
    """Faces (0, i, i + 1) around vertex 0, every seventh also once more with its corners
    reversed, shuffled and each rotated at random: vertex 0 is the smallest id of every face,
    so the kernels' buckets by smallest id hold one long bucket (sorted, not insertion-sorted)."""
    rng = np.random.default_rng(seed)
    i = np.arange(1, n_faces + 1)
    faces = np.stack([np.zeros_like(i), i, i + 1], axis=1)
    faces = np.concatenate([faces, faces[::7, ::-1]])[rng.permutation(n_faces + (n_faces + 6) // 7)]
    shift = rng.integers(0, 3, size=faces.shape[0])
    return np.take_along_axis(faces, (np.arange(3) + shift[:, None]) % 3, axis=1)


def assert_same_edges(faces):
    edges, face_edges = topology.unique_edges(faces)
    ref_edges, ref_face_edges = oracle_unique_edges(faces)
    assert edges.dtype == face_edges.dtype == np.int64
    np.testing.assert_array_equal(edges, ref_edges)
    np.testing.assert_array_equal(face_edges, ref_face_edges)
    assert edges.shape == ref_edges.shape and face_edges.shape == ref_face_edges.shape


def assert_same_graph(faces, valid):
    edges, face_edges = oracle_unique_edges(faces)
    graph = topology.dual_graph(face_edges, valid, edges.shape[0])
    arcs, arc_edges, nonmanifold = oracle_dual_graph(face_edges, valid, edges.shape[0])
    assert graph.arcs.dtype == graph.arc_edges.dtype == np.int64
    np.testing.assert_array_equal(graph.arcs, arcs)
    np.testing.assert_array_equal(graph.arc_edges, arc_edges)
    assert graph.arcs.shape == arcs.shape and graph.arc_edges.shape == arc_edges.shape
    assert type(graph.nonmanifold_edges) is int and graph.nonmanifold_edges == nonmanifold


def assert_same_repair(faces, poses):
    repair = topology.repair_faces(faces, poses)
    duplicate, degenerate = oracle_repair_faces(faces, poses)
    assert repair.duplicate.dtype == repair.degenerate.dtype == np.bool_
    np.testing.assert_array_equal(repair.duplicate, duplicate)
    np.testing.assert_array_equal(repair.degenerate, degenerate)
    return repair


@settings(max_examples=300, deadline=None)
@given(meshes(), st.sampled_from([(1, 0), (1, 5), (1000, 7), (2**20 + 1, 3), (10**8, 2**31 - 10**9)]))
def test_unique_edges_is_the_sorted_pairs_unique(mesh, scale):
    """Dense ids, ids with unused ones below, and ids sparser than the corners (renumbered)."""
    faces, _ = mesh
    step, offset = scale
    assert_same_edges(faces * step + offset)


@settings(max_examples=300, deadline=None)
@given(meshes(), st.data())
def test_dual_graph_is_the_stable_sort_of_face_edges(mesh, data):
    faces, _ = mesh
    valid = np.array(data.draw(st.lists(st.booleans(), min_size=faces.shape[0], max_size=faces.shape[0])), dtype=bool)
    assert_same_graph(faces, valid)
    assert_same_graph(faces, np.ones(faces.shape[0], dtype=bool))


@settings(max_examples=300, deadline=None)
@given(meshes(), st.integers(0, 2**32 - 1))
def test_repair_faces_finds_the_first_of_each_vertex_set(mesh, seed):
    """The oracle needs a face (its n is the largest id + 1); no faces is its own test."""
    faces, n = mesh
    if faces.shape[0] == 0:
        return
    rng = np.random.default_rng(seed)
    pose0 = rng.normal(size=(n, 3))
    pose1 = pose0.copy()
    pose1[rng.integers(0, n)] = pose1[rng.integers(0, n)]  # a zero area in one pose only
    assert_same_repair(faces, (pose0, pose1))
    flat = np.zeros((n, 3))
    assert_same_repair(faces, (flat,))


def test_no_faces():
    faces = np.zeros((0, 3), dtype=np.int64)
    assert_same_edges(faces)
    assert_same_graph(faces, np.zeros(0, dtype=bool))
    repair = topology.repair_faces(faces, (np.zeros((4, 3)),))
    assert repair.duplicate.shape == repair.degenerate.shape == (0,)
    assert repair.duplicate.dtype == repair.degenerate.dtype == np.bool_


def test_a_closed_tube():
    faces, pose0, pose1 = tube(20, 21)
    assert_same_edges(faces)
    repair = topology.repair_faces(faces, (pose0, pose1))
    assert not repair.duplicate.any()
    assert_same_graph(faces, repair.valid)
    edges, face_edges = topology.unique_edges(faces)
    graph = topology.dual_graph(face_edges, repair.valid, edges.shape[0])
    assert graph.nonmanifold_edges == 0 and graph.arcs.shape[0] == 20 * 20 * 3 - 20


def test_two_faces_on_one_vertex_set_share_three_edges():
    """(0, 0, 1) and (1, 1, 0) have one vertex set but not one sorted key: not duplicates."""
    faces = np.array([[0, 1, 2], [2, 1, 0], [0, 0, 1], [1, 0, 0], [2, 3, 1], [1, 1, 0]], dtype=np.int64)
    assert_same_edges(faces)
    assert_same_graph(faces, np.ones(6, dtype=bool))
    assert_same_graph(faces, np.array([True, False, True, True, True, False]))
    assert_same_graph(faces, np.array([True, True, False, False, False, False]))
    repair = assert_same_repair(faces, (np.eye(4, 3),))
    np.testing.assert_array_equal(repair.duplicate, [False, True, False, True, False, False])


def test_a_fan_around_one_vertex():
    faces = fan(100_000)
    assert_same_edges(faces)
    assert_same_graph(faces, np.ones(faces.shape[0], dtype=bool))
    pose = np.random.default_rng(2).normal(size=(100_002, 3))
    assert assert_same_repair(faces, (pose,)).duplicate.sum() == (100_000 + 6) // 7


def test_duplicates_with_two_million_vertex_ids_or_more():
    """The oracle's other path (n >= 2,000,000: packed keys would overflow)."""
    rng = np.random.default_rng(1)
    faces = rng.integers(2_000_000 - 50, 2_000_020, size=(3000, 3))
    faces[::5] = faces[1::5, ::-1]  # the same vertex sets in another order
    pose = np.random.default_rng(3).normal(size=(2_000_020, 3))
    assert assert_same_repair(faces, (pose, pose)).duplicate.any()
    assert_same_edges(faces)
