"""Smooth vertex normals of triangle meshes, for writers that carry shading with the positions.

>>> vertex_normals(np.array([[0, 1, 2]]), np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]])).tolist()
[[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
"""

from __future__ import annotations

import numpy as np

__all__ = ["vertex_normals"]


def vertex_normals(faces: np.ndarray, positions: np.ndarray, fallback: np.ndarray | None = None) -> np.ndarray:
    """Area-weighted smooth unit normals (..., n, 3) of `positions` (..., n, 3): the sum of the
    (twice-area, winding-oriented) normals of each vertex's faces, normalised. A vertex whose
    faces have no area (or that no face uses) gets `fallback` (n, 3) or (..., n, 3) there, else +Z,
    so every normal is a unit vector (as glTF's NORMAL must be).
    """
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    positions = np.asarray(positions, dtype=np.float64)
    a, b, c = (positions[..., faces[:, i], :] for i in range(3))
    face = np.cross(b - a, c - a)
    summed = np.zeros_like(positions)
    for i in range(3):
        np.add.at(np.moveaxis(summed, -2, 0), faces[:, i], np.moveaxis(face, -2, 0))
    length = np.linalg.norm(summed, axis=-1, keepdims=True)
    ok = length > 0
    out = np.divide(summed, length, out=np.zeros_like(summed), where=ok)
    default = np.broadcast_to(np.array([0.0, 0.0, 1.0]) if fallback is None else np.asarray(fallback, float),
                              out.shape)
    return np.where(ok, out, default)
