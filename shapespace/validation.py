"""Checks at the public boundary: turn caller input into float64/int64 arrays or raise.

Internal code trusts what these functions return; nothing past the boundary re-checks.
"""

from __future__ import annotations

import numpy as np

from .errors import (
    IndexRangeError,
    InputShapeError,
    NonFiniteError,
    TimeRangeError,
    TopologyError,
)


def points(name: str, value, n: int | None = None) -> np.ndarray:
    """Return `value` as a C-contiguous float64 (n, 3) array, or raise naming `name`."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputShapeError(f"{name} must be numeric (n, 3) coordinates: {exc}", field=name) from exc
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InputShapeError(f"expected {name} to have shape (n, 3), got {arr.shape}", field=name)
    if n is not None and arr.shape[0] != n:
        raise InputShapeError(
            f"expected {name} to have {n} points (as many as the other pose), got {arr.shape[0]}",
            field=name,
        )
    bad = ~np.isfinite(arr)
    if bad.any():
        i = int(np.argwhere(bad)[0, 0])
        raise NonFiniteError(f"{name}[{i}] is not finite: {arr[i].tolist()}", field=name, index=i)
    return np.ascontiguousarray(arr)


def faces(value, n_vertices: int) -> np.ndarray:
    """Return `value` as an int64 (m, 3) face array with indices in [0, n_vertices)."""
    arr = np.asarray(value)
    if arr.ndim != 2 or arr.shape[1] != 3 or arr.shape[0] == 0:
        raise InputShapeError(f"expected faces to have shape (m, 3) with m >= 1, got {arr.shape}", field="faces")
    if arr.dtype.kind == "f":
        if not np.isfinite(arr).all() or (arr != np.round(arr)).any():
            bad = ~(np.isfinite(arr) & (arr == np.round(np.nan_to_num(arr))))
            i = int(np.argwhere(bad)[0, 0])
            raise InputShapeError(f"faces[{i}] holds a non-integer index: {arr[i].tolist()}", field="faces", index=i)
    elif arr.dtype.kind not in "iu":
        raise InputShapeError(f"faces must hold integer indices, got dtype {arr.dtype}", field="faces")
    arr = np.ascontiguousarray(arr, dtype=np.int64)  # int64 faces as given: no copy
    if arr.min() < 0 or arr.max() >= n_vertices:
        i = int(np.argwhere((arr < 0) | (arr >= n_vertices))[0, 0])
        raise IndexRangeError(
            f"faces[{i}] = {arr[i].tolist()} refers to a vertex outside [0, {n_vertices})",
            field="faces",
            index=i,
        )
    return arr


def parents(value) -> np.ndarray:
    """Return `value` as an int64 parent array with exactly one root (-1) and no cycle."""
    arr = np.asarray(value)
    if arr.ndim != 1 or arr.shape[0] == 0:
        raise InputShapeError(f"expected parents to have shape (n,) with n >= 1, got {arr.shape}", field="parents")
    if arr.dtype.kind == "f" and (~np.isfinite(arr) | (arr != np.round(np.nan_to_num(arr)))).any():
        i = int(np.argwhere(~np.isfinite(arr) | (arr != np.round(np.nan_to_num(arr))))[0, 0])
        raise InputShapeError(f"parents[{i}] is not an integer: {arr[i]}", field="parents", index=i)
    if arr.dtype.kind not in "iuf":
        raise InputShapeError(f"parents must hold integer indices, got dtype {arr.dtype}", field="parents")
    arr = arr.astype(np.int64)
    n = arr.shape[0]
    bad = (arr < -1) | (arr >= n)
    if bad.any():
        i = int(np.argwhere(bad)[0, 0])
        raise IndexRangeError(f"parents[{i}] = {arr[i]} is outside [-1, {n})", field="parents", index=i)
    roots = np.flatnonzero(arr == -1)
    if roots.size != 1:
        where = roots[:5].tolist()
        raise TopologyError(
            f"expected exactly one root (parent -1), got {roots.size}" + (f" at {where}" if roots.size else ""),
            field="parents",
            index=int(roots[1]) if roots.size > 1 else None,
        )
    self_loop = np.flatnonzero(arr == np.arange(n))
    if self_loop.size:
        i = int(self_loop[0])
        raise TopologyError(f"parents[{i}] = {i}: a joint cannot be its own parent", field="parents", index=i)
    depth = _depths(arr)
    if (depth < 0).any():
        i = int(np.flatnonzero(depth < 0)[0])
        raise TopologyError(
            f"parents has a cycle through joint {i}: it never reaches the root", field="parents", index=i
        )
    return arr


def _depths(parent: np.ndarray) -> np.ndarray:
    """Depth of each joint below the root; -1 for joints on or under a cycle."""
    n = parent.shape[0]
    depth = np.full(n, -1, dtype=np.int64)
    depth[parent == -1] = 0
    for _ in range(n):
        todo = depth < 0
        if not todo.any():
            break
        p = parent[todo]
        known = depth[p] >= 0
        if not known.any():
            break
        idx = np.flatnonzero(todo)[known]
        depth[idx] = depth[parent[idx]] + 1
    return depth


def times(value) -> tuple[np.ndarray, bool]:
    """Return (times as float64 (T,), whether the input was a scalar); each in [0, 1]."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputShapeError(f"times must be numbers in [0, 1]: {exc}", field="times") from exc
    scalar = arr.ndim == 0
    arr = np.atleast_1d(arr)
    if arr.ndim != 1:
        raise InputShapeError(f"expected times to be a scalar or 1-D, got shape {arr.shape}", field="times")
    bad = ~np.isfinite(arr) | (arr < 0.0) | (arr > 1.0)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise TimeRangeError(f"times[{i}] = {arr[i]} is outside [0, 1]", field="times", index=i)
    return arr, scalar
