"""Unit directions: normalisation, spherical angles and SLERP of many directions at once.

SLERP is written in the tangent form d(t) = cos(t*theta) a + sin(t*theta) w, with w the unit
tangent at a towards b, which stays finite for theta near 0 and near pi. For exactly
antipodal pairs the tangent is not defined by a and b; a fixed perpendicular of a is chosen
instead, so the result is deterministic, finite and continuous in t.
"""

from __future__ import annotations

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
