"""Self-intersections of a triangle mesh frame: the pairs of faces that pass through each other.

Two faces intersect when they share no vertex and an edge of one crosses the other (faces that
share a vertex or an edge meet there by construction, which is contact, not intersection).
Real poses often touch themselves already; what a morph must not do is add pairs that neither
end pose has (`new_pairs`). The pairs are found with ipctk (PyPI `ipctk`, the IPC toolkit):
its LBVH broad phase proposes the edge-face pairs whose bounding boxes overlap, and
`is_edge_intersecting_triangle` decides each one exactly enough for float64 frames.
"""

from __future__ import annotations

import ipctk
import numpy as np


def mesh_edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The edges (E, 2) of faces (m, 3), lower vertex first, and for each edge the faces that
    hold it: CSR offsets (E + 1,) into face indices (3m,)."""
    faces = np.asarray(faces, dtype=np.int64)
    sides = np.sort(faces[:, [[0, 1], [1, 2], [2, 0]]], axis=2).reshape(-1, 2)
    edges, inverse = np.unique(sides, axis=0, return_inverse=True)
    order = np.argsort(inverse.ravel(), kind="stable")
    offsets = np.concatenate([[0], np.cumsum(np.bincount(inverse.ravel(), minlength=len(edges)))])
    return edges, offsets, np.repeat(np.arange(len(faces)), 3)[order]


def intersecting_pairs(faces: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """The pairs (k, 2) of faces (m, 3) that pass through each other at `vertices` (n, 3), each pair
    once (lower face first), sorted."""
    faces = np.asarray(faces, dtype=np.int64)
    vertices = np.asfortranarray(vertices, dtype=np.float64)
    if len(faces) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    edges, offsets, holders = mesh_edges(faces)
    broad = ipctk.LBVH()
    broad.build(vertices, np.asfortranarray(edges, dtype=np.int32), np.asfortranarray(faces, dtype=np.int32))
    found = np.array([(c.edge_id, c.face_id) for c in broad.detect_edge_face_candidates()], dtype=np.int64)
    if found.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    ends, corners = edges[found[:, 0]], faces[found[:, 1]]
    apart = ~(ends[:, :, None] == corners[:, None, :]).any(axis=(1, 2))  # the edge shares no vertex
    pairs = set()
    for e, g in found[apart].tolist():
        a, b = edges[e]
        if not ipctk.is_edge_intersecting_triangle(vertices[a], vertices[b], *vertices[faces[g]]):
            continue
        for f in holders[offsets[e]:offsets[e + 1]].tolist():
            if not np.isin(faces[f], faces[g]).any():
                pairs.add((min(f, g), max(f, g)))
    return np.array(sorted(pairs), dtype=np.int64).reshape(-1, 2)


def new_pairs(pairs: np.ndarray, *ends: np.ndarray) -> np.ndarray:
    """The face pairs (k, 2) of `pairs` that none of the `ends` (each (j, 2), the end poses' own
    pairs) has: the intersections the morph added."""
    known = {tuple(p) for end in ends for p in np.asarray(end).tolist()}
    return np.array([p for p in np.asarray(pairs).tolist() if tuple(p) not in known], dtype=np.int64).reshape(-1, 2)
