"""Mesh shape space (paper Sections 3, 5 and 6) and the morph object built on it.

A point of the space holds, per connected piece of the dual graph, the first vertex and the
direction of the first edge; and, for the whole mesh, every edge length and every face's unit
normal. Morphing lerps lengths and first vertices; the normals turn with their faces: the
root face's frame (first edge, normal) by quaternion SLERP, and every other face from its
parent in the spanning tree about their shared edge, by the lerped dihedral angle (a normal
turning by about pi has no great circle of its own, and half way it could lie along its
face's shared edge, where placement is singular; a hinge angle has neither problem). Decoding
walks a spanning tree of the dual graph, placing each face's third vertex from its shared
edge, its two target lengths and its target normal:

- ``polygon``: the mesh is a triangulated polygon, the dual graph is a tree, every vertex is
  placed once and the morph is exactly isometric (Theorem 1).
- ``lsq``: every face placed by the walk, then the vertex positions that agree best with all
  placed faces' edge vectors (a sparse least-squares solve factorised once per morph), with
  ``iterations`` local/global refinements (see `shapespace.lsq`).
- ``averaging``: the paper's Section 6 rule with a candidate budget ``candidates`` (K): pair
  the newest candidate of the more recently updated shared vertex with at most the K newest
  of the other, keep at most K per vertex, and average every candidate computed.
- ``exponential``: pair every candidate with every candidate (Section 5); refused beyond an
  explicit candidate budget, computed from the topology before any geometry.
- ``linear``: plain vertex interpolation, the baseline.

Messy assets are repaired rather than refused: optional welding of coincident vertices,
duplicate faces dropped, zero-area faces and faces with a repeated index left out of the dual
graph, non-manifold edges cut. Vertices no valid face holds move linearly.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.spatial.transform import Rotation

from . import kernels, lsq, topology, validation
from .alignment import RigidAlignment
from .cache import Topology, TopologyCache, TopologyKey
from .errors import BudgetExceededError, TopologyError
from .lsq import LeastSquaresSolver, rest_triangles
from .methods import BUDGET, CANDIDATES, FIRST_EDGES, ITERATIONS
from .methods import method as registered_method
from .sphere import normalize, to_spherical


_HALF_TURN_TOL = 1e-9
_REFERENCE = np.array([0.5773502691896258, 0.6172133998483676, 0.5345224838248488])

WELD_DEFAULT = True
"""Every front end welds by default: exported meshes split vertices at UV and normal seams, and a
weld at 1e-9 of the bounding-box diagonal merges nothing else."""


LANE_FACES = 5_000
"""From this many faces a morph prepares in two lanes (`MeshMorph`) unless a factorisation is
running, which has the other core; below it one thread is faster. Medians of alternating
`lsq` builds, two lanes against one: cached (no factorisation) 244.5 against 326.7 ms at
331,200 faces, 11.2 against 14.7 ms at 19,800, 3.3 against 3.6 ms at 4,900; cold, with the
factorisation on a thread of its own, 505.4 against 484.3 ms, 24.5 against 20.4 ms and 7.7
against 5.6 ms."""


def _halves(lane) -> Callable[[Callable[[int, int], None], int], None]:
    """How to run fill(start, stop) over range(count) on two lanes: the second half on `lane`
    (a helper thread's executor, or `_Inline`), the first here, at once. For kernels whose
    entries are independent (each writes its own rows), so the result is the same bit for bit."""
    def run(fill: Callable[[int, int], None], count: int) -> None:
        half = count // 2
        other = lane.submit(fill, half, count)
        fill(0, half)
        other.result()
    return run


class _Inline:
    """An executor that runs each call at once on the caller's thread: the helper lane of a
    small mesh, where a thread costs more than it saves, and of a morph whose factorisation has
    the other core (`LANE_FACES`)."""

    def __enter__(self) -> "_Inline":
        return self

    def __exit__(self, *exc) -> None:
        return None

    def submit(self, fn, *args, **kwargs) -> Future:
        done = Future()
        try:
            done.set_result(fn(*args, **kwargs))
        except Exception as exc:
            done.set_exception(exc)
        return done


@dataclass(frozen=True)
class MeshPoint:
    """A point of the mesh shape space.

    Attributes
    ----------
    first_vertices : (C, 3) float64, the first vertex of each dual component
    first_directions : (C, 3) float64, unit direction of each component's first edge
    edge_lengths : (E,) float64, length of every edge (`MeshSpace.edges` order)
    normals : (m, 3) float64, unit normal of every face; zero for faces outside the dual graph
    """

    first_vertices: np.ndarray
    first_directions: np.ndarray
    edge_lengths: np.ndarray
    normals: np.ndarray

    @property
    def spherical_directions(self) -> np.ndarray:
        """(C, 2) first-edge directions as (polar, azimuth) angles, as the paper stores them."""
        return to_spherical(self.first_directions)

    @property
    def spherical_normals(self) -> np.ndarray:
        """(m, 2) face normals as (polar, azimuth) angles."""
        return to_spherical(self.normals)


class MeshSpace:
    """The pose-independent structure of one mesh: edges, repairs, dual graph, spanning forest
    and the depth-first placement schedule. Built once per morph.

    Parameters
    ----------
    faces : (m, 3) int64, validated
    poses : one or two (n, 3) float64 poses (used for repairs and the spanning-tree weights)
    roots : optional root face per dual component (for order-invariance experiments)
    repair : the faces' `topology.Repair` in these poses, when already computed
    connectivity : (edges, face_edges, dual graph) of these faces with this repair's valid mask
        (`topology.connectivity`, or a cached `shapespace.cache.Topology`'s), when known
    is_polygon : whether they are a triangulated polygon, when known (a cached topology's)
    normals : the faces' unit normals (m, 3) in each pose (`topology.face_normals`), when known
    weights, forest : the spanning forest's arc weights (`topology.dihedral_change`) and the
        forest of them with these roots (`topology.spanning_forest`), when built already
    lane : an executor (a helper thread's) that fills half of the walk schedule at once
    """

    def __init__(self, faces: np.ndarray, poses: tuple[np.ndarray, ...], roots: np.ndarray | None = None, *,
                 repair: topology.Repair | None = None, connectivity: tuple | None = None,
                 is_polygon: bool | None = None, normals: list[np.ndarray] | None = None,
                 weights: np.ndarray | None = None, forest: topology.SpanningForest | None = None, lane=None):
        self.faces = faces
        self.n_vertices = poses[0].shape[0]
        self.repair = topology.repair_faces(faces, poses) if repair is None else repair
        self.valid = self.repair.valid
        self.edges, self.face_edges, self.graph = (topology.connectivity(faces, self.valid) if connectivity is None
                                                   else connectivity)
        if is_polygon is not None:
            self.__dict__["is_polygon"] = is_polygon
        if weights is None:
            if normals is None:
                normals = [topology.face_normals(faces, p)[0] for p in poses]
            weights = (topology.dihedral_change(self.graph.arcs, normals[0], normals[-1])
                       if len(poses) > 1 else np.zeros(self.graph.arcs.shape[0]))
        self._weights = weights
        self.forest = (topology.spanning_forest(faces.shape[0], self.valid, self.graph, weights, roots)
                       if forest is None else forest)
        self._schedule(lane)

    def with_roots(self, roots: np.ndarray) -> "MeshSpace":
        """The same space walked from other root faces (one per dual component), sharing the
        repairs, edges and dual graph; only the forest and the schedule are rebuilt."""
        other = object.__new__(MeshSpace)
        other.__dict__.update({k: v for k, v in self.__dict__.items() if k in
                               ("faces", "n_vertices", "repair", "valid", "edges", "face_edges", "graph", "_weights")})
        other.forest = topology.spanning_forest(self.faces.shape[0], self.valid, self.graph, self._weights, roots)
        other._schedule()
        return other

    def farthest_roots(self, pose: np.ndarray, k: int) -> list[np.ndarray]:
        """k root choices, each (C,): per dual component, faces picked by farthest-point
        sampling of face centroids in `pose`, starting from the face farthest from the
        component's centroid, so the choice depends on the geometry, not on the labelling."""
        centroids = pose[self.faces].mean(axis=1)
        order, starts = self.forest.order, self.forest.comp_start
        picks = np.empty((k, self.n_components), dtype=np.int64)
        for c in range(self.n_components):
            faces_c = order[starts[c]:starts[c + 1]]
            pts = centroids[faces_c]
            dist = np.linalg.norm(pts - pts.mean(axis=0), axis=1)
            for s in range(k):
                i = int(np.argmax(dist))
                picks[s, c] = faces_c[i]
                dist = np.minimum(dist, np.linalg.norm(pts - pts[i], axis=1))
        return list(picks)

    def _schedule(self, lane=None) -> None:
        """Per tree arc (root faces included): the face, its shared vertices u, w, the placed
        vertex x, their corner slots, the parent's face and arc, the parent's slots of u and w,
        and the three edge ids; half of them on `lane` (an executor) when given."""
        f = np.ascontiguousarray(self.faces, dtype=np.int64)
        face_edges = np.ascontiguousarray(self.face_edges, dtype=np.int64)
        order, parent = self.forest.order, self.forest.parent
        position = np.empty(f.shape[0], dtype=np.int64)
        position[order] = np.arange(order.size)
        rows = np.empty((13, order.size), dtype=np.int64)

        def fill(start: int, stop: int) -> None:
            kernels.walk_schedule(f, face_edges, order, parent, position, rows, start, stop)

        _halves(lane or _Inline())(fill, order.size)
        (self.arc_parent, self.arc_cu, self.arc_cw, self.arc_cx, self.parent_cu, self.parent_cw,
         self.arc_u, self.arc_w, self.arc_x, self.arc_euw, self.arc_eux, self.arc_ewx, self.arc_parent_arc) = rows
        self.arc_face = order
        roots = self.forest.roots
        self.root_u = f[roots, 0]
        self.root_w = f[roots, 1]
        self.root_edge = self.face_edges[roots, 2]

    @property
    def n_components(self) -> int:
        return int(self.forest.roots.size)

    @cached_property
    def is_polygon(self) -> bool:
        """A triangulated polygon with nothing repaired: the polygon algorithm applies."""
        if not self.valid.all():
            return False
        return topology.is_triangulated_polygon(self.faces, self.edges, self.face_edges, self.n_vertices)

    @cached_property
    def placed(self) -> np.ndarray:
        """(n,) bool: vertices that some valid face places; the rest move linearly."""
        return topology.placed_vertices(self.faces, self.valid, self.n_vertices)

    def encode(self, pose: np.ndarray, normals: np.ndarray | None = None,
               lengths: np.ndarray | None = None) -> MeshPoint:
        """The shape-space point of an (n, 3) pose; `normals`: its faces' unit normals (m, 3)
        (`topology.face_normals`), `lengths`: its edge lengths (E,) (`topology.edge_lengths`), when
        known (the point holds them: a copy of the normals only when faces left out are zeroed)."""
        lengths = topology.edge_lengths(self.edges, pose) if lengths is None else lengths
        normals = topology.face_normals(self.faces, pose)[0] if normals is None else normals
        if not self.valid.all():
            normals = normals.copy()
            normals[~self.valid] = 0.0
        first = pose[self.root_u]
        direction, _ = normalize(pose[self.root_w] - first)
        return MeshPoint(first, direction, lengths, normals)

    def decode(self, point: MeshPoint, method: str = "averaging", *, candidates: int = CANDIDATES.default,
               fallback: np.ndarray | None = None, offsets: np.ndarray | None = None) -> np.ndarray:
        """Vertex positions (n, 3) of a shape-space point by a walk of the spanning forest.

        method 'polygon' (one candidate per vertex), 'averaging' (budget `candidates`) or
        'exponential' (`offsets` from `candidate_counts`, computed when not given). Vertices
        that no valid face places take `fallback` (zeros when not given).
        """
        args = (self.n_vertices, self.root_u, self.root_w, point.first_vertices, point.first_directions,
                point.edge_lengths[self.root_edge], self.forest.comp_start, self.arc_u, self.arc_w, self.arc_x,
                self.arc_face, self.arc_euw, self.arc_eux, self.arc_ewx, point.edge_lengths, point.normals)
        if method == "exponential":
            if offsets is None:
                offsets = np.concatenate([[0], np.cumsum(self.candidate_counts(BUDGET.default))])
            sums, counts = kernels.walk_exponential(*args, offsets.astype(np.int64))
        else:
            sums, counts = kernels.walk_averaging(*args, 1 if method == "polygon" else int(candidates))
        out = np.zeros((self.n_vertices, 3)) if fallback is None else fallback.copy()
        has = counts > 0
        out[has] = sums[has] / counts[has, None]
        return out

    def dihedrals(self, pose: np.ndarray, normals: np.ndarray | None = None) -> np.ndarray:
        """Signed angles (A,) per tree arc in schedule order: the rotation about the shared
        edge u -> w of an (n, 3) pose that takes the parent face's unit normal to the child's,
        in (-pi, pi]; 0 at the root arcs. `normals`: the pose's unit face normals (m, 3), when
        known."""
        if normals is None:
            normals = topology.face_normals(self.faces, pose)[0]
        return self.hinge_motion(*[topology.edge_hinge_angles(self.graph, self.edges, normals, pose)] * 2)[0]

    def hinge_motion(self, edge_angles0: np.ndarray, edge_angles1: np.ndarray,
                     lane=None) -> tuple[np.ndarray, np.ndarray]:
        """Per tree arc (A,): pose0's `dihedrals` and their change to pose1's, the shorter way
        round (in [-pi, pi)), from each pose's hinge angle per edge (E,)
        (`topology.edge_hinge_angles`, which every walk of one graph shares); one pass, half of
        it on `lane` (an executor) when given."""
        angle0, change = np.zeros(self.arc_face.size), np.zeros(self.arc_face.size)

        def fill(start: int, stop: int) -> None:
            kernels.hinge_motion(edge_angles0, edge_angles1, self.edges, self.arc_face, self.arc_parent, self.arc_u,
                                 self.arc_euw, angle0, change, start, stop)

        _halves(lane or _Inline())(fill, angle0.size)
        return angle0, change

    def place_hinged(self, first_vertices: np.ndarray, first_directions: np.ndarray, root_normals: np.ndarray,
                     lengths: np.ndarray, angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(corners (m, 3, 3), normals (m, 3)) of every valid face placed by the tree walk
        that turns each child face from its parent about their shared edge by angles (A,)
        (see `dihedrals`); the root faces from first vertices, first-edge directions and unit
        normals (C, 3) each, lengths (E,) exact per face. Faces outside the dual graph stay 0."""
        none = np.zeros((0, 3))
        walked, normals = self.place_fit(first_vertices, first_directions, root_normals, lengths, angles,
                                         np.zeros((0, 3), dtype=np.int64), none, none)
        corners = np.zeros((self.faces.shape[0], 3, 3))
        corners[self.arc_face] = walked
        out = np.zeros((self.faces.shape[0], 3))
        out[self.arc_face] = normals
        return corners, out

    def place_fit(self, first_vertices: np.ndarray, first_directions: np.ndarray, root_normals: np.ndarray,
                  lengths: np.ndarray, angles: np.ndarray, arc_local: np.ndarray, rhs: np.ndarray,
                  sums: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The walk of `place_hinged` in walk order (`arc_face`), (corners (A, 3, 3), normals
        (A, 3)), each placed face added to a least-squares fit's sums as it is placed (rhs, sums
        (nu, 3), `LeastSquaresSolver.accumulators`; arc_local (A, 3): each tree face's vertices
        in the solver's numbering; no rows: nothing added; `kernels.walk_tree`)."""
        return kernels.walk_tree(
            np.ascontiguousarray(first_vertices, dtype=np.float64), np.ascontiguousarray(first_directions),
            np.ascontiguousarray(root_normals), lengths[self.root_edge], self.forest.comp_start,
            self.arc_parent_arc, self.arc_cu, self.arc_cw, self.arc_cx, self.parent_cu, self.parent_cw,
            self.arc_euw, self.arc_eux, self.arc_ewx, lengths, angles, arc_local, rhs, sums)

    def candidate_counts(self, budget: int) -> np.ndarray:
        """Final candidate count per vertex under the exponential algorithm, from the topology
        alone; raises BudgetExceededError as soon as the total passes `budget`."""
        count = np.zeros(self.n_vertices, dtype=object)
        total = 0
        starts = self.forest.comp_start
        for c in range(self.n_components):
            for v in (self.root_u[c], self.root_w[c]):
                count[v] += 1
                total += 1
            for a in range(starts[c], starts[c + 1]):
                new = count[self.arc_u[a]] * count[self.arc_w[a]]
                count[self.arc_x[a]] += new
                total += new
                if total > budget:
                    raise BudgetExceededError(
                        f"the exponential algorithm needs more than {budget:,} candidate coordinates on this "
                        f"mesh ({self.faces.shape[0]} faces); use method 'averaging' or raise the budget",
                        field="method",
                    )
        return count.astype(np.int64)


class MeshMorph:
    """Morph of a triangle mesh between two poses in shape space; built once, evaluated at any t.

    Parameters
    ----------
    faces : (m, 3) int, vertex indices per triangle (any winding; need not be consistent)
    pose0, pose1 : (n, 3) float, vertex positions with one correspondence
    method : 'auto' | 'polygon' | 'lsq' | 'averaging' | 'exponential' | 'linear'
        'auto' is 'polygon' for a triangulated polygon, else 'lsq'.
    align : bool, rigidly align pose1 onto pose0 first and map frames back along the screw
        motion of the alignment (a mesh moved rigidly morphs along exactly that motion)
    weld : bool or float
        Merge vertices coincident in both poses (UV seams) before building the dual graph;
        a float is the tolerance, True means 1e-9 of the bounding-box diagonal. Frames are
        always returned in the caller's vertex order.
    candidates : int, the averaging budget K (candidates kept per vertex and paired per arc)
    budget : int, most candidate coordinates the exponential algorithm may compute
    iterations : int, local/global refinement iterations of 'lsq' (0 = the plain fit)
    first_edges : int
        The paper's remedy for its order dependence (Section 6): decode from this many root
        faces per component, chosen by farthest-point sampling, and average the results.
    cache : a `shapespace.cache.TopologyCache`: the pose-independent part (edges, dual graph,
        the 'lsq' factorisation) is looked up by the hash of the welded faces, the valid-face
        mask, the vertex count, the method and the options, and kept there on a miss;
        `cache_status` is then "hit" or "miss" (None without a cache). Frames are the same.

    Examples
    --------
    >>> faces = [[0, 1, 2], [0, 2, 3]]
    >>> flat = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    >>> folded = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]]
    >>> m = MeshMorph(faces, flat, folded, align=False)
    >>> m.method
    'polygon'
    >>> float(np.round(np.linalg.norm(m(0.5)[3] - m(0.5)[0]), 12))
    1.0
    """

    def __init__(self, faces, pose0, pose1, *, method: str = "auto", align: bool = True,
                 weld: bool | float = WELD_DEFAULT, candidates: int = CANDIDATES.default, budget: int = BUDGET.default,
                 iterations: int = ITERATIONS.default, first_edges: int = FIRST_EDGES.default, roots=None,
                 cache: TopologyCache | None = None):
        registered_method(method)
        candidates, budget = CANDIDATES.check(candidates), BUDGET.check(budget)
        self.iterations = ITERATIONS.check(iterations)
        first_edges = FIRST_EDGES.check(first_edges)
        self.pose0 = validation.points("pose0", pose0)
        n = self.pose0.shape[0]
        self.pose1 = validation.points("pose1", pose1, n)
        self.faces = validation.faces(faces, n)
        self.keep, self.inverse = self._weld(weld)
        self._welded = self.keep.size < n  # else frames are already in the caller's order
        p0, p1, faces_w = ((self.pose0[self.keep], self.pose1[self.keep], self.inverse[self.faces]) if self._welded
                           else (self.pose0, self.pose1, self.faces))
        self.cache_status: str | None = None
        shared = key = None
        # two lanes: pose1's shading and the spanning forest (compiled, without the GIL) on a
        # helper thread; pose0's shading, the repairs, the connectivity (on a miss), the
        # alignment, pose1's aligned normals, both poses' hinge angles (which need the graph, not
        # the tree) and edge lengths here; the forest's weights, its walk schedule and the tree's
        # hinge motion half on each
        with (ThreadPoolExecutor(1, thread_name_prefix="shapespace-prepare") if faces_w.shape[0] >= LANE_FACES
              else _Inline()) as helper:
            other = helper.submit(topology.face_shading, faces_w, p1)
            duplicates = helper.submit(topology.duplicate_faces, faces_w)
            shading = [topology.face_shading(faces_w, p0)]  # (normals, doubled areas, edges' squares)
            caching = cache is not None and cache.enabled
            if caching:  # the faces hashed while the helper finds the duplicates
                keyed = TopologyKey(faces_w, p0.shape[0], method, {"candidates": candidates, "budget": budget,
                                                                   "iterations": self.iterations,
                                                                   "first_edges": first_edges})
            shading.append(other.result())
            repair = topology.repair_faces(faces_w, (p0, p1), shading=shading, duplicates=duplicates.result())
            if caching:
                key = keyed.with_valid(repair.valid)
                shared = cache.get(key)
                self.cache_status = "miss" if shared is None else "hit"
            factoring = self._factor_early(method, faces_w, repair.valid, p0.shape[0], shared)
            # a factorisation running has the other core: the forest is then built here too
            lane = helper if factoring is None else _Inline()
            try:
                edges, face_edges, graph = (topology.connectivity(faces_w, repair.valid) if shared is None
                                            else (shared.edges, shared.face_edges, shared.graph))
                weights = topology.dihedral_change(graph.arcs, shading[0][0], shading[1][0], _halves(lane))
                forest = lane.submit(topology.spanning_forest, faces_w.shape[0], repair.valid, graph, weights, roots)
                placed = (topology.placed_vertices(faces_w, repair.valid, p0.shape[0]) if shared is None
                          else shared.placed)
                if align:
                    some = placed.any() and not placed.all()  # else all points (no copies of every vertex)
                    self.alignment = RigidAlignment.fit(p0[placed] if some else p0, p1[placed] if some else p1,
                                                        motion="screw")
                else:
                    self.alignment = RigidAlignment.identity("screw")
                self._p0, self._p1 = p0, self.alignment.apply(p1)
                # the aligned pose1's normals: pose1's turned by the alignment (not recomputed)
                normals1 = np.ascontiguousarray(self.alignment.rotation.apply(shading[1][0]))
                hinges = [topology.edge_hinge_angles(graph, edges, normals, pose)
                          for normals, pose in ((shading[0][0], self._p0), (normals1, self._p1))]
                lengths = [topology.edge_lengths(edges, pose) for pose in (self._p0, self._p1)]
                self.space = MeshSpace(faces_w, (p0, p1), roots, repair=repair, connectivity=(edges, face_edges, graph),
                                       is_polygon=None if shared is None else shared.is_polygon, weights=weights,
                                       forest=forest.result(), lane=lane)
                self.space.__dict__["placed"] = placed
                self.spaces = [self.space] if first_edges == 1 else [
                    self.space.with_roots(r) for r in self.space.farthest_roots(p0, int(first_edges))]
                self.point0 = self.space.encode(self._p0, shading[0][0], lengths[0])  # _p0 is p0
                self.point1 = self.space.encode(self._p1, normals1, lengths[1])
                self.method = self._resolve(method)
                self.candidates = int(candidates)
                if self.method == "exponential":
                    self._offsets = [np.concatenate([[0], np.cumsum(space.candidate_counts(budget))]).astype(np.int64)
                                     for space in self.spaces]
                self._roots = [self._root_motion(space) for space in self.spaces]
                self._hinges = [self._hinge_motion(space, *hinges, lane) for space in self.spaces]
                if self.method == "lsq":
                    if shared is not None and shared.solver is not None:
                        self.__dict__["solver"] = shared.solver
                    elif factoring is not None:
                        self.__dict__["solver"] = factoring.result()
                    elif key is not None:  # built where the cache can free it (shapespace/cache.py)
                        self.__dict__["solver"] = cache.build(self._new_solver)
                    else:
                        self.solver
                if key is not None and shared is None:
                    space = self.space
                    cache.put(key, Topology(space.edges, space.face_edges, space.graph, space.is_polygon, placed,
                                            self.__dict__.get("solver")))
            finally:
                if factoring is not None and not factoring.done():
                    factoring.exception()  # a build that failed waits for its factorisation: no work left behind

    @staticmethod
    def _factor_early(method: str, faces: np.ndarray, valid: np.ndarray, n: int, shared) -> Future | None:
        """The 'lsq' factorisation of welded faces (m, 3) with their valid mask (m,), started on a
        thread of its own when the morph will need it and nothing cached has it: CHOLMOD runs
        without the GIL (`shapespace.cholmod`), so it overlaps the pose-dependent preparation.
        None for the other methods (and 'auto' on what may be a polygon), a cached factor, and a
        backend whose factor must stay on its thread (SuperLU)."""
        likely = method == "lsq" or (method == "auto" and (faces.shape[0] != n - 2 or not valid.all()))
        if not likely or (shared is not None and shared.solver is not None) or lsq.Factor.backend_thread_bound(
                lsq.default_backend()):
            return None
        pool = ThreadPoolExecutor(1, thread_name_prefix="shapespace-factor")
        try:
            return pool.submit(LeastSquaresSolver, faces, valid, n)
        finally:
            pool.shutdown(wait=False)  # its thread ends when the factorisation is done

    def _weld(self, weld) -> tuple[np.ndarray, np.ndarray]:
        n = self.pose0.shape[0]
        if weld is False or weld is None:
            return np.arange(n), np.arange(n)
        if weld is True:
            diag = float(np.linalg.norm(topology.spans(self.pose0, self.pose1)))
            tol = 1e-9 * diag if diag > 0 else 1e-12
        else:
            tol = float(weld)
            if not np.isfinite(tol) or tol <= 0:
                raise validation.InputShapeError(f"weld tolerance must be a positive number, got {weld!r}",
                                                 field="weld")
            extent = float(np.max(topology.spans(self.pose0, self.pose1)))
            if extent / tol > 1e15:
                raise validation.InputShapeError(
                    f"weld tolerance {tol:g} is too small for a mesh {extent:g} across: the extent / tolerance "
                    "ratio must stay below 1e15 (float64 cannot resolve finer)", field="weld")
        return topology.weld((self.pose0, self.pose1), tol)

    def _resolve(self, method: str) -> str:
        if method == "auto":
            return "polygon" if self.space.is_polygon else "lsq"
        if method == "polygon" and not self.space.is_polygon:
            raise TopologyError(
                "method 'polygon' needs a triangulated polygon (every vertex on one boundary, "
                "n - 2 faces, 2n - 3 edges, a dual tree); use 'averaging' or 'auto'", field="method")
        return method

    @property
    def diagnostics(self) -> dict:
        """Counts of what was repaired, and how the mesh was decoded."""
        s = self.space
        return {
            "method": self.method,
            "vertices": int(self.pose0.shape[0]),
            "faces": int(self.faces.shape[0]),
            "welded_vertices": int(self.pose0.shape[0] - self.keep.size),
            "duplicate_faces": int(s.repair.duplicate.sum()),
            "degenerate_faces": int(s.repair.degenerate.sum()),
            "nonmanifold_edges": int(s.graph.nonmanifold_edges),
            "components": s.n_components,
            "unplaced_vertices": int((~s.placed).sum()),
        }

    def target_lengths(self, t: float) -> np.ndarray:
        """Interpolated edge lengths (E,) at scalar t, in `space.edges` order."""
        return (1.0 - t) * self.point0.edge_lengths + t * self.point1.edge_lengths

    def target_normals(self, t: float) -> np.ndarray:
        """Interpolated unit face normals (m, 3) at scalar t in pose0's frame (zero for faces
        outside the graph): each normal turned with its face, the root face's by its frame's
        rotation and every other face's from its parent's about their shared edge (the walk of
        `spaces[0]`)."""
        return self.point_at(t).normals

    def __call__(self, times) -> np.ndarray:
        """Vertex positions at `times`, in the caller's vertex order: (T, n, 3), or (n, 3) for a scalar.
        At t = 0 and t = 1 they are pose0 and pose1 themselves (`input_at`)."""
        t, scalar = validation.times(times)
        frames = np.empty((t.size, self.pose0.shape[0], 3))
        inner = (t != 0.0) & (t != 1.0)
        frames[t == 0.0] = self.pose0
        frames[t == 1.0] = self.pose1
        if inner.any():
            decode = self._decode_lsq if self.method == "lsq" else self._decode
            decoded = np.stack([decode(float(tk)) for tk in t[inner]])
            frames[inner] = self._caller_order(self.alignment.unalign(decoded, t[inner]))
        return frames[0] if scalar else frames

    def input_at(self, t: float) -> np.ndarray | None:
        """The frame (n, 3) at scalar t when t is an end, 0 or 1: a copy of pose0 or pose1 as given;
        None at any other t.

        Decoding an end's shape-space point rebuilds that pose in exact arithmetic: every face is
        placed as a rigid copy of itself there (its lengths and hinge angles are the pose's own).
        'polygon' and 'lsq' (which solves a system its pose satisfies exactly) give it back to
        rounding; the walks of 'averaging' and 'exponential' can drift from it on a large mesh
        (averaging, a 10,000-vertex tube 1 long: 0.02 at K = 1, 0.7 at K = 4). The pose itself is
        that frame without the rounding or the drift, and without the solve: a morph passes
        through its inputs exactly, seam vertices the weld merged included."""
        if not self.is_end(t):
            return None
        return (self.pose0 if t == 0.0 else self.pose1).copy()

    @staticmethod
    def is_end(t: float) -> bool:
        """Whether scalar t is 0 or 1, where the frame is an input pose (`input_at`)."""
        return t == 0.0 or t == 1.0

    @cached_property
    def solver(self) -> LeastSquaresSolver:
        """The factorised least-squares system of 'lsq' (built once, on first use)."""
        return self._new_solver()

    def _new_solver(self) -> LeastSquaresSolver:
        return LeastSquaresSolver(self.space.faces, self.space.valid, self.space.n_vertices)

    def _root_motion(self, space: MeshSpace) -> tuple:
        """Per component of `space`: first vertex at t = 0 and 1, and the rotation of the root
        face's frame (first edge, normal) at t = 0 with its rotation vector to t = 1.

        The first-edge direction is interpolated with its face, as the frame's rotation by
        quaternion SLERP. For an edge perpendicular to the motion's axis this is the paper's
        SLERP of the direction; unlike it, it also follows any edge of a rigidly rotating
        part exactly (a fold about a hinge not perpendicular to the first edge)."""
        roots = space.forest.roots

        def frame(pose):
            e1, _ = normalize(pose[space.root_w] - pose[space.root_u])
            n, _ = topology.face_normals(space.faces[roots], pose)
            return Rotation.from_matrix(np.stack([e1, np.cross(n, e1), n], axis=2))

        r0, r1 = frame(self._p0), frame(self._p1)
        return self._p0[space.root_u], self._p1[space.root_u], r0, (r1 * r0.inv()).as_rotvec()

    def _hinge_motion(self, space: MeshSpace, edge_angles0: np.ndarray, edge_angles1: np.ndarray,
                      lane) -> tuple[np.ndarray, np.ndarray]:
        """Per tree arc of `space` (A,): the dihedral angle at t = 0 and its change to t = 1,
        the shorter way round (in [-pi, pi)), from each pose's hinge angle per edge (E,)
        (`topology.edge_hinge_angles`), half of them on `lane`."""
        a0, change = space.hinge_motion(edge_angles0, edge_angles1, lane)
        # a half turn is as short one way as the other: turn every such hinge the same way
        # about its edge oriented along a fixed direction, so parallel hinges (a fold by pi
        # crossed by the tree at several arcs) agree
        half = np.abs(change) > np.pi - _HALF_TURN_TOL
        if half.any():
            axis = self._p0[space.arc_w[half]] - self._p0[space.arc_u[half]]
            change[half] = np.where(axis @ _REFERENCE >= 0.0, np.pi, -np.pi)
        return a0, change

    def placed_at(self, t: float, space: int = 0) -> tuple[MeshPoint, np.ndarray]:
        """The interpolated shape-space point at scalar t (in pose0's frame) with the first
        vertices and edges of `spaces[space]`, and the corners (m, 3, 3) of every face placed
        by that space's walk.

        Lengths and first vertices are lerped, the root face's frame (first edge, normal) is
        turned by quaternion SLERP, and every other face turns with its parent about their
        shared edge by its lerped dihedral angle: a normal turning by about pi has no defined
        great circle of its own, but its face's hinge angle does, so the walk is continuous
        in t and exact (every face a rigid copy) for folds and rigid motions."""
        first, frame, lengths, angles = self._targets(t, space)
        corners, normals = self.spaces[space].place_hinged(first, frame[:, :, 0], frame[:, :, 2], lengths, angles)
        return MeshPoint(first, frame[:, :, 0], lengths, normals), corners

    def _targets(self, t: float, space: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """What the walk of `spaces[space]` places at scalar t (`placed_at`): first vertices
        (C, 3), root frames (C, 3, 3) (columns: first edge, its perpendicular, normal), edge
        lengths (E,) and hinge angles (A,)."""
        first0, first1, rot0, delta = self._roots[space]
        angle0, change = self._hinges[space]
        first = (1.0 - t) * first0 + t * first1
        frame = (Rotation.from_rotvec(t * delta) * rot0).as_matrix()
        return first, frame, self.target_lengths(t), angle0 + t * change

    def point_at(self, t: float, space: int = 0) -> MeshPoint:
        """The interpolated shape-space point at scalar t (in pose0's frame), with the first
        vertices and edges of `spaces[space]` (see `placed_at`)."""
        return self.placed_at(t, space)[0]

    def _decode(self, t: float) -> np.ndarray:
        """Vertex positions (k, 3) at t in the aligned frame, for the welded vertices."""
        linear = (1.0 - t) * self._p0 + t * self._p1
        if self.method == "linear":
            return linear
        offsets = getattr(self, "_offsets", [None] * len(self.spaces))
        return np.mean([space.decode(self.point_at(t, i), self.method, candidates=self.candidates, fallback=linear,
                                     offsets=off) for i, (space, off) in enumerate(zip(self.spaces, offsets))], axis=0)

    def frames(self, times, walks: dict[float, Future] | None = None) -> Iterator[np.ndarray]:
        """Each frame (n, 3) at `times` in turn, in the caller's vertex order, equal to `self(t)`.

        For 'lsq' the decoding is two stages: the tree walk and the fit's right-hand side
        (compiled kernels that release the GIL), then the least-squares solve. From the first
        frame between the ends on, the next frame's first stage runs on a helper thread while
        this frame is solved, so a stream of frames uses two cores. The ends (t = 0, 1) are the
        poses themselves (`input_at`), neither walked nor solved. `walks` ({t: Future of
        `walk(t)[t]`}) holds first stages begun elsewhere; each is taken out of it when used."""
        t, _ = validation.times(times)
        if self.method != "lsq":
            for tk in t:
                yield self(float(tk))
            return
        walks = {} if walks is None else walks
        inner = [tk for tk in t.tolist() if not self.is_end(tk)]
        mats, shift = self.alignment.motions(np.asarray(inner, dtype=np.float64))
        with ThreadPoolExecutor(1, thread_name_prefix="shapespace-walk") as walker:
            def ahead_of(i) -> Future:
                begun = walks.pop(inner[i], None)
                return walker.submit(self._place_lsq, inner[i]) if begun is None else begun

            ahead = None
            i = 0
            for tk in t.tolist():
                if self.is_end(tk):
                    yield self.input_at(tk)
                    continue
                placed = (ahead_of(0) if ahead is None else ahead).result()
                if i + 1 < len(inner):
                    ahead = ahead_of(i + 1)
                frame = self._decode_lsq(tk, placed)[None]
                yield self._caller_order(self.alignment.move(frame, mats[i:i + 1], shift[i:i + 1]))[0]
                i += 1

    def walk(self, times) -> dict[float, tuple]:
        """The first decoding stage of 'lsq' (`frames`) at each of `times`, {t: walk}: for
        `anchored` and then `solved`. The ends are walked too when asked (`frames` answers them
        without their walk)."""
        t, _ = validation.times(times)
        return {tk: self._place_lsq(tk) for tk in t.tolist()}

    def walk_one(self, t: float) -> tuple:
        """`walk([t])[t]`: the first decoding stage of 'lsq' at scalar t."""
        return self._place_lsq(t)

    def solved(self, t: float, walked: tuple) -> np.ndarray:
        """The 'lsq' frame (n, 3) at scalar t in the caller's vertex order from its walk `walked`
        (`walk(t)[t]`): the second stage of `frames`, equal to `self(t)`."""
        mats, shift = self.alignment.motions(np.array([t], dtype=np.float64))
        return self._caller_order(self.alignment.move(self._decode_lsq(t, walked)[None], mats, shift))[0]

    def anchored(self, t: float, walked: tuple) -> np.ndarray:
        """The frame (n, 3) at scalar t of 'lsq', in the caller's vertex order, before its solve:
        every used vertex at the mean of its copies placed by the walk `walked` (from `walk`),
        the rest linear: the decoded frame to rounding at the ends, and near it between them,
        where the solve reconciles the copies. The solve cannot make a finite frame non-finite
        (its matrix depends on the faces alone), so checking this frame checks the decoding."""
        out = self._with_linear(t, walked[1][1])
        mats, shift = self.alignment.motions(np.array([t]))
        return self._caller_order(self.alignment.move(out[None], mats, shift))[0]

    def _caller_order(self, frames: np.ndarray) -> np.ndarray:
        """Frames (T, k, 3) of the welded vertices as (T, n, 3) in the caller's vertex order (the
        frames themselves when nothing was welded)."""
        return frames[:, self.inverse] if self._welded else frames

    def _with_linear(self, t: float, used: np.ndarray) -> np.ndarray:
        """Welded vertex positions (k, 3) at scalar t: the solver's used vertices at `used`
        (nu, 3), the others (in no valid face) moving linearly; `used` itself when every vertex
        is used."""
        if self.solver.used.size == self._p0.shape[0]:
            return used
        out = (1.0 - t) * self._p0 + t * self._p1
        out[self.solver.used] = used
        return out

    def _place_lsq(self, t: float) -> tuple[tuple[np.ndarray, np.ndarray | None], tuple[np.ndarray, np.ndarray]]:
        """The walk of every space at scalar t, straight into the fit's right-hand side and anchors
        (what `LeastSquaresSolver.prepare` returns): ((edge lengths (E,), the first space's face normals
        (m, 3) when the refinement needs them, else None), (right-hand side, anchors))."""
        solver = self.solver
        rhs, sums = solver.accumulators()
        normals = None
        for i, (space, arc_local) in enumerate(zip(self.spaces, self._arc_local)):
            first, frame, lengths, angles = self._targets(t, i)
            _, walked = space.place_fit(first, frame[:, :, 0], frame[:, :, 2], lengths, angles, arc_local, rhs, sums)
            if i == 0 and self.iterations:
                normals = np.zeros((space.faces.shape[0], 3))
                normals[space.arc_face] = walked
        return (lengths, normals), solver.prepared(rhs, sums, len(self.spaces))

    @cached_property
    def _arc_local(self) -> list[np.ndarray]:
        """Per space: its tree faces' vertices (A, 3) in walk order, in the solver's numbering."""
        return [self.solver.local_vertices(space.faces, space.arc_face) for space in self.spaces]

    def _decode_lsq(self, t: float, placed: tuple | None = None) -> np.ndarray:
        """Vertex positions (k, 3) at t by the least-squares reconstruction of the walks `placed`
        (`_place_lsq(t)`, walked here when None), one frame at a time (a back-substitution is
        fastest with the three coordinate columns alone)."""
        solver, valid = self.solver, self.space.valid
        (lengths, normals), prepared = self._place_lsq(t) if placed is None else placed
        x = solver.solve_prepared(prepared)[None]
        if self.iterations:
            rest = rest_triangles(self.space.face_edges[valid], lengths[None])
            x = solver.refine(x, rest, normals[valid][None], self.iterations)
        return self._with_linear(t, x[0])


def morph_mesh(faces, pose0, pose1, times, *, method: str = "auto", align: bool = True, **options) -> np.ndarray:
    """Vertex positions (len(times), n, 3) of the shape-space morph of a mesh between two poses.

    A one-call convenience around `MeshMorph` (which takes the same keyword options).
    """
    t, _ = validation.times(times)
    return MeshMorph(faces, pose0, pose1, method=method, align=align, **options)(t)
