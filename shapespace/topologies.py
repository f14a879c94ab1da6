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
morphed later still find their warm `Precompute` there.

A `FaceStore` is a `shapespace.lru.ByteLRU`: bounded in bytes (`max_bytes`, the int32 arrays'
sizes), least recently used first out; a faces array larger than the whole bound is not kept
(`put` says so). One store per process (`process_store`), shared by every request of a service
worker; thread-safe.
"""

from __future__ import annotations

import hashlib
import re
from operator import attrgetter
from typing import Any

import numpy as np

from .errors import IndexRangeError, InputShapeError, LimitExceededError
from .lru import MIB, ByteLRU, PerProcess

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


class FaceStore(ByteLRU[str, np.ndarray]):
    """An LRU store of faces by `topology_id`, bounded by `max_bytes` (0: off, nothing kept).

    Entries are read-only (m, 3) int32 arrays (indices are below 2**31 by `check_faces`).
    `counts` and the listeners see "stored" (a new entry), "hit" and "miss" (lookups by id) and
    "evict" (an entry pushed out by the bound)."""

    def __init__(self, max_bytes: int = DEFAULT_BYTES):
        super().__init__(max_bytes, attrgetter("nbytes"))

    def put(self, faces: np.ndarray, key: str | None = None) -> tuple[str, bool | None]:
        """Keep `faces` (m, 3) integers (checked by the caller, see `check_faces`) under their id
        (`key` if the caller has computed it already): ``(id, created)``, `created` True for a new
        entry, False when the id was kept already (it becomes the most recently used), None when
        the faces are not kept (larger than the whole bound, or the store is off)."""
        key = topology_id(faces) if key is None else key
        if self.touch(key):
            return key, False
        if 12 * len(faces) > self.max_bytes:  # int32 (m, 3)
            return key, None
        F = np.ascontiguousarray(faces, dtype=np.int32)
        F.setflags(write=False)
        return key, self.keep(key, F)

    def get(self, key: str, *, use: bool = True) -> np.ndarray | None:
        """The faces stored under `key` as (m, 3) int64 (as `ByteLRU.get`: counted and now the most
        recently used, unless `use` is False), or None."""
        F = super().get(key, use=use)
        return None if F is None else F.astype(np.int64)

    def peek(self, key: str) -> int | None:
        """The face count stored under `key`, or None; neither counted nor reordered."""
        F = super().get(key, use=False)
        return None if F is None else len(F)


_PROCESS = PerProcess(FaceStore, DEFAULT_BYTES)


def process_store(max_bytes: int | None = None) -> FaceStore:
    """This process's one store (a service worker's), bounded by `max_bytes` (0: off; None: as it
    is, `DEFAULT_BYTES` when new)."""
    return _PROCESS.get(max_bytes)
