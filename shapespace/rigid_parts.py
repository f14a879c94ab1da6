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
  opposite) it is fitted to the first bone, the one farthest off its line and the new one.
- A part whose bones are not all on one line has the least-squares rotation of its bones
  (`alignment.kabsch`, weighted by length), exact for a rigid part; a part on one line, a single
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

from .alignment import kabsch
from .sphere import normalize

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
        towards d1 (b, 3): a fixed part's rotation; else the least rotation of the part's first bone."""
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


def least_rotations(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotation vectors (k, 3) of the least rotations carrying unit directions a (k, 3) onto b (k, 3);
    opposite directions turn about a fixed perpendicular of a (`sphere.perpendicular`), equal ones not at all."""
    from .sphere import perpendicular

    cross = np.cross(a, b)
    sin = np.linalg.norm(cross, axis=1)
    cos = np.einsum("ij,ij->i", a, b)
    angle = np.arctan2(sin, cos)
    axis, _ = normalize(cross)
    opposite = (sin <= 1e-12) & (cos < 0.0)
    if opposite.any():
        axis[opposite] = perpendicular(a[opposite])
    return axis * np.where(sin <= 1e-12, np.where(cos < 0.0, np.pi, 0.0), angle)[:, None]


def anchors(parents: np.ndarray, bones: np.ndarray, zero: np.ndarray) -> np.ndarray:
    """(b,) the joint each bone leaves: its parent, or, through bones of zero length (`zero` (b,) bool,
    in both poses), the first ancestor they start from."""
    n = parents.shape[0]
    bone_of = np.full(n, -1, dtype=np.int64)
    bone_of[bones] = np.arange(bones.size)
    anchor_of = np.arange(n)  # where a joint sits: itself, or where its zero-length bone starts
    for i, j in enumerate(bones.tolist()):  # depth-first order: a parent is settled before its children
        if zero[i]:
            anchor_of[j] = anchor_of[parents[j]]
    return anchor_of[parents[bones]]


def find_rigid_parts(parents: np.ndarray, bones: np.ndarray, d0: np.ndarray, d1: np.ndarray,
                     lengths0: np.ndarray, lengths1: np.ndarray) -> RigidParts:
    """The rigid parts (module docstring) of bones (b,) with unit directions d0, d1 (b, 3) and
    lengths (b,) in the two poses; a bone of zero length in either pose is a part of its own."""
    b = bones.size
    zero0, zero1 = lengths0 == 0.0, lengths1 == 0.0
    anchor = anchors(parents, bones, zero0 & zero1)
    part = np.arange(b, dtype=np.int64)
    counts = np.bincount(anchor, minlength=parents.shape[0])
    weight = 0.5 * (lengths0 + lengths1)
    rotations: dict[int, np.ndarray] = {}
    for joint in np.flatnonzero(counts > 1).tolist():
        members = np.flatnonzero((anchor == joint) & ~zero0 & ~zero1)
        if members.size < 2:
            continue
        members = members[np.argsort(-weight[members], kind="stable")]
        for label, group in _group(members, d0, d1):
            part[group] = label
            if label in rotations or len(group) < 2:
                continue
            pairs = d0[group], d1[group]
            if _off_line(pairs[0]):
                w = weight[group] / weight[group].sum()
                rotations[label] = kabsch(np.einsum("k,ki,kj->ij", w, pairs[1], pairs[0])).as_rotvec()
    labels, part = np.unique(part, return_inverse=True)
    fixed = np.array([int(label) in rotations for label in labels], dtype=bool)
    out = np.zeros((labels.size, 3))
    for k, label in enumerate(labels.tolist()):
        if label in rotations:
            out[k] = rotations[label]
    return RigidParts(part.astype(np.int64), anchor, out, fixed, np.bincount(part, minlength=labels.size))


def _off_line(directions: np.ndarray) -> bool:
    """True when the unit directions (k, 3) are not all on the line of the first."""
    return bool((np.linalg.norm(np.cross(directions[0], directions), axis=1) > COLLINEAR).any())


def _group(members: np.ndarray, d0: np.ndarray, d1: np.ndarray) -> list[tuple[int, list[int]]]:
    """Greedy parts of one joint's bones `members` (longest first): (label, bones) per part, the label
    a bone of the part. Each check costs one 3 x 3 fit, so a joint costs O(bones x MAX_PARTS)."""
    parts: list[_Part] = []
    for i in members.tolist():
        for part in parts[:MAX_PARTS]:
            if part.takes(i, d0, d1):
                break
        else:
            parts.append(_Part([i]))
    return [(p.bones[0], p.bones) for p in parts]


@dataclass(eq=False)
class _Part:
    """A part being grown: its bones, the one farthest off the first's line (`wide`, with the sine of
    its angle to it) and, once that sine reaches `WELL_FIXED`, the rotation the two fix."""

    bones: list[int]
    wide: int | None = None
    sine: float = 0.0
    matrix: np.ndarray | None = None

    def takes(self, i: int, d0: np.ndarray, d1: np.ndarray) -> bool:
        """Add bone i if the part's rotation carries it within `TOLERANCE`: the fixed rotation; else,
        while the part is near one line (its rotation about the line ill-fixed), the rotation fitted
        to the first bone, the widest and i, which must carry all three; with nothing off the
        line yet and i on it, i must keep its angle to the first bone."""
        if self.matrix is not None:
            if np.linalg.norm(self.matrix @ d0[i] - d1[i]) > TOLERANCE:
                return False
            self.bones.append(i)
            return True
        first = self.bones[0]
        sine = float(np.linalg.norm(np.cross(d0[first], d0[i])))
        basis = [first] + ([self.wide] if self.wide is not None else []) + [i]
        if len(basis) == 2 and sine <= COLLINEAR:
            if abs(float(d0[first] @ d0[i]) - float(d1[first] @ d1[i])) > TOLERANCE:
                return False
        else:
            b = np.asarray(basis)
            r = kabsch(d1[b].T @ d0[b]).as_matrix()
            if (np.linalg.norm(d0[b] @ r.T - d1[b], axis=1) > TOLERANCE).any():
                return False
            if max(self.sine, sine) >= WELL_FIXED:
                self.matrix = r
        self.bones.append(i)
        if sine > self.sine:
            self.wide, self.sine = i, sine
        return True

