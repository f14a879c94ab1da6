"""The least-squares factor: CHOLMOD (sksparse-minimal) by default, SuperLU with COLAMD as the
tested fallback; both solve the pinned system, the morph is the same with either, and the topology
cache's estimate of a CHOLMOD factor's memory holds."""

import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
import scipy.sparse as sp
from scipy.sparse.linalg import spsolve

from shapespace import MeshMorph, lsq
from shapespace.lsq import BACKENDS, Factor, LeastSquaresSolver

from .shapes import DATA, icosphere, load_mesh


def spd_matrix(n: int, seed: int) -> sp.csc_matrix:
    """A random sparse graph Laplacian plus a positive diagonal: symmetric positive definite."""
    rng = np.random.default_rng(seed)
    i, j = rng.integers(0, n, size=(2, 4 * n))
    w = rng.uniform(0.1, 1.0, size=i.size)
    adj = sp.coo_matrix((w, (i, j)), shape=(n, n))
    adj = adj + adj.T
    lap = sp.diags(np.asarray(adj.sum(axis=1)).ravel()) - adj
    return (lap + sp.diags(rng.uniform(0.01, 1.0, size=n))).tocsc()


@pytest.mark.parametrize("backend", BACKENDS)
def test_each_backend_solves_spd_systems(backend):
    a = spd_matrix(300, 1)
    rhs = np.random.default_rng(2).normal(size=(300, 6))
    x = Factor(a, backend).solve(rhs)
    np.testing.assert_allclose(x, spsolve(a, rhs), atol=1e-9)
    np.testing.assert_allclose(a @ x, rhs, atol=1e-9)


def test_default_is_cholmod_when_installed_and_colamd_without(monkeypatch):
    assert lsq.default_backend() == "cholmod"
    monkeypatch.setattr(lsq, "CHOLMOD", False)
    assert lsq.default_backend() == "colamd"
    with pytest.raises(ImportError, match="sksparse-minimal"):
        Factor(spd_matrix(10, 0), "cholmod")
    with pytest.raises(ValueError, match="backend"):
        Factor(spd_matrix(10, 0), "mmd")


def test_fallback_morph_matches_the_default(monkeypatch):
    verts, faces = load_mesh(DATA / "meshes/hand/0.off")
    other, _ = load_mesh(DATA / "meshes/hand/10.off")
    times = np.linspace(0, 1, 5)
    default = MeshMorph(faces, verts, other, method="lsq", iterations=1)
    assert default.solver._factor.backend == "cholmod"
    expected = default(times)
    monkeypatch.setattr(lsq, "CHOLMOD", False)
    fallback = MeshMorph(faces, verts, other, method="lsq", iterations=1)
    assert fallback.solver._factor.backend == "colamd"
    np.testing.assert_allclose(fallback(times), expected, atol=1e-9)


def test_solver_pieces_and_pins_with_either_backend():
    v, f = icosphere(1)
    verts = np.concatenate([v, v + [3.0, 0.0, 0.0]])
    faces = np.concatenate([f, f + v.shape[0]])
    valid = np.ones(faces.shape[0], dtype=bool)
    corners = verts[faces]
    for backend in BACKENDS:
        solver = LeastSquaresSolver(faces, valid, verts.shape[0], backend)
        np.testing.assert_allclose(solver.fit([corners]), verts, atol=1e-12)


def test_factor_is_built_used_and_freed_on_one_thread():
    """A factor built, used and dropped on a worker thread (the build-thread rule of app/admission.py)."""
    a = spd_matrix(200, 3)
    rhs = np.ones((200, 3))
    out = {}

    def work():
        factor = Factor(a)
        out["x"] = factor.solve(rhs)
        out["thread"] = threading.get_ident()
        del factor

    t = threading.Thread(target=work)
    t.start()
    t.join()
    assert out["thread"] != threading.get_ident()
    np.testing.assert_allclose(a @ out["x"], rhs, atol=1e-9)


RSS_OF_A_FACTOR = """
import ctypes, gc, json, os, sys
import numpy as np
from bench.cases import tube
from shapespace import lsq
from shapespace.cache import CHOLMOD_BYTES_PER_NONZERO

def rss():
    return int(open("/proc/self/statm").read().split()[1]) * os.sysconf("SC_PAGE_SIZE")

faces, pose, _ = tube(250, 250)
solver = lsq.LeastSquaresSolver(faces, np.ones(len(faces), bool), pose.shape[0], "cholmod")
laplacian = (solver.incidence.T @ solver.incidence).tocsr()
matrix = laplacian[solver._free][:, solver._free].tocsc()
libc = ctypes.CDLL("libc.so.6")
gc.collect(); libc.malloc_trim(0)
before = rss()
factor = lsq.Factor(matrix, "cholmod")
gc.collect(); libc.malloc_trim(0)
print(json.dumps({"measured": rss() - before, "estimated": CHOLMOD_BYTES_PER_NONZERO * factor.nnz}))
"""


@pytest.mark.skipif(not Path("/proc/self/statm").exists() or not lsq.CHOLMOD,
                    reason="needs Linux's /proc and the cholmod backend")
def test_the_cache_estimate_of_a_cholmod_factor_is_its_resident_memory():
    """`shapespace.cache.solver_bytes` counts a CHOLMOD factor at a fixed number of bytes per
    nonzero of its matrix: measured in a fresh process on a 62,500-vertex tube, the factor's
    resident memory lies within a factor 1.5 of that figure, so the cache's byte bound means
    what it says."""
    root = Path(__file__).resolve().parents[1]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")])}
    out = subprocess.run([sys.executable, "-c", RSS_OF_A_FACTOR], cwd=root, env=env, capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    figures = json.loads(out.stdout.strip().splitlines()[-1])
    assert figures["estimated"] / 1.5 <= figures["measured"] <= figures["estimated"] * 1.5, figures


@pytest.mark.skipif(not lsq.CHOLMOD, reason="needs the cholmod backend")
def test_a_cholmod_factorisation_lets_other_threads_run():
    """`shapespace.cholmod` calls CHOLMOD through ctypes, which releases the GIL: a Python thread
    spinning beside a factorisation counts about as fast as beside this thread's own Python
    (where the two share the GIL), at least half as fast; a call that holds the GIL (ctypes.PyDLL,
    or the binding sksparse-minimal ships) all but stops it."""
    from bench.cases import tube
    from shapespace import cholmod

    faces, pose, _ = tube(200, 200)
    solver = LeastSquaresSolver(faces, np.ones(len(faces), bool), pose.shape[0], "colamd")
    laplacian = (solver.incidence.T @ solver.incidence).tocsr()
    lower = sp.tril(laplacian[solver._free][:, solver._free]).tocsc()
    arrays = (lower.indptr.astype(np.int32), lower.indices.astype(np.int32), lower.data.astype(np.float64))
    ticks, stop = [0], threading.Event()

    def spin():
        while not stop.is_set():
            ticks[0] += 1

    spinner = threading.Thread(target=spin)
    spinner.start()
    try:
        start, t0 = ticks[0], time.perf_counter()
        while time.perf_counter() - t0 < 0.05:
            pass
        shared = (ticks[0] - start) / (time.perf_counter() - t0)  # ticks a second, sharing the GIL
        start, t0 = ticks[0], time.perf_counter()
        factor = cholmod.CholeskyFactor(lower.shape[0], *arrays)
        seconds = time.perf_counter() - t0
        beside = (ticks[0] - start) / seconds  # ticks a second beside the factorisation
    finally:
        stop.set()
        spinner.join()
    assert seconds > 0.02, seconds  # long enough to tell
    assert beside > 0.5 * shared, (beside, shared, seconds)  # about 1 to 2 measured; 0.16 holding the GIL
    rhs = np.ones((lower.shape[0], 3))
    np.testing.assert_allclose(laplacian[solver._free][:, solver._free] @ factor.solve(rhs), rhs, atol=1e-8)


@pytest.mark.skipif(not lsq.CHOLMOD, reason="needs the cholmod backend")
def test_cholmod_refuses_a_matrix_that_is_not_positive_definite_and_a_wrong_right_hand_side():
    a = spd_matrix(50, 4) - sp.diags(np.full(50, 100.0))
    with pytest.raises(np.linalg.LinAlgError, match="not positive definite"):
        Factor(a.tocsc(), "cholmod")
    factor = Factor(spd_matrix(50, 4), "cholmod")
    with pytest.raises(ValueError, match=r"\(50, r\)"):
        factor.solve(np.ones((49, 3)))


def _record_solver_builds(monkeypatch, seconds: float = 0.0) -> list[str]:
    """The thread name of every LeastSquaresSolver built from now on, appended when it is done
    (each build made to take `seconds` longer)."""
    built = []
    real = lsq.LeastSquaresSolver.__init__

    def init(self, *args, **kwargs):
        real(self, *args, **kwargs)
        time.sleep(seconds)
        built.append(threading.current_thread().name)

    monkeypatch.setattr(lsq.LeastSquaresSolver, "__init__", init)
    return built


@pytest.mark.skipif(not lsq.CHOLMOD, reason="needs the cholmod backend")
def test_a_cold_lsq_morph_factorises_on_its_own_thread_beside_the_preparation(monkeypatch):
    built = _record_solver_builds(monkeypatch)
    verts, faces = load_mesh(DATA / "meshes/hand/0.off")
    other, _ = load_mesh(DATA / "meshes/hand/10.off")
    early = MeshMorph(faces, verts, other, method="auto")
    assert early.method == "lsq" and built == ["shapespace-factor_0"]
    monkeypatch.setattr(lsq, "default_backend", lambda: "colamd")  # SuperLU stays on its thread
    late = MeshMorph(faces, verts, other, method="lsq")
    assert built[1] == threading.current_thread().name
    np.testing.assert_allclose(late(np.linspace(0, 1, 3)), early(np.linspace(0, 1, 3)), atol=1e-9)


def test_no_early_factorisation_for_other_methods_or_what_may_be_a_polygon(monkeypatch):
    built = _record_solver_builds(monkeypatch)
    verts, faces = load_mesh(DATA / "meshes/hand/0.off")
    MeshMorph(faces, verts, verts, method="averaging")
    strip = np.array([[0, 1, 2], [2, 1, 3]])
    sheet = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.0]])
    assert MeshMorph(strip, sheet, sheet + [0, 0, 0.5], method="auto").method == "polygon"
    assert built == []


@pytest.mark.skipif(not lsq.CHOLMOD, reason="needs the cholmod backend")
def test_a_morph_whose_build_fails_waits_for_its_factorisation(monkeypatch):
    built = _record_solver_builds(monkeypatch, seconds=0.5)
    verts, faces = load_mesh(DATA / "meshes/hand/0.off")

    def fail(*args, **kwargs):
        raise RuntimeError("the alignment failed")

    monkeypatch.setattr("shapespace.mesh.RigidAlignment.fit", fail)
    with pytest.raises(RuntimeError, match="alignment failed"):
        MeshMorph(faces, verts, verts, method="lsq")
    assert built == ["shapespace-factor_0"]  # done before the error reached the caller


def _scipy_pinned_laplacian(local: np.ndarray, nu: int):
    """The pinned normal matrix as scipy's sparse algebra built it: D^T D from the directed face
    edges, pieces by connected_components, each pinned at its lowest vertex."""
    from scipy.sparse.csgraph import connected_components

    step = sp.csr_matrix((np.ones(local.size), (local.ravel(), local[:, [1, 2, 0]].ravel())), shape=(nu, nu))
    adjacent = (step + step.T).tocsr()
    lap = (sp.diags(np.asarray(adjacent.sum(axis=1)).ravel()) - adjacent).tocsr()
    _, piece = connected_components(lap, directed=False)
    pinned = np.zeros(nu, dtype=bool)
    pinned[np.unique(piece, return_index=True)[1]] = True
    free = np.flatnonzero(~pinned)
    return piece, free, lap[free][:, free].tocsc()


@settings(max_examples=40, deadline=None)
@given(st.integers(3, 30), st.integers(1, 60), st.integers(0, 2**32 - 1))
def test_the_compiled_pinned_laplacian_is_scipys(nu, k, seed):
    """Random faces without repeated corners over a few pieces (shared edges, non-manifold
    edges, isolated faces): the same free vertices, the same pieces (up to their numbering) and
    the lower triangle of the same matrix, entry for entry."""
    from hypothesis import assume

    from shapespace import kernels

    rng = np.random.default_rng(seed)
    local = np.array([rng.choice(nu, size=3, replace=False) for _ in range(k)])
    assume(np.unique(local).size == nu)  # every vertex in a face, as the solver's numbering is
    piece, n_pieces, free, indptr, indices, data = kernels.pinned_laplacian(local, nu)
    want_piece, want_free, want = _scipy_pinned_laplacian(local, nu)
    np.testing.assert_array_equal(free, want_free)
    assert n_pieces == want_piece.max() + 1
    relabel = {}
    for mine, theirs in zip(piece, want_piece):
        assert relabel.setdefault(mine, theirs) == theirs
    got = sp.csc_matrix((data, indices, indptr), shape=(free.size,) * 2)
    assert got.has_sorted_indices
    np.testing.assert_array_equal(got.toarray(), sp.tril(want).toarray())
    assert got.nnz == sp.tril(want).nnz


def test_the_pinned_laplacian_of_a_fan_sorts_its_long_column():
    from shapespace import kernels

    spokes = 200
    rim = [0] + list(range(2, spokes + 1))  # around vertex 1, which is free (0 is pinned)
    local = np.array([[1, rim[i], rim[(i + 1) % spokes]] for i in range(spokes)])[::-1]
    piece, n_pieces, free, indptr, indices, data = kernels.pinned_laplacian(local, spokes + 1)
    _, want_free, want = _scipy_pinned_laplacian(local, spokes + 1)
    assert indptr[1] - indptr[0] == spokes  # vertex 1's column: its diagonal and 199 rows below
    got = sp.csc_matrix((data, indices, indptr), shape=(free.size,) * 2)
    np.testing.assert_array_equal(got.toarray(), sp.tril(want).toarray())
    assert n_pieces == 1 and free.tolist() == want_free.tolist()
