"""The faces of a mesh stream's header as JSON text, made beside the build and kept by topology id.

A stream's header lists the mesh's faces (`MorphJob.header`): at 332,000 triangles a million
integers, 7 MB of JSON that took 21 ms to write on the event loop, while the first in-between
frame was being solved on the other core. So the service writes them on a thread of its own while
the morph builds (`json_text.int_rows`, which releases the GIL), and keeps the text by
topology id: the next morph of the same faces (a cached topology) finds it made. Bounded in bytes
like the faces themselves (`topology_store_bytes`), least recently used first out; one per worker
process (`process_texts`), thread-safe.
"""

from __future__ import annotations

import threading
from collections import OrderedDict

import numpy as np
import orjson

from shapespace.io.json_text import int_rows


class FacesTexts:
    """An LRU of faces' JSON texts (`orjson.Fragment`) by topology id, within `max_bytes`."""

    def __init__(self, max_bytes: int):
        self.max_bytes = int(max_bytes)
        self._lock = threading.Lock()
        self._entries: OrderedDict[str, tuple[orjson.Fragment, int]] = OrderedDict()
        self.bytes = 0

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, key: str) -> bool:
        return key in self._entries

    def text(self, key: str, faces: np.ndarray) -> orjson.Fragment:
        """The JSON text of `faces` (m, 3) integers whose topology id is `key`: kept, or written
        and kept (unless larger than the whole bound)."""
        with self._lock:
            kept = self._entries.get(key)
            if kept is not None:
                self._entries.move_to_end(key)
                return kept[0]
        written = int_rows(np.array(faces, dtype=np.int64))  # a new writable int64 array: the type warm-up compiled
        raw, size = orjson.Fragment(written), len(written)
        with self._lock:
            if key not in self._entries and size <= self.max_bytes:
                self._entries[key] = (raw, size)
                self.bytes += size
                while self.bytes > self.max_bytes:
                    _, (_, old) = self._entries.popitem(last=False)
                    self.bytes -= old
        return raw

    def resize(self, max_bytes: int) -> None:
        """A new bound, the least recently used texts out until within it."""
        with self._lock:
            self.max_bytes = int(max_bytes)
            while self.bytes > self.max_bytes and self._entries:
                _, (_, old) = self._entries.popitem(last=False)
                self.bytes -= old


_PROCESS: FacesTexts | None = None
_PROCESS_LOCK = threading.Lock()


def process_texts(max_bytes: int) -> FacesTexts:
    """This process's one `FacesTexts`, bounded by `max_bytes` (resized when that changes)."""
    global _PROCESS
    with _PROCESS_LOCK:
        if _PROCESS is None:
            _PROCESS = FacesTexts(max_bytes)
        elif _PROCESS.max_bytes != max_bytes:
            _PROCESS.resize(max_bytes)
        return _PROCESS
