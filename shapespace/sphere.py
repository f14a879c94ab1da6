"""Unit directions: normalisation, spherical angles, least rotations (as rotation vectors, and
applied in closed form) and SLERP of many directions at once.

SLERP is written in the tangent form d(t) = cos(t*theta) a + sin(t*theta) w, with w the unit
tangent at a towards b, which stays finite for theta near 0 and near pi. For exactly
antipodal pairs the tangent is not defined by a and b; a fixed perpendicular of a is chosen
instead, so the result is deterministic, finite and continuous in t.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

_TINY = 1e-300


def normalize(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (unit vectors, norms) of (..., 3) `v`; zero vectors stay zero."""
    norm = np.linalg.norm(v, axis=-1)
    safe = np.where(norm > _TINY, norm, 1.0)
    return v / safe[..., None], norm


def perpendicular(a: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each unit (..., 3) `a`, chosen deterministically."""
    axis = np.zeros_like(a)
    k = np.argmin(np.abs(a), axis=-1)
    np.put_along_axis(axis, k[..., None], 1.0, axis=-1)
    p, _ = normalize(np.cross(a, axis))
    return p


def least_rotations(a: np.ndarray, b: np.ndarray, about: Callable[[np.ndarray], np.ndarray] = perpendicular,
                    half_turn: bool = True) -> np.ndarray:
    """Rotation vectors (k, 3) of the least rotations carrying unit directions a (k, 3) onto unit b (k, 3).

    The axis is a x b, the angle arctan2(|a x b|, a . b). Where the sine |a x b| is at most 1e-12 the
    axis is lost to rounding: a pair that agrees (or has a zero row) gets no rotation, an opposite pair
    turns about ``about(a)``, unit vectors (m, 3) perpendicular to the opposite rows of a, by exactly
    pi (`half_turn`) or by its angle (False: pi less at most 1e-12). The defaults are the skeleton
    morph's (`shapespace.rigid_parts`); the BVH output keeps its own (`shapespace.io.bvh_writer`),
    which its files were written with.

    >>> a, b = np.array([[1.0, 0, 0], [0, 0, 1.0]]), np.array([[0, 1.0, 0], [0, 0, -1.0]])
    >>> least_rotations(a, b).round(12).tolist()
    [[0.0, 0.0, 1.570796326795], [0.0, 3.14159265359, 0.0]]
    """
    cross = np.cross(a, b)
    sin = np.linalg.norm(cross, axis=1)
    cos = np.einsum("ij,ij->i", a, b)
    angle = np.arctan2(sin, cos)
    axis, _ = normalize(cross)
    opposite = (sin <= 1e-12) & (cos < 0.0)
    if opposite.any():
        axis[opposite] = about(a[opposite])
    return axis * np.where(sin <= 1e-12, np.where(cos < 0.0, np.pi if half_turn else angle, 0.0), angle)[:, None]


def turn(vectors: np.ndarray, start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """`vectors` (..., 3) turned by the least rotation taking unit `start` (..., 3) to unit `end` (..., 3);
    unchanged where either is zero, `end` itself (as long as the vector) where they are opposite
    (cosine at most -1 + 1e-9).

    The rotation is applied in closed form, Rodrigues' formula in k = start x end and c = start . end
    with no angle or axis: v c + k x v + k (k . v) / (1 + c). It has no threshold and stays exact as
    the turn goes to zero, so the change of a normal by a tiny turn keeps its digits (the glTF round
    trip's NORMAL and TANGENT deltas), which `least_rotations`, whose axis is lost below a sine of
    1e-12, cannot give.

    >>> turn(np.array([[1.0, 0, 0]]), np.array([[0, 0, 1.0]]), np.array([[0, 1.0, 0]])).round(12).tolist()
    [[1.0, 0.0, 0.0]]
    """
    axis = np.cross(start, end)
    cosine = np.einsum("...i,...i->...", start, end)[..., None]
    opposite = cosine <= -1.0 + 1e-9
    safe = np.where(opposite, 1.0, 1.0 + cosine)
    turned = (vectors * cosine + np.cross(axis, vectors)
              + axis * np.einsum("...i,...i->...", axis, vectors)[..., None] / safe)
    missing = (np.linalg.norm(start, axis=-1) == 0) | (np.linalg.norm(end, axis=-1) == 0)
    turned = np.where(missing[..., None], vectors, turned)
    return np.where(opposite & ~missing[..., None], end * np.linalg.norm(vectors, axis=-1, keepdims=True), turned)


def to_spherical(d: np.ndarray) -> np.ndarray:
    """Spherical angles (..., 2) = (polar v, azimuth u) of unit (..., 3) directions.

    The paper's convention: d = [sin v cos u, sin v sin u, cos v].
    """
    v = np.arccos(np.clip(d[..., 2], -1.0, 1.0))
    u = np.arctan2(d[..., 1], d[..., 0])
    return np.stack([v, u], axis=-1)


def from_spherical(angles: np.ndarray) -> np.ndarray:
    """Unit directions (..., 3) from (..., 2) spherical angles (polar v, azimuth u)."""
    v, u = angles[..., 0], angles[..., 1]
    return np.stack([np.sin(v) * np.cos(u), np.sin(v) * np.sin(u), np.cos(v)], axis=-1)


class DirectionSlerp:
    """SLERP between two stacks of unit directions, precomputed once for many times.

    Parameters
    ----------
    a, b : (k, 3) float64
        Unit directions at t = 0 and t = 1.

    Calling the object with times (T,) returns (T, k, 3) unit directions; a is returned
    exactly at t = 0 and b (to rounding) at t = 1.
    """

    def __init__(self, a: np.ndarray, b: np.ndarray):
        self.a = a
        cross_norm = np.linalg.norm(np.cross(a, b), axis=-1)
        dot = np.einsum("ij,ij->i", a, b)
        self.theta = np.arctan2(cross_norm, dot)
        tangent, tnorm = normalize(b - dot[:, None] * a)
        antipodal = (tnorm <= 1e-12) & (dot < 0.0)
        if antipodal.any():
            tangent[antipodal] = perpendicular(a[antipodal])
        self.tangent = tangent

    def __call__(self, times: np.ndarray) -> np.ndarray:
        angle = times[:, None] * self.theta[None, :]
        out = np.cos(angle)[..., None] * self.a[None] + np.sin(angle)[..., None] * self.tangent[None]
        return out
