"""Skeleton shape space (paper Section 4): root position, bone lengths, bone directions.

A skeleton is a tree of n joints given by a parent array (one root, parent -1). Its point
in shape space lists the root position, then the n - 1 bone lengths and unit directions in
a fixed depth-first order, every bone pointing away from the root. Morphing interpolates the
root and the lengths linearly and the directions by SLERP; decoding adds the bones up the
tree. Theorem 2: every bone length at t is (1 - t) l0 + t l1, exactly.

Decoding is vectorised over many times at once and over all joints of one depth, so a frame
costs O(depth) numpy operations rather than O(n) Python steps.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from scipy.spatial.transform import Rotation

from . import kernels, twist, validation
from .alignment import RigidAlignment
from .rigid_parts import RigidParts, find_rigid_parts
from .sphere import DirectionSlerp, normalize, to_spherical

DEFAULT_DIRECTION = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class SkeletonTopology:
    """Derived, pose-independent structure of a parent array.

    Attributes
    ----------
    parents : (n,) int64, -1 at the root
    root : int
    bones : (n - 1,) int64, the child joint of each bone in depth-first (pre-)order
    """

    parents: np.ndarray
    root: int = field(init=False)
    bones: np.ndarray = field(init=False)

    def __post_init__(self):
        parents = self.parents
        n = parents.shape[0]
        root = int(np.flatnonzero(parents == -1)[0])
        children: list[list[int]] = [[] for _ in range(n)]
        for j in range(n):
            if parents[j] >= 0:
                children[parents[j]].append(j)
        order: list[int] = []
        stack = [root]
        while stack:
            j = stack.pop()
            order.append(j)
            stack.extend(reversed(children[j]))
        object.__setattr__(self, "root", root)
        object.__setattr__(self, "bones", np.asarray(order[1:], dtype=np.int64))

    @classmethod
    def from_parents(cls, parents) -> "SkeletonTopology":
        """Validate a parent array (one root, no cycle, indices in range) and derive the order."""
        return cls(validation.parents(parents))

    @property
    def n_joints(self) -> int:
        return int(self.parents.shape[0])

    @cached_property
    def levels(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """(bone indices, child joints) grouped by depth, shallowest first, for decoding."""
        depth = validation._depths(self.parents)
        child_depth = depth[self.bones]
        out = []
        for d in range(1, int(depth.max()) + 1 if self.bones.size else 1):
            idx = np.flatnonzero(child_depth == d)
            out.append((idx, self.bones[idx]))
        return out


@dataclass(frozen=True)
class SkeletonPoint:
    """A point of the skeleton shape space.

    Attributes
    ----------
    root : (3,) float64, root joint position
    lengths : (n - 1,) float64, bone lengths in depth-first order (`SkeletonTopology.bones`)
    directions : (n - 1, 3) float64, unit bone directions, pointing away from the root
    """

    root: np.ndarray
    lengths: np.ndarray
    directions: np.ndarray

    @property
    def spherical(self) -> np.ndarray:
        """(n - 1, 2) bone directions as the paper stores them: (polar v, azimuth u)."""
        return to_spherical(self.directions)


def encode_skeleton(topology: SkeletonTopology, pose: np.ndarray) -> SkeletonPoint:
    """Shape-space point of one (n, 3) pose. A zero-length bone gets the default direction +z."""
    bones = topology.bones
    offsets = pose[bones] - pose[topology.parents[bones]]
    directions, lengths = normalize(offsets)
    zero = lengths <= _zero_length(lengths)
    directions[zero] = DEFAULT_DIRECTION
    lengths = np.where(zero, 0.0, lengths)
    return SkeletonPoint(pose[topology.root].copy(), lengths, directions)


def decode_skeleton(topology: SkeletonTopology, root, lengths, directions) -> np.ndarray:
    """Joint positions (T, n, 3) from stacked roots (T, 3), lengths (T, n-1), directions (T, n-1, 3)."""
    offsets = lengths[..., None] * directions
    out = np.empty((root.shape[0], topology.n_joints, 3))
    out[:, topology.root] = root
    parents = topology.parents
    for bone_idx, joints in topology.levels:
        out[:, joints] = out[:, parents[joints]] + offsets[:, bone_idx]
    return out


def _zero_length(lengths: np.ndarray) -> float:
    """Lengths at or below this are zero-length bones (scale-relative, so units do not matter)."""
    scale = float(lengths.max()) if lengths.size else 0.0
    return 1e-12 * scale


@dataclass(frozen=True, eq=False)
class BonePaths:
    """How each bone's direction moves from pose 0 to the aligned pose 1: turned with its rigid part
    by the SLERP of the part's rotation (unit `axis` (b, 3) and `angle` (b,) radians, at t: t * angle),
    applied to the SLERP `rest` from its pose-0 direction to what the part's rotation leaves of its
    pose-1 direction (none for a rigid part, and none for a bone alone, whose part's rotation is its
    least rotation: the paper's SLERP)."""

    axis: np.ndarray
    angle: np.ndarray
    rest: DirectionSlerp

    @classmethod
    def build(cls, parts: RigidParts, d0: np.ndarray, d1: np.ndarray) -> "BonePaths":
        """The paths of unit directions d0 (b, 3) onto d1 (b, 3), pose 1 aligned, `parts` turned to match."""
        carriers = parts.carriers(d0, d1)
        axis, angle = normalize(carriers)
        left = np.ascontiguousarray(Rotation.from_rotvec(-carriers).apply(d1)) if d0.shape[0] else d1.copy()
        alone = parts.size[parts.part] == 1
        left[alone] = d0[alone]  # the least rotation carries a bone alone exactly: nothing is left
        return cls(axis, angle, DirectionSlerp(d0, normalize(left)[0]))

    def __call__(self, times: np.ndarray) -> np.ndarray:
        """Unit directions (T, b, 3) at `times`."""
        rest = self.rest(times)
        turn = Rotation.from_rotvec((times[:, None, None] * (self.angle[:, None] * self.axis)[None]).reshape(-1, 3))
        return turn.apply(rest.reshape(-1, 3)).reshape(rest.shape)


class SkeletonMorph:
    """Isometric morph of a skeleton between two poses; built once, evaluated at any times.

    Bone lengths are lerped (Theorem 2) and bone directions turn on the sphere; the bones that
    leave one joint and move rigidly between the poses (a pelvis, a hand: `shapespace.rigid_parts`)
    turn together by the SLERP of their rotation, so a rigid part stays rigid at every t. A bone
    alone follows the paper's SLERP.

    Parameters
    ----------
    parents : (n,) int, parent joint of each joint, -1 for the one root
    pose0, pose1 : (n, 3) float, joint positions
    align : bool
        Rigidly align pose1 onto pose0 before encoding (paper Section 3) by a rotation about the
        root, and map frames back along the interpolated rigid motion, so frame 0 is pose0 and
        frame 1 is pose1 as given. The root follows the straight line between its two positions
        either way (the rotation turns about it). The rotation is how the root turned: the root
        joint's own rotation when joint rotations are given; else the rotation of the rigid part
        nearest the root (a pelvis: `rigid_parts`); else, for a skeleton without one, the best
        fit of all joints (Kabsch). A best fit is not used when the rig says more: on a walk whose
        legs swap it turns the figure half a turn, and a fit of any other rotation composed with
        the pelvis's own SLERP would turn the pelvis off its halfway rotation at t = 1/2.
        `aligned_by` says which was used.
    rotations0, rotations1 : (n, 4) float, optional
        World joint orientations (unit quaternions, xyzw) in both poses. When given,
        `orientations` interpolates them with swing and twist (see `shapespace.twist`).

    Examples
    --------
    >>> m = SkeletonMorph([-1, 0], [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 2, 0]])
    >>> round(float(np.linalg.norm(m(0.5)[1] - m(0.5)[0])), 12)  # the bone length, lerped
    1.5
    """

    def __init__(self, parents, pose0, pose1, *, align: bool = True, rotations0=None, rotations1=None):
        self.topology = topo = SkeletonTopology.from_parents(parents)
        n = topo.n_joints
        self.pose0 = validation.points("pose0", pose0)
        if self.pose0.shape[0] != n:
            raise validation.InputShapeError(
                f"expected pose0 to have {n} joints (one per parent entry), got {self.pose0.shape[0]}", field="pose0"
            )
        self.pose1 = validation.points("pose1", pose1, n)
        if (rotations0 is None) != (rotations1 is None):
            raise validation.InputShapeError("give joint rotations for both poses or for neither",
                                             field="rotations1" if rotations1 is None else "rotations0")
        q0 = q1 = None
        if rotations0 is not None:
            q0 = twist.quaternions("rotations0", rotations0, n)
            q1 = twist.quaternions("rotations1", rotations1, n)
        self.point0 = encode_skeleton(topo, self.pose0)
        raw1 = encode_skeleton(topo, self.pose1)
        d0, d1 = self.point0.directions.copy(), raw1.directions.copy()
        zero0 = self.point0.lengths == 0.0
        zero1 = raw1.lengths == 0.0
        self.zero_length_bones = int((zero0 | zero1).sum())
        self._lengths1 = raw1.lengths
        self.parts = find_rigid_parts(topo.parents, topo.bones, d0, d1, self.point0.lengths, raw1.lengths)
        root = topo.root
        pivots = (self.pose0[root], self.pose1[root])
        if not align:
            self.aligned_by, rotation = "none", Rotation.identity()
        elif q0 is not None:
            self.aligned_by, rotation = "root_rotation", q0[root] * q1[root].inv()
        elif (part := self._root_part()) is not None:
            self.aligned_by, rotation = "root_part", Rotation.from_rotvec(self.parts.rotations[part]).inv()
        else:
            self.aligned_by, rotation = "best_fit", RigidAlignment.fit(self.pose0, self.pose1, pivots=pivots).rotation
        """how the alignment's rotation was chosen: none, root_rotation, root_part or best_fit (`align`)"""
        self.alignment = RigidAlignment(rotation, *(p.copy() for p in pivots))
        self.paths = self._bone_paths(self.alignment, d0, d1, zero0, zero1)
        self.point1 = SkeletonPoint(self.alignment.apply(self.pose1[root][None])[0], raw1.lengths,
                                    np.ascontiguousarray(self.alignment.rotation.apply(raw1.directions)) if n > 1
                                    else raw1.directions)
        """pose1's point, aligned"""
        self._twist = None
        if q0 is not None:
            self._twist = twist.TwistInterpolator(
                q0, self.alignment.rotation * q1, twist.joint_bones(topo.parents, topo.bones, self.parts),
                self.paths)

    def _root_part(self) -> int | None:
        """The rigid part that says how the root turned: of the parts whose bones fix a rotation, the one
        nearest the root (its anchor shallowest), the largest among those; None when no part is fixed."""
        parts = self.parts
        if not parts.fixed.any():
            return None
        depth = validation._depths(self.topology.parents)
        fixed = np.flatnonzero(parts.fixed)
        anchor_depth = np.full(parts.size.size, np.iinfo(np.int64).max)
        np.minimum.at(anchor_depth, parts.part, depth[parts.anchor])
        key = np.lexsort((-parts.size[fixed], anchor_depth[fixed]))
        return int(fixed[key[0]])

    def _bone_paths(self, alignment: RigidAlignment, d0, d1, zero0, zero1) -> BonePaths:
        """The bone paths with pose 1 turned by `alignment`; a bone of zero length in one pose keeps the
        other pose's direction."""
        d1 = np.ascontiguousarray(alignment.rotation.apply(d1)) if d1.shape[0] else d1.copy()
        a = d0.copy()
        a[zero0 & ~zero1] = d1[zero0 & ~zero1]
        d1[zero1 & ~zero0] = a[zero1 & ~zero0]
        return BonePaths.build(self.parts.turned(alignment.rotation), a, d1)

    def _decode(self, t: np.ndarray, alignment: RigidAlignment, paths: BonePaths) -> np.ndarray:
        """Joint positions (T, n, 3) at times t (T,) of the morph with this alignment and these paths."""
        topo, rest = self.topology, paths.rest
        mats, shift = alignment.motions(t)
        root1 = alignment.apply(self.pose1[topo.root][None])[0]
        return kernels.skeleton_frames(
            t, self.point0.root, root1, self.point0.lengths, self._lengths1, paths.axis, paths.angle, rest.a,
            rest.tangent, rest.theta, topo.bones, topo.parents[topo.bones], topo.root, mats, alignment.center0, shift,
        )

    @property
    def has_orientations(self) -> bool:
        """True when joint rotations were given, so `orientations` can be asked."""
        return self._twist is not None

    def orientations(self, times) -> np.ndarray:
        """World joint orientations at `times`: (T, n, 4) unit quaternions (xyzw), or (n, 4)
        for a scalar; sign-continuous along t. Needs rotations0 and rotations1."""
        if self._twist is None:
            raise validation.InputShapeError("this morph was built without joint rotations", field="rotations0")
        t, scalar = validation.times(times)
        out = self._twist(t, self.alignment.rotations(t))
        return out[0] if scalar else out

    @property
    def diagnostics(self) -> dict:
        """What was repaired or special-cased while encoding."""
        return {"joints": self.topology.n_joints, "zero_length_bones": self.zero_length_bones,
                "rigid_parts": int((self.parts.size > 1).sum()), "alignment": self.aligned_by}

    def lengths(self, times) -> np.ndarray:
        """Target bone lengths (T, n-1) at the given times, in `topology.bones` order."""
        t, _ = validation.times(times)
        return (1.0 - t)[:, None] * self.point0.lengths + t[:, None] * self.point1.lengths

    def __call__(self, times) -> np.ndarray:
        """Joint positions at `times`: (T, n, 3) for 1-D times, (n, 3) for a scalar."""
        t, scalar = validation.times(times)
        frames = self._decode(t, self.alignment, self.paths)
        return frames[0] if scalar else frames


def morph_skeleton(parents, pose0, pose1, times, *, align: bool = True) -> np.ndarray:
    """Joint positions (len(times), n, 3) of the shape-space morph between two poses.

    A one-call convenience around `SkeletonMorph`; build the object instead to evaluate
    the same pair at many times.
    """
    t, _ = validation.times(times)
    return SkeletonMorph(parents, pose0, pose1, align=align)(t)
