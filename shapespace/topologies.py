"""Stored faces by content address: send a mesh's connectivity once, then name it by its id.

A mesh morphed again and again with new poses sends the same faces every time: at 166,000
vertices that is 332,000 triangles, 4 MB as int32 and ~8 MB of JSON, before any pose. A
`FaceStore` keeps faces by their *topology id* (`topology_id`): ``"sha256:"`` and the hex
SHA-256 of the faces as little-endian int64, row-major, shape (m, 3). The id depends on the
faces alone, so any process (another replica, the client itself) computes the same id for the
same faces without asking anyone:

>>> import numpy as np
>>> F = np.array([[0, 1, 2], [0, 2, 3]])
>>> topology_id(F) == "sha256:" + __import__("hashlib").sha256(F.astype("<i8").tobytes()).hexdigest()
True
>>> topology_id(F.astype(np.int32)) == topology_id(F.tolist())   # the dtype and container do not matter
True

This is the caller's connectivity as given; `shapespace.cache` then keys the expensive
precomputation by the *welded* faces, the method and the options, so faces stored here and
morphed later still find their warm `Topology` there.

Bounded in bytes (`max_bytes`, the int32 arrays' sizes), least recently used first out; a
faces array larger than the whole bound is not kept (`put` says so). One store per process
(`process_store`), shared by every request of a service worker; thread-safe.
"""

from __future__ import annotations

import hashlib
import re
import threading
import weakref
from collections import OrderedDict
from collections.abc import Callable
from typing import Any

import numpy as np

from .errors import IndexRangeError, InputShapeError, LimitExceededError

MIB = 1024 * 1024
DEFAULT_BYTES = 64 * MIB
PREFIX = "sha256:"
ID_PATTERN = r"^sha256:[0-9a-f]{64}$"
_ID = re.compile(ID_PATTERN)


def topology_id(faces: Any) -> str:
    """The content address of `faces` (m, 3) integers: ``"sha256:<64 hex digits>"`` of their
    little-endian int64 bytes, row-major."""
    F = np.ascontiguousarray(np.asarray(faces), dtype="<i8")
    if F.ndim != 2 or F.shape[1] != 3:
        raise InputShapeError(f"faces must have shape (m, 3), got {F.shape}", field="faces")
    return PREFIX + hashlib.sha256(F.reshape(-1).view(np.uint8)).hexdigest()  # the bytes themselves, not a copy


def is_topology_id(value: str) -> bool:
    """Whether `value` has the form of a topology id (``sha256:`` and 64 lowercase hex digits)."""
    return bool(_ID.match(value))


def check_faces(faces: Any, *, max_vertices: int, max_faces: int) -> np.ndarray:
    """`faces` as an (m, 3) int64 array, checked as a store takes it: 1 <= m <= `max_faces`, and
    every index in [0, `max_vertices`) (a face that refers past the vertex limit can never be
    morphed). Raises InputShapeError, LimitExceededError or IndexRangeError with ``field="faces"``."""
    F = np.asarray(faces)
    if F.dtype.kind not in "iu" and F.size:
        raise InputShapeError(f"faces must be integers, got {F.dtype}", field="faces")
    F = F.astype(np.int64, copy=False)
    if F.ndim != 2 or F.shape[1] != 3 or F.shape[0] < 1:
        raise InputShapeError(f"faces must have shape (m, 3) with m >= 1, got {F.shape}", field="faces")
    if len(F) > max_faces:
        raise LimitExceededError(f"faces has {len(F):,} triangles, more than the {max_faces:,} a mesh within "
                                 "max_vertices may have", field="faces")
    bad = np.flatnonzero((F < 0).any(axis=1) | (F >= max_vertices).any(axis=1))
    if bad.size:
        i = int(bad[0])
        raise IndexRangeError(f"faces[{i}] = {F[i].tolist()} has an index outside [0, {max_vertices:,}) "
                              "(max_vertices)", field="faces", index=i)
    return F


class FaceStore:
    """An LRU store of faces by `topology_id`, bounded by `max_bytes` (0: off, nothing kept).

    Entries are read-only int32 arrays (indices are below 2**31 by `check_faces`). `counts`
    and the listeners see "stored" (a new entry), "hit" and "miss" (lookups by id) and "evict"
    (an entry pushed out by the bound)."""

    def __init__(self, max_bytes: int = DEFAULT_BYTES):
        self.max_bytes = int(max_bytes)
        self._lock = threading.Lock()
        self._entries: OrderedDict[str, np.ndarray] = OrderedDict()
        self.bytes = 0
        self.counts = {"stored": 0, "hit": 0, "miss": 0, "evict": 0}
        self._listeners: list[weakref.WeakMethod] = []

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, key: str) -> bool:
        return key in self._entries

    def add_listener(self, fn: Callable[[str], None]) -> None:
        """Also call the bound method `fn(event)` on every event, for as long as its object lives."""
        self._listeners.append(weakref.WeakMethod(fn))
        self._listeners = [r for r in self._listeners if r() is not None]

    def _event(self, name: str) -> None:
        self.counts[name] += 1
        for ref in list(self._listeners):
            fn = ref()
            if fn is not None:
                fn(name)

    def _evict_over(self, bound: int) -> None:
        while self.bytes > bound and self._entries:
            _, old = self._entries.popitem(last=False)
            self.bytes -= old.nbytes
            self._event("evict")

    def put(self, faces: np.ndarray, key: str | None = None) -> tuple[str, bool | None]:
        """Keep `faces` (m, 3) integers (checked by the caller, see `check_faces`) under their id
        (`key` if the caller has computed it already): ``(id, created)``, `created` True for a new
        entry, False when the id was kept already (it becomes the most recently used), None when
        the faces are not kept (larger than the whole bound, or the store is off)."""
        key = topology_id(faces) if key is None else key
        with self._lock:
            if key in self._entries:
                self._entries.move_to_end(key)
                return key, False
        if 12 * len(faces) > self.max_bytes:  # int32 (m, 3)
            return key, None
        F = np.ascontiguousarray(faces, dtype=np.int32)
        F.setflags(write=False)
        with self._lock:
            if key in self._entries:
                return key, False
            self._entries[key] = F
            self.bytes += F.nbytes
            self._event("stored")
            self._evict_over(self.max_bytes)
            return key, True

    def get(self, key: str) -> np.ndarray | None:
        """The faces stored under `key` as (m, 3) int64 (now the most recently used), or None;
        counts a hit or a miss."""
        with self._lock:
            F = self._entries.get(key)
            if F is not None:
                self._entries.move_to_end(key)
            self._event("hit" if F is not None else "miss")
        return None if F is None else F.astype(np.int64)

    def peek(self, key: str) -> int | None:
        """The face count stored under `key`, or None; neither counted nor reordered."""
        with self._lock:
            F = self._entries.get(key)
            return None if F is None else len(F)

    def resize(self, max_bytes: int) -> None:
        """A new bound; entries over it are evicted at once (0: off, and empty)."""
        with self._lock:
            self.max_bytes = int(max_bytes)
            self._evict_over(max(self.max_bytes, 0))

    def clear(self) -> None:
        with self._lock:
            self._entries.clear()
            self.bytes = 0

    def stats(self) -> dict[str, int]:
        with self._lock:
            return {"entries": len(self._entries), "bytes": self.bytes, "max_bytes": self.max_bytes, **self.counts}


_PROCESS: FaceStore | None = None
_PROCESS_LOCK = threading.Lock()


def process_store(max_bytes: int | None = None) -> FaceStore:
    """This process's one store (a service worker's), bounded by `max_bytes` (0: off; None: as it
    is, `DEFAULT_BYTES` when new)."""
    global _PROCESS
    with _PROCESS_LOCK:
        if _PROCESS is None:
            _PROCESS = FaceStore(DEFAULT_BYTES if max_bytes is None else max_bytes)
        elif max_bytes is not None and _PROCESS.max_bytes != max_bytes:
            _PROCESS.resize(max_bytes)
        return _PROCESS
