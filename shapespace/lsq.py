"""Least-squares reconstruction ('lsq'): the shape space's targets, reconciled globally.

The tree walk places every face of the spanning forest with its exact interpolated edge
lengths and its interpolated normal, but a vertex shared by faces on different branches gets
different copies (the averaging algorithm's candidates). Instead of averaging copies, solve
for the vertex positions whose edge vectors agree best, in the least-squares sense, with the
edge vectors of all placed faces:

    minimise  sum_f sum_{(i, j) in f} |(x_j - x_i) - (c_fj - c_fi)|^2

The normal matrix D^T D (D the directed face-edge incidence) depends only on the
connectivity, so it is factorised once per morph and each frame is a back-substitution. Its
null space is one translation per connected piece: one vertex per piece is pinned while
solving, which leaves a symmetric positive definite system, then each piece is translated so
that its mean matches the mean of its vertices' placed copies.

The factor (`Factor`) is CHOLMOD's Cholesky (the SuiteSparse that PyPI `sksparse-minimal`
ships, called through ctypes by `shapespace.cholmod` so that it runs without the GIL):
factorised supernodally with CHOLMOD's default choice of fill-reducing ordering, then turned
into its simplicial form for the per-frame solves, which are faster with it. It factorises
with the system's OpenBLAS where there is one (`shapespace.blas`), else with the wheel's
reference BLAS; the README's tables give the times. Where sksparse-minimal is not installed,
scipy's SuperLU with the COLAMD ordering (SuperLU's minimum-degree orderings are far too slow
on large meshes). A SuperLU factor must be freed by the thread that built it (scipy's SuperLU
frees memory only on the thread that allocated it; the `lsq` decoder and the topology cache
keep it there); the CHOLMOD factor has no such restriction.

Optional refinement (local/global, as-rigid-as-possible): fit each face's in-plane rotation
of its target triangle to the current positions, rebuild the target edge vectors, re-solve.
Each iteration lowers Q further at the price of one more back-substitution.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from . import blas, cholmod, kernels

BLAS = blas.load()
"""What CHOLMOD's factorisation calls: the system's OpenBLAS, or the wheel's reference BLAS."""

CHOLMOD = cholmod.available()
"""Whether the 'cholmod' backend can run; without it the tested fallback, SuperLU with COLAMD."""

_NEXT = np.array([1, 2, 0])
BACKENDS = ("cholmod", "colamd")


def default_backend() -> str:
    """'cholmod' when sksparse-minimal is installed, else 'colamd'."""
    return "cholmod" if CHOLMOD else "colamd"


class Factor:
    """A factorised sparse symmetric positive definite matrix, solved for many right-hand sides.

    Parameters
    ----------
    matrix : (k, k) scipy sparse, symmetric positive definite, whole or (`lower`) its lower
        triangle with the diagonal
    backend : 'cholmod' (CHOLMOD's Cholesky, factorised supernodally, solved simplicially) or
        'colamd' (scipy SuperLU with COLAMD); the default is `default_backend()`.

    `nnz` counts the nonzeros of the whole symmetric matrix either way.
    """

    def __init__(self, matrix, backend: str | None = None, *, lower: bool = False):
        backend = default_backend() if backend is None else backend
        if backend not in BACKENDS:
            raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
        if backend == "cholmod" and not CHOLMOD:
            raise ImportError("backend 'cholmod' needs the sksparse-minimal package")
        self.backend = backend
        self.shape = matrix.shape
        csc = sp.csc_matrix(matrix)
        csc.sum_duplicates()
        csc.sort_indices()
        if lower and backend == "colamd":  # SuperLU factorises the whole matrix
            csc = (csc + sp.tril(csc, -1).T).tocsc()
        self.nnz = int(2 * csc.nnz - csc.shape[0]) if lower and backend == "cholmod" else int(csc.nnz)
        if backend == "cholmod":
            self._impl = cholmod.CholeskyFactor(csc.shape[0], csc.indptr, csc.indices, csc.data)
        else:
            self._impl = splu(csc, permc_spec="COLAMD")

    @staticmethod
    def backend_thread_bound(backend: str) -> bool:
        """Whether a factor of `backend` must be freed on the thread that built it: SuperLU
        ('colamd') yes (scipy issue #15921), CHOLMOD ('cholmod') no (measured, see
        shapespace/cache.py)."""
        return backend == "colamd"

    @property
    def thread_bound(self) -> bool:
        return self.backend_thread_bound(self.backend)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """The solution (k, r) of matrix x = rhs for (k, r) float64 right-hand sides."""
        return self._impl.solve(np.ascontiguousarray(rhs, dtype=np.float64))


class LeastSquaresSolver:
    """Pre-factorised least-squares fit of vertex positions to per-face edge vectors.

    Parameters
    ----------
    faces : (m, 3) int64, the mesh's faces
    valid : (m,) bool, faces that take part (those of the dual graph)
    n_vertices : int
    backend : the factor's backend (see `Factor`); None for `default_backend()`
    """

    def __init__(self, faces: np.ndarray, valid: np.ndarray, n_vertices: int, backend: str | None = None):
        self.faces = faces[valid]
        self.valid = valid
        used = np.zeros(n_vertices, dtype=bool)
        used[self.faces.ravel()] = True
        self.used = np.flatnonzero(used)
        index = np.full(n_vertices, -1, dtype=np.int64)
        index[self.used] = np.arange(self.used.size)
        self._index = index
        local = index[self.faces]
        nu = self.used.size
        # D^T D with a vertex per piece pinned, built as the lower triangle CHOLMOD reads, in one
        # compiled pass that holds no GIL (scipy's sparse algebra for the same matrix held it
        # for 0.13 s at 166,000 vertices, beside the factorisation thread's own work)
        self._piece, n_pieces, self._free, indptr, indices, data = kernels.pinned_laplacian(
            np.ascontiguousarray(local, dtype=np.int64), nu)
        self._piece_size = np.bincount(self._piece, minlength=n_pieces).astype(np.float64)
        lower = sp.csc_matrix((data, indices, indptr), shape=(self._free.size,) * 2)
        self._factor = Factor(lower, backend, lower=True) if self._free.size else None
        self._valid_faces = np.flatnonzero(valid)
        self._inverse_count = 1.0 / np.bincount(local.ravel(), minlength=nu).astype(np.float64)
        self._local = np.ascontiguousarray(local)

    @cached_property
    def incidence(self) -> sp.csr_matrix:
        """D (3 m_valid, nu): row k of face f is its corner k -> corner k + 1 edge (-1 at the
        tail, +1 at the head); built when `solve` first needs it (the refinement)."""
        tail = self._local.ravel()
        head = self._local[:, _NEXT].ravel()
        rows = np.arange(tail.size)
        return sp.csr_matrix((np.r_[-np.ones(tail.size), np.ones(tail.size)], (np.r_[rows, rows], np.r_[tail, head])),
                             shape=(tail.size, self.used.size))

    def solve(self, edge_vectors: np.ndarray, anchor: np.ndarray) -> np.ndarray:
        """Positions (T, nu, 3) of the used vertices from target edge vectors (T, m_valid, 3, 3)
        (row k: corner k -> corner k+1 of each valid face); each connected piece is then
        translated so its mean equals the mean of its anchors (T, nu, 3)."""
        n_t = edge_vectors.shape[0]
        g = edge_vectors.reshape(n_t, -1, 3).transpose(1, 0, 2).reshape(-1, 3 * n_t)
        rhs = np.asarray(self.incidence.T @ g).reshape(-1, n_t, 3).transpose(1, 0, 2)
        return np.stack([self._solve_one(rhs[k], anchor[k]) for k in range(n_t)])

    def _solve_one(self, rhs: np.ndarray, anchor: np.ndarray) -> np.ndarray:
        """Positions (nu, 3) from the normal equations' right-hand side D^T g (nu, 3), each piece
        translated so its mean equals the mean of anchor (nu, 3)."""
        solved = self._factor.solve(rhs[self._free]) if self._factor is not None else np.zeros((0, 3))
        return kernels.place_pieces(np.ascontiguousarray(solved, dtype=np.float64), self._free, self._piece,
                                    self._piece_size, np.ascontiguousarray(anchor, dtype=np.float64))

    def fit(self, placements: list[np.ndarray]) -> np.ndarray:
        """Positions (nu, 3) agreeing best with the mean of one frame's placements, each the
        corners (m, 3, 3) of every face of the mesh (rows of invalid faces are ignored); the
        pieces' translations from the mean of each vertex's placed copies."""
        return self.solve_prepared(self.prepare(placements))

    def prepare(self, placements: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        """The part of `fit` before the solve, (right-hand side D^T g (nu, 3), anchors (nu, 3)):
        each corner c -> c + 1 edge vector g of every valid face added at its head and taken at
        its tail, each corner added to its vertex's sum. In numpy: a morph's own walks add to the
        fit as they place (`kernels.walk_tree`), so this is the API's and the tests' way in."""
        rhs, sums = self.accumulators()
        tails, heads = self._local.ravel(), self._local[:, _NEXT].ravel()
        for corners in placements:
            placed = np.asarray(corners, dtype=np.float64)[self._valid_faces]
            edges = (placed[:, _NEXT] - placed).reshape(-1, 3)
            np.add.at(rhs, heads, edges)
            np.add.at(rhs, tails, -edges)
            np.add.at(sums, tails, placed.reshape(-1, 3))
        return self.prepared(rhs, sums, len(placements))

    @property
    def thread_bound(self) -> bool:
        """Its factor must be freed on the thread that built it (SuperLU; see `Factor`)."""
        return self._factor is not None and self._factor.thread_bound

    def accumulators(self) -> tuple[np.ndarray, np.ndarray]:
        """Zeroed (right-hand side, corner sums), (nu, 3) each, for `prepare` or
        `kernels.walk_tree` to add placements to."""
        return np.zeros((self.used.size, 3)), np.zeros((self.used.size, 3))

    def prepared(self, rhs: np.ndarray, sums: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray]:
        """`prepare`'s (right-hand side, anchors) from the accumulated sums of `count` placements
        (one: the right-hand side as it is, which times 1.0 it would equal bit for bit)."""
        if count == 1:
            return rhs, sums * self._inverse_count[:, None]
        scale = 1.0 / count
        return rhs * scale, sums * (scale * self._inverse_count[:, None])

    def local_vertices(self, faces: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """The vertices of valid faces (m, 3) `faces[rows]` (k, 3) in the solver's numbering (the
        used vertices')."""
        return kernels.renumbered_rows(self._index, np.ascontiguousarray(faces, dtype=np.int64),
                                       np.ascontiguousarray(rows, dtype=np.int64))

    def solve_prepared(self, prepared: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
        """Positions (nu, 3) from `prepare`'s (right-hand side, anchors)."""
        return self._solve_one(*prepared)

    def refine(self, positions: np.ndarray, rest: np.ndarray, normals: np.ndarray, iterations: int,
               solve=None) -> np.ndarray:
        """Local/global iterations from positions (T, nu, 3).

        rest (T, m_valid, 3, 2): each face's target triangle in its own plane (exact target
        lengths, corners counter-clockwise); normals (T, m_valid, 3): target normals, used
        where a current face is degenerate; `solve` (edge vectors, anchors) -> positions, the
        global step (default `solve`; a `HeldSolver`'s with its held positions).
        """
        solve = self.solve if solve is None else solve
        for _ in range(iterations):
            full = positions[:, self._local]
            edges = np.stack([kernels.fit_rest_edges(full[k], rest[k], normals[k]) for k in range(full.shape[0])])
            positions = solve(edges, positions)
        return positions


def rest_triangles(face_edges: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """Planar target triangles (T, m, 3, 2) from edge lengths (T, E): corner 0 at the origin,
    corner 1 on +x, corner 2 above, so the right-hand normal is +z in the face's own order."""
    l12 = lengths[:, face_edges[:, 0]]
    l20 = lengths[:, face_edges[:, 1]]
    l01 = lengths[:, face_edges[:, 2]]
    safe = np.where(l01 > 0, l01, 1.0)
    s = (l20**2 - l12**2 + l01**2) / (2.0 * safe)
    h = np.sqrt(np.maximum(l20**2 - s**2, 0.0))
    out = np.zeros(l01.shape + (3, 2))
    out[..., 1, 0] = l01
    out[..., 2, 0] = s
    out[..., 2, 1] = h
    return out


class HeldSolver:
    """The least-squares fit of a `LeastSquaresSolver` with some of its vertices held where they
    are told each frame (hard constraints: eliminated from the system, which is factorised once
    more for them); a connected piece with no held vertex is pinned and translated as before.

    Parameters
    ----------
    solver : the morph's `LeastSquaresSolver` (its connectivity and pieces)
    held : (h,) indices into the solver's used vertices, the vertices to hold
    """

    def __init__(self, solver: LeastSquaresSolver, held: np.ndarray):
        self.held = np.asarray(held, dtype=np.int64)
        nu = solver.used.size
        laplacian = (solver.incidence.T @ solver.incidence).tocsc()
        holds = np.zeros(nu, dtype=bool)
        holds[self.held] = True
        self._loose = ~np.bincount(solver._piece, weights=holds, minlength=solver._piece_size.size).astype(bool)
        pinned = np.ones(nu, dtype=bool)
        pinned[solver._free] = False  # the lowest vertex of each piece
        fixed = holds | (pinned & self._loose[solver._piece])
        self.free = np.flatnonzero(~fixed)
        self._coupling = laplacian[self.free][:, self.held].tocsr()
        backend = solver._factor.backend if solver._factor is not None else None
        self._factor = Factor(sp.tril(laplacian[self.free][:, self.free]), backend, lower=True) \
            if self.free.size else None
        self._solver = solver
        self._loose_vertex = self._loose[solver._piece]

    def solve(self, edge_vectors: np.ndarray, anchor: np.ndarray, held: np.ndarray) -> np.ndarray:
        """`LeastSquaresSolver.solve` with the held vertices at `held` (T, h, 3)."""
        n_t = edge_vectors.shape[0]
        g = edge_vectors.reshape(n_t, -1, 3).transpose(1, 0, 2).reshape(-1, 3 * n_t)
        rhs = np.asarray(self._solver.incidence.T @ g).reshape(-1, n_t, 3).transpose(1, 0, 2)
        return np.stack([self.solve_prepared((rhs[k], anchor[k]), held[k]) for k in range(n_t)])

    def solve_prepared(self, prepared: tuple[np.ndarray, np.ndarray], held: np.ndarray) -> np.ndarray:
        """Positions (nu, 3) from `LeastSquaresSolver.prepare`'s (right-hand side, anchors), the held
        vertices at `held` (h, 3), each piece without one translated so its mean is its anchors'."""
        rhs, anchor = prepared
        x = np.zeros((self._solver.used.size, 3))
        x[self.held] = held
        if self._factor is not None:
            x[self.free] = self._factor.solve(rhs[self.free] - self._coupling @ held)
        loose = self._loose_vertex
        if loose.any():
            piece = self._solver._piece[loose]
            size = self._solver._piece_size
            for d in range(3):
                shift = np.bincount(piece, weights=anchor[loose, d] - x[loose, d], minlength=size.size) / size
                x[loose, d] += shift[piece]
        return x
