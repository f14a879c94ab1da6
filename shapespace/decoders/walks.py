"""The paper's walks (Sections 3, 5 and 6): every vertex placed from the faces of the spanning
forest that reach it, the copies of a vertex placed along different branches averaged.

- ``polygon``: the dual graph is a tree, each vertex is placed once and every edge length is
  exactly interpolated (Theorem 1).
- ``averaging``: Section 6's rule with a candidate budget K (``candidates``): the newest candidate
  of the more recently updated shared vertex is paired with at most the K newest of the other,
  at most K are kept per vertex, and every candidate computed is averaged.
- ``exponential``: Section 5, every candidate paired with every candidate; its candidate count is
  computed from the topology before any geometry and refused beyond ``budget``.

With ``first_edges`` above 1, the decodings from several root faces are averaged. Vertices no
valid face places move linearly.
"""

from __future__ import annotations

from abc import abstractmethod

import numpy as np

from ..errors import TopologyError
from ..mesh_space import MeshPoint, MeshSpace
from ..options import BUDGET, CANDIDATES, FIRST_EDGES
from .base import Decoder


CANDIDATES_PER_VERTEX = 8
"""Candidates of the exponential walk that cost about one vertex of another walk (about 110 ns against
1 us, measured; rounded towards more work)."""


class _Walk(Decoder):
    """A walk of each space of the morph, the results averaged over the spaces."""

    def decode(self, t: float) -> np.ndarray:
        m = self.morph
        linear = (1.0 - t) * m.start_pose + t * m.end_pose
        return np.mean([self.walk(i, space, m.point_at(t, i), linear) for i, space in enumerate(m.spaces)], axis=0)

    @abstractmethod
    def walk(self, i: int, space: MeshSpace, point: MeshPoint, fallback: np.ndarray) -> np.ndarray:
        """Vertex positions (k, 3) of `point` walked on `space` (the morph's `i`-th), `fallback`
        where no valid face places a vertex."""


class Polygon(_Walk):
    name = "polygon"
    summary = "Section 3: the dual graph is a tree, every edge length is exactly interpolated"
    options = (FIRST_EDGES,)

    @classmethod
    def chosen(cls, space: MeshSpace) -> type[Decoder]:
        if not space.is_polygon:
            raise TopologyError(
                "method 'polygon' needs a triangulated polygon (every vertex on one boundary, "
                "n - 2 faces, 2n - 3 edges, a dual tree); use 'averaging' or 'auto'", field="method")
        return cls

    def walk(self, i, space, point, fallback):
        return space.averaged_walk(point, 1, fallback)


class Averaging(_Walk):
    name = "averaging"
    summary = "Section 6, with the candidate budget K"
    options = (CANDIDATES, FIRST_EDGES)

    @classmethod
    def weight(cls, options):
        """More candidates cost more per walk, by less than their number (64 cost 2.4 times 4, measured)."""
        return options["first_edges"] * max(1.0, options["candidates"] / 16)

    def walk(self, i, space, point, fallback):
        return space.averaged_walk(point, self.values["candidates"], fallback)


class Exponential(_Walk):
    name = "exponential"
    summary = "Section 5, every candidate pair, refused beyond an explicit budget"
    options = (BUDGET, FIRST_EDGES)

    def __init__(self, morph, options, begun=None, cached=None, cache=None):
        super().__init__(morph, options, begun, cached, cache)
        # each vertex's candidate slots, from the topology alone: refused here, before any geometry
        self.offsets = [np.concatenate([[0], np.cumsum(space.candidate_counts(options["budget"]))]).astype(np.int64)
                        for space in morph.spaces]

    def frame_work(self):
        """Each walk pairs its candidates: a frame's work is its candidates (`CANDIDATES_PER_VERTEX` to a
        vertex-frame), and never less than a walk of the vertices."""
        n = self.morph.pose0.shape[0]
        return float(sum(max(n, int(offsets[-1]) / CANDIDATES_PER_VERTEX) for offsets in self.offsets))

    def walk(self, i, space, point, fallback):
        return space.exponential_walk(point, self.offsets[i], fallback)

