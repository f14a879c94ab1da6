"""Best rigid alignment of two corresponding point sets, and its interpolation in time.

The paper aligns pose1 onto pose0 before encoding (Section 3): the shape-space interpolation
depends on the relative placement. Users expect the frames at t = 0 and t = 1 to be the poses
as they gave them, so each decoded frame is mapped back by the rigid motion interpolated to t.
Two interpolations of that motion are offered, both with the rotation part the quaternion
SLERP S_t from the identity to the inverse alignment rotation:

- ``pivot`` (skeletons): a rotation about a pivot carried along the straight line between its
  two positions, x -> S_t (x - c0) + c0 + t (c1 - c0). With the root joints as the pivots the
  root follows the straight line between its two positions, as the paper's skeleton space
  lerps the root.
- ``screw`` (meshes): the screw motion g^t of the motion g that maps the aligned pose1 back
  onto pose1 (what dual-quaternion ScLERP computes): a rotation by t theta about g's screw
  axis plus t times g's slide along it. A rigid motion g is reproduced along exactly its own
  rotation: points on the axis of a pure rotation never move. The result does not depend on
  the centres, only on g.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from . import kernels

MOTIONS = ("pivot", "screw")
_COLLINEAR = 1e-12  # second singular value over the first below which the points are on one line


def kabsch(covariance: np.ndarray) -> Rotation:
    """The proper rotation R maximising trace(R^T B) for the cross-covariance B (3, 3) =
    sum_i w_i a_i b_i^T (`kernels.cross_covariance`): the least-squares rotation of the b_i onto
    the a_i (Kabsch), R = U diag(1, 1, det(U V^T)) V^T from B = U S V^T. What scipy's
    `Rotation.align_vectors` computes, without its (n, 3) passes (20 ms at 166,000 points, the
    covariance's pass 1 ms). Collinear points leave the turn about their line free: the shortest
    arc from the b line onto the a line is taken (no spin about it); coincident points give the
    identity."""
    u, s, vt = np.linalg.svd(covariance)
    if not s[0] > 0.0:
        return Rotation.identity()
    if s[1] <= _COLLINEAR * s[0]:
        return Rotation.align_vectors(u[:, 0], vt[0])[0]
    if np.linalg.det(u @ vt) < 0.0:
        u[:, 2] = -u[:, 2]
    return Rotation.from_matrix(u @ vt)


@dataclass(frozen=True)
class RigidAlignment:
    """pose1 aligned = rotation.apply(pose1 - center1) + center0.

    Attributes
    ----------
    rotation : scipy Rotation, proper (no reflection)
    center0, center1 : (3,) float64, the centres (centroids, or the pivots the fit was given)
    motion : 'pivot' or 'screw', how `unalign` interpolates the motion (module docstring)
    """

    rotation: Rotation
    center0: np.ndarray
    center1: np.ndarray
    motion: str = "pivot"

    def __post_init__(self):
        if self.motion not in MOTIONS:
            raise ValueError(f"motion must be one of {MOTIONS}, got {self.motion!r}")

    @classmethod
    def identity(cls, motion: str = "pivot") -> "RigidAlignment":
        zero = np.zeros(3)
        return cls(Rotation.identity(), zero, zero, motion)

    @classmethod
    def fit(cls, pose0: np.ndarray, pose1: np.ndarray, weights: np.ndarray | None = None, *,
            pivots: tuple[np.ndarray, np.ndarray] | None = None, motion: str = "pivot") -> "RigidAlignment":
        """Least-squares rotation taking (n, 3) pose1 onto pose0 (Kabsch).

        Without `pivots` the translation is free (the centres are the weighted centroids);
        with pivots = ((3,), (3,)) the rotation is the best one about them, pivot1 landing on
        pivot0.
        """
        if weights is None:
            weights = np.ones(pose0.shape[0])
        w = weights / weights.sum()
        if pivots is None:
            c0, c1 = w @ pose0, w @ pose1
        else:
            c0, c1 = (np.asarray(p, dtype=np.float64).copy() for p in pivots)
        if pose0.shape[0] < 2:
            return cls(Rotation.identity(), c0, c1, motion)
        return cls(kabsch(kernels.cross_covariance(np.ascontiguousarray(pose0, dtype=np.float64),
                                                    np.ascontiguousarray(pose1, dtype=np.float64),
                                                    np.ascontiguousarray(w, dtype=np.float64), c0, c1)),
                   c0, c1, motion)

    def apply(self, pose1: np.ndarray) -> np.ndarray:
        """pose1 (n, 3) in the frame of pose0."""
        return self.rotation.apply(pose1 - self.center1) + self.center0

    def unalign(self, frames: np.ndarray, times: np.ndarray) -> np.ndarray:
        """Map frames (T, n, 3) decoded in pose0's frame back along the interpolated motion:
        the identity at t = 0, the inverse of `apply` at t = 1."""
        return self.move(frames, *self.motions(times))

    def move(self, frames: np.ndarray, mats: np.ndarray, shift: np.ndarray) -> np.ndarray:
        """frames (T, n, 3) moved by the motions (mats (T, 3, 3), shift (T, 3)) of `motions`."""
        return kernels.rigid_move(np.ascontiguousarray(frames, dtype=np.float64), np.ascontiguousarray(mats),
                                  np.ascontiguousarray(self.center0, dtype=np.float64), np.ascontiguousarray(shift))

    def motions(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The motion at each of the (T,) times as (mats (T, 3, 3), shift (T, 3)):
        x -> mats[k] (x - center0) + shift[k]."""
        times = np.asarray(times, dtype=np.float64)
        mats = self.rotations(times).as_matrix()
        if self.motion == "pivot":
            return mats, self.center0[None, :] + times[:, None] * (self.center1 - self.center0)[None, :]
        # g(x) = Q x + d with Q the inverse rotation and d = c1 - Q c0; g^t(x) = Q_t x + b_t
        inv = self.rotation.inv()
        rotvec = inv.as_rotvec()
        theta = float(np.linalg.norm(rotvec))
        d = self.center1 - inv.apply(self.center0)
        axis = rotvec / theta if theta > 0.0 else np.zeros(3)
        along = (d @ axis) * axis
        across = d - along
        half = np.sin(0.5 * theta)
        # (I - Q_t) p for the axis point p (p perpendicular to the axis, (I - Q) p = across):
        # a_t across + b_t axis x across, in a form that stays finite as theta -> 0
        ratio = np.sin(0.5 * times * theta) / half if half > 1e-12 else times
        a_t = ratio * np.cos(0.5 * (1.0 - times) * theta)
        b_t = -ratio * np.sin(0.5 * (1.0 - times) * theta)
        b = (a_t[:, None] * across[None] + b_t[:, None] * np.cross(axis, across)[None]
             + times[:, None] * along[None])
        return mats, np.einsum("tij,j->ti", mats, self.center0) + b

    def rotations(self, times: np.ndarray) -> Rotation:
        """The rotation part S_t of the motion at each time, as one stacked Rotation."""
        slerp = Slerp([0.0, 1.0], Rotation.concatenate([Rotation.identity(), self.rotation.inv()]))
        return slerp(times)
