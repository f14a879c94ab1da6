"""Best rigid alignment of two corresponding point sets, and its interpolation in time.

The paper aligns pose1 onto pose0 before encoding (Section 3): the shape-space interpolation
depends on the relative placement. Users expect the frames at t = 0 and t = 1 to be the poses
as they gave them, so each decoded frame is mapped back by the rigid motion interpolated to t:
rotation by quaternion SLERP, translation linearly.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation, Slerp


@dataclass(frozen=True)
class RigidAlignment:
    """pose1 aligned = rotation.apply(pose1 - center1) + center0.

    Attributes
    ----------
    rotation : scipy Rotation, proper (no reflection)
    center0, center1 : (3,) float64 centroids of the two poses
    """

    rotation: Rotation
    center0: np.ndarray
    center1: np.ndarray

    @classmethod
    def identity(cls) -> "RigidAlignment":
        zero = np.zeros(3)
        return cls(Rotation.identity(), zero, zero)

    @classmethod
    def fit(cls, pose0: np.ndarray, pose1: np.ndarray, weights: np.ndarray | None = None) -> "RigidAlignment":
        """Least-squares rotation and translation taking (n, 3) pose1 onto pose0 (Kabsch)."""
        if weights is None:
            weights = np.ones(pose0.shape[0])
        w = weights / weights.sum()
        c0 = w @ pose0
        c1 = w @ pose1
        if pose0.shape[0] < 2:
            return cls(Rotation.identity(), c0, c1)
        with warnings.catch_warnings():
            # collinear or coincident points: any of the optimal rotations will do
            warnings.simplefilter("ignore", UserWarning)
            rot, _ = Rotation.align_vectors(pose0 - c0, pose1 - c1, weights=w)
        return cls(rot, c0, c1)

    def apply(self, pose1: np.ndarray) -> np.ndarray:
        """pose1 (n, 3) in the frame of pose0."""
        return self.rotation.apply(pose1 - self.center1) + self.center0

    def unalign(self, frames: np.ndarray, times: np.ndarray) -> np.ndarray:
        """Map frames (T, n, 3) decoded in pose0's frame back along the interpolated motion.

        At t the motion is x -> S_t (x - c0) + c0 + t (c1 - c0), S_t the SLERP from the
        identity to the inverse rotation: the identity at t = 0, the inverse of `apply` at 1.
        """
        mats = self.rotations(times).as_matrix()
        shift = self.center0[None, :] + times[:, None] * (self.center1 - self.center0)[None, :]
        return np.einsum("tij,tnj->tni", mats, frames - self.center0) + shift[:, None, :]

    def rotations(self, times: np.ndarray) -> Rotation:
        """The rotation part S_t of the motion at each time, as one stacked Rotation."""
        slerp = Slerp([0.0, 1.0], Rotation.concatenate([Rotation.identity(), self.rotation.inv()]))
        return slerp(times)
