"""Kinematics of joint hierarchies: the one place for rotations, transforms and skinning.

Readers (glTF skins, BVH clips), writers (glTF joint animations) and the morphs share these
array functions, so a convention (quaternions xyzw as scipy's `Rotation`, world = parent *
local) is written once.
"""

from __future__ import annotations

import numpy as np


def continuous_quaternions(quats: np.ndarray, previous: np.ndarray | None = None) -> np.ndarray:
    """Unit quaternions (T, n, 4), xyzw, signs chosen so each lies within 90 degrees (in 4-D)
    of the same joint's quaternion one step before; `previous` (n, 4) is the step before the
    first (the last key of an earlier batch), None to keep the first step's signs.

    q and -q are the same rotation, but an interpolating player (glTF LINEAR, a slerp between
    keys) takes the long way round when consecutive keys have opposite signs.

    >>> q = np.array([[[0, 0, 0, 1.0]], [[0, 0, 0, -1.0]]])
    >>> continuous_quaternions(q)[:, 0, 3].tolist()
    [1.0, 1.0]
    """
    out = np.array(quats, dtype=np.float64)
    out /= np.linalg.norm(out, axis=-1, keepdims=True)
    before = None if previous is None else np.asarray(previous, dtype=np.float64)
    for k in range(out.shape[0]):
        if before is not None:
            flip = np.einsum("ij,ij->i", out[k], before) < 0.0
            out[k, flip] *= -1.0
        before = out[k]
    return out
