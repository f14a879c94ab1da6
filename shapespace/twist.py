"""Joint orientations through a skeleton morph: swing with the bone, twist about it.

A bone direction carries no roll, so SLERPing directions alone loses the twist of a forearm.
When both poses give world joint orientations (unit quaternions, xyzw, as glTF and BVH
carry), each joint's orientation at t is built from three rotations:

    Q(t) = S(t) * T(t) * W(t) * Q0

W(t) is the swing that carries the joint's bone from its t = 0 direction to its SLERPed
direction d(t) (the same great-circle rotation the positions follow); T(t) the twist about
d(t) by t * phi, phi the shortest-arc twist (hemisphere-checked, |phi| <= pi) that remains at
t = 1; S(t) any residual swing, interpolated from the identity, which is the identity for
rigs whose joint frames follow their bones. Q(0) = Q0 and Q(1) = Q1 exactly.

The bone of a joint is the one to its only child, else the one from its parent; a root with
several children (or none) has no bone, and its orientation is SLERPed.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from . import validation
from .kinematics import continuous_quaternions
from .sphere import DirectionSlerp, normalize


def joint_bones(parents: np.ndarray, bones: np.ndarray) -> np.ndarray:
    """(n,) index into `bones` of each joint's bone, -1 for a joint without one."""
    n = parents.shape[0]
    bone_of_child = np.full(n, -1, dtype=np.int64)
    bone_of_child[bones] = np.arange(bones.size)
    child_count = np.bincount(parents[parents >= 0], minlength=n)
    only_child = np.full(n, -1, dtype=np.int64)
    single = child_count[parents[bones]] == 1
    only_child[parents[bones][single]] = bones[single]
    out = np.where(only_child >= 0, bone_of_child[np.maximum(only_child, 0)], bone_of_child)
    return np.where((only_child >= 0) | (bone_of_child >= 0), out, -1)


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
    slerp : the morph's DirectionSlerp of bone directions
    """

    def __init__(self, q0: Rotation, q1: Rotation, bone: np.ndarray, slerp: DirectionSlerp):
        self.q0 = q0
        self.bone = bone
        has = bone >= 0
        b = np.maximum(bone, 0)
        a, tangent, theta = slerp.a[b], slerp.tangent[b], slerp.theta[b]
        axis, _ = normalize(np.cross(a, tangent))
        self.swing = np.where(has[:, None], axis * theta[:, None], 0.0)
        self.a, self.tangent, self.theta = a, tangent, np.where(has, theta, 0.0)
        d1 = np.cos(self.theta)[:, None] * a + np.sin(self.theta)[:, None] * tangent
        residual = q1 * (Rotation.from_rotvec(self.swing) * q0).inv()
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
        angle = t * self.theta[None]
        d = np.cos(angle)[..., None] * self.a[None] + np.sin(angle)[..., None] * self.tangent[None]
        swing = Rotation.from_rotvec((t[..., None] * self.swing[None]).reshape(-1, 3))
        twist = Rotation.from_rotvec(((t * self.phi[None])[..., None] * d).reshape(-1, 3))
        rest = Rotation.from_rotvec((t[..., None] * self.rest[None]).reshape(-1, 3))
        q0 = Rotation.concatenate([self.q0] * n_t) if n_t > 1 else self.q0
        q = rest * twist * swing * q0
        if frame_rotations is not None:
            q = Rotation.from_quat(np.repeat(frame_rotations.as_quat(), n, axis=0)) * q
        return continuous_quaternions(q.as_quat().reshape(n_t, n, 4))
