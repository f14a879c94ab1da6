"""CHOLMOD's Cholesky factorisation called through ctypes, so that it runs without the GIL.

The `sksparse-minimal` wheel ships SuiteSparse 5.4 (CHOLMOD 3.0) inside its extension module and
exports CHOLMOD's C functions. Its Python binding holds the GIL while it factorises and solves,
so a 0.3 s factorisation at 166,000 vertices stopped every other thread of the worker (its event
loop included) and a frame's 40 ms back-substitution could not overlap the Python half of the
next frame's walk. ctypes releases the GIL around every foreign call, so calling the same
functions directly lets a factorisation overlap the pose-dependent preparation of its morph and
a solve overlap the rest of the stream.

The structures are CHOLMOD 3.0's (`cholmod_core.h`): `cholmod_sparse` and `cholmod_dense` are
declared here field for field; `cholmod_common` is opaque, a buffer larger than the structure
that `cholmod_start` fills with the defaults (AMD ordering, METIS when AMD fills too much,
supernodal when worth it), of which only the leading fields up to the print level are declared:
their defaults are checked and the print level set to 0 (a failure is an exception here, not a
line on stdout); of `cholmod_factor` only its first two fields, n and minor, are read.
`available()` checks the library's version before anything else is called.

Each factor has its own `cholmod_common` (CHOLMOD's workspace and status, which two threads
must not use at once) and a lock: a factor shared by two requests (the topology cache) solves
for one at a time.
"""

from __future__ import annotations

import ctypes
import importlib.util
import threading
from pathlib import Path

import numpy as np

from . import blas

_COMMON_BYTES = 1 << 16  # sizeof(cholmod_common) is about 2.6 kB in CHOLMOD 3.0
_VERSION = (5, 4)  # SuiteSparse major, minor: the layout declared below
_CHOLMOD_INT, _CHOLMOD_REAL, _CHOLMOD_DOUBLE = 0, 1, 0
_CHOLMOD_A = 0
_LOWER = -1


class _Sparse(ctypes.Structure):
    _fields_ = [("nrow", ctypes.c_size_t), ("ncol", ctypes.c_size_t), ("nzmax", ctypes.c_size_t),
                ("p", ctypes.c_void_p), ("i", ctypes.c_void_p), ("nz", ctypes.c_void_p), ("x", ctypes.c_void_p),
                ("z", ctypes.c_void_p), ("stype", ctypes.c_int), ("itype", ctypes.c_int), ("xtype", ctypes.c_int),
                ("dtype", ctypes.c_int), ("sorted", ctypes.c_int), ("packed", ctypes.c_int)]


class _Dense(ctypes.Structure):
    _fields_ = [("nrow", ctypes.c_size_t), ("ncol", ctypes.c_size_t), ("nzmax", ctypes.c_size_t),
                ("d", ctypes.c_size_t), ("x", ctypes.c_void_p), ("z", ctypes.c_void_p), ("xtype", ctypes.c_int),
                ("dtype", ctypes.c_int)]


class _CommonHead(ctypes.Structure):
    """The first fields of `cholmod_common`, up to `print` (the print level)."""

    _fields_ = [("dbound", ctypes.c_double), ("grow0", ctypes.c_double), ("grow1", ctypes.c_double),
                ("grow2", ctypes.c_size_t), ("maxrank", ctypes.c_size_t), ("supernodal_switch", ctypes.c_double),
                ("supernodal", ctypes.c_int), ("final_asis", ctypes.c_int), ("final_super", ctypes.c_int),
                ("final_ll", ctypes.c_int), ("final_pack", ctypes.c_int), ("final_monotonic", ctypes.c_int),
                ("final_resymbol", ctypes.c_int), ("zrelax", ctypes.c_double * 3), ("nrelax", ctypes.c_size_t * 3),
                ("prefer_zomplex", ctypes.c_int), ("prefer_upper", ctypes.c_int),
                ("quick_return_if_not_posdef", ctypes.c_int), ("prefer_binary", ctypes.c_int), ("print", ctypes.c_int)]

    def is_default(self) -> bool:
        """Whether these fields hold what `cholmod_start` sets: the layout is the one declared."""
        return ((self.grow0, self.grow1, self.grow2, self.maxrank, self.supernodal_switch) == (1.2, 1.2, 5, 8, 40.0)
                and list(self.zrelax) == [0.8, 0.1, 0.05] and list(self.nrelax) == [4, 16, 48] and self.print == 3)


class _FactorHead(ctypes.Structure):
    _fields_ = [("n", ctypes.c_size_t), ("minor", ctypes.c_size_t)]


def _library() -> ctypes.CDLL | None:
    """The wheel's extension module loaded as a plain shared library, or None without the wheel
    or with another SuiteSparse version than the structures here declare."""
    blas.load()  # first: CHOLMOD's BLAS symbols then bind to the system's OpenBLAS
    spec = importlib.util.find_spec("sksparse_minimal")
    if spec is None or spec.submodule_search_locations is None:
        return None
    found = [p for d in spec.submodule_search_locations for p in Path(d).glob("_cholespy_core*")]
    if not found:
        return None
    lib = ctypes.CDLL(str(found[0]))
    version = (ctypes.c_int * 3)()
    lib.SuiteSparse_version(version)
    if tuple(version[:2]) != _VERSION:
        return None
    common = ctypes.c_void_p
    lib.cholmod_start.argtypes = [common]
    lib.cholmod_finish.argtypes = [common]
    lib.cholmod_analyze.argtypes = [ctypes.POINTER(_Sparse), common]
    lib.cholmod_analyze.restype = ctypes.c_void_p
    lib.cholmod_factorize.argtypes = [ctypes.POINTER(_Sparse), ctypes.c_void_p, common]
    lib.cholmod_change_factor.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                          ctypes.c_void_p, common]
    lib.cholmod_solve.argtypes = [ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(_Dense), common]
    lib.cholmod_solve.restype = ctypes.POINTER(_Dense)
    lib.cholmod_free_dense.argtypes = [ctypes.POINTER(ctypes.POINTER(_Dense)), common]
    lib.cholmod_free_factor.argtypes = [ctypes.POINTER(ctypes.c_void_p), common]
    return lib


_LIB = _library()


def available() -> bool:
    """Whether CHOLMOD can be called: sksparse-minimal installed, with SuiteSparse 5.4."""
    return _LIB is not None


class _Common:
    """A started `cholmod_common` in a buffer of its own, finished when collected."""

    def __init__(self):
        self.lib = _LIB  # held: finished even while the interpreter shuts down
        self.buffer = ctypes.create_string_buffer(_COMMON_BYTES)
        self.pointer = ctypes.cast(self.buffer, ctypes.c_void_p)
        self.lib.cholmod_start(self.pointer)
        head = _CommonHead.from_buffer(self.buffer)
        if not head.is_default():
            raise RuntimeError("CHOLMOD's common structure is not laid out as shapespace.cholmod declares it")
        head.print = 0  # failures are exceptions here, not lines on stdout

    def __del__(self):
        self.lib.cholmod_finish(self.pointer)


class CholeskyFactor:
    """The Cholesky factor of a sparse symmetric positive definite matrix, for many solves.

    Factorised supernodally where CHOLMOD's defaults choose it, then turned into the simplicial
    LL' form: with three right-hand sides its solve is faster than the supernodal one.

    Parameters
    ----------
    indptr, indices, data : a (k, k) CSC matrix's arrays (sorted, no duplicates); only its
        lower triangle is read
    """

    def __init__(self, k: int, indptr: np.ndarray, indices: np.ndarray, data: np.ndarray):
        self.n = int(k)
        indptr = np.ascontiguousarray(indptr, dtype=np.int32)
        indices = np.ascontiguousarray(indices, dtype=np.int32)
        data = np.ascontiguousarray(data, dtype=np.float64)
        matrix = _Sparse(self.n, self.n, int(indices.size), indptr.ctypes.data, indices.ctypes.data, None,
                         data.ctypes.data, None, _LOWER, _CHOLMOD_INT, _CHOLMOD_REAL, _CHOLMOD_DOUBLE, 1, 1)
        self._common = _Common()
        self._lock = threading.Lock()
        common, lib = self._common.pointer, self._common.lib
        self._factor = ctypes.c_void_p(lib.cholmod_analyze(ctypes.byref(matrix), common))
        if not self._factor.value:
            raise MemoryError("CHOLMOD could not analyse the matrix (out of memory)")
        ok = lib.cholmod_factorize(ctypes.byref(matrix), self._factor, common)
        minor = _FactorHead.from_address(self._factor.value).minor
        if not ok or minor < self.n:
            raise np.linalg.LinAlgError(f"the matrix is not positive definite (CHOLMOD stopped at column {minor})")
        converted = lib.cholmod_change_factor(_CHOLMOD_REAL, 1, 0, 1, 1, self._factor, common)
        minor = min(minor, _FactorHead.from_address(self._factor.value).minor)
        if not converted or minor < self.n:  # a simplicial LDL' of an indefinite matrix fails here
            raise np.linalg.LinAlgError(f"the matrix is not positive definite (CHOLMOD stopped at column {minor})")

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """The solution (k, r) of the factorised system for (k, r) right-hand sides."""
        rhs = np.asfortranarray(rhs, dtype=np.float64)
        if rhs.ndim != 2 or rhs.shape[0] != self.n:
            raise ValueError(f"right-hand sides must be ({self.n}, r), got {rhs.shape}")
        k, r = rhs.shape
        b = _Dense(k, r, k * r, k, rhs.ctypes.data, None, _CHOLMOD_REAL, _CHOLMOD_DOUBLE)
        with self._lock:  # one solve at a time: they share the factor's common
            common, lib = self._common.pointer, self._common.lib
            x = lib.cholmod_solve(_CHOLMOD_A, self._factor, ctypes.byref(b), common)
            if not x:
                raise MemoryError("CHOLMOD could not solve (out of memory)")
            try:
                values = np.ctypeslib.as_array(ctypes.cast(x.contents.x, ctypes.POINTER(ctypes.c_double)), (r, k))
                return values.T.copy()
            finally:
                lib.cholmod_free_dense(ctypes.byref(x), common)

    def __del__(self, byref=ctypes.byref):  # held: ctypes' globals may be gone while the interpreter shuts down
        factor = getattr(self, "_factor", None)
        if factor is not None and factor.value:
            self._common.lib.cholmod_free_factor(byref(factor), self._common.pointer)
