"""Peer methods for the benchmark: the two mesh shape spaces of the PyPI package `morphomatics`
(version 4.2, jax-based), FundamentalCoords (Ambellan et al., MICCAI 2019) and
DifferentialCoords (von Tycowicz et al., MedIA 2018), used to interpolate one pose pair along
the geodesic of the shape space.

morphomatics is an optional benchmark dependency: nothing in shapespace/ or app/ imports it, and
this module imports without it (`available()` is then False).

Side effect on import: if jax is importable, this module switches jax to 64-bit floats,
``jax.config.update("jax_enable_x64", True)``, for the whole process. Without it jax computes in
float32 (morphomatics entangles its coordinates with ``jnp.concatenate``, which would silently
downcast our float64 input) and pose0 is reproduced only to ~1e-7 of the mesh size (hand,
measured) instead of ~1e-13. The switch
has to happen before jax creates its first array, so import this module before other jax users.

Second side effect on import: ``--xla_cpu_enable_concurrency_optimized_scheduler=false`` is
appended to the environment variable XLA_FLAGS (unless XLA_FLAGS already sets that flag). With
jax/jaxlib 0.10.2 on this 2-core machine the jitted logarithm deadlocks intermittently (2 of 6
runs that built all six real-mesh morphs twice, and 6 of 6 runs of 300 repeated calls on the
cactus): the logarithm of the
log-Euclidean SPD part holds two independent batched symmetric eigendecompositions (LAPACK syevd
custom calls), XLA's CPU thunk executor runs them concurrently on the two threads of its intra-op
pool, and each splits its batch over that same pool (``jax::ParallelBatchMap``) and waits for the
pieces, which no free thread is left to run (gdb: both ``tf_XLAEigen`` threads in
``BlockingCounter::Wait`` under ``lapack_dsyevd_ffi``). With the flag XLA schedules the program
without optimising for concurrency; 16 of 16 runs of 300 calls then completed. Neither
``--xla_cpu_multi_thread_eigen=false`` nor ``jax_cpu_enable_async_dispatch=False`` helped. XLA
reads the flag when it creates its CPU backend: import this module before any jax computation
(a warning is issued otherwise). The flag applies to every jax program in the process.

How morphomatics is called (morphomatics 4.2; the modules are snake_case:
morphomatics/manifold/fundamental_coords.py, differential_coords.py, shape_space.py,
morphomatics/geom/surface.py):

    ref   = morphomatics.geom.Surface(pose0.copy(), faces)      # pose0 is the reference
    space = FundamentalCoords(ref)  or  DifferentialCoords(ref) # default weights (1, 1); builds
                                                                # grad/div and factorises the
                                                                # Poisson matrix (scipy SuperLU
                                                                # unless scikit-sparse is found)
    c0, c1 = space.to_coords(pose0), space.to_coords(pose1)
    X     = jax.jit(space.connec.log)(c0, c1)                   # t-independent, in __init__
    c_t   = jax.jit(lambda c, x, t: space.connec.exp(c, t * x))(c0, X, t)   # in __call__
    v_t   = space.from_coords(c_t)

``connec.exp(c0, t * connec.log(c0, c1))`` is literally what ``connec.geopoint(c0, c1, t)`` does
in this version (base `Connection.geopoint`, not overridden by the product connection of either
space); splitting it moves the t-independent logarithm into __init__. Both maps are wrapped in
``jax.jit`` (morphomatics does not jit them itself; eager, the vmapped per-element maps cost
~3 s on the first call and 0.07-0.12 s afterwards on the 1.5k-vertex hand, against 5-10 ms jitted),
with t a traced argument, so one compilation serves every t. Both coordinate manifolds are
products of power manifolds of SO(3) (per face for DifferentialCoords, per inner edge transition
rotations for FundamentalCoords) and SPD(3) resp. SPD(2) stretches with the log-Euclidean
structure, so the geodesic is per-element and the metric weights do not change it.

Normalisation (neither space preserves the absolute placement of the shapes):

* DifferentialCoords.to_coords first aligns the shape onto the reference by Kabsch
  (`morphomatics.manifold.util.align`), and from_coords solves the Poisson system and moves the
  result to the reference's centroid: at t = 1 it returns pose1 rigidly aligned onto pose0.
* FundamentalCoords encodes only relative (transition) rotations and stretches, so it is
  invariant to rigid motions; from_coords turns the result so that the frame of face
  ``FCM_INIT_FACE`` (0) matches the reference's and shifts it so that vertex ``FCM_INIT_VERT``
  (0) sits where it is in pose0. Its reconstruction is an approximate local/global solve
  (``FCM_INTEGRATION_ITER`` = 3 iterations, tolerance 1e-5, morphomatics' defaults, kept here).

So, by default (``align=True``), each frame is rigidly aligned by Kabsch (proper rotation plus
translation, unit weights, no scaling) onto the linear interpolation (1 - t) pose0 + t pose1. This
fixes only the rigid placement: edge lengths, hence Q, are unchanged, and at t = 0 and t = 1 the
frames land on pose0 / pose1 up to the reconstruction error of the space. ``align=False`` returns
morphomatics' own output.
"""

from __future__ import annotations

import os
import time
import warnings

import numpy as np

# Work around a deadlock of jaxlib 0.10.2's CPU runtime (see the module docstring); XLA reads
# XLA_FLAGS when it creates its CPU backend, so this must precede the first jax computation.
XLA_FLAG = "--xla_cpu_enable_concurrency_optimized_scheduler=false"
if XLA_FLAG.split("=")[0] not in os.environ.get("XLA_FLAGS", ""):
    os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "") + " " + XLA_FLAG).strip()

try:  # enable float64 before jax creates any array (see the module docstring)
    import jax

    jax.config.update("jax_enable_x64", True)
    try:
        from jax._src.xla_bridge import backends_are_initialized
    except ImportError:  # pragma: no cover - other jax versions
        backends_are_initialized = None
    if backends_are_initialized is not None and backends_are_initialized():
        warnings.warn("bench.peers imported after jax initialised its backend: XLA_FLAGS "
                      f"({XLA_FLAG}) may not apply and the CPU runtime can deadlock", stacklevel=2)
except ImportError:  # pragma: no cover - optional dependency
    jax = None

SPACES = ("fundamental", "differential")


def available() -> bool:
    """True when morphomatics (and hence jax) can be imported."""
    if jax is None:
        return False
    try:
        import morphomatics.geom  # noqa: F401
        import morphomatics.manifold  # noqa: F401
    except Exception:
        return False
    return True


def kabsch(source: np.ndarray, target: np.ndarray) -> np.ndarray:
    """`source` (n, 3) moved by the proper rigid motion that best fits it onto `target` (n, 3)
    in the least-squares sense (unit weights, no scaling)."""
    cs, ct = source.mean(axis=0), target.mean(axis=0)
    h = (source - cs).T @ (target - ct)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rot = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return (source - cs) @ rot.T + ct


class MorphomaticsMorph:
    """Geodesic interpolation between pose0 and pose1 in a morphomatics shape space.

    space: 'fundamental' (FundamentalCoords) | 'differential' (DifferentialCoords).

    __init__ does all work independent of t: the reference Surface (pose0), the shape space
    (operators and factorised Poisson matrix), the coordinates of both poses and the logarithm
    c0 -> c1; it then calls ``self(0.5)`` once as a warm-up, which jit-compiles the exponential
    map (jax compiles on first call), so timing __call__ afterwards measures the steady state of
    one frame: one jitted exp, morphomatics' from_coords and the Kabsch placement. __init__
    therefore includes the compile times; `timings` (seconds) splits it into 'space' (Surface and
    shape-space construction, Poisson factorisation), 'to_coords' (both poses), 'log' (jitted
    logarithm, compile included) and 'warmup' (the first frame, compile of exp included).

    __call__(t) returns (n, 3) float64 vertex positions at t. With ``align=True`` (default) the
    frame is rigidly aligned onto (1 - t) pose0 + t pose1 (see the module docstring: neither space
    preserves absolute placement); ``align=False`` gives morphomatics' normalised output.
    """

    def __init__(self, faces, pose0, pose1, space: str, *, align: bool = True):
        if space not in SPACES:
            raise ValueError(f"space must be one of {SPACES}, got {space!r}")
        if not available():
            raise ImportError("morphomatics is not installed (optional benchmark dependency)")
        import jax.numpy as jnp
        from morphomatics.geom import Surface
        from morphomatics.manifold import DifferentialCoords, FundamentalCoords

        self.faces = np.ascontiguousarray(faces, dtype=np.int64)
        self.pose0 = np.array(pose0, dtype=np.float64)
        self.pose1 = np.array(pose1, dtype=np.float64)
        if self.pose0.shape != self.pose1.shape or self.pose0.ndim != 2 or self.pose0.shape[1] != 3:
            raise ValueError("pose0 and pose1 must both be (n, 3)")
        self.space_name = space
        self.align = align
        self.timings: dict[str, float] = {}

        t0 = time.perf_counter()
        ref = Surface(self.pose0.copy(), self.faces)
        cls = FundamentalCoords if space == "fundamental" else DifferentialCoords
        self.space = cls(ref)
        t1 = time.perf_counter()
        self._c0 = jax.block_until_ready(jnp.asarray(self.space.to_coords(self.pose0)))
        self._c1 = jax.block_until_ready(jnp.asarray(self.space.to_coords(self.pose1)))
        t2 = time.perf_counter()
        connec = self.space.connec
        self._log = jax.block_until_ready(jax.jit(connec.log)(self._c0, self._c1))
        self._exp = jax.jit(lambda c, x, t: connec.exp(c, t * x))
        t3 = time.perf_counter()
        self(0.5)  # warm-up: jit compilation of the exponential map
        t4 = time.perf_counter()
        self.timings = {"space": t1 - t0, "to_coords": t2 - t1, "log": t3 - t2, "warmup": t4 - t3}

    def coords(self, t: float):
        """Shape-space coordinates of the geodesic at t (= space.connec.geopoint(c0, c1, t))."""
        return self._exp(self._c0, self._log, float(t))

    def __call__(self, t: float) -> np.ndarray:
        verts = np.asarray(self.space.from_coords(self.coords(t)), dtype=np.float64)
        if self.align:
            verts = kabsch(verts, (1.0 - t) * self.pose0 + t * self.pose1)
        return verts


def peer_rows(cases, spaces=SPACES, repeat: int = 3):
    """(name, n, space, encode s, frame s at t = 0.5 (best of `repeat`), Q, max endpoint error
    relative to the bounding-box diagonal) for each case (faces, pose0, pose1) and space.
    Q = sum over unique edges (|v_a - v_b| - l(e))^2 with l(e) = (l0(e) + l1(e)) / 2."""
    from shapespace.metrics import edge_lengths, energy
    from shapespace.topology import unique_edges

    rows = []
    for name, (faces, p0, p1) in cases.items():
        edges = unique_edges(faces)[0]
        target = 0.5 * (edge_lengths(p0, edges) + edge_lengths(p1, edges))
        diag = float(np.linalg.norm(p0.max(axis=0) - p0.min(axis=0)))
        for space in spaces:
            t0 = time.perf_counter()
            morph = MorphomaticsMorph(faces, p0, p1, space)
            t_enc = time.perf_counter() - t0
            t_dec = np.inf
            for _ in range(repeat):
                t0 = time.perf_counter()
                frame = morph(0.5)
                t_dec = min(t_dec, time.perf_counter() - t0)
            err = max(np.abs(morph(0.0) - p0).max(), np.abs(morph(1.0) - p1).max()) / diag
            rows.append((name, p0.shape[0], space, t_enc, t_dec, energy(frame, edges, target), err,
                         dict(morph.timings)))
    return rows


def main() -> None:
    """python -m bench.peers [--quick]: the real pose pairs of bench.cases (--quick: no horse)."""
    import argparse

    from .cases import mesh_cases

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--quick", action="store_true", help="skip the 8k-vertex horse")
    args = ap.parse_args()
    if not available():
        raise SystemExit("morphomatics is not installed")
    names = ["cactus 0->10", "hand 0->20"] + ([] if args.quick else ["horse-gallop 1->6"])
    cases = {k: v for k, v in mesh_cases(large=False).items() if k in names}
    print("| mesh | vertices | morphomatics space | encode (s) | frame (ms) | Q | endpoint err / diag |")
    print("|---|---:|---|---:|---:|---:|---:|")
    for name, n, space, te, td, q, err, tm in peer_rows(cases):
        print(f"| {name} | {n:,} | {space} | {te:.3f} | {td * 1e3:.1f} | {q:.4g} | {err:.1e} |")
        print("    " + ", ".join(f"{k} {v:.3f}" for k, v in tm.items()), flush=True)


if __name__ == "__main__":
    main()
