"""Mesh shape space (paper Sections 3, 5 and 6) and the morph object built on it.

`MeshMorph` prepares what every method shares (the weld, the repairs, the dual graph and its
spanning forest, the alignment and the two shape-space points, `shapespace.mesh_space`) and
hands the rest to its method's decoder. A point of the space holds, per connected piece of the dual graph, the first vertex and the
direction of the first edge; and, for the whole mesh, every edge length and every face's unit
normal. Morphing lerps lengths and first vertices; the normals turn with their faces: the
root face's frame (first edge, normal) by quaternion SLERP, and every other face from its
parent in the spanning tree about their shared edge, by the lerped dihedral angle (a normal
turning by about pi has no great circle of its own, and half way it could lie along its
face's shared edge, where placement is singular; a hinge angle has neither problem). Decoding
walks a spanning tree of the dual graph, placing each face's third vertex from its shared
edge, its two target lengths and its target normal; how the walk becomes a frame is the
method's (`shapespace.decoders`, registered in `shapespace.methods`):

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

from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor

import numpy as np
from scipy.spatial.transform import Rotation

from . import topology, validation
from .alignment import RigidAlignment
from .cache import Precompute, PrecomputeCache, TopologyKey
from .mesh_space import Inline, MeshPoint, MeshSpace, halves
from .methods import OPTIONS
from .methods import method as registered_method
from .sphere import normalize

__all__ = ["LANE_FACES", "WELD_DEFAULT", "MeshMorph", "MeshPoint", "MeshSpace", "morph_mesh"]

_HALF_TURN_TOL = 1e-9
_REFERENCE = np.array([0.5773502691896258, 0.6172133998483676, 0.5345224838248488])

WELD_DEFAULT = True
"""Every front end welds by default: exported meshes split vertices at UV and normal seams, and a
weld at 1e-9 of the bounding-box diagonal merges nothing else."""


LANE_FACES = 5_000
"""From this many faces a morph prepares in two lanes (`MeshMorph`) unless work its method began
(a factorisation) has the other core; below it one thread is faster (measured in alternating
builds: the figures are in the commit that set it)."""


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
    **options : the method options of `shapespace.methods.OPTIONS`, each an int checked against
        its range (a missing one takes its default; an unknown keyword is a TypeError):
        candidates, the averaging budget K (candidates kept per vertex and paired per arc);
        budget, most candidate coordinates the exponential algorithm may compute; iterations,
        local/global refinement iterations of 'lsq' (0 = the plain fit); first_edges, the
        paper's remedy for its order dependence (Section 6): decode from this many root faces
        per component, chosen by farthest-point sampling, and average the results.
    cache : a `shapespace.cache.PrecomputeCache`: the pose-independent part (edges, dual graph,
        what the decoder keeps: the 'lsq' factorisation) is looked up by the hash of the welded
        faces, the valid-face mask, the vertex count, the method and the options, and kept there
        on a miss;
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
                 weld: bool | float = WELD_DEFAULT, roots=None, cache: PrecomputeCache | None = None, **options):
        chooser = registered_method(method).decoder
        unknown = sorted(set(options) - set(OPTIONS))
        if unknown:
            raise TypeError(f"MeshMorph() got an unexpected keyword argument {unknown[0]!r}")
        self.options = {name: option.check(options[name]) if name in options else option.default
                        for name, option in OPTIONS.items()}
        """every method option's value (`shapespace.methods.OPTIONS`), checked"""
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
              else Inline()) as helper:
            other = helper.submit(topology.face_shading, faces_w, p1)
            duplicates = helper.submit(topology.duplicate_faces, faces_w)
            shading = [topology.face_shading(faces_w, p0)]  # (normals, doubled areas, edges' squares)
            caching = cache is not None and cache.enabled
            if caching:  # the faces hashed while the helper finds the duplicates
                keyed = TopologyKey(faces_w, p0.shape[0], method, self.options)
            shading.append(other.result())
            repair = topology.repair_faces(faces_w, (p0, p1), shading=shading, duplicates=duplicates.result())
            if caching:
                key = keyed.with_valid(repair.valid)
                shared = cache.get(key)
                self.cache_status = "miss" if shared is None else "hit"
            begun = chooser.begin(faces_w, repair.valid, p0.shape[0], shared, self.options)
            # work begun (a factorisation) has the other core: the forest is then built here too
            lane = helper if begun is None else Inline()
            try:
                edges, face_edges, graph = (topology.connectivity(faces_w, repair.valid) if shared is None
                                            else (shared.edges, shared.face_edges, shared.graph))
                weights = topology.dihedral_change(graph.arcs, shading[0][0], shading[1][0], halves(lane))
                forest = lane.submit(topology.spanning_forest, faces_w.shape[0], repair.valid, graph, weights, roots)
                placed = (topology.placed_vertices(faces_w, repair.valid, p0.shape[0]) if shared is None
                          else shared.placed)
                if align:
                    some = placed.any() and not placed.all()  # else all points (no copies of every vertex)
                    self.alignment = RigidAlignment.fit(p0[placed] if some else p0, p1[placed] if some else p1,
                                                        motion="screw")
                else:
                    self.alignment = RigidAlignment.identity("screw")
                self.start_pose, self.end_pose = p0, self.alignment.apply(p1)
                """the welded poses (k, 3) the space is decoded between: pose0 and the aligned pose1"""
                self.given_pose1 = p1
                """the welded pose1 (k, 3) as given, before the alignment"""
                # the aligned pose1's normals: pose1's turned by the alignment (not recomputed)
                normals1 = np.ascontiguousarray(self.alignment.rotation.apply(shading[1][0]))
                hinges = [topology.edge_hinge_angles(graph, edges, normals, pose)
                          for normals, pose in ((shading[0][0], self.start_pose), (normals1, self.end_pose))]
                lengths = [topology.edge_lengths(edges, pose) for pose in (self.start_pose, self.end_pose)]
                self.space = MeshSpace(faces_w, (p0, p1), roots, repair=repair, connectivity=(edges, face_edges, graph),
                                       is_polygon=None if shared is None else shared.is_polygon, weights=weights,
                                       forest=forest.result(), lane=lane)
                self.space.__dict__["placed"] = placed
                first_edges = self.options["first_edges"]
                self.spaces = [self.space] if first_edges == 1 else [
                    self.space.with_roots(r) for r in self.space.farthest_roots(p0, first_edges)]
                self.point0 = self.space.encode(self.start_pose, shading[0][0], lengths[0])  # start_pose is p0
                self.point1 = self.space.encode(self.end_pose, normals1, lengths[1])
                decoder = chooser.chosen(self.space)
                self.method = decoder.name
                """the method that decodes (`auto` resolved)"""
                self._roots = [self._root_motion(space) for space in self.spaces]
                self._hinges = [self._hinge_motion(space, *hinges, lane) for space in self.spaces]
                self.decoder = decoder(self, self.options, begun, shared, cache if caching else None)
                """the method's `shapespace.decoders.base.Decoder`: what turns t into frames"""
                if key is not None and shared is None:
                    space = self.space
                    cache.put(key, Precompute(space.edges, space.face_edges, space.graph, space.is_polygon, placed,
                                            self.decoder.cached_part()))
            finally:
                if isinstance(begun, Future) and not begun.done():
                    begun.exception()  # a build that failed waits for what it began: no work left behind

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
            **self.decoder.diagnostics,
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
            decoded = np.stack([self.decoder.decode(float(tk)) for tk in t[inner]])
            frames[inner] = self.caller_order(self.alignment.unalign(decoded, t[inner]))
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

    @property
    def solver(self):
        """The factorised least-squares system of 'lsq' (`shapespace.lsq.LeastSquaresSolver`);
        AttributeError for a method without one."""
        return self.decoder.solver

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

        r0, r1 = frame(self.start_pose), frame(self.end_pose)
        return self.start_pose[space.root_u], self.end_pose[space.root_u], r0, (r1 * r0.inv()).as_rotvec()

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
            axis = self.start_pose[space.arc_w[half]] - self.start_pose[space.arc_u[half]]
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
        first, frame, lengths, angles = self.targets(t, space)
        corners, normals = self.spaces[space].place_hinged(first, frame[:, :, 0], frame[:, :, 2], lengths, angles)
        return MeshPoint(first, frame[:, :, 0], lengths, normals), corners

    def targets(self, t: float, space: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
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

    def frames(self, times, walks: dict[float, Future] | None = None) -> Iterator[np.ndarray]:
        """Each frame (n, 3) at `times` in turn, in the caller's vertex order, equal to `self(t)`:
        the decoder's stream (for 'lsq', the next frame's walk beside this frame's solve). `walks`
        ({t: Future}) holds work for some t begun elsewhere (`first_frame`); each is taken out of
        it when used."""
        t, _ = validation.times(times)
        return self.decoder.frames(t, {} if walks is None else walks)

    def first_frame(self, t: float, after: float | None = None, walks: dict[float, Future] | None = None):
        """The first frame a job computes, at scalar t (not an end), with what the stream answers
        for it (`shapespace.decoders.base.FirstFrame`); `after` is the next time computed, whose
        work may be begun into `walks`."""
        return self.decoder.first_frame(float(t), after, {} if walks is None else walks)

    def caller_order(self, frames: np.ndarray) -> np.ndarray:
        """Frames (T, k, 3) of the welded vertices as (T, n, 3) in the caller's vertex order (the
        frames themselves when nothing was welded)."""
        return frames[:, self.inverse] if self._welded else frames



def morph_mesh(faces, pose0, pose1, times, *, method: str = "auto", align: bool = True, **options) -> np.ndarray:
    """Vertex positions (len(times), n, 3) of the shape-space morph of a mesh between two poses.

    A one-call convenience around `MeshMorph` (which takes the same keyword options).
    """
    t, _ = validation.times(times)
    return MeshMorph(faces, pose0, pose1, method=method, align=align, **options)(t)
