"""Joint orientations through a skeleton morph: swing with the bone, twist about it.

A bone direction carries no roll, so SLERPing directions alone loses the twist of a forearm.
When both poses give world joint orientations (unit quaternions, xyzw, as glTF and BVH
carry), each joint's orientation at t is built from three rotations:

    Q(t) = S(t) * T(t) * W(t) * Q0

W(t) is the rotation the joint's bone turns with in the positions (`skeleton.BonePaths`): the
SLERP of its rigid part's rotation, which for a bone alone is the great-circle rotation of its
direction; d(t) the bone's direction turned by it; T(t) the twist about d(t) by t * phi, phi
the shortest-arc twist (hemisphere-checked, |phi| <= pi) that remains at t = 1; S(t) any
residual swing, interpolated from the identity, which is the identity for rigs whose joint
frames follow their bones. Q(0) = Q0 and Q(1) = Q1 exactly. A joint whose outgoing bones are a
rigid part (a pelvis) so turns with them, and its twist and residual vanish for a rigid rig.

The bone of a joint is the first of the largest rigid part leaving it, else the one to its only
child, else the one from its parent; a root with none has no bone, and its orientation is
SLERPed.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from . import validation
from .kinematics import continuous_quaternions
from .rigid_parts import RigidParts


def joint_bones(parents: np.ndarray, bones: np.ndarray, parts: RigidParts) -> np.ndarray:
    """(n,) index into `bones` of the bone each joint turns with, -1 for a joint without one: the first
    bone of the largest rigid part that leaves the joint and fixes a rotation (`rigid_parts`), else the
    bone to its only child, else the bone from its parent."""
    n = parents.shape[0]
    bone_of_child = np.full(n, -1, dtype=np.int64)
    bone_of_child[bones] = np.arange(bones.size)
    child_count = np.bincount(parents[parents >= 0], minlength=n)
    only_child = np.full(n, -1, dtype=np.int64)
    single = child_count[parents[bones]] == 1
    only_child[parents[bones][single]] = bones[single]
    out = np.where(only_child >= 0, bone_of_child[np.maximum(only_child, 0)], bone_of_child)
    out = np.where((only_child >= 0) | (bone_of_child >= 0), out, -1)
    fixed = np.flatnonzero(parts.fixed[parts.part])  # bones in parts that fix a rotation
    if fixed.size:  # per anchor, the largest part's first bone
        order = fixed[np.lexsort((fixed, -parts.size[parts.part[fixed]]))]
        anchor = parts.anchor[order]
        _, first = np.unique(anchor, return_index=True)
        out[anchor[first]] = order[first]
    return out


def quaternions(name: str, value, n: int) -> Rotation:
    """Validate (n, 4) xyzw unit-ish quaternions and return them as one stacked Rotation."""
    arr = np.asarray(value, dtype=np.float64) if not isinstance(value, Rotation) else value.as_quat()
    if arr.shape != (n, 4):
        raise validation.InputShapeError(f"expected {name} to have shape ({n}, 4) (xyzw quaternions), got {arr.shape}",
                                         field=name)
    bad = ~np.isfinite(arr).all(axis=1) | (np.linalg.norm(arr, axis=1) < 1e-6)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise validation.NonFiniteError(f"{name}[{i}] is not a finite non-zero quaternion: {arr[i].tolist()}",
                                        field=name, index=i)
    return Rotation.from_quat(arr)


class TwistInterpolator:
    """Orientations (T, n, 4) of all joints at many times, precomputed from the two poses.

    Parameters
    ----------
    q0, q1 : stacked Rotation (n,), world orientations, q1 already in pose0's frame
    bone : (n,) bone index per joint (`joint_bones`), -1 for none
    paths : the morph's `BonePaths`: a joint swings by the rotation its bone turns with
    """

    def __init__(self, q0: Rotation, q1: Rotation, bone: np.ndarray, paths):
        self.q0 = q0
        self.bone = bone
        has = bone >= 0
        b = np.maximum(bone, 0)
        self.swing = np.where(has[:, None], paths.axis[b] * paths.angle[b][:, None], 0.0)
        self.a = paths.rest.a[b]
        swing = Rotation.from_rotvec(self.swing)
        d1 = swing.apply(self.a)
        residual = q1 * (swing * q0).inv()
        r = residual.as_quat()
        r = np.where(r[:, 3:] < 0, -r, r)
        phi = 2.0 * np.arctan2(np.einsum("ij,ij->i", r[:, :3], d1), r[:, 3])
        self.phi = np.where(has, phi, 0.0)
        twist = Rotation.from_rotvec(self.phi[:, None] * d1)
        self.rest = np.where(has[:, None], (residual * twist.inv()).as_rotvec(), (q1 * q0.inv()).as_rotvec())

    def __call__(self, times: np.ndarray, frame_rotations: Rotation | None = None) -> np.ndarray:
        """Unit quaternions (T, n, 4), xyzw, sign-continuous along t; `frame_rotations` (T,)
        maps each frame back out of pose0's frame (the interpolated alignment)."""
        n_t, n = times.size, self.bone.size
        t = times[:, None]
        swing = Rotation.from_rotvec((t[..., None] * self.swing[None]).reshape(-1, 3))
        d = swing.apply(np.tile(self.a, (n_t, 1)))
        twist = Rotation.from_rotvec((t * self.phi[None]).reshape(-1)[:, None] * d)
        rest = Rotation.from_rotvec((t[..., None] * self.rest[None]).reshape(-1, 3))
        q0 = Rotation.concatenate([self.q0] * n_t) if n_t > 1 else self.q0
        q = rest * twist * swing * q0
        if frame_rotations is not None:
            q = Rotation.from_quat(np.repeat(frame_rotations.as_quat(), n, axis=0)) * q
        return continuous_quaternions(q.as_quat().reshape(n_t, n, 4))
