"""Memory a worker frees is kept for its next request: glibc's malloc tuned once per worker.

A large mesh morph allocates a few hundred MB of arrays (poses, dual graph, spanning forest, walk
schedule, walks, right-hand sides), some on the request's build thread, some on its helper
threads. By default glibc serves blocks of more than 32 MB with their own mmap (returned to the
system on free), gives each thread an arena of its own and trims free memory at the top of a
heap: so the next request's arrays are often new pages, and each new page is a page fault,
zero-filled by the kernel (about 0.3 ms per MB on a 2-CPU VM, measured). The first cached
166,000-vertex morph after a cold one took 34,000 to 44,000 minor faults (136 to 176 MB of new
pages) in the build alone; with one arena, no mmap and no trimming, 2,500, and the next ones none
(`python -m bench.stream`; docs/operations.md). The worker's resident size then stays at its peak
instead of falling back between requests (820 MB against 765 to 880 MB after the same requests:
the peak is what a pod's memory limit must hold either way).

`retain_freed_memory` sets this with `mallopt` (one arena: every thread reuses what any freed; no
mmap: large blocks come from the heap too; a trim threshold of 2 GiB - 1, the most `mallopt`
takes), before the worker starts any thread of its own. Elsewhere than glibc (musl, macOS) it does
nothing and says so.
"""

from __future__ import annotations

import ctypes
import platform

M_TRIM_THRESHOLD, M_MMAP_MAX, M_ARENA_MAX = -1, -4, -8  # glibc's <malloc.h>
TRIM_THRESHOLD = 2**31 - 1  # mallopt's value is an int
RETAIN = ((M_ARENA_MAX, 1), (M_MMAP_MAX, 0), (M_TRIM_THRESHOLD, TRIM_THRESHOLD))


def retain_freed_memory() -> bool:
    """Tune glibc's malloc to keep freed memory for reuse (module doc); True when it took every
    setting, False on another C library (nothing changed there)."""
    if platform.libc_ver()[0] != "glibc":
        return False
    mallopt = ctypes.CDLL(None).mallopt
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt.restype = ctypes.c_int
    return all(mallopt(param, value) == 1 for param, value in RETAIN)
