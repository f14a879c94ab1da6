"""Compile every numba kernel before the first real morph needs it.

The kernels are compiled with ``cache=True``: the first process that runs them writes machine
code to numba's cache (``NUMBA_CACHE_DIR``), later processes load it. `warm_up` runs a tiny
morph through every kernel (a skeleton's rigid parts and frames, the polygon, averaging and exponential walks, the
per-face walk and the refinement of ``lsq``) and writes the faces of a stream header, so a
container built with ``python -m shapespace.warmup`` or a worker that calls it before it
reports ready never makes a request pay the compile (about 14 s into an empty cache on the 2-core machine; loading a filled cache
takes well under a second).

>>> seconds = warm_up()
>>> seconds >= 0.0
True
"""

from __future__ import annotations

import sys
import time

import numpy as np

from .io.json_text import int_rows
from .mesh import MeshMorph
from .skeleton import SkeletonMorph

# A closed octahedron, folded: a general mesh, so every mesh method (and lsq's refinement) runs.
_OCTAHEDRON = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1.0]])
_FACES = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
_FOLDED = _OCTAHEDRON * [1.0, 1.0, 0.5] + [[0.0, 0.0, 0.3 * x] for x in _OCTAHEDRON[:, 0]]
_STRIP = np.array([[0, 1, 2], [2, 1, 3]])
_FORK = (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0.0]]), np.array([[0, 0, 0], [0, 1, 0], [-1, 0, 0], [0, 2, 0.0]]))
_SHEET = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.0]])


def warm_up() -> float:
    """Run every kernel once on tiny inputs; returns the seconds it took (compile or cache load)."""
    start = time.perf_counter()
    times = np.array([0.0, 0.5, 1.0])
    SkeletonMorph([-1, 0, 0, 1], *_FORK)(times)  # a joint with two bones: the rigid parts too
    MeshMorph(_STRIP, _SHEET, _SHEET + [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0.5]], method="polygon")(times)
    for method, options in (("averaging", {}), ("exponential", {}), ("lsq", {"iterations": 1})):
        MeshMorph(_FACES, _OCTAHEDRON, _FOLDED, method=method, **options)(times)
    int_rows(_FACES)  # a stream header's faces
    return time.perf_counter() - start


if __name__ == "__main__":
    print(f"shapespace kernels ready in {warm_up():.2f} s", file=sys.stderr)
