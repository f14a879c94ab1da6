"""Mesh connectivity as arrays: edges, dual graph, repairs, spanning forest, outer-planarity.

Conventions (libigl's): a face (i, j, k) has its edges numbered by the opposite corner,
column 0 = edge (j, k), column 1 = edge (k, i), column 2 = edge (i, j). Everything here
depends on the faces (and, for the spanning tree weights, on the two poses) but never on t.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from . import kernels

WELD_PROBES = 8  # table probes per vertex the weld allows before it groups by sorting (a made collision)


def face_shading(faces: np.ndarray, vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """(unit normals (m, 3), doubled areas (m,), sum of the faces' squared edge lengths) by the
    right-hand rule over each face's order, in one pass: what the repairs, the forest's weights
    and the encoding read of a pose."""
    return kernels.face_shading(np.ascontiguousarray(faces, dtype=np.int64),
                                np.ascontiguousarray(vertices, dtype=np.float64))


def face_normals(faces: np.ndarray, vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(unit normals (m, 3), doubled areas (m,)) by the right-hand rule over each face's order."""
    return face_shading(faces, vertices)[:2]


def edge_lengths(edges: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Lengths (E,) of (E, 2) edges in (n, 3) vertices."""
    return kernels.edge_lengths(np.ascontiguousarray(edges, dtype=np.int64),
                                np.ascontiguousarray(vertices, dtype=np.float64))


def spans(*points: np.ndarray) -> np.ndarray:
    """The extent (3,) along each axis of all the rows of finite (n, 3) arrays together, as
    np.ptp(np.concatenate(points), axis=0), without the copy; zeros when there are no rows."""
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for array in points:
        kernels.bounding_box(np.ascontiguousarray(array, dtype=np.float64), lo, hi)
    return np.where(hi >= lo, hi - lo, 0.0)


def unique_edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(edges (E, 2) sorted pairs in lexicographic order, face_edges (m, 3) edge id opposite
    each corner), int64.

    The pairs are bucketed by their smaller id in a compiled kernel (O(m + n), eight times
    faster than numpy's unique over packed keys at 166,000 vertices); faces with a negative id or
    one past the corners' count 3m are first renumbered in order, so the buckets never outnumber
    the corners.
    """
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    n = int(faces.max()) + 1 if faces.size else 0
    if n > faces.size or (faces.size and faces.min() < 0):
        ids, dense = np.unique(faces, return_inverse=True)
        edges, face_edges = kernels.unique_edges(dense.reshape(faces.shape), ids.size)
        return ids[edges], face_edges
    return kernels.unique_edges(faces, n)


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


def duplicate_faces(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(each face's ids sorted (m, 3), duplicate (m,) bool: an earlier face has the same ids) of
    faces (m, 3): the pose-independent half of `repair_faces`.

    One compiled kernel sorts each face's ids and buckets the faces by the smallest: O(m + n) at
    any vertex count (numpy's row sort and unique over packed keys took four times as long at
    166,000 vertices, and needed a slower row-wise unique from 2,000,000 on, where keys overflow).
    """
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    return kernels.duplicate_faces(faces, int(faces.max()) + 1 if faces.size else 0)


def repair_faces(faces: np.ndarray, poses: tuple[np.ndarray, ...], rel_area: float = 1e-12, *,
                 shading: tuple[tuple, ...] | None = None, duplicates: tuple | None = None) -> Repair:
    """Find duplicate faces and degenerate ones (repeated index, zero area in any pose: a doubled
    area at most `rel_area` times the mean squared edge length); `shading`: each pose's
    `face_shading`, `duplicates`: the faces' `duplicate_faces`, when the caller has them."""
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    key, duplicate = duplicate_faces(faces) if duplicates is None else duplicates
    repeated = (key[:, 0] == key[:, 1]) | (key[:, 1] == key[:, 2])
    degenerate = repeated.copy()
    for k, pose in enumerate(poses):
        _, area2, square_sum = face_shading(faces, pose) if shading is None else shading[k]
        scale = square_sum / max(faces.shape[0] * 3, 1)
        degenerate |= area2 <= rel_area * max(scale, 1e-300)
    return Repair(duplicate, degenerate & ~duplicate)


def placed_vertices(faces: np.ndarray, valid: np.ndarray, n_vertices: int) -> np.ndarray:
    """(n,) bool: the vertices that some valid face of faces (m, 3) holds (valid (m,) bool)."""
    out = np.zeros(n_vertices, dtype=bool)
    out[(faces if valid.all() else faces[valid]).ravel()] = True  # no copy of the faces when all are valid
    return out


@dataclass(frozen=True)
class DualGraph:
    """Arcs between valid faces that share a manifold edge (an edge of exactly two valid faces).

    arcs : (a, 2) int64 face pairs; arc_edges : (a,) the shared edge ids
    nonmanifold_edges : number of edges held by more than two valid faces (cut)
    entries : the arcs in the CSR order the spanning forest takes them (`kernels.arc_entries`),
        computed once with the graph, so a cached graph's forest only weighs and joins them
    """

    arcs: np.ndarray
    arc_edges: np.ndarray
    nonmanifold_edges: int
    entries: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def dual_graph(face_edges: np.ndarray, valid: np.ndarray, n_edges: int) -> DualGraph:
    """Dual graph over manifold edges only; non-manifold edges cut the graph.

    Arcs come in edge order, each pairing the edge's two faces in face order (a face that holds
    an edge twice makes no arc); one compiled pass over the faces and one over the edges,
    seven times faster at 166,000 vertices than a stable sort of every (face, edge) entry.
    """
    m = int(face_edges.shape[0])
    arcs, arc_edges, nonmanifold = kernels.dual_graph(np.ascontiguousarray(face_edges, dtype=np.int64),
                                                      np.ascontiguousarray(valid, dtype=bool), int(n_edges))
    return DualGraph(arcs, arc_edges, int(nonmanifold), kernels.arc_entries(arcs[:, 0].copy(), arcs[:, 1].copy(), m))


def connectivity(faces: np.ndarray, valid: np.ndarray) -> tuple[np.ndarray, np.ndarray, DualGraph]:
    """The pose-independent structure of faces (m, 3) with their valid mask (m,): (edges,
    face_edges) (`unique_edges`) and the dual graph of the valid faces (`dual_graph`); what the
    topology cache keeps."""
    edges, face_edges = unique_edges(faces)
    return edges, face_edges, dual_graph(face_edges, valid, edges.shape[0])


def edge_hinge_angles(graph: DualGraph, edges: np.ndarray, normals: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """Per edge (E,): the signed hinge angle across it of the dual arc it carries, about the
    edge from edges[e, 0] to edges[e, 1] of an (n, 3) pose, from the lower-numbered face's unit
    normal to the other's (normals (m, 3)); 0 for an edge without an arc. Needs no spanning tree
    (`kernels.edge_hinge_angles`), so a morph computes it beside the forest, once per pose for
    all its walks."""
    out = np.zeros(edges.shape[0])
    kernels.edge_hinge_angles(graph.arcs, graph.arc_edges, edges, np.ascontiguousarray(normals, dtype=np.float64),
                              np.ascontiguousarray(pose, dtype=np.float64), out)
    return out


def dihedral_change(arcs: np.ndarray, normals0: np.ndarray, normals1: np.ndarray,
                    halves: Callable[[Callable[[int, int], None], int], None] | None = None) -> np.ndarray:
    """|angle(n_f, n_g) in pose0 - the same in pose1| per arc; invariant to each face's winding.
    `halves(fill, count)`: how to run fill(start, stop) over range(count) (two threads, each a
    half), when given."""
    arcs = np.ascontiguousarray(arcs, dtype=np.int64)
    normals0 = np.ascontiguousarray(normals0, dtype=np.float64)
    normals1 = np.ascontiguousarray(normals1, dtype=np.float64)
    out = np.empty(arcs.shape[0])

    def fill(start: int, stop: int) -> None:
        kernels.arc_angle_changes(arcs, normals0, normals1, out, start, stop)

    (halves or _whole)(fill, arcs.shape[0])
    return out


def _whole(fill: Callable[[int, int], None], count: int) -> None:
    fill(0, count)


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

    Every weight is shifted by 1, as scipy needed (it drops zero-weight entries; all spanning
    trees of a component have the same arc count, so the minimum is unchanged). The forest and
    its walk are scipy's minimum_spanning_tree and depth_first_order compiled, rule for rule
    (the arcs' CSR order `graph.entries`, made with the graph by `kernels.arc_entries`, then
    `kernels.entry_forest` and `kernels.tree_preorder`;
    tests/test_spanning_forest.py compares them with scipy): at 332,000 faces about 60 ms.
    """
    indptr, indices = kernels.entry_forest(*graph.entries, np.ascontiguousarray(weights + 1.0, dtype=np.float64),
                                           n_faces)
    # without given roots each component starts at its lowest valid face: walking the valid faces
    # in ascending order, every face not reached yet is one
    starts = np.flatnonzero(valid) if roots is None else np.unique(np.asarray(roots, dtype=np.int64))
    order, parent = kernels.tree_preorder(indptr, indices, starts)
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
    """Merge vertices that coincide (within `tolerance`) in every pose (one or two).

    Coordinates are snapped to a grid of cell `tolerance` anchored at each pose's minimum, so
    the grid indices stay small whatever the coordinates' offset from the origin; vertices in
    the same cell in both poses are grouped by a hash table (`kernels.grid_cells`), or by
    sorting when its probes pass WELD_PROBES per vertex.

    Returns (keep, inverse): keep (k,) the caller's index of each welded vertex (its first
    occurrence) and inverse (n,) the welded index of each caller vertex, so that
    welded = pose[keep] and pose ~= welded[inverse].
    """
    pose0, pose1 = (np.ascontiguousarray(p, dtype=np.float64) for p in (poses[0], poses[-1]))
    key, hashes, first, done = kernels.grid_cells(pose0, pose1, float(tolerance), WELD_PROBES * len(pose0))
    if not done:  # rows made to collide in the table: grouped by sorting instead
        first = kernels.first_of_equal_rows(key, hashes, kernels.stable_order(hashes))
    kept = first == np.arange(first.size)
    return np.flatnonzero(kept), (np.cumsum(kept) - 1)[first]
