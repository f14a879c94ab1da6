"""Texture coordinates of face corners, and the seam split that writers with per-vertex attributes need.

A mesh file gives UVs per face corner: OBJ faces name a ``vt`` for every ``v`` (``f 1/4 2/5 3/6``),
PLY gives them per vertex (``s``/``t`` properties) or per face (a ``texcoord`` list). Here they are
always corner UVs, (m, 3, 2) float64 in the faces' order, so one vertex may carry several values: a
*UV seam*, which every textured character has (the texture is cut open along some edges).

The morph works on the geometric vertices, the ones the two files share. A writer whose vertices carry
one UV each (glTF's TEXCOORD_0) splits the seam vertices (`split_seams`): one written vertex per
distinct (vertex, UV) pair, each copy drawn from its geometric vertex every frame; a writer that indexes
UVs on their own (OBJ's ``f v/vt``) takes the distinct values and an index per corner (`texcoord_table`).

>>> faces = np.array([[0, 1, 2], [0, 2, 3]])
>>> corners = np.array([[[0, 0], [1, 0], [1, 1]], [[0.5, 0], [1, 1], [0, 1]]])  # vertex 0 on a seam
>>> split = split_seams(faces, corners, 4)
>>> split.source.tolist(), split.faces.tolist()
([0, 1, 2, 3, 0], [[0, 1, 2], [4, 2, 3]])
>>> split.uvs.tolist()
[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.0]]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["SeamSplit", "corner_uvs", "split_seams", "texcoord_table"]


def corner_uvs(uvs: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Per-vertex texture coordinates (n, 2) as corner UVs (m, 3, 2) of `faces` (m, 3).

    >>> corner_uvs(np.array([[0, 0], [1, 0], [0, 1.0]]), np.array([[0, 1, 2]])).tolist()
    [[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]]
    """
    return np.asarray(uvs, dtype=np.float64)[np.asarray(faces, dtype=np.int64)]


def texcoord_table(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct UV values (u, 2) in order of first use and, per corner, its value's index (m, 3).

    >>> table, index = texcoord_table(np.array([[[0, 0], [1, 0], [0, 1]], [[1, 0], [1, 1], [0, 1.0]]]))
    >>> table.tolist(), index.tolist()
    ([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]], [[0, 1, 2], [1, 3, 2]])
    """
    rows = np.ascontiguousarray(np.asarray(corners, dtype=np.float64).reshape(-1, 2)) + 0.0  # -0.0 is 0.0
    values, first, inverse = np.unique(rows, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    rank = np.empty(len(order), dtype=np.int64)
    rank[order] = np.arange(len(order))
    return values[order], rank[inverse.reshape(-1)].reshape(-1, 3)


@dataclass(frozen=True, eq=False)
class SeamSplit:
    """A mesh with one vertex per distinct (geometric vertex, UV) pair.

    `source` (w,) int64: the geometric vertex each written vertex copies (positions and normals), the
    first n being the geometric vertices themselves in order, then one copy per further UV of a seam
    vertex in order of first use; `faces` (m, 3) int64 the triangles over the written vertices; `uvs`
    (w, 2) float64 each written vertex's UV ((0, 0) for a vertex no face uses).
    """

    source: np.ndarray
    faces: np.ndarray
    uvs: np.ndarray

    @property
    def added(self) -> int:
        """How many vertices the seams added (0: the geometric vertices as they are)."""
        return int(np.count_nonzero(self.source != np.arange(self.source.shape[0])))


def split_seams(faces: np.ndarray, corners: np.ndarray, n: int) -> SeamSplit:
    """The seam split (`SeamSplit`) of triangles `faces` (m, 3) over n vertices with corner UVs (m, 3, 2).

    A vertex keeps its index with the UV of its first corner (in face order); each other distinct UV it
    has becomes a new vertex after the n, in order of first use, and the corners with that UV refer to it.
    Without seams the result is the input: source 0..n-1, the same faces.
    """
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    table, index = texcoord_table(corners)
    v, t = faces.reshape(-1), index.reshape(-1)
    keys, first, inverse = np.unique(v * max(len(table), 1) + t, return_index=True, return_inverse=True)
    pair_v, pair_t = v[first], t[first]
    by_vertex = np.lexsort((first, pair_v))  # each vertex's pairs together, its first-used pair first
    leads = np.ones(len(keys), dtype=bool)
    leads[1:] = pair_v[by_vertex][1:] != pair_v[by_vertex][:-1]
    primary = np.empty(len(keys), dtype=bool)
    primary[by_vertex] = leads
    extra = np.flatnonzero(~primary)
    extra = extra[np.argsort(first[extra], kind="stable")]
    written = np.empty(len(keys), dtype=np.int64)
    written[primary] = pair_v[primary]
    written[extra] = n + np.arange(len(extra))
    uvs = np.zeros((n + len(extra), 2))
    uvs[pair_v[primary]] = table[pair_t[primary]]
    uvs[n:] = table[pair_t[extra]]
    source = np.concatenate([np.arange(n, dtype=np.int64), pair_v[extra]])
    return SeamSplit(source, written[inverse.reshape(-1)].reshape(-1, 3), uvs)
