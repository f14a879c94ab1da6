"""Rigid parts of a skeleton between two poses: the bones leaving one joint that move as one.

A joint with several children (a pelvis, a chest, a hand) is one rigid part in every rig: its
outgoing bones keep their angles, whatever the pose. SLERPing each bone direction on its own
great circle bends such a part in between (the hips of a walk close in), so the skeleton morph
turns a part's bones together by the part's rotation and SLERPs only what is left of each bone
(`SkeletonMorph`). A part is found from the two poses alone, so a JSON skeleton gets it as a
BVH does:

- Bones are grouped by their anchor, the joint they leave, found through bones that have zero
  length in both poses (CMU's ``LHipJoint`` sits on the hips, its thigh leaves the hips).
- Within an anchor, longest bone first, a bone joins the first part that carries it from pose 0
  to pose 1 within `TOLERANCE`, else it starts a part of its own. A part's rotation is fixed
  once two of its bones are `WELL_FIXED` apart; until then (two arms leaving a chest are nearly
  opposite) it is the rotation that carries the first bone and turns the bone farthest off its
  line (the part's widest or the new one) into place, which must carry the first, the widest
  and the new bone; while they are all on one line, the new bone must keep its angle to the first.
- A part whose bones are not all on one line has the least-squares rotation of its bones
  (Kabsch, weighted by length), exact for a rigid part; a part on one line, a single
  bone among them, has the least rotation of its first bone, so a joint with one child keeps the
  paper's SLERP.

A joint compares each bone with at most `MAX_PARTS` parts (a hostile star of 10,000 bones costs
a bounded loop, and no rig has so many rigid parts at one joint): the bones after that stay
parts of their own, which is the paper's per-bone SLERP.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from . import kernels
from .sphere import least_rotations

TOLERANCE = 1e-4
"""largest distance (radians, on unit directions) between a part's rotation of a bone and the bone in pose 1:
well above float32 keys' rounding (1e-6 on CesiumMan's pelvis), well below a visible bend"""
COLLINEAR = 1e-3
"""sine of the angle below which two bone directions are on one line (they do not fix a rotation)"""
WELL_FIXED = 0.2
"""sine of the angle from which a part's first bone and another fix its rotation well (float32 keys' noise
grows by 1 / sine about their line: the arms of CesiumMan's chest, 0.0016 apart from opposite, fix nothing)"""
MAX_PARTS = 32
"""parts one joint's bones are compared with"""


@dataclass(frozen=True, eq=False)
class RigidParts:
    """The rigid parts of a skeleton between two poses.

    Attributes
    ----------
    part : (b,) int64, the part of each bone (`SkeletonTopology.bones` order)
    anchor : (b,) int64, the joint each bone leaves through zero-length bones
    rotations : (p, 3) float64, each part's rotation pose 0 -> pose 1 as a rotation vector
    fixed : (p,) bool, the part has two bones off one line, so its bones fix its rotation
    size : (p,) int64, bones in each part
    """

    part: np.ndarray
    anchor: np.ndarray
    rotations: np.ndarray
    fixed: np.ndarray
    size: np.ndarray

    def carriers(self, d0: np.ndarray, d1: np.ndarray) -> np.ndarray:
        """Rotation vectors (b, 3) that turn each bone with its part from unit directions d0 (b, 3)
        towards d1 (b, 3): a fixed part's rotation; else the least rotation of the part's first bone
        (`shapespace.sphere.least_rotations`)."""
        _, first = np.unique(self.part, return_index=True)  # the lowest bone index of each part
        arcs = least_rotations(d0[first], d1[first])
        per_part = np.where(self.fixed[:, None], self.rotations, arcs)
        return per_part[self.part]

    def turned(self, alignment: Rotation) -> "RigidParts":
        """The same parts with pose 1 turned by `alignment` (a part's rotation becomes alignment * rotation)."""
        rotations = self.rotations
        if self.fixed.any():
            rotations = rotations.copy()
            rotations[self.fixed] = (alignment * Rotation.from_rotvec(rotations[self.fixed])).as_rotvec()
        return RigidParts(self.part, self.anchor, rotations, self.fixed, self.size)


def anchors(parents: np.ndarray, bones: np.ndarray, zero: np.ndarray) -> np.ndarray:
    """(b,) the joint each bone leaves: its parent, or, through bones of zero length (`zero` (b,) bool,
    in both poses), the first ancestor they start from."""
    anchor_of = np.arange(parents.shape[0])  # where a joint sits: itself, or where its zero-length bone starts
    for i, j in enumerate(bones.tolist()):  # depth-first order: a parent is settled before its children
        if zero[i]:
            anchor_of[j] = anchor_of[parents[j]]
    return anchor_of[parents[bones]]


def find_rigid_parts(parents: np.ndarray, bones: np.ndarray, d0: np.ndarray, d1: np.ndarray,
                     lengths0: np.ndarray, lengths1: np.ndarray) -> RigidParts:
    """The rigid parts (module docstring) of bones (b,) with unit directions d0, d1 (b, 3) and
    lengths (b,) in the two poses; a bone of zero length in either pose is a part of its own.
    One compiled pass (`kernels.rigid_groups`: each check is a 3 x 3 rotation, a joint costs
    O(bones x MAX_PARTS)), then the parts' rotations in one batched fit (`proper_fits`)."""
    zero0, zero1 = lengths0 == 0.0, lengths1 == 0.0
    anchor = anchors(parents, bones, zero0 & zero1)
    weight = 0.5 * (lengths0 + lengths1)
    grouped = np.flatnonzero(~zero0 & ~zero1)
    grouped = grouped[np.lexsort((-weight[grouped], anchor[grouped]))]  # by anchor, longest first
    starts = np.flatnonzero(np.r_[True, np.diff(anchor[grouped]) != 0, True]) if grouped.size else np.zeros(1, np.int64)
    first, fixed_bone, covariances = kernels.rigid_groups(
        grouped, starts, np.ascontiguousarray(d0, dtype=np.float64), np.ascontiguousarray(d1, dtype=np.float64),
        weight, TOLERANCE, COLLINEAR, WELL_FIXED, MAX_PARTS)
    labels, part = np.unique(first, return_inverse=True)
    fixed = fixed_bone[labels]
    rotations = np.zeros((labels.size, 3))
    if fixed.any():
        rotations[fixed] = Rotation.from_matrix(proper_fits(covariances[labels[fixed]])).as_rotvec()
    return RigidParts(part.astype(np.int64), anchor, rotations, fixed, np.bincount(part, minlength=labels.size))


def proper_fits(covariances: np.ndarray) -> np.ndarray:
    """The proper rotations (p, 3, 3) maximising trace(R^T B) for cross-covariances B (p, 3, 3) =
    sum w d1 d0^T (Kabsch, batched: R = U diag(1, 1, det(U V^T)) V^T from B = U S V^T); each B
    here has two directions off one line, so its rotation is unique."""
    u, _, vt = np.linalg.svd(covariances)
    u[np.linalg.det(u @ vt) < 0.0, :, 2] *= -1.0
    return u @ vt
