"""`lsq`: every face placed by the walk of the spanning forest, then the vertex positions that
agree best with all placed faces (`shapespace.lsq`), with `iterations` local/global refinements.

The decoder owns the whole pipeline of the method:

- the factorisation of the least-squares system, which depends on the faces alone: taken from
  the topology cache, or started on a thread of its own (`begin`) before the morph's shared
  preparation, which it overlaps (CHOLMOD runs without the GIL), or built where the cache can
  free it (`PrecomputeCache.build`) when the factor is bound to its thread (SuperLU);
- each frame in two stages: the tree walk straight into the fit's right-hand side (compiled,
  without the GIL), then the solve. In a stream (`frames`) the next frame's walk runs on a
  helper thread while this frame is solved, so a stream uses two cores;
- the first frame a job checks (`first_frame`): the check reads the walk's frame before the
  solve (`anchored`: the solve cannot make a finite frame non-finite, its matrix depends on the
  faces alone), while the solve runs on a thread of its own, which then walks the next frame
  once the check has passed.

A factor that must be freed on the thread that built it (SuperLU) is never solved or held on a
thread of the decoder's own: such a thread could hold the morph last, were the job dropped.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from functools import cached_property
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from .. import kernels, lsq, validation
from ..alignment import RigidAlignment
from ..lsq import HeldSolver, LeastSquaresSolver, rest_triangles
from ..options import FIRST_EDGES, ITERATIONS
from .base import Decoder, FirstFrame


class LeastSquares(Decoder):
    name = "lsq"
    summary = ("every face placed by the walk of the minimum spanning tree, then the vertex positions that agree "
               "best with all placed faces (a sparse least-squares fit factorised once per morph)")
    options = (ITERATIONS, FIRST_EDGES)

    @classmethod
    def begin(cls, faces, valid, n_vertices, cached, options) -> Future | None:
        """The factorisation of the welded faces (m, 3) with their valid mask (m,), started on a thread
        of its own; None when the cache has it or the backend's factor must stay on its thread."""
        if (cached is not None and cached.solver is not None) or lsq.Factor.backend_thread_bound(
                lsq.default_backend()):
            return None
        pool = ThreadPoolExecutor(1, thread_name_prefix="shapespace-factor")
        try:
            return pool.submit(LeastSquaresSolver, faces, valid, n_vertices)
        finally:
            pool.shutdown(wait=False)  # its thread ends when the factorisation is done

    def __init__(self, morph, options, begun=None, cached=None, cache=None):
        super().__init__(morph, options, begun, cached, cache)
        self.iterations = options["iterations"]
        if cached is not None and cached.solver is not None:
            self.solver = cached.solver
        elif begun is not None:
            self.solver = begun.result()
        elif cache is not None:  # built where the cache can free it (shapespace/cache.py)
            self.solver = cache.build(self._new_solver)
        else:
            self.solver = self._new_solver()
        self.still = still_vertices(morph, self.solver)
        self.held = HeldSolver(self.solver, self.solver._index[self.still]) if self.still.size else None
        if self.held is not None:
            self._still_start, self._still_end = morph.start_pose[self.still], morph.end_pose[self.still]
            self._still_motion, self._still_rest = still_motion(morph, self.still)
            self._turns = fixes_rotation(self._still_start)
        self._turns_each = self.held is not None and len(morph.spaces) > 1
        """the walk of each root face is moved onto the still vertices in `walk_one`, not the mean in `decode`"""

    @property
    def diagnostics(self) -> dict[str, int]:
        """How many vertices are still between the poses and held on their line (`still_vertices`)."""
        return {"still_vertices": int(self.still.size)}

    @classmethod
    def weight(cls, options):
        """A walk from each root face, and each refinement iteration about 1.5 walks (a local step and a
        back-substitution; 0.75 to 1.3 measured at 10,000 and 40,000 vertices): counted as 2."""
        return float(options["first_edges"] + 2 * options["iterations"])

    def _new_solver(self) -> LeastSquaresSolver:
        space = self.morph.space
        return LeastSquaresSolver(space.faces, space.valid, space.n_vertices)

    def cached_part(self) -> LeastSquaresSolver:
        return self.solver

    def decode(self, t: float, walked: tuple | None = None) -> np.ndarray:
        """Welded vertex positions (k, 3) at t by the least-squares reconstruction of the walk
        `walked` (`walk_one(t)`, walked here when None), one frame at a time (a back-substitution
        is fastest with the three coordinate columns alone)."""
        solver, valid = self.solver, self.morph.space.valid
        (lengths, normals), prepared = self.walk_one(t) if walked is None else walked
        if self.held is None:
            x = solver.solve_prepared(prepared)[None]
            solve = None
        else:
            held = self.held_at(t)
            turn, shift = (np.eye(3), np.zeros(3)) if self._turns_each else self._turn(prepared[1], held)
            # the fit of the walk turned onto the held vertices, solved unturned: with those turned back
            # (held - shift) turn, then turned (a rigid motion leaves the fit's differences unchanged)
            x = self.held.solve_prepared(prepared, (held - shift) @ turn)
            kernels.move_rows(x, turn, shift)
            x = x[None]
            if normals is not None:
                normals = normals @ turn.T
            solve = lambda edges, anchor: self.held.solve(edges, anchor, held[None])  # noqa: E731
        if self.iterations:
            rest = rest_triangles(self.morph.space.face_edges[valid], lengths[None])
            x = solver.refine(x, rest, normals[valid][None], self.iterations, solve)
        return self._with_linear(t, x[0])

    def _turn(self, anchors: np.ndarray, held: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The rigid motion (rotation (3, 3), shift (3,)) that best takes a walk's still vertices, at
        its `anchors` (nu, 3: each vertex at the mean of its copies the walk placed), onto where they
        are `held` (h, 3) (Kabsch). The fit of the walk moved so is the fit moved so, with the same
        edge lengths: the held solve then only reconciles the still part's own small non-rigid motion
        with the walk's, not the slight turn the shape-space path gives the still part as a whole
        (held in the walk's own orientation, the cactus pair's Q at t = 1/2 was 1.67 times its plain
        fit's; turned, 1.12). Fitted to the walk's vertices, not to a plain solve of it, which would
        cost a second back-substitution a frame (fitted to that, the tube-10k's Q at t = 1/2 is 2.88e-7
        instead of 4.72e-7; the cactus's the same). No motion when the still vertices fix no rotation
        (`_turns`)."""
        if not self._turns:
            return np.eye(3), np.zeros(3)
        fit = RigidAlignment.fit(held, anchors[self.held.held])
        turn = fit.rotation.as_matrix()
        return turn, fit.center0 - turn @ fit.center1

    def held_at(self, t: float) -> np.ndarray:
        """The still vertices (h, 3) at scalar t where the decoder must put them, in the frame decoding
        works in (the alignment's motion at t undone), along `still_motion`'s path."""
        m = self.morph
        times = np.array([t], dtype=np.float64)
        start = self._still_start
        if self._still_motion is None:  # they move with the whole: on their line where the rest is decoded
            return (1.0 - t) * start + t * self._still_end
        carried = self._still_motion.unalign(start[None], times)[0] + t * self._still_rest
        mats, shift = m.alignment.motions(times)
        return (carried - shift[0]) @ mats[0] + m.alignment.center0

    def frames(self, times: np.ndarray, walks: dict[float, Future]) -> Iterator[np.ndarray]:
        """Each frame (n, 3) in turn (`Decoder.frames`), the next frame walked on a helper thread
        while this one is solved; the ends are the poses themselves, neither walked nor solved."""
        m = self.morph
        inner = [t for t in times.tolist() if not m.is_end(t)]
        mats, shift = m.alignment.motions(np.asarray(inner, dtype=np.float64))
        with ThreadPoolExecutor(1, thread_name_prefix="shapespace-walk") as walker:
            def ahead_of(i) -> Future:
                begun = walks.pop(inner[i], None)
                return walker.submit(self.walk_one, inner[i]) if begun is None else begun

            ahead = None
            i = 0
            for t in times.tolist():
                if m.is_end(t):
                    yield m.input_at(t)
                    continue
                walked = (ahead_of(0) if ahead is None else ahead).result()
                if i + 1 < len(inner):
                    ahead = ahead_of(i + 1)
                frame = self.decode(t, walked)[None]
                yield m.caller_order(m.alignment.move(frame, mats[i:i + 1], shift[i:i + 1]))[0]
                i += 1

    def walk(self, times) -> dict[float, tuple]:
        """The first stage (`walk_one`) at each of `times`, {t: walk}; the ends are walked too."""
        t, _ = validation.times(times)
        return {tk: self.walk_one(tk) for tk in t.tolist()}

    def walk_one(self, t: float) -> tuple:
        """The walk of every space at scalar t, straight into the fit's right-hand side and anchors
        (what `LeastSquaresSolver.prepare` returns): ((edge lengths (E,), the first space's face
        normals (m, 3) when the refinement needs them, else None), (right-hand side, anchors)).
        With still vertices and several root faces, each space's walk is moved onto them (`_turn`)
        before the walks are averaged, so the fit from several root faces stays the mean of the fits
        from each (one walk is moved by `decode`, where the move costs no arrays of its size)."""
        m, solver = self.morph, self.solver
        each = self._turns_each
        held = self.held_at(t) if each else None
        rhs, sums = solver.accumulators()
        normals = None
        for i, (space, arc_local) in enumerate(zip(m.spaces, self.arc_local)):
            first, frame, lengths, angles = m.targets(t, i)
            own = solver.accumulators() if each else (rhs, sums)
            _, walked = space.place_fit(first, frame[:, :, 0], frame[:, :, 2], lengths, angles, arc_local, *own)
            if each:
                one_rhs, anchors = solver.prepared(*own, 1)
                turn, shift = self._turn(anchors, held)
                walked = walked @ turn.T
                rhs += one_rhs @ turn.T
                sums += anchors @ turn.T + shift  # the anchors themselves: averaged below
            if i == 0 and self.iterations:
                normals = np.zeros((space.faces.shape[0], 3))
                normals[space.arc_face] = walked
        if not each:
            return (lengths, normals), solver.prepared(rhs, sums, len(m.spaces))
        return (lengths, normals), (rhs / len(m.spaces), sums / len(m.spaces))

    @cached_property
    def arc_local(self) -> list[np.ndarray]:
        """Per space: its tree faces' vertices (A, 3) in walk order, in the solver's numbering."""
        return [self.solver.local_vertices(space.faces, space.arc_face) for space in self.morph.spaces]

    def solved(self, t: float, walked: tuple) -> np.ndarray:
        """The frame (n, 3) at scalar t in the caller's vertex order from its walk `walked`
        (`walk_one(t)`): the second stage of `frames`, equal to `morph(t)`."""
        m = self.morph
        mats, shift = m.alignment.motions(np.array([t], dtype=np.float64))
        return m.caller_order(m.alignment.move(self.decode(t, walked)[None], mats, shift))[0]

    def anchored(self, t: float, walked: tuple) -> np.ndarray:
        """The frame (n, 3) at scalar t, in the caller's vertex order, before its solve: every used
        vertex at the mean of its copies placed by the walk `walked`, the rest linear: the decoded
        frame to rounding at the ends, and near it between them, where the solve reconciles the
        copies. The solve cannot make a finite frame non-finite (its matrix depends on the faces
        alone), so checking this frame checks the decoding."""
        m = self.morph
        out = self._with_linear(t, walked[1][1])
        mats, shift = m.alignment.motions(np.array([t]))
        return m.caller_order(m.alignment.move(out[None], mats, shift))[0]

    def first_frame(self, t: float, after: float | None, walks: dict[float, Future]) -> FirstFrame:
        """The walk at t, checked as `anchored`; its solve starts on a thread of its own as soon
        as the walk is done, and that thread then walks `after` into `walks` once the check has
        passed (`FirstFrame.settle`), so the stream's first computed frame is ready while the
        check ends and the header is sent, and the next walk runs while that frame is sent."""
        passed: Future = Future()
        try:
            with np.errstate(all="ignore"):
                walked = self.walk_one(t)
                answer = self._solve_early(t, walked, after, walks, passed)
                check = self.anchored(t, walked)
        except BaseException:
            passed.set_result(False)
            raise
        return FirstFrame(check, answer, passed)

    def _solve_early(self, t: float, walked: tuple, after: float | None, walks: dict[float, Future],
                     passed: Future) -> Future:
        """`solved(t, walked)` on a thread of its own that then walks `after` once `passed` is True;
        solved here, with nothing walked ahead, for a thread-bound factor (module docstring)."""
        if self.solver.thread_bound:
            done: Future = Future()
            done.set_result(self.solved(t, walked))
            return done
        pool = ThreadPoolExecutor(1, thread_name_prefix="shapespace-solve")
        try:
            solving = pool.submit(_quietly, self.solved, t, walked)
            if after is not None:
                walks[after] = pool.submit(_walk_if, passed, self.walk_one, after)
            return solving
        finally:
            pool.shutdown(wait=False)

    def _with_linear(self, t: float, used: np.ndarray) -> np.ndarray:
        """Welded vertex positions (k, 3) at scalar t: the solver's used vertices at `used`
        (nu, 3), the others (in no valid face) moving linearly; `used` itself when every vertex
        is used."""
        m = self.morph
        if self.solver.used.size == m.start_pose.shape[0]:
            return used
        out = (1.0 - t) * m.start_pose + t * m.end_pose
        out[self.solver.used] = used
        return out


def _walk_if(passed: Future, walk: Callable[[float], tuple], t: float) -> tuple | None:
    """walk(t) once the check has passed (`passed` True), else nothing (the job is refused)."""
    return walk(t) if passed.result() else None


def _quietly(fn: Callable[..., Any], *args) -> Any:
    """fn(*args) with numpy's floating-point warnings off: a solve started before its walk is
    checked may meet the non-finite numbers the check then refuses."""
    with np.errstate(all="ignore"):
        return fn(*args)


STILL = 1e-3
"""A vertex is still when it moves less than this fraction of pose0's size (its bounding box's
diagonal) from pose0 to pose1 as given: a planted foot."""


def still_vertices(morph, solver: LeastSquaresSolver) -> np.ndarray:
    """The welded vertices (h,) of the solver's faces that are still (`STILL`), which the decoder
    holds on their line between the poses (linear interpolation moves them less than that)."""
    p0, p1 = morph.start_pose, morph.given_pose1
    size = float(np.linalg.norm(np.ptp(p0, axis=0))) if len(p0) else 0.0
    moved = np.linalg.norm(p1 - p0, axis=1)
    still = np.zeros(len(p0), dtype=bool)
    still[solver.used] = moved[solver.used] <= STILL * size
    return np.flatnonzero(still)


def still_motion(morph, still: np.ndarray) -> tuple[RigidAlignment | None, np.ndarray | None]:
    """How the still vertices (`still`, welded indices) travel from pose0 to pose1 as given: (None,
    None) when the morph's alignment carries them at least as well as staying put does (the mesh
    turns as a whole, these near its axis: they move with it, exactly as a rigid motion does);
    else the screw of the rigid motion that best takes them there and what is left of their own
    motion, added linearly (their line when they stay put: never farther from either pose than the
    other pose is). Fewer than three of them, or all on one line, fix no rotation: their line."""
    start, end = morph.start_pose[still], morph.given_pose1[still]
    carried = np.abs(morph.end_pose[still] - start).max()
    if carried <= np.abs(end - start).max():
        return None, None
    if not fixes_rotation(start):
        motion = RigidAlignment(Rotation.identity(), start.mean(axis=0), end.mean(axis=0), "screw")
    else:
        motion = RigidAlignment.fit(start, end, motion="screw")
    return motion, end - motion.unalign(start[None], np.ones(1))[0]


def fixes_rotation(points: np.ndarray) -> bool:
    """Whether points (h, 3) fix a rotation: at least three, not all on one line."""
    if len(points) < 3:
        return False
    spread = np.linalg.svd(points - points.mean(axis=0), compute_uv=False)
    return bool(spread[1] > 1e-9 * max(spread[0], 1e-300))

