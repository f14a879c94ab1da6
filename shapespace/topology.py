"""Mesh connectivity as arrays: edges, dual graph, repairs, spanning forest, outer-planarity.

Conventions (libigl's): a face (i, j, k) has its edges numbered by the opposite corner,
column 0 = edge (j, k), column 1 = edge (k, i), column 2 = edge (i, j). Everything here
depends on the faces (and, for the spanning tree weights, on the two poses) but never on t.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components, minimum_spanning_tree

from . import kernels


def face_normals(faces: np.ndarray, vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(unit normals (m, 3), doubled areas (m,)) by the right-hand rule over each face's order."""
    return kernels.face_normals(np.ascontiguousarray(faces, dtype=np.int64),
                                np.ascontiguousarray(vertices, dtype=np.float64))


def edge_lengths(edges: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Lengths (E,) of (E, 2) edges in (n, 3) vertices."""
    return kernels.edge_lengths(np.ascontiguousarray(edges, dtype=np.int64),
                                np.ascontiguousarray(vertices, dtype=np.float64))


def unique_edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(edges (E, 2) sorted pairs, face_edges (m, 3) edge id opposite each corner)."""
    m = faces.shape[0]
    half = np.stack([faces[:, [1, 2]], faces[:, [2, 0]], faces[:, [0, 1]]], axis=1).reshape(-1, 2)
    half = np.sort(half, axis=1)
    n = int(half.max()) + 1 if half.size else 1
    keys, inverse = np.unique(half[:, 0] * n + half[:, 1], return_inverse=True)
    edges = np.stack([keys // n, keys % n], axis=1)
    return edges, inverse.reshape(m, 3)


@dataclass(frozen=True)
class Repair:
    """What `repair_faces` left out of the dual graph, as masks over the caller's faces.

    duplicate : (m,) bool, same vertex set as an earlier face (dropped)
    degenerate : (m,) bool, a repeated index or zero area in either pose (kept for Q, no normal)
    """

    duplicate: np.ndarray
    degenerate: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        return ~(self.duplicate | self.degenerate)


def repair_faces(faces: np.ndarray, poses: tuple[np.ndarray, ...], rel_area: float = 1e-12, *,
                 areas: tuple[np.ndarray, ...] | None = None) -> Repair:
    """Find duplicate faces and degenerate ones (repeated index, zero area in any pose); `areas`:
    the faces' doubled areas (m,) per pose (`face_normals`), when the caller has them."""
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
    for k, pose in enumerate(poses):
        area2 = face_normals(faces, pose)[1] if areas is None else areas[k]
        scale = kernels.edge_square_sum(np.ascontiguousarray(faces, dtype=np.int64),
                                        np.ascontiguousarray(pose, dtype=np.float64)) / max(faces.shape[0] * 3, 1)
        degenerate |= area2 <= rel_area * max(scale, 1e-300)
    return Repair(duplicate, degenerate & ~duplicate)


@dataclass(frozen=True)
class DualGraph:
    """Arcs between valid faces that share a manifold edge (an edge of exactly two valid faces).

    arcs : (a, 2) int64 face pairs; arc_edges : (a,) the shared edge ids
    nonmanifold_edges : number of edges held by more than two valid faces (cut)
    """

    arcs: np.ndarray
    arc_edges: np.ndarray
    nonmanifold_edges: int


def dual_graph(face_edges: np.ndarray, valid: np.ndarray, n_edges: int) -> DualGraph:
    """Dual graph over manifold edges only; non-manifold edges cut the graph."""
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
    return DualGraph(arcs[keep], fe2[0::2][keep], int((count > 2).sum()))


def dihedral_change(arcs: np.ndarray, normals0: np.ndarray, normals1: np.ndarray) -> np.ndarray:
    """|angle(n_f, n_g) in pose0 - the same in pose1| per arc; invariant to each face's winding."""
    arcs = np.ascontiguousarray(arcs, dtype=np.int64)
    return np.abs(kernels.arc_angles(arcs, normals0) - kernels.arc_angles(arcs, normals1))


@dataclass(frozen=True)
class SpanningForest:
    """A spanning tree of each dual component, as depth-first arc lists.

    roots : (C,) root face of each component (its lowest-numbered face, or a chosen one)
    order : (F_valid,) faces in depth-first preorder, components one after another
    parent : (m,) parent face in the tree, -1 at roots and for faces outside the graph
    comp_start : (C + 1,) offsets of each component in `order`
    """

    roots: np.ndarray
    order: np.ndarray
    parent: np.ndarray
    comp_start: np.ndarray


def spanning_forest(n_faces: int, valid: np.ndarray, graph: DualGraph, weights: np.ndarray,
                    roots: np.ndarray | None = None) -> SpanningForest:
    """Minimum spanning forest of the dual graph, walked depth-first from each component's root.

    scipy drops zero-weight entries, so every weight is shifted by 1 (all spanning trees of a
    component have the same arc count, so the minimum is unchanged). The components are walked
    in the order of their roots (`kernels.tree_preorder`, scipy's depth-first rule compiled:
    at 332,000 faces 13 ms instead of 60 ms of graph building and traversal in scipy).
    """
    a = graph.arcs
    mat = coo_matrix((weights + 1.0, (a[:, 0], a[:, 1])), shape=(n_faces, n_faces)).tocsr()
    tree = minimum_spanning_tree(mat)
    tree = (tree + tree.T).tocsr()
    tree.sort_indices()
    # without given roots each component starts at its lowest valid face: walking the valid faces
    # in ascending order, every face not reached yet is one
    starts = np.flatnonzero(valid) if roots is None else np.unique(np.asarray(roots, dtype=np.int64))
    order, parent = kernels.tree_preorder(tree.indptr.astype(np.int64), tree.indices.astype(np.int64), starts)
    is_root = np.zeros(n_faces, dtype=bool)
    is_root[order[parent[order] < 0] if roots is None else np.asarray(roots, dtype=np.int64)] = True
    begins = np.flatnonzero(is_root[order])
    return SpanningForest(order[begins], order, parent, np.append(begins, order.size).astype(np.int64))


def is_triangulated_polygon(faces: np.ndarray, edges: np.ndarray, face_edges: np.ndarray, n_vertices: int) -> bool:
    """True when the mesh is an outer-planar triangulation of one polygon: every vertex on the
    single boundary cycle, 2n - 3 edges, n - 2 faces, and a dual graph that is a tree."""
    m = faces.shape[0]
    if n_vertices < 3 or m != n_vertices - 2 or edges.shape[0] != 2 * n_vertices - 3:
        return False
    if np.unique(faces).size != n_vertices:
        return False
    count = np.bincount(face_edges.ravel(), minlength=edges.shape[0])
    if (count > 2).any():
        return False
    boundary = edges[count == 1]
    if boundary.shape[0] != n_vertices:
        return False
    if (np.bincount(boundary.ravel(), minlength=n_vertices) != 2).any():
        return False
    adj = coo_matrix((np.ones(boundary.shape[0]), (boundary[:, 0], boundary[:, 1])), shape=(n_vertices,) * 2)
    n_cycles, _ = connected_components(adj, directed=False)
    if n_cycles != 1:
        return False
    interior = np.flatnonzero(count == 2)
    if interior.size != m - 1:
        return False
    g = dual_graph(face_edges, np.ones(m, dtype=bool), edges.shape[0])
    mat = coo_matrix((np.ones(g.arcs.shape[0]), (g.arcs[:, 0], g.arcs[:, 1])), shape=(m, m))
    n_comp, _ = connected_components(mat, directed=False)
    return n_comp == 1


def weld(poses: tuple[np.ndarray, ...], tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """Merge vertices that coincide (within `tolerance`) in every pose.

    Coordinates are snapped to a grid of cell `tolerance` anchored at each pose's minimum, so
    the grid indices stay small whatever the coordinates' offset from the origin.

    Returns (keep, inverse): keep (k,) the caller's index of each welded vertex (its first
    occurrence) and inverse (n,) the welded index of each caller vertex, so that
    welded = pose[keep] and pose ~= welded[inverse].
    """
    key = np.empty((poses[0].shape[0], 3 * len(poses)), dtype=np.int64)
    for k, pose in enumerate(poses):
        kernels.grid_key(np.ascontiguousarray(pose, dtype=np.float64), float(tolerance), key, 3 * k)
    hashes = kernels.row_hashes(key)
    first = kernels.first_of_equal_rows(key, hashes, np.argsort(hashes, kind="stable"))
    kept = first == np.arange(first.size)
    return np.flatnonzero(kept), (np.cumsum(kept) - 1)[first]
