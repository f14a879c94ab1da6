"""The faces of a mesh stream's header as JSON text, made beside the build and kept by topology id.

A stream's header lists the mesh's faces (`MorphJob.header`): for a large mesh millions of
integers, whose JSON written on the event loop would hold it while the first in-between frame
was being solved on the other core. So the service writes them on a thread of its own while the
morph builds (`json_text.int_rows`, which releases the GIL), and keeps the text by topology id:
the next morph of the same faces (a cached precompute) finds it made. A `FacesJsonCache` is a
`shapespace.lru.ByteLRU` bounded like the faces themselves (`topology_store_bytes`), least
recently used first out; one per worker process (`process_texts`), thread-safe.
"""

from __future__ import annotations

from operator import itemgetter

import numpy as np
import orjson

from shapespace.io.json_text import int_rows
from shapespace.lru import ByteLRU, PerProcess
from shapespace.topologies import DEFAULT_BYTES


class FacesJsonCache(ByteLRU[str, tuple[orjson.Fragment, int]]):
    """An LRU of faces' JSON texts (`orjson.Fragment`, kept with its length) by topology id,
    within `max_bytes`."""

    def __init__(self, max_bytes: int):
        super().__init__(max_bytes, itemgetter(1))

    def text(self, key: str, faces: np.ndarray) -> orjson.Fragment:
        """The JSON text of `faces` (m, 3) integers whose topology id is `key`: kept, or written
        and kept (unless larger than the whole bound)."""
        kept = self.get(key)
        if kept is not None:
            return kept[0]
        written = int_rows(np.array(faces, dtype=np.int64))  # a new writable int64 array: the type warm-up compiled
        raw = orjson.Fragment(written)
        self.keep(key, (raw, len(written)))
        return raw


_PROCESS = PerProcess(FacesJsonCache, DEFAULT_BYTES)


def process_texts(max_bytes: int | None = None) -> FacesJsonCache:
    """This process's one `FacesJsonCache`, bounded by `max_bytes` (resized when that changes;
    None: as it is, the face store's `DEFAULT_BYTES` when new)."""
    return _PROCESS.get(max_bytes)
