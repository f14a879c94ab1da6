"""The mesh shape space (paper Sections 3, 5 and 6): its points and the structure they are read on.

A point (`MeshPoint`) holds, per connected piece of the dual graph, the first vertex and the
direction of the first edge; and, for the whole mesh, every edge length and every face's unit
normal. `MeshSpace` is what one mesh's decoding walks: the repaired faces, the edge table, the
dual graph, a spanning forest of it and the depth-first placement schedule of the forest's arcs;
its walks (`decode`, `place_hinged`, `place_fit`) are the compiled kernels every mesh method
decodes with (`shapespace.decoders`).

Two-lane work: a kernel whose entries are independent fills half of its rows on a helper thread
(`halves`), the same result bit for bit; `Inline` is the helper of a morph that has no second
lane to give.
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import Future
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from . import kernels, topology
from .errors import BudgetExceededError
from .options import BUDGET, CANDIDATES
from .sphere import normalize, to_spherical

def halves(lane) -> Callable[[Callable[[int, int], None], int], None]:
    """How to run fill(start, stop) over range(count) on two lanes: the second half on `lane`
    (a helper thread's executor, or `Inline`), the first here, at once. For kernels whose
    entries are independent (each writes its own rows), so the result is the same bit for bit."""
    def run(fill: Callable[[int, int], None], count: int) -> None:
        half = count // 2
        other = lane.submit(fill, half, count)
        fill(0, half)
        other.result()
    return run


class Inline:
    """An executor that runs each call at once on the caller's thread: the helper lane of a
    small mesh, where a thread costs more than it saves, and of a morph whose factorisation has
    the other core (`shapespace.mesh.LANE_FACES`)."""

    def __enter__(self) -> "Inline":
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
        (`topology.connectivity`, or a cached `shapespace.cache.Precompute`'s), when known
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

        halves(lane or Inline())(fill, order.size)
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
        fallback = np.zeros((self.n_vertices, 3)) if fallback is None else fallback
        if method == "exponential":
            if offsets is None:
                offsets = np.concatenate([[0], np.cumsum(self.candidate_counts(BUDGET.default))])
            return self.exponential_walk(point, offsets.astype(np.int64), fallback)
        return self.averaged_walk(point, 1 if method == "polygon" else int(candidates), fallback)

    def averaged_walk(self, point: MeshPoint, candidates: int, fallback: np.ndarray) -> np.ndarray:
        """Vertex positions (n, 3) of `point` by the averaging walk with budget K = `candidates`
        (1: the polygon walk), `fallback` (n, 3) where no valid face places a vertex."""
        return self._averaged(kernels.walk_averaging(*self._walk_args(point), int(candidates)), fallback)

    def exponential_walk(self, point: MeshPoint, offsets: np.ndarray, fallback: np.ndarray) -> np.ndarray:
        """Vertex positions (n, 3) of `point` by the exponential walk, each vertex's candidate
        slots from `offsets` (n + 1,) int64 (the cumulative `candidate_counts`), `fallback` (n, 3)
        where no valid face places a vertex."""
        return self._averaged(kernels.walk_exponential(*self._walk_args(point), offsets), fallback)

    def _walk_args(self, point: MeshPoint) -> tuple:
        return (self.n_vertices, self.root_u, self.root_w, point.first_vertices, point.first_directions,
                point.edge_lengths[self.root_edge], self.forest.comp_start, self.arc_u, self.arc_w, self.arc_x,
                self.arc_face, self.arc_euw, self.arc_eux, self.arc_ewx, point.edge_lengths, point.normals)

    @staticmethod
    def _averaged(walked: tuple[np.ndarray, np.ndarray], fallback: np.ndarray) -> np.ndarray:
        sums, counts = walked
        out = fallback.copy()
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

        halves(lane or Inline())(fill, angle0.size)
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
