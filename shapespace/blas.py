"""The BLAS that CHOLMOD's supernodal factorisation calls.

The `sksparse-minimal` wheel links CHOLMOD against the reference BLAS it bundles, which is
unoptimised. Its BLAS functions (dgemm_, dsyrk_, dtrsm_, dpotrf_ ...) are resolved by the
dynamic loader by name, globally loaded libraries first; so an optimised BLAS with the same
names, loaded into the global namespace before the wheel's extension is imported, is the one it
uses. At 166,000 vertices (bench.cases.tube(400, 415)) the factorisation takes 0.25 s with
OpenBLAS and 0.69 s with the bundled BLAS, the solves are the same (one run on the 2-core
machine); numpy and scipy are not affected (their own OpenBLAS has prefixed names).

`load()` looks for the system's OpenBLAS (Debian: libopenblas0-pthread; the Docker image
installs it) and keeps the bundled BLAS when there is none. Its thread count follows
OPENBLAS_NUM_THREADS as usual (the image sets 1: the uvicorn workers are the parallelism).
`shapespace.cholmod` calls it before it loads the wheel's library.
"""

from __future__ import annotations

import ctypes
import ctypes.util

BUNDLED = "bundled reference BLAS"
_loaded: str | None = None


def load() -> str:
    """Load the system's OpenBLAS into the global namespace, once; returns what CHOLMOD will
    call: the library's name, or `BUNDLED` when no OpenBLAS is installed."""
    global _loaded
    if _loaded is None:
        name = ctypes.util.find_library("openblas")
        _loaded = BUNDLED
        if name is not None:
            try:
                ctypes.CDLL(name, mode=ctypes.RTLD_GLOBAL)
                _loaded = name
            except OSError:
                pass
    return _loaded
