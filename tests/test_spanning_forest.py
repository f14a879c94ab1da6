"""The spanning forest's compiled depth-first walk (`kernels.tree_preorder`) against scipy's
`depth_first_order` over a virtual node joined to every root, which it replaced: the same
roots, order, parents and component offsets, so the walk and every frame are the same."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components, depth_first_order, minimum_spanning_tree

from bench.cases import tube
from shapespace import topology
from shapespace.topology import SpanningForest


def scipy_forest(n_faces, valid, graph, weights, roots=None) -> SpanningForest:
    """The spanning forest as scipy walked it: a virtual node joined to every root, one
    depth-first order from it."""
    a = graph.arcs
    mat = coo_matrix((weights + 1.0, (a[:, 0], a[:, 1])), shape=(n_faces, n_faces)).tocsr()
    tree = minimum_spanning_tree(mat)
    tree = (tree + tree.T).tocsr()
    n_comp, labels = connected_components(tree, directed=False)
    fids = np.flatnonzero(valid)
    if roots is None:
        first = np.full(n_comp, n_faces, dtype=np.int64)
        np.minimum.at(first, labels[fids], fids)
        roots = first[np.unique(labels[fids])]
    roots = np.asarray(roots, dtype=np.int64)
    tree = tree.tocoo()
    virtual = n_faces
    rows = np.concatenate([tree.row, np.full(roots.size, virtual), roots])
    cols = np.concatenate([tree.col, roots, np.full(roots.size, virtual)])
    vals = np.concatenate([tree.data, np.ones(2 * roots.size)])
    full = coo_matrix((vals, (rows, cols)), shape=(n_faces + 1,) * 2).tocsr()
    nodes, pred = depth_first_order(full, virtual, directed=False, return_predecessors=True)
    order = nodes[1:].astype(np.int64)
    parent = np.full(n_faces, -1, dtype=np.int64)
    parent[order] = pred[order]
    parent[parent == virtual] = -1
    is_root = np.zeros(n_faces + 1, dtype=bool)
    is_root[roots] = True
    starts = np.flatnonzero(is_root[order])
    return SpanningForest(order[starts], order, parent, np.append(starts, order.size).astype(np.int64))


def assert_same_forest(got: SpanningForest, want: SpanningForest) -> None:
    for name in ("roots", "order", "parent", "comp_start"):
        np.testing.assert_array_equal(getattr(got, name), getattr(want, name), err_msg=name)
        assert getattr(got, name).dtype == np.int64, name


def mesh_graph(faces: np.ndarray, n: int, seed: int):
    """Valid mask, dual graph and tie-heavy weights of a mesh with random poses."""
    rng = np.random.default_rng(seed)
    poses = (rng.normal(size=(n, 3)), rng.normal(size=(n, 3)))
    valid = topology.repair_faces(faces, poses).valid
    edges, face_edges = topology.unique_edges(faces)
    graph = topology.dual_graph(face_edges, valid, edges.shape[0])
    weights = rng.choice([0.0, 0.25, 0.5, 1.0], size=graph.arcs.shape[0])  # many equal weights
    return valid, graph, weights


@settings(max_examples=40, deadline=None)
@given(st.integers(3, 40), st.integers(1, 80), st.integers(0, 2**32 - 1), st.booleans())
def test_the_compiled_walk_is_scipys_on_random_meshes(n, m, seed, chosen_roots):
    """Random triangle soups: duplicate faces, repeated indices, non-manifold edges, several
    components, isolated faces; default roots, or one chosen face per component."""
    rng = np.random.default_rng(seed)
    faces = rng.integers(0, n, size=(m, 3))
    valid, graph, weights = mesh_graph(faces, n, seed)
    want = scipy_forest(m, valid, graph, weights)
    roots = None
    if chosen_roots:
        roots = np.array([want.order[rng.integers(a, b)] for a, b in zip(want.comp_start[:-1], want.comp_start[1:])],
                         dtype=np.int64)
        want = scipy_forest(m, valid, graph, weights, roots)
    assert_same_forest(topology.spanning_forest(m, valid, graph, weights, roots), want)


def test_the_compiled_walk_is_scipys_on_a_closed_tube_with_ties_and_its_farthest_roots():
    faces, pose0, pose1 = tube(40, 41)
    valid, graph, weights = mesh_graph(faces, pose0.shape[0], 5)
    want = scipy_forest(faces.shape[0], valid, graph, weights)
    assert_same_forest(topology.spanning_forest(faces.shape[0], valid, graph, weights), want)
    rng = np.random.default_rng(1)
    roots = rng.integers(0, faces.shape[0], size=1)
    assert_same_forest(topology.spanning_forest(faces.shape[0], valid, graph, weights, roots),
                       scipy_forest(faces.shape[0], valid, graph, weights, roots))


def test_a_mesh_of_only_invalid_faces_has_an_empty_forest():
    faces = np.array([[0, 0, 1], [1, 1, 2]])
    valid, graph, weights = mesh_graph(faces, 3, 0)
    forest = topology.spanning_forest(2, valid, graph, weights)
    assert forest.order.size == 0 and forest.roots.size == 0 and forest.comp_start.tolist() == [0]
    assert_same_forest(forest, scipy_forest(2, valid, graph, weights))


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 30), st.integers(0, 90), st.integers(0, 2**32 - 1))
def test_the_compiled_minimum_spanning_forest_is_scipys_on_any_graph(n, a, seed):
    """Arcs in both directions, repeated pairs (their weights summed, as scipy's CSR does),
    self-loops and many equal weights: the same forest as scipy's minimum_spanning_tree."""
    from shapespace import kernels

    rng = np.random.default_rng(seed)
    rows, cols = rng.integers(0, n, size=(2, a))
    weights = rng.choice([1.0, 1.25, 1.5, 2.0], size=a)
    entries = kernels.arc_entries(rows.astype(np.int64), cols.astype(np.int64), n)
    indptr, indices = kernels.entry_forest(*entries, weights, n)
    tree = minimum_spanning_tree(coo_matrix((weights, (rows, cols)), shape=(n, n)).tocsr())
    want = (tree + tree.T).tocsr()
    want.sort_indices()
    np.testing.assert_array_equal(indptr, want.indptr)
    np.testing.assert_array_equal(indices, want.indices)


def test_the_stable_radix_order_is_numpys_stable_argsort():
    from shapespace import kernels

    rng = np.random.default_rng(3)
    for values in (rng.random(1000) * 5, np.repeat(rng.random(50), 20), np.ones(300), np.zeros(0),
                   np.array([0.0, 5e-324, 1e300, 1.0, 0.0])):
        np.testing.assert_array_equal(kernels._stable_order(values), np.argsort(values, kind="stable"))
    hashes = rng.integers(0, 2**63, size=2000, dtype=np.uint64) * np.uint64(2) + rng.integers(0, 2, size=2000,
                                                                                                dtype=np.uint64)
    hashes[::7] = hashes[3]  # repeated keys keep their order
    np.testing.assert_array_equal(kernels.stable_order(hashes), np.argsort(hashes, kind="stable"))


def test_the_merge_order_for_long_runs_is_numpys_stable_argsort():
    from shapespace import kernels

    rng = np.random.default_rng(11)
    for values in (rng.integers(0, 5, size=997), rng.integers(0, 2**62, size=64), np.zeros(0, dtype=np.int64),
                   np.arange(40)[::-1].copy(), np.full(33, 7)):
        np.testing.assert_array_equal(kernels._stable_argsort(values.astype(np.int64)),
                                      np.argsort(values, kind="stable"))
