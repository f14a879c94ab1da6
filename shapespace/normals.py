"""Smooth vertex normals of triangle meshes, for writers that carry shading with the positions.

>>> vertex_normals(np.array([[0, 1, 2]]), np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]])).tolist()
[[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
"""

from __future__ import annotations

import numpy as np

__all__ = ["vertex_normals"]


def vertex_normals(faces: np.ndarray, positions: np.ndarray, fallback: np.ndarray | None = None, *,
                   face_order: bool = False) -> np.ndarray:
    """Area-weighted smooth unit normals (..., n, 3) of `positions` (..., n, 3): the sum of the
    (twice-area, winding-oriented) normals of each vertex's faces (m, 3), normalised.

    A vertex whose faces have no area (or that no face uses) has no normal: it gets `fallback`,
    anything that broadcasts to (..., n, 3), else +Z, so every normal is a unit vector as glTF's
    NORMAL must be (the glTF writer gives a frame the pose-0 normals there). The glTF round trip
    gives zeros (3,) instead, so that such a vertex keeps its authored normal (`sphere.turn`).

    `face_order` sums each vertex's face normals in the order of the faces rather than corner by
    corner (first the faces where the vertex is the first corner, then the second, then the third).
    The normals are the same to rounding; the last bits differ, and each writer keeps the order its
    output was written with: by corner the OBJ and glTF writers, by face the glTF round trip (its
    NORMAL and TANGENT deltas, where a small turn's change keeps those bits).
    """
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    positions = np.asarray(positions, dtype=np.float64)
    n, poses = positions.shape[-2], int(np.prod(positions.shape[:-2], dtype=np.int64))
    a, b, c = (positions[..., faces[:, i], :] for i in range(3))
    face = np.cross(b - a, c - a).reshape(poses, len(faces), 3)
    # each corner's face normal, in the order they are summed (bincount adds in its input's order)
    corners = (faces if face_order else faces.T).reshape(-1)
    terms = np.repeat(face, 3, axis=1) if face_order else np.tile(face, (1, 3, 1))
    summed = np.empty((poses, n, 3))
    for pose, out in zip(terms, summed):
        for i in range(3):
            out[:, i] = np.bincount(corners, pose[:, i], minlength=n)
    summed = summed.reshape(positions.shape)
    length = np.linalg.norm(summed, axis=-1, keepdims=True)
    ok = length > 0
    out = np.divide(summed, length, out=np.zeros_like(summed), where=ok)
    default = np.broadcast_to(np.array([0.0, 0.0, 1.0]) if fallback is None else np.asarray(fallback, float),
                              out.shape)
    return np.where(ok, out, default)
