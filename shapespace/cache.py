"""A per-process, content-addressed cache of the pose-independent part of a mesh morph.

What a mesh morph precomputes splits in two (profiled at 166,000 vertices, `tube(400, 415)`):

- pose-dependent, rebuilt every time: the weld, the repairs (zero-area faces, in either pose),
  the spanning forest (its weights are the dihedral changes between the poses) and its walk
  schedule, the hinge angles, the alignment and the two encodings (about 0.3 s together);
- pose-independent, given the welded faces and the valid-face mask: the edge table, the dual
  graph and its arcs in the forest's order, which vertices a valid face places, whether the mesh
  is a triangulated polygon, and for `lsq` the whole `LeastSquaresSolver`, its CHOLMOD
  factorisation included (0.25 s, on a thread of its own beside the pose-dependent part): this
  is what a `Topology` holds.

The key (`topology_key`) is a SHA-256 of what that part depends on: the welded faces, the
valid-face mask, the welded vertex count, the method and the options. A second morph of the same
connectivity with new poses finds its `Topology` here and skips all of it; its frames equal a
cold build's bit for bit (the same arrays, the same factor).

Bounded in bytes (`max_bytes`, an estimate per entry: its arrays, sparse matrices and factor),
least recently used first out; an entry larger than the whole bound is not kept.

Threads. A factor may have to be freed on the thread that built it: scipy's SuperLU (the
`colamd` backend) tracks its memory per thread and leaks a factor freed elsewhere, while
CHOLMOD's factor (the default `cholmod` backend, sksparse-minimal) does not (measured: 60
factors of a 10,000-vertex mesh built on one thread and freed on another: resident memory flat
with cholmod, growing by 12.4 MB per factor with colamd). A cache outlives requests and is shared by
every admission slot of a worker, so for a thread-bound backend it has one owning thread: every
such topology is built there (`build`), and an evicted one goes to a graveyard that the owning
thread empties once nothing else (a morph still streaming) refers to the factor. For cholmod,
builds run on the caller's thread (two slots factorise in parallel) and eviction just lets go.
"""

from __future__ import annotations

import hashlib
import sys
import threading
import weakref
from collections import OrderedDict
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.sparse as sp

from . import lsq

MIB = 1024 * 1024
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
"""Resident bytes of a CHOLMOD factor per nonzero of the matrix it factorises (see `solver_bytes`)."""


def solver_bytes(solver: lsq.LeastSquaresSolver) -> int:
    """An estimate of a solver's memory: its arrays and sparse matrices, plus its factor
    (SuperLU: the nonzeros of L and U; CHOLMOD: the resident memory its simplicial factor adds,
    measured at 109 to 127 bytes per nonzero of the reduced Laplacian from 10,000 to 360,000
    vertices, rounded up to 128; tests/test_factor.py checks it)."""
    total = sum(_nbytes(v) for v in vars(solver).values())
    factor = solver._factor
    if factor is not None:
        if factor.backend == "colamd":
            total += 12 * int(factor._impl.L.nnz + factor._impl.U.nnz)
        else:
            total += CHOLMOD_BYTES_PER_NONZERO * int(factor.nnz)
    return total


@dataclass(eq=False)
class Topology:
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


class TopologyCache:
    """An LRU cache of `Topology` values by `topology_key`, bounded by `max_bytes` (0: off).

    `on_event(name)` is called with "hit", "miss" or "evict" (the metrics)."""

    def __init__(self, max_bytes: int = DEFAULT_BYTES, on_event: Callable[[str], None] | None = None):
        self.max_bytes = int(max_bytes)
        self.on_event = on_event
        self._lock = threading.Lock()
        self._entries: OrderedDict[str, Topology] = OrderedDict()
        self._graveyard: list[Any] = []  # thread-bound factors evicted, freed by the owner thread
        self._owner: ThreadPoolExecutor | None = None
        self.bytes = 0
        self.counts = {"hit": 0, "miss": 0, "evict": 0}
        self._listeners: list[weakref.WeakMethod] = []

    @property
    def enabled(self) -> bool:
        return self.max_bytes > 0

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, key: str) -> bool:
        return key in self._entries

    def _event(self, name: str) -> None:
        self.counts[name] += 1
        if self.on_event is not None:
            self.on_event(name)
        for ref in list(self._listeners):
            fn = ref()
            if fn is not None:
                fn(name)

    def add_listener(self, fn: Callable[[str], None]) -> None:
        """Also call the bound method `fn(name)` on every event, for as long as its object lives."""
        self._listeners.append(weakref.WeakMethod(fn))
        self._listeners = [r for r in self._listeners if r() is not None]

    def resize(self, max_bytes: int) -> None:
        """A new bound; entries over it are evicted at once (0: off, and empty)."""
        self.max_bytes = int(max_bytes)
        if self.max_bytes <= 0:
            self.clear()
            return
        with self._lock:
            while self.bytes > self.max_bytes:
                _, old = self._entries.popitem(last=False)
                self.bytes -= old.nbytes
                self._event("evict")
                if old.thread_bound:
                    self._graveyard.append(old.solver._factor)
            bury = bool(self._graveyard)
        if bury:
            self.owner().submit(self.sweep)

    def get(self, key: str) -> Topology | None:
        """The cached topology (now the most recently used), or None; counts a hit or a miss."""
        with self._lock:
            entry = self._entries.get(key)
            if entry is not None:
                self._entries.move_to_end(key)
            self._event("hit" if entry is not None else "miss")
            bury = bool(self._graveyard)
        if bury:  # a factor evicted while in use may be free by now
            self.owner().submit(self.sweep)
        return entry

    def build(self, fn: Callable[[], Topology]) -> Topology:
        """`fn()`, on the owning thread when the factor backend is thread-bound, else here."""
        if not self.enabled or not lsq.Factor.backend_thread_bound(lsq.default_backend()):
            return fn()
        return self.owner().submit(fn).result()

    def owner(self) -> ThreadPoolExecutor:
        with self._lock:
            if self._owner is None:
                self._owner = ThreadPoolExecutor(1, thread_name_prefix="shapespace-topology-cache")
            return self._owner

    def put(self, key: str, value: Topology) -> None:
        """Keep `value` (unless it alone is over the bound), evicting the least recently used."""
        if not self.enabled or value.nbytes > self.max_bytes:
            if self.enabled and value.thread_bound:  # built on the owning thread: freed there too
                with self._lock:
                    self._graveyard.append(value.solver._factor)
                self.owner().submit(self.sweep)
            return
        with self._lock:
            if key in self._entries:
                return
            self._entries[key] = value
            self.bytes += value.nbytes
            while self.bytes > self.max_bytes:
                _, old = self._entries.popitem(last=False)
                self.bytes -= old.nbytes
                self._event("evict")
                if old.thread_bound:
                    self._graveyard.append(old.solver._factor)
                del old
            bury = bool(self._graveyard)
        if bury:
            self.owner().submit(self.sweep)

    def sweep(self) -> int:
        """On the owning thread: free the evicted thread-bound factors nothing else holds any more;
        the number still held (a later sweep frees them)."""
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
        with self._lock:
            for entry in self._entries.values():
                if entry.thread_bound:
                    self._graveyard.append(entry.solver._factor)
            self._entries.clear()
            self.bytes = 0
        if self._graveyard:
            self.owner().submit(self.sweep).result()

    def stats(self) -> dict[str, int]:
        with self._lock:
            return {"entries": len(self._entries), "bytes": self.bytes, "max_bytes": self.max_bytes, **self.counts}


_PROCESS: TopologyCache | None = None
_PROCESS_LOCK = threading.Lock()


def process_cache(max_bytes: int | None = None) -> TopologyCache:
    """This process's one cache (a service worker's), bounded by `max_bytes` (0: off; None: as
    it is, `DEFAULT_BYTES` when new)."""
    global _PROCESS
    with _PROCESS_LOCK:
        if _PROCESS is None:
            _PROCESS = TopologyCache(DEFAULT_BYTES if max_bytes is None else max_bytes)
        elif max_bytes is not None and _PROCESS.max_bytes != max_bytes:
            _PROCESS.resize(max_bytes)
        return _PROCESS
