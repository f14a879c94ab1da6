"""The per-process cache of the pose-independent precompute of mesh morphs, keyed by content.

(The service calls it the topology cache: `topology_cache_bytes`, `shapespace_topology_cache_total`.)
What a mesh morph precomputes splits in two:

- pose-dependent, rebuilt every time: the weld, the repairs (zero-area faces, in either pose),
  the spanning forest (its weights are the dihedral changes between the poses) and its walk
  schedule, the hinge angles, the alignment and the two encodings;
- pose-independent, given the welded faces and the valid-face mask: the edge table, the dual
  graph and its arcs in the forest's order, which vertices a valid face places, whether the mesh
  is a triangulated polygon, and for `lsq` the whole `LeastSquaresSolver`, its CHOLMOD
  factorisation included (on a thread of its own beside the pose-dependent part): this is what
  a `Precompute` holds.

The key (`topology_key`) is a SHA-256 of what that part depends on: the welded faces, the
valid-face mask, the welded vertex count, the method and the options. A second morph of the same
connectivity with new poses finds its `Precompute` here and skips all of it; its frames equal a
cold build's bit for bit (the same arrays, the same factor).

`PrecomputeCache` is a `shapespace.lru.ByteLRU`: bounded in bytes (`max_bytes`, an estimate per
entry: its arrays, sparse matrices and factor), least recently used first out; an entry larger
than the whole bound is not kept.

Threads. A factor may have to be freed on the thread that built it: scipy's SuperLU (the
`colamd` backend) tracks its memory per thread and leaks a factor freed elsewhere, while
CHOLMOD's factor (the default `cholmod` backend, sksparse-minimal) does not (docs/operations.md
gives the measurement). A cache outlives requests and is shared by every admission slot of a
worker, so for a thread-bound backend it has one owning thread: every such precompute is built
there (`build`), and one evicted, cleared or declined goes to a graveyard that the owning thread
empties once nothing else (a morph still streaming) refers to the factor. For cholmod, builds
run on the caller's thread (two slots factorise in parallel) and eviction just lets go.
"""

from __future__ import annotations

import hashlib
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from operator import attrgetter
from typing import Any

import numpy as np
import scipy.sparse as sp

from . import lsq
from .lru import MIB, ByteLRU, PerProcess

DEFAULT_BYTES = 256 * MIB


def topology_key(faces: np.ndarray, valid: np.ndarray, n_vertices: int, method: str, options: dict[str, Any]) -> str:
    """SHA-256 (hex) of the welded faces (m, 3), the valid-face mask (m,), the welded vertex
    count, the method and the options: everything the pose-independent precomputation reads."""
    return TopologyKey(faces, n_vertices, method, options).with_valid(valid)


class TopologyKey:
    """`topology_key` in two steps: the faces hashed first (the bulk of it, 8 bytes an index),
    while the poses' repairs are still being found; then the valid mask they give."""

    def __init__(self, faces: np.ndarray, n_vertices: int, method: str, options: dict[str, Any]):
        faces = np.ascontiguousarray(faces, dtype=np.int64)
        self._hash = hashlib.sha256(repr((faces.shape, int(n_vertices), method, sorted(options.items()),
                                          lsq.default_backend())).encode())
        self._hash.update(faces.reshape(-1).view(np.uint8))  # the bytes themselves, not a copy

    def with_valid(self, valid: np.ndarray) -> str:
        """The key (hex) of these faces with the valid-face mask (m,)."""
        h = self._hash.copy()
        h.update(np.packbits(np.asarray(valid, dtype=bool)).tobytes())
        return h.hexdigest()


def _nbytes(value: Any) -> int:
    if isinstance(value, np.ndarray):
        return int(value.nbytes)
    if sp.issparse(value):
        return int(sum(getattr(value, a).nbytes for a in ("data", "indices", "indptr") if hasattr(value, a)))
    return 0


CHOLMOD_BYTES_PER_NONZERO = 128
"""Resident bytes of a CHOLMOD factor per nonzero of the matrix it factorises, measured and
rounded up (see `solver_bytes`)."""


def solver_bytes(solver: lsq.LeastSquaresSolver) -> int:
    """An estimate of a solver's memory: its arrays and sparse matrices, plus its factor
    (SuperLU: the nonzeros of L and U; CHOLMOD: the resident memory its simplicial factor adds,
    `CHOLMOD_BYTES_PER_NONZERO` per nonzero of the reduced Laplacian; tests/test_factor.py
    checks it against the resident memory of a factor)."""
    total = sum(_nbytes(v) for v in vars(solver).values())
    factor = solver._factor
    if factor is not None:
        if factor.backend == "colamd":
            total += 12 * int(factor._impl.L.nnz + factor._impl.U.nnz)
        else:
            total += CHOLMOD_BYTES_PER_NONZERO * int(factor.nnz)
    return total


@dataclass(eq=False)
class Precompute:
    """The pose-independent part of a mesh morph (see the module doc)."""

    edges: np.ndarray
    face_edges: np.ndarray
    graph: Any  # topology.DualGraph
    is_polygon: bool
    placed: np.ndarray  # (n,) bool, `topology.placed_vertices`
    solver: lsq.LeastSquaresSolver | None = None
    nbytes: int = field(default=0)

    def __post_init__(self) -> None:
        if not self.nbytes:
            self.nbytes = (_nbytes(self.edges) + _nbytes(self.face_edges) + _nbytes(self.placed)
                           + _nbytes(self.graph.arcs) + _nbytes(self.graph.arc_edges)
                           + sum(_nbytes(a) for a in self.graph.entries)
                           + (solver_bytes(self.solver) if self.solver else 0))

    @property
    def thread_bound(self) -> bool:
        """Its factor must be freed on the thread that built it (SuperLU)."""
        return self.solver is not None and self.solver.thread_bound


class PrecomputeCache(ByteLRU[str, Precompute]):
    """An LRU cache of `Precompute` values by `topology_key`, bounded by `max_bytes` (0: off),
    that frees thread-bound factors on its owning thread (see the module doc).

    `counts` and the listeners see "hit" and "miss" (lookups) and "evict" (an entry pushed out by
    the bound; the metrics)."""

    def __init__(self, max_bytes: int = DEFAULT_BYTES):
        super().__init__(max_bytes, attrgetter("nbytes"), events=("hit", "miss", "evict"))
        self._graveyard: list[Any] = []  # thread-bound factors let go of, freed by the owner thread
        self._owner: ThreadPoolExecutor | None = None

    def dropped(self, value: Precompute) -> None:
        """An evicted or cleared entry's thread-bound factor goes to the graveyard."""
        if value.thread_bound:
            self._graveyard.append(value.solver._factor)

    def _sweep_soon(self) -> None:
        """Have the owning thread sweep, when there are factors to free."""
        with self._lock:
            bury = bool(self._graveyard)
        if bury:
            self.owner().submit(self.sweep)

    def resize(self, max_bytes: int) -> None:
        """A new bound; entries over it are evicted at once (0: off, and empty, as `clear`)."""
        if int(max_bytes) <= 0:
            self.max_bytes = int(max_bytes)
            self.clear()
            return
        super().resize(max_bytes)
        self._sweep_soon()

    def get(self, key: str, *, use: bool = True) -> Precompute | None:
        """The cached precompute (as `ByteLRU.get`: counted and now the most recently used, unless
        `use` is False), or None."""
        entry = super().get(key, use=use)
        self._sweep_soon()  # a factor evicted while in use may be free by now
        return entry

    def build(self, fn: Callable[[], Precompute]) -> Precompute:
        """`fn()`, on the owning thread when the factor backend is thread-bound, else here."""
        if not self.enabled or not lsq.Factor.backend_thread_bound(lsq.default_backend()):
            return fn()
        return self.owner().submit(fn).result()

    def owner(self) -> ThreadPoolExecutor:
        """The owning thread (made on first use), where thread-bound factors are built and freed."""
        with self._lock:
            if self._owner is None:
                self._owner = ThreadPoolExecutor(1, thread_name_prefix="shapespace-topology-cache")
            return self._owner

    def put(self, key: str, value: Precompute) -> None:
        """Keep `value` (unless it alone is over the bound), evicting the least recently used."""
        if not self.enabled:  # built on the caller's thread (`build`): let go of here
            return
        if self.keep(key, value) is None and value.thread_bound:  # built on the owning thread: freed there too
            with self._lock:
                self._graveyard.append(value.solver._factor)
        self._sweep_soon()

    def sweep(self) -> int:
        """On the owning thread: free the thread-bound factors let go of that nothing else holds
        any more; the number still held (a later sweep frees them)."""
        with self._lock:
            dead, self._graveyard = self._graveyard, []
        keep = []
        while dead:
            factor = dead.pop()
            if sys.getrefcount(factor) > 2:  # `factor` and getrefcount's argument
                keep.append(factor)
            del factor
        with self._lock:
            self._graveyard.extend(keep)
            return len(self._graveyard)

    def clear(self) -> None:
        """Let go of every entry, their thread-bound factors freed on the owning thread before
        this returns (unless a morph still holds them)."""
        super().clear()
        with self._lock:
            bury = bool(self._graveyard)
        if bury:
            self.owner().submit(self.sweep).result()


_PROCESS = PerProcess(PrecomputeCache, DEFAULT_BYTES)


def process_cache(max_bytes: int | None = None) -> PrecomputeCache:
    """This process's one precompute cache (a service worker's), bounded by `max_bytes` (0: off;
    None: as it is, `DEFAULT_BYTES` when new)."""
    return _PROCESS.get(max_bytes)
