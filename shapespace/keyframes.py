"""Skeleton morphs through more than two keyframes, piecewise in shape space.

Keyframe poses P_0..P_k at strictly increasing key times. Piecewise ('linear'): between two
consecutive keys, the two-pose `SkeletonMorph` (so every segment keeps Theorem 2 and each
key is reproduced exactly). Smooth ('smooth'): a C1 path through the same shape-space
points, a Catmull-Rom spline in the shape space's own terms, so velocities agree at the keys.
Roots, lengths and the rigid motion follow the Barry-Goldman pyramid with each linear
interpolation replaced by the space's own (roots and lengths linearly, rotations by SLERP).
Bone directions follow a spherical Bezier curve per segment instead: de Casteljau's SLERPs
between the two keys and two control points set from the Catmull-Rom tangents in each key's
tangent plane. The pyramid's SLERPs extrapolate, and two of its intermediate directions can
pass through antipodes, where the great circle between them flips (a pop in 1 of about 150
random keyframe sets); the Bezier's SLERPs stay between nearby points. Lengths follow the cubic
through the key lengths (clamped at zero) rather than a straight line.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from . import validation
from .alignment import RigidAlignment
from .errors import InputShapeError
from .kinematics import continuous_quaternions
from .skeleton import SkeletonMorph, SkeletonTopology, decode_skeleton, encode_skeleton
from .sphere import normalize, perpendicular


def _great_circle(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(angle (...,), unit tangent (..., 3) at a toward b) of unit (..., 3) directions a -> b;
    antipodal pairs turn about a fixed perpendicular, so neither is ever NaN."""
    dot = np.sum(a * b, axis=-1)
    theta = np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), dot)
    tangent, tn = normalize(b - dot[..., None] * a)
    anti = (tn <= 1e-12) & (dot < 0)
    if anti.any():
        tangent[anti] = perpendicular(a[anti])
    return theta, tangent


def slerp_directions(a: np.ndarray, b: np.ndarray, u: np.ndarray) -> np.ndarray:
    """SLERP of unit (..., 3) directions a -> b at parameters u (...,), extrapolating outside
    [0, 1] (`_great_circle`)."""
    theta, tangent = _great_circle(a, b)
    ang = u[..., None] * theta[..., None]
    return np.cos(ang) * a + np.sin(ang) * tangent


def log_directions(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The tangent vectors (..., 3) at unit directions a that point along the great circle to
    unit directions b, as long as the angle between them (`_great_circle`)."""
    theta, tangent = _great_circle(a, b)
    return theta[..., None] * tangent


def exp_directions(a: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Unit directions (..., 3) reached from unit directions a along tangent vectors v."""
    unit, angle = normalize(v)
    return np.cos(angle)[..., None] * a + np.sin(angle)[..., None] * unit


def slerp_rotations(a: Rotation, b: Rotation, u: np.ndarray) -> Rotation:
    """Shortest-arc SLERP of stacked rotations a -> b at parameters u (same length)."""
    return Rotation.from_rotvec((b * a.inv()).as_rotvec() * u[:, None]) * a


class KeyframeMorph:
    """A skeleton morph through keyframes.

    Parameters
    ----------
    parents : (n,) int
    poses : (k + 1, n, 3) float, keyframe joint positions, k >= 1
    key_times : (k + 1,) float, strictly increasing, default evenly spaced on [0, 1]
    smooth : bool, a C1 path instead of piecewise geodesics
    align : bool, align each keyframe onto the previous one and map frames back
    rotations : (k + 1, n, 4) optional world joint orientations (piecewise mode only)
    """

    def __init__(self, parents, poses, key_times=None, *, smooth: bool = False, align: bool = True, rotations=None):
        self.topology = SkeletonTopology.from_parents(parents)
        n = self.topology.n_joints
        arr = np.asarray(poses, dtype=np.float64) if not isinstance(poses, np.ndarray) else poses.astype(np.float64)
        if arr.ndim != 3 or arr.shape[0] < 2:
            raise InputShapeError(f"expected poses to have shape (keys >= 2, {n}, 3), got {arr.shape}", field="poses")
        self.poses = np.stack([validation.points(f"poses[{i}]", p, n) for i, p in enumerate(arr)])
        k = self.poses.shape[0]
        if key_times is None:
            key_times = np.linspace(0.0, 1.0, k)
        kt = np.asarray(key_times, dtype=np.float64)
        if kt.shape != (k,) or not np.isfinite(kt).all():
            raise InputShapeError(f"expected key_times to be {k} finite numbers, got {kt.shape}", field="key_times")
        steps = np.flatnonzero(np.diff(kt) <= 0)
        if steps.size:
            i = int(steps[0]) + 1
            raise InputShapeError(f"key_times must increase strictly: key_times[{i}] = {kt[i]} <= {kt[i - 1]}",
                                  field="key_times", index=i)
        self.key_times = kt
        self.smooth = bool(smooth)
        if self.smooth and rotations is not None:
            raise InputShapeError("joint rotations are interpolated piecewise only; use smooth=False",
                                  field="rotations")
        rots = None if rotations is None else np.asarray(rotations, dtype=np.float64)
        if rots is not None and rots.shape != (k, n, 4):
            raise InputShapeError(f"expected rotations to have shape ({k}, {n}, 4), got {rots.shape}",
                                  field="rotations")
        self.segments = [SkeletonMorph(parents, self.poses[i], self.poses[i + 1], align=align,
                                       rotations0=None if rots is None else rots[i],
                                       rotations1=None if rots is None else rots[i + 1])
                         for i in range(k - 1)]
        if self.smooth:
            self._states = self._key_states(align)

    def _key_states(self, align: bool) -> list[tuple]:
        """Per key: (root, lengths, directions, motion rotation, motion shift) in one frame.

        Key i is aligned onto aligned key i - 1, and its motion maps the aligned pose back
        to the caller's: pose_i = R_i (aligned_i - c) + c + shift_i, c key 0's centroid."""
        topo = self.topology
        center = self.poses[0].mean(axis=0)
        states = []
        previous = self.poses[0]
        for i, pose in enumerate(self.poses):
            a = RigidAlignment.fit(previous, pose) if (align and i) else RigidAlignment(Rotation.identity(),
                                                                                        center, center)
            aligned = a.apply(pose) if align else pose
            p = encode_skeleton(topo, aligned)
            states.append((p.root, p.lengths, p.directions, a.rotation.inv(), a.center1 - center))
            previous = aligned
        for i in range(len(states)):
            zero = states[i][1] == 0.0
            if zero.any():
                near = [j for j in (i - 1, i + 1) if 0 <= j < len(states)]
                for j in near:
                    states[i][2][zero & (states[j][1] > 0)] = states[j][2][zero & (states[j][1] > 0)]
        self._center = center
        return states

    def __call__(self, times) -> np.ndarray:
        """Joint positions (T, n, 3) at times within [key_times[0], key_times[-1]]."""
        t = self._times(times)
        if not self.smooth:
            seg = self._segment(t)
            out = np.empty((t.size, self.topology.n_joints, 3))
            for i in np.unique(seg):
                sel = seg == i
                out[sel] = self.segments[i](self._local(t[sel], i))
            return out
        return self._smooth(t)

    def orientations(self, times) -> np.ndarray:
        """World joint orientations (T, n, 4) (piecewise mode, rotations given)."""
        t = self._times(times)
        seg = self._segment(t)
        out = np.empty((t.size, self.topology.n_joints, 4))
        for i in np.unique(seg):
            sel = seg == i
            out[sel] = self.segments[i].orientations(self._local(t[sel], i))
        return continuous_quaternions(out)

    def _times(self, times) -> np.ndarray:
        t = np.atleast_1d(np.asarray(times, dtype=np.float64))
        lo, hi = self.key_times[0], self.key_times[-1]
        bad = ~np.isfinite(t) | (t < lo) | (t > hi)
        if t.ndim != 1 or bad.any():
            i = int(np.flatnonzero(bad)[0]) if t.ndim == 1 else 0
            raise validation.TimeRangeError(f"times[{i}] is outside the keyframes' range [{lo}, {hi}]",
                                            field="times", index=i)
        return t

    def _segment(self, t: np.ndarray) -> np.ndarray:
        return np.clip(np.searchsorted(self.key_times, t, side="right") - 1, 0, len(self.segments) - 1)

    def _local(self, t: np.ndarray, i: int) -> np.ndarray:
        t0, t1 = self.key_times[i], self.key_times[i + 1]
        return np.clip((t - t0) / (t1 - t0), 0.0, 1.0)

    def _smooth(self, t: np.ndarray) -> np.ndarray:
        kt, states = self.key_times, self._states
        ext_t = np.concatenate([[2 * kt[0] - kt[1]], kt, [2 * kt[-1] - kt[-2]]])
        ext_s = [states[0]] + states + [states[-1]]
        seg = self._segment(t)
        out = np.empty((t.size, self.topology.n_joints, 3))
        for i in np.unique(seg):
            sel = seg == i
            tt = t[sel]
            j = i + 1
            p = [ext_s[j - 1], ext_s[j], ext_s[j + 1], ext_s[j + 2]]
            q = [ext_t[j - 1], ext_t[j], ext_t[j + 1], ext_t[j + 2]]
            a1 = _mix(p[0], p[1], (tt - q[0]) / (q[1] - q[0]))
            a2 = _mix(p[1], p[2], (tt - q[1]) / (q[2] - q[1]))
            a3 = _mix(p[2], p[3], (tt - q[2]) / (q[3] - q[2]))
            b1 = _mix(a1, a2, (tt - q[0]) / (q[2] - q[0]))
            b2 = _mix(a2, a3, (tt - q[1]) / (q[3] - q[1]))
            root, lengths, _, rot, shift = _mix(b1, b2, (tt - q[1]) / (q[2] - q[1]))
            dirs = _bezier_directions([state[2] for state in p], q, (tt - q[1]) / (q[2] - q[1]))
            local = decode_skeleton(self.topology, root, np.maximum(lengths, 0.0), dirs)
            mats = rot.as_matrix()
            out[sel] = np.einsum("tij,tnj->tni", mats, local - self._center) + (self._center + shift)[:, None, :]
        return out


def _bezier_directions(keys: list[np.ndarray], q: list[float], u: np.ndarray) -> np.ndarray:
    """Bone directions (T, B, 3) at parameters u (T,) in [0, 1] of the segment from keys[1] to
    keys[2] ((B, 3) unit directions each; keys[0] and keys[3] their neighbours, q their four
    times): the spherical Bezier curve whose control points leave keys[1] and reach keys[2]
    along the non-uniform Catmull-Rom tangents, each taken in its key's tangent plane."""
    d0, d1, d2, d3 = keys
    span = q[2] - q[1]
    in1 = (q[2] - q[1]) / (q[2] - q[0]) * -log_directions(d1, d0) / (q[1] - q[0]) \
        + (q[1] - q[0]) / (q[2] - q[0]) * log_directions(d1, d2) / span
    in2 = (q[3] - q[2]) / (q[3] - q[1]) * -log_directions(d2, d1) / span \
        + (q[2] - q[1]) / (q[3] - q[1]) * log_directions(d2, d3) / (q[3] - q[2])
    points = [d1, exp_directions(d1, in1 * span / 3.0), exp_directions(d2, -in2 * span / 3.0), d2]
    points = [np.broadcast_to(p, (u.size,) + p.shape) for p in points]
    w = np.broadcast_to(u[:, None], points[0].shape[:2])
    while len(points) > 1:  # de Casteljau: SLERP neighbours until one point is left
        points = [slerp_directions(a, b, w) for a, b in zip(points[:-1], points[1:])]
    return points[0]


def _broadcast(state, size: int):
    root, lengths, dirs, rot, shift = state
    if np.ndim(root) == 1:
        return (np.broadcast_to(root, (size, 3)), np.broadcast_to(lengths, (size,) + lengths.shape),
                np.broadcast_to(dirs, (size,) + dirs.shape), Rotation.concatenate([rot] * size) if size > 1
                else Rotation.from_quat(rot.as_quat().reshape(1, 4)), np.broadcast_to(shift, (size, 3)))
    return state


def _mix(sa, sb, u: np.ndarray):
    """The shape space's interpolation of two (stacks of) skeleton states at parameters u (T,)."""
    size = u.size
    ra, la, da, qa, ha = _broadcast(sa, size)
    rb, lb, db, qb, hb = _broadcast(sb, size)
    w = u[:, None]
    return ((1 - w) * ra + w * rb, (1 - w) * la + w * lb,
            slerp_directions(da, db, np.broadcast_to(w, da.shape[:2])),
            slerp_rotations(qa, qb, u), (1 - w) * ha + w * hb)
