"""The one bounded cache type (shapespace/lru.py) and the precompute cache's thread rule around it
(shapespace/cache.py): bytes through the size function, least recently used out, a value over
the bound declined, resize, clear, counts and listeners, what is dropped, one map per process."""

from __future__ import annotations

import threading
import weakref
from types import SimpleNamespace

import numpy as np

from shapespace.cache import Precompute, PrecomputeCache
from shapespace.lru import ByteLRU, PerProcess


def test_bounded_by_the_size_function_least_recently_used_out():
    lru = ByteLRU(10, len)
    assert lru.keep("a", "xxxx") is True and lru.keep("b", "yyy") is True and lru.bytes == 7
    assert lru.keep("a", "zz") is False and lru.get("a") == "xxxx" and lru.bytes == 7  # kept as it was
    assert lru.keep("c", "www") is True  # 10 bytes: nothing out yet
    assert lru.keep("d", "v") is True  # 11: b goes (a was used after it)
    assert "b" not in lru and [k for k in "acd" if k in lru] == ["a", "c", "d"] and lru.bytes == 8
    assert lru.keep("e", "u" * 11) is None and "e" not in lru and lru.bytes == 8  # over the whole bound
    assert lru.counts == {"stored": 4, "hit": 1, "miss": 0, "evict": 1}
    assert lru.stats() == {"entries": 3, "bytes": 8, "max_bytes": 10, "stored": 4, "hit": 1, "miss": 0, "evict": 1}


def test_a_look_and_a_touch_are_not_counted_and_only_a_touch_reorders():
    lru = ByteLRU(3, len)
    for key in "abc":
        lru.keep(key, key)
    assert lru.get("a", use=False) == "a" and lru.get("z", use=False) is None
    assert lru.counts["hit"] == lru.counts["miss"] == 0
    lru.keep("d", "d")  # a was only looked at: still the least recently used
    assert "a" not in lru
    assert lru.touch("b") is True and lru.touch("a") is False
    lru.keep("e", "e")  # b was touched: c goes
    assert [k for k in "bcde" if k in lru] == ["b", "d", "e"]
    assert lru.get("z") is None and lru.counts["miss"] == 1 and lru.counts["hit"] == 0


def test_resize_evicts_the_oldest_and_zero_is_off():
    lru = ByteLRU(100, len)
    for key, size in zip("abc", (30, 20, 40)):
        lru.keep(key, "x" * size)
    lru.get("a")  # order now b, c, a
    lru.resize(75)  # 90 bytes: b goes, 70 left
    assert "b" not in lru and lru.bytes == 70 and lru.max_bytes == 75 and lru.counts["evict"] == 1
    lru.resize(0)
    assert len(lru) == 0 and lru.bytes == 0 and lru.counts["evict"] == 3 and not lru.enabled
    assert lru.keep("a", "x") is None and len(lru) == 0
    lru.resize(-5)  # below zero is off too
    assert lru.keep("a", "") is None and ByteLRU(0, len).keep("a", "") is None


def test_dropped_sees_what_is_evicted_or_cleared_not_what_is_declined():
    class Recording(ByteLRU):
        def __init__(self, max_bytes):
            super().__init__(max_bytes, len)
            self.seen = []

        def dropped(self, value):
            assert self._lock.locked()
            self.seen.append(value)

    lru = Recording(5)
    lru.keep("a", "aaa")
    lru.keep("b", "bb")
    lru.keep("c", "c")  # 6 bytes: a goes
    assert lru.seen == ["aaa"]
    lru.keep("d", "dddddd")  # declined
    assert lru.seen == ["aaa"]
    lru.clear()
    assert lru.seen == ["aaa", "bb", "c"] and len(lru) == 0 and lru.bytes == 0
    assert lru.counts["evict"] == 1  # clearing is not counted


def test_only_the_named_events_are_counted_and_heard_while_the_listener_lives():
    class Meter:
        def __init__(self):
            self.heard = []

        def event(self, name):
            self.heard.append(name)

    lru = ByteLRU(2, len, events=("hit", "evict"))
    meter = Meter()
    lru.add_listener(meter.event)
    lru.keep("a", "a")
    lru.get("a")
    lru.get("b")
    lru.keep("b", "bb")  # a out
    assert lru.counts == {"hit": 1, "evict": 1} and meter.heard == ["hit", "evict"]
    gone = weakref.ref(meter)
    del meter  # the map does not keep its listeners alive, nor calls them once gone
    assert gone() is None
    lru.get("b")
    assert lru.counts["hit"] == 2


def test_threads_keeping_at_once_leave_the_bytes_exact():
    lru = ByteLRU(1000, len)
    sizes = {f"{t}-{k}": 1 + (7 * t + k) % 13 for t in range(4) for k in range(500)}

    def work(t):
        for k in range(500):
            key = f"{t}-{k}"
            lru.keep(key, "x" * sizes[key])
            lru.get(f"{(t + 1) % 4}-{k}")

    threads = [threading.Thread(target=work, args=(t,)) for t in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert lru.bytes == sum(sizes[k] for k in sizes if k in lru) <= 1000
    assert lru.counts["stored"] == 2000 and lru.counts["hit"] + lru.counts["miss"] == 2000
    assert len(lru) == 2000 - lru.counts["evict"]


def test_one_map_per_process_made_once_and_resized_when_asked():
    made = []

    def make(max_bytes):
        made.append(max_bytes)
        return ByteLRU(max_bytes, len)

    one = PerProcess(make, 64)
    first = one.get()
    assert made == [64] and first.max_bytes == 64
    assert one.get(None) is first and first.max_bytes == 64
    first.keep("a", "x" * 10)
    assert one.get(8) is first and first.max_bytes == 8 and len(first) == 0 and made == [64]
    assert PerProcess(make, 64).get(5).max_bytes == 5 and made == [64, 5]


# -- the precompute cache's thread-bound factors ----------------------------------------------


class Factor:
    """Stands for a SuperLU factor: records the thread it is freed on."""

    freed: list[str] = []

    def __del__(self):
        Factor.freed.append(threading.current_thread().name)


def entry(nbytes: int, thread_bound: bool = True) -> Precompute:
    solver = SimpleNamespace(thread_bound=thread_bound, _factor=Factor())
    empty = np.zeros(0)
    return Precompute(empty, empty, None, False, empty, solver, nbytes)


OWNER = "shapespace-topology-cache_0"


def test_declined_evicted_and_cleared_factors_are_freed_on_the_owning_thread():
    Factor.freed = []
    here = threading.current_thread().name
    cache = PrecomputeCache(100)
    cache.put("big", entry(101))  # declined: freed on the owner thread
    assert cache.owner().submit(cache.sweep).result() == 0
    assert Factor.freed == [OWNER] and len(cache) == 0
    cache.put("a", entry(60))
    cache.put("b", entry(60))  # a evicted
    assert cache.owner().submit(cache.sweep).result() == 0
    assert Factor.freed == [OWNER] * 2 and "b" in cache and cache.counts == {"hit": 0, "miss": 0, "evict": 1}
    cache.put("c", entry(10, thread_bound=False))
    cache.clear()  # b's factor freed on the owner before clear returns; c's, not thread-bound, here
    assert sorted(Factor.freed) == sorted([OWNER] * 3 + [here]) and cache.counts["evict"] == 1
    assert len(cache) == 0 and cache.sweep() == 0


def test_a_held_factor_waits_and_an_off_cache_keeps_nothing():
    Factor.freed = []
    cache = PrecomputeCache(100)
    held = entry(60)
    cache.put("a", held)
    cache.resize(50)  # evicted while held
    cache.owner().submit(lambda: None).result()
    assert Factor.freed == [] and cache.sweep() == 1
    del held
    assert cache.owner().submit(cache.sweep).result() == 0 and Factor.freed == [OWNER]
    cache.put("b", entry(10))
    cache.resize(0)  # off: emptied as by clear, not counted as evictions
    assert Factor.freed == [OWNER] * 2 and cache.counts["evict"] == 1 and not cache.enabled
    off = PrecomputeCache(0)
    off.put("c", entry(10))  # built on the caller's thread when off: let go of here
    assert len(off) == 0 and Factor.freed == [OWNER] * 2 + [threading.current_thread().name]
    assert off.sweep() == 0
