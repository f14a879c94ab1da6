"""A least-recently-used map bounded by the bytes of its values, and one of it per process.

A service worker keeps three things by key between requests: the pose-independent precompute
of mesh morphs (`shapespace.cache`), faces by topology id (`shapespace.topologies`) and those
faces' JSON text for stream headers (`app.faces_text`). One mesh's entry may be a thousand times
another's, so each is bounded in bytes, not in entries: a `ByteLRU`, made once per process by a
`PerProcess`.

`cachetools.LRUCache(maxsize, getsizeof=...)` bounds by a size function too, but its bound is
fixed when it is made (a worker resizes when its settings change), must be positive (0 here
means off), and a value over it raises instead of being declined; it has no lock, counts or
listeners. Wrapped to do all that it would be longer than this module.

>>> lru = ByteLRU(10, len)
>>> lru.keep("a", b"123456"), lru.keep("b", b"1234"), lru.keep("c", b"12345678901")
(True, True, None)
>>> lru.get("a") and lru.keep("d", b"12")  # a is now the most recent, b the least
True
>>> sorted(k for k in "abcd" if k in lru), lru.bytes, lru.counts
(['a', 'd'], 8, {'stored': 3, 'hit': 1, 'miss': 0, 'evict': 1})
"""

from __future__ import annotations

import threading
import weakref
from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Generic, TypeVar

MIB = 1024 * 1024
EVENTS = ("stored", "hit", "miss", "evict")
"""What a `ByteLRU` may count: a new entry, a lookup that found its key or did not, an entry
pushed out by the bound."""

K = TypeVar("K", bound=Hashable)
V = TypeVar("V")


class ByteLRU(Generic[K, V]):
    """Values by key within `max_bytes` (0: off, nothing kept), each weighing `size(value)` bytes
    (taken once, when it is kept); the least recently used goes first, and a value larger than
    the whole bound is not kept. Thread-safe.

    The events named in `events` (of `EVENTS`) are counted in `counts` and passed to the
    listeners; the others are not. A subclass that must act on what leaves the map overrides
    `dropped`."""

    def __init__(self, max_bytes: int, size: Callable[[V], int], *, events: tuple[str, ...] = EVENTS):
        self.max_bytes = int(max_bytes)
        self.bytes = 0
        self.counts = dict.fromkeys(events, 0)
        self._size = size
        self._lock = threading.Lock()
        self._entries: OrderedDict[K, tuple[V, int]] = OrderedDict()
        self._listeners: list[weakref.WeakMethod] = []

    @property
    def enabled(self) -> bool:
        """Whether anything can be kept (the bound is positive)."""
        return self.max_bytes > 0

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, key: K) -> bool:
        return key in self._entries

    def add_listener(self, fn: Callable[[str], None]) -> None:
        """Also call the bound method `fn(event)` on every counted event, for as long as its object
        lives (so a metrics registry that goes away is not kept alive by the map)."""
        self._listeners.append(weakref.WeakMethod(fn))
        self._listeners = [r for r in self._listeners if r() is not None]

    def _event(self, name: str) -> None:
        if name not in self.counts:
            return
        self.counts[name] += 1
        for ref in list(self._listeners):
            fn = ref()
            if fn is not None:
                fn(name)

    def dropped(self, value: V) -> None:
        """Called, under the map's lock, with each value that leaves it: evicted or cleared (not
        one declined by `keep`). Nothing by default."""

    def _evict_over(self, bound: int) -> None:
        while self.bytes > bound and self._entries:
            _, (old, nbytes) = self._entries.popitem(last=False)
            self.bytes -= nbytes
            self._event("evict")
            self.dropped(old)

    def get(self, key: K, *, use: bool = True) -> V | None:
        """The value kept under `key`, or None. A use counts a hit or a miss and makes the entry
        the most recently used; `use=False` only looks."""
        with self._lock:
            kept = self._entries.get(key)
            if use:
                if kept is not None:
                    self._entries.move_to_end(key)
                self._event("hit" if kept is not None else "miss")
        return None if kept is None else kept[0]

    def touch(self, key: K) -> bool:
        """Make the entry under `key` the most recently used, uncounted: whether there is one."""
        with self._lock:
            if key not in self._entries:
                return False
            self._entries.move_to_end(key)
            return True

    def keep(self, key: K, value: V) -> bool | None:
        """Keep `value` under `key` as the most recently used, evicting the least recently used
        entries until within the bound: True when kept, False when `key` was kept already (that
        entry stays as it was), None when `value` alone is over the bound or the map is off (not
        kept)."""
        nbytes = int(self._size(value))
        with self._lock:
            if key in self._entries:
                return False
            if nbytes > self.max_bytes or self.max_bytes <= 0:
                return None
            self._entries[key] = (value, nbytes)
            self.bytes += nbytes
            self._event("stored")
            self._evict_over(self.max_bytes)
            return True

    def resize(self, max_bytes: int) -> None:
        """A new bound; the least recently used entries over it are evicted at once."""
        with self._lock:
            self.max_bytes = int(max_bytes)
            self._evict_over(max(self.max_bytes, 0))

    def clear(self) -> None:
        """Let go of every entry (uncounted)."""
        with self._lock:
            for value, _ in self._entries.values():
                self.dropped(value)
            self._entries.clear()
            self.bytes = 0

    def stats(self) -> dict[str, int]:
        """Entries, bytes and bound, and the count of each counted event."""
        with self._lock:
            return {"entries": len(self._entries), "bytes": self.bytes, "max_bytes": self.max_bytes, **self.counts}


L = TypeVar("L", bound=ByteLRU)


class PerProcess(Generic[L]):
    """One `ByteLRU` (of a subclass, made by `make(max_bytes)`) for the whole process: a service
    worker's, shared by its requests; made on first use and resized when asked for another bound."""

    def __init__(self, make: Callable[[int], L], default_bytes: int):
        self._make = make
        self._default = int(default_bytes)
        self._lock = threading.Lock()
        self._one: L | None = None

    def get(self, max_bytes: int | None = None) -> L:
        """The process's one map, bounded by `max_bytes` (None: as it is, `default_bytes` when new)."""
        with self._lock:
            if self._one is None:
                self._one = self._make(self._default if max_bytes is None else max_bytes)
            elif max_bytes is not None and self._one.max_bytes != max_bytes:
                self._one.resize(max_bytes)
            return self._one
