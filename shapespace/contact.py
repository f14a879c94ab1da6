"""Self-intersections of a triangle mesh frame: the pairs of faces that pass through each other.

Two faces intersect when they share no vertex and an edge of one crosses the other (faces that
share a vertex or an edge meet there by construction, which is contact, not intersection).
Real poses often touch themselves already; what a morph must not do is add pairs that neither
end pose has (`new_pairs`). The pairs are found with ipctk (PyPI `ipctk`, the IPC toolkit):
its LBVH broad phase proposes the edge-face pairs whose bounding boxes overlap, and
`is_edge_intersecting_triangle` decides each one with its robust orientation predicates.

`SelfIntersections(faces)` is the precompute (the edges, which faces hold each) shared by every
frame of one topology; calling it on a frame is the solve. Between the two phases a vectorised
sign test (`_cannot_cross`) drops the candidates whose edge surely misses the face, by margins
far above the float64 error of its determinants, so only pairs that can cross reach
the exact test.
"""

from __future__ import annotations

import operator
from typing import Any

import ipctk
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from .errors import LimitExceededError

_EDGE_ID, _FACE_ID = operator.attrgetter("edge_id"), operator.attrgetter("face_id")

CANDIDATE_LIMIT = 4_000_000
"""The most edge-face pairs sharing no vertex whose boxes overlap that one frame's check may take
on (ipctk hands each over as a Python object of about 300 bytes, beside the pairs of neighbouring
faces, a few per edge); real frames have 0.2 to 1.8 per edge (340,000 at 166,000 vertices), a frame
whose surface collapses or tangles has up to every pair. Estimated before the broad phase from
`GUARD_SAMPLE` edges; beyond it the check refuses the frame (`LimitExceededError`)."""
GUARD_SAMPLE = 32
_FILTER_BLOCK = 1 << 20  # candidates the sign filter takes at once: its temporaries stay near 0.5 GB

# Shewchuk's bound for a float64 orient3d is about 7.8e-16 of its permanent; a side is trusted
# only beyond 1e-13 of it, so rounding never drops a candidate that the exact test would keep.
_SIDE_MARGIN = 1e-13


def mesh_edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The edges (E, 2) of faces (m, 3), lower vertex first, and for each edge the faces that
    hold it: CSR offsets (E + 1,) into face indices (3m,)."""
    faces = np.asarray(faces, dtype=np.int64)
    sides = np.sort(faces[:, [[0, 1], [1, 2], [2, 0]]], axis=2).reshape(-1, 2)
    edges, inverse = np.unique(sides, axis=0, return_inverse=True)
    order = np.argsort(inverse.ravel(), kind="stable")
    offsets = np.concatenate([[0], np.cumsum(np.bincount(inverse.ravel(), minlength=len(edges)))])
    return edges, offsets, np.repeat(np.arange(len(faces)), 3)[order]


def _orientation(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The orientation determinants (k,) of the tetrahedra a, b, c, d (each (k, 3)), as
    Shewchuk's orient3d computes them in float64, and for each a bound that its rounding error
    cannot reach: `_SIDE_MARGIN` times its permanent."""
    u, v, w = a - d, b - d, c - d
    det = (u * np.cross(v, w)).sum(axis=1)
    permanent = (np.abs(u) * (np.abs(v[:, [1, 2, 0]] * w[:, [2, 0, 1]]) + np.abs(v[:, [2, 0, 1]] * w[:, [1, 2, 0]]))).sum(axis=1)
    return det, _SIDE_MARGIN * permanent


def _cannot_cross(a: np.ndarray, b: np.ndarray, p: np.ndarray, q: np.ndarray, r: np.ndarray) -> np.ndarray:
    """(k,) True where the segment a-b surely misses the triangle p, q, r (each (k, 3)): both ends
    strictly on one side of its plane, or the segment's line strictly on opposite sides of two of
    its edges. Signs within their rounding bound are taken as zero, so a candidate that the exact
    test would keep is never dropped. A triangle with no plane (corners on one line, within
    rounding) is crossed by no edge: ipctk's test answers yes for it whatever the edge, and its
    own edges still meet the faces they cross."""
    def sign(det: np.ndarray, bound: np.ndarray) -> np.ndarray:
        return np.where(det > bound, 1, np.where(det < -bound, -1, 0))

    side_a, side_b = sign(*_orientation(a, p, q, r)), sign(*_orientation(b, p, q, r))
    normal = np.cross(q - p, r - p)
    flat = (np.abs(normal) <= _SIDE_MARGIN * (np.abs(q - p)[:, [1, 2, 0]] * np.abs(r - p)[:, [2, 0, 1]]
                                             + np.abs(q - p)[:, [2, 0, 1]] * np.abs(r - p)[:, [1, 2, 0]])).all(axis=1)
    around = [sign(*_orientation(a, b, x, y)) for x, y in ((p, q), (q, r), (r, p))]
    one_side = (side_a * side_b) > 0
    split = np.zeros(len(a), dtype=bool)
    for i, j in ((0, 1), (1, 2), (2, 0)):
        split |= (around[i] * around[j]) < 0
    return one_side | split | flat


class SelfIntersections:
    """The self-intersecting face pairs of frames of one triangle mesh, faces (m, 3)."""

    def __init__(self, faces: np.ndarray):
        self.faces = np.asarray(faces, dtype=np.int64)
        self.edges, self._offsets, self._holders = mesh_edges(self.faces)
        self._edges32 = np.asfortranarray(self.edges, dtype=np.int32)
        self._faces32 = np.asfortranarray(self.faces, dtype=np.int32)

    def _guard(self, vertices: np.ndarray) -> None:
        """LimitExceededError when the frame's overlapping boxes would give the broad phase more than
        `CANDIDATE_LIMIT` edge-face pairs that share no vertex."""
        estimate = _estimated_overlaps(self.edges, self.faces, vertices)
        if estimate > CANDIDATE_LIMIT:
            raise LimitExceededError(
                f"the frame is too tangled to check for self-intersections: about {estimate:,.0f} pairs of an edge "
                f"and a face apart from it overlap among its {len(self.faces):,} faces, more than the "
                f"{CANDIDATE_LIMIT:,} one check may hold "
                "(a surface that collapses, as linear interpolation does half way through a turn, or a method "
                "whose frames drift); leave intersections and avoid_intersections off, or choose another method",
                field="intersections")

    def __call__(self, vertices: np.ndarray) -> np.ndarray:
        """The pairs (k, 2) of faces that pass through each other at `vertices` (n, 3), each pair
        once (lower face first), sorted; LimitExceededError for a frame too tangled to check."""
        none = np.zeros((0, 2), dtype=np.int64)
        if len(self.faces) < 2:
            return none
        vertices = np.asfortranarray(vertices, dtype=np.float64)
        self._guard(vertices)
        broad = ipctk.LBVH()
        broad.build(vertices, self._edges32, self._faces32)
        candidates = broad.detect_edge_face_candidates()
        edge = np.fromiter(map(_EDGE_ID, candidates), np.int64, len(candidates))
        face = np.fromiter(map(_FACE_ID, candidates), np.int64, len(candidates))
        del candidates
        x = vertices
        kept_edges, kept_faces = [], []
        for start in range(0, len(edge), _FILTER_BLOCK):
            e, g = edge[start:start + _FILTER_BLOCK], face[start:start + _FILTER_BLOCK]
            ends, corners = self.edges[e], self.faces[g]
            apart = ~(ends[:, :, None] == corners[:, None, :]).any(axis=(1, 2))  # the edge shares no vertex
            e, g, ends, corners = e[apart], g[apart], ends[apart], corners[apart]
            crossing = ~_cannot_cross(x[ends[:, 0]], x[ends[:, 1]], x[corners[:, 0]], x[corners[:, 1]],
                                      x[corners[:, 2]])
            kept_edges.append(e[crossing])
            kept_faces.append(g[crossing])
        pairs = set()
        for e, g in zip(np.concatenate(kept_edges).tolist() if kept_edges else [],
                        np.concatenate(kept_faces).tolist() if kept_faces else []):
            a, b = self.edges[e]
            if not ipctk.is_edge_intersecting_triangle(x[a], x[b], *x[self.faces[g]]):
                continue
            for f in self._holders[self._offsets[e]:self._offsets[e + 1]].tolist():
                if not np.isin(self.faces[f], self.faces[g]).any():
                    pairs.add((min(f, g), max(f, g)))
        return np.array(sorted(pairs), dtype=np.int64).reshape(-1, 2) if pairs else none


def _estimated_overlaps(edges: np.ndarray, faces: np.ndarray, vertices: np.ndarray) -> float:
    """The edge-face pairs of a frame whose bounding boxes overlap and that share no vertex (what the
    broad phase proposes), estimated from `GUARD_SAMPLE` edges spread evenly over the mesh, each
    against every face, and scaled to all the edges."""
    corners = vertices[faces]
    low, high = corners.min(axis=1).T.copy(), corners.max(axis=1).T.copy()  # (3, m) each
    sample = edges[np.linspace(0, len(edges) - 1, min(GUARD_SAMPLE, len(edges))).astype(np.int64)]
    count = 0
    for a, b in sample.tolist():
        e_low, e_high = np.minimum(vertices[a], vertices[b]), np.maximum(vertices[a], vertices[b])
        near = (low[0] <= e_high[0]) & (high[0] >= e_low[0])
        for k in (1, 2):
            near &= (low[k] <= e_high[k]) & (high[k] >= e_low[k])
        hit = faces[near]
        count += int(len(hit) - ((hit == a) | (hit == b)).any(axis=1).sum())
    return count / len(sample) * len(edges)


def intersecting_pairs(faces: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """The pairs (k, 2) of faces (m, 3) that pass through each other at `vertices` (n, 3); one
    frame's `SelfIntersections`."""
    return SelfIntersections(faces)(vertices)


def new_pairs(pairs: np.ndarray, *ends: np.ndarray) -> np.ndarray:
    """The face pairs (k, 2) of `pairs` that none of the `ends` (each (j, 2), the end poses' own
    pairs) has: the intersections the morph added."""
    known = {tuple(p) for end in ends for p in np.asarray(end).tolist()}
    return np.array([p for p in np.asarray(pairs).tolist() if tuple(p) not in known], dtype=np.int64).reshape(-1, 2)


class ContactReport:
    """What the `intersections` option reports of a mesh morph, faces (m, 3) between poses pose0
    and pose1 (n, 3): per frame the face pairs that pass through each other and those of them
    that neither pose has (new), kept by frame index for the end's summary and a document's
    extras. The poses' own pairs are found once, here."""

    def __init__(self, faces: np.ndarray, pose0: np.ndarray, pose1: np.ndarray):
        self.check = SelfIntersections(faces)
        self.ends = (self.check(pose0), self.check(pose1))
        self._known = {tuple(p) for end in self.ends for p in end.tolist()}
        self.counts: dict[int, tuple[int, int]] = {}

    def frame(self, index: int, vertices: np.ndarray, end: int | None = None) -> dict[str, Any]:
        """The record fields of frame `index` at `vertices` (n, 3): "intersections" (the pairs
        through each other), "new_intersections" and "new_pairs" (k, 2) face index pairs, lower
        first. `end` 0 or 1: the frame is that pose (its pairs are known, none new)."""
        pairs = self.ends[end] if end is not None else self.check(vertices)
        new = [p for p in pairs.tolist() if tuple(p) not in self._known]
        self.counts[index] = (len(pairs), len(new))
        return {"intersections": len(pairs), "new_intersections": len(new), "new_pairs": new}

    def summary(self) -> dict[str, Any]:
        """The report of every frame seen so far: the poses' own counts ("ends"), how many frames
        have new pairs, the most new pairs of one frame and the first frame that has that many."""
        order = sorted(self.counts)
        new = [self.counts[i][1] for i in order]
        most = max(new, default=0)
        return {"ends": [len(end) for end in self.ends], "frames_with_new": sum(1 for k in new if k),
                "most_new": most, "frame_most_new": order[new.index(most)] if most else None}

    def per_frame(self) -> dict[str, Any]:
        """The summary with every frame's counts, in frame order: a document's extras."""
        order = sorted(self.counts)
        return {**self.summary(), "intersections": [self.counts[i][0] for i in order],
                "new_intersections": [self.counts[i][1] for i in order]}


class Avoidance:
    """The least local blend toward linear interpolation that leaves a mesh frame no face pair
    through each other that neither pose nor linear interpolation at its t has.

    Built once per morph from faces (m, 3) and the poses (n, 3), in the caller's order; called
    per frame with its index, its t and the decoded vertices (n, 3).
    Where the frame has such pairs, the vertices within `RINGS[0]` edges of their faces are
    blended toward linear interpolation by a weight that is 1 up to half that distance and falls
    smoothly to 0 at it, times the least factor in (0, 1] that clears them (bisection, `STEPS`
    halvings; each try is a check); when the blend at 1 does not clear them, the next, larger
    ring in `RINGS`, the last one the whole mesh, where the frame becomes the linear one, whose
    pairs are allowed: so every frame ends without a pair that linear interpolation lacks. The
    blend is small where the pairs are shallow and the region is smooth, so the frames stay
    continuous in t (bench.contact measures the largest step over the median).
    """

    RINGS = (4, 16, None)
    STEPS = 6
    CHECKS = 2 + len(RINGS) + STEPS
    """the most checks of one frame: the frame's, linear interpolation's, a try per ring and the halvings"""

    def __init__(self, faces: np.ndarray, pose0: np.ndarray, pose1: np.ndarray, report: ContactReport | None = None):
        """`report`: the same morph's intersections report, whose check and poses' pairs are taken
        instead of being found again."""
        self.check = SelfIntersections(faces) if report is None else report.check
        self.pose0, self.pose1 = pose0, pose1
        ends = (self.check(pose0), self.check(pose1)) if report is None else report.ends
        self._known = {tuple(p) for end in ends for p in end.tolist()}
        n = len(pose0)
        edges = self.check.edges
        self._adjacency = coo_matrix((np.ones(2 * len(edges)), (np.r_[edges[:, 0], edges[:, 1]],
                                                                np.r_[edges[:, 1], edges[:, 0]])), shape=(n, n)).tocsr()
        self.cleared: dict[int, float] = {}
        """per frame index the blend factor that cleared it (frames that needed none are absent)"""

    def __call__(self, index: int, t: float, vertices: np.ndarray) -> np.ndarray:
        """Frame `index` at scalar t, decoded at `vertices` (n, 3), blended toward linear
        interpolation at t where it must be."""
        pairs = self.check(vertices)
        bad = self._added(pairs, None)
        if not bad:
            return vertices
        linear = (1.0 - t) * self.pose0 + t * self.pose1
        allowed = self._known | {tuple(p) for p in self.check(linear).tolist()}
        if not self._added(pairs, allowed):
            return vertices
        seeds = np.unique(self.check.faces[np.array(sorted(bad)).ravel()])
        for rings in self.RINGS:
            weight = self._weights(seeds, rings, len(vertices))
            if self._added(self.check(vertices + weight[:, None] * (linear - vertices)), allowed):
                continue
            low, high = 0.0, 1.0
            for _ in range(self.STEPS):
                middle = 0.5 * (low + high)
                if self._added(self.check(vertices + (middle * weight)[:, None] * (linear - vertices)), allowed):
                    low = middle
                else:
                    high = middle
            self.cleared[index] = high
            return vertices + (high * weight)[:, None] * (linear - vertices)
        raise AssertionError("linear interpolation's own pairs are allowed, so the last ring clears the frame")

    def _added(self, pairs: np.ndarray, allowed: set | None) -> set:
        known = self._known if allowed is None else allowed
        return {p for p in map(tuple, pairs.tolist()) if p not in known}

    def _weights(self, seeds: np.ndarray, rings: int | None, n: int) -> np.ndarray:
        """(n,): 1 within rings / 2 edges of the seed vertices, a cosine down to 0 at `rings`, 0
        beyond; 1 everywhere for None."""
        if rings is None:
            return np.ones(n)
        hops = dijkstra(self._adjacency, indices=seeds, unweighted=True, limit=rings + 0.5, min_only=True)
        inner = 0.5 * rings
        weight = np.zeros(n)
        near = np.isfinite(hops) & (hops <= rings)
        weight[near] = 0.5 * (1.0 + np.cos(np.pi * np.clip(hops[near] - inner, 0.0, None) / (rings - inner)))
        return weight
