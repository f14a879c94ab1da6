"""Twist about bones (swing-twist orientations) and morphs through several keyframes."""

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from shapespace import InputShapeError, KeyframeMorph, NonFiniteError, SkeletonMorph, TimeRangeError

from .shapes import random_tree

ARM = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [2.5, 0, 0]], float)
ARM_PARENTS = [-1, 0, 1, 2]


def test_pure_twist_rolls_smoothly_about_the_bone():
    q0 = Rotation.identity(4).as_quat()
    q1 = q0.copy()
    q1[1] = Rotation.from_rotvec([np.pi / 2, 0, 0]).as_quat()  # the elbow rolls the forearm 90 degrees
    m = SkeletonMorph(ARM_PARENTS, ARM, ARM, rotations0=q0, rotations1=q1)
    t = np.linspace(0, 1, 21)
    o = m.orientations(t)
    roll = Rotation.from_quat(o[:, 1]).as_rotvec()
    np.testing.assert_allclose(roll[:, 0], t * np.pi / 2, atol=1e-12)
    np.testing.assert_allclose(roll[:, 1:], 0.0, atol=1e-12)
    np.testing.assert_allclose(o[:, [0, 2, 3]], np.broadcast_to([0, 0, 0, 1.0], (21, 3, 4)), atol=1e-12)
    np.testing.assert_allclose(m(t), np.broadcast_to(ARM, (21, 4, 3)), atol=1e-12)


def test_twist_takes_the_shortest_arc():
    q0 = Rotation.identity(4).as_quat()
    q1 = q0.copy()
    q1[1] = Rotation.from_rotvec([np.radians(270), 0, 0]).as_quat()  # same as -90 degrees
    m = SkeletonMorph(ARM_PARENTS, ARM, ARM, rotations0=q0, rotations1=q1)
    half = Rotation.from_quat(m.orientations(0.5)[1]).as_rotvec()
    np.testing.assert_allclose(half, [-np.pi / 4, 0, 0], atol=1e-12)


@settings(max_examples=25, deadline=None)
@given(n=st.integers(2, 25), seed=st.integers(0, 2**31), align=st.booleans())
def test_orientations_reproduce_endpoints_unit_and_continuous(n, seed, align):
    rng = np.random.default_rng(seed)
    parents = random_tree(n, rng)
    p0, p1 = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    r0 = Rotation.random(n, random_state=seed % 2**32)
    r1 = Rotation.random(n, random_state=(seed + 1) % 2**32)
    q0 = r0.as_quat() * np.where(rng.random(n) < 0.5, -1, 1)[:, None]
    m = SkeletonMorph(parents, p0, p1, align=align, rotations0=q0, rotations1=r1.as_quat())
    t = np.linspace(0, 1, 201)
    o = m.orientations(t)
    np.testing.assert_allclose(np.linalg.norm(o, axis=-1), 1.0, atol=1e-12)
    assert (Rotation.from_quat(o[0]) * r0.inv()).magnitude().max() < 1e-9
    assert (Rotation.from_quat(o[-1]) * r1.inv()).magnitude().max() < 1e-9
    assert (np.einsum("tij,tij->ti", o[1:], o[:-1]) > 0).all()
    assert np.abs(np.diff(o, axis=0)).max() < 0.2


def test_bone_following_frames_swing_with_the_bone():
    """A joint frame attached to its bone, bent 90 degrees and rolled: the swing part follows
    the SLERPed bone, so the residual swing is the identity."""
    bent = ARM.copy()
    bent[2:] = [[1, 1, 0], [1, 1.5, 0]]
    bend = Rotation.from_rotvec([0, 0, np.pi / 2])
    roll = Rotation.from_rotvec([0, np.pi / 3, 0])  # about the new bone direction +y
    q0 = Rotation.identity(4)
    q1 = Rotation.from_quat(np.stack([[0, 0, 0, 1.0], (roll * bend).as_quat(), (roll * bend).as_quat(),
                                      (roll * bend).as_quat()]))
    m = SkeletonMorph(ARM_PARENTS, ARM, bent, align=False, rotations0=q0.as_quat(), rotations1=q1.as_quat())
    mid = Rotation.from_quat(m.orientations(0.5)[1])
    bone = m(0.5)[2] - m(0.5)[1]
    np.testing.assert_allclose(mid.apply([1, 0, 0]), bone / np.linalg.norm(bone), atol=1e-12)


def test_rotation_errors():
    with pytest.raises(InputShapeError, match="give joint rotations for both poses or for neither") as info:
        SkeletonMorph(ARM_PARENTS, ARM, ARM, rotations0=Rotation.identity(4).as_quat())
    assert info.value.field == "rotations1" and info.value.index is None
    bad = Rotation.identity(4).as_quat()
    bad[2] = np.nan
    with pytest.raises(NonFiniteError, match=r"rotations1\[2\] is not a finite non-zero quaternion") as info:
        SkeletonMorph(ARM_PARENTS, ARM, ARM, rotations0=Rotation.identity(4).as_quat(), rotations1=bad)
    assert info.value.field == "rotations1" and info.value.index == 2
    with pytest.raises(InputShapeError, match="this morph was built without joint rotations") as info:
        SkeletonMorph(ARM_PARENTS, ARM, ARM).orientations(0.5)
    assert info.value.field == "rotations0"


def keyframe_poses(rng, n=12, keys=4):
    parents = random_tree(n, rng)
    base = rng.normal(size=(n, 3))
    poses = [base + rng.normal(scale=0.4, size=(n, 3)) for _ in range(keys)]
    return parents, np.stack(poses)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31), smooth=st.booleans(), keys=st.integers(2, 5))
@example(seed=164, smooth=True, keys=5)  # found by CI: the pyramid's SLERPs met an antipode (a 0.33 step)
@example(seed=3, smooth=True, keys=5)  # the pyramid's directions jump here by less than the largest step
@example(seed=13, smooth=True, keys=5)  # Bezier tangents not scaled by the segment's span: 6x the step
def test_keyframes_pass_through_every_key_and_are_continuous(seed, smooth, keys):
    """Every key is reproduced, no step between frames is large, and none is a jump: the largest
    step halves when the frames are twice as dense, as on a path without a jump (a jump keeps its
    size)."""
    rng = np.random.default_rng(seed)
    parents, poses = keyframe_poses(rng, keys=keys)
    key_times = np.cumsum(rng.uniform(0.2, 1.0, size=keys))
    m = KeyframeMorph(parents, poses, key_times, smooth=smooth)
    # measured on seeds 0 to 59 and 250 to 399 (both modes, 2 to 5 keys: 1,680 sets): keys to 3.3e-15,
    # and the largest step shrinks by 0.5000 to 0.5037 at twice the frames (by 0.81 with the pyramid's
    # jump at seed 3); on seeds 0 to 399 (3,200 sets) the largest of 2,000 steps is at most 0.0042 of
    # the poses' extent
    np.testing.assert_allclose(m(key_times), poses, rtol=0, atol=1e-13)
    largest = [np.abs(np.diff(m(np.linspace(key_times[0], key_times[-1], frames)), axis=0)).max()
               for frames in (2001, 4001)]
    assert largest[0] < 0.01 * np.ptp(poses)
    assert largest[1] < 0.55 * largest[0]


def test_piecewise_keyframes_keep_theorem_2_per_segment():
    rng = np.random.default_rng(3)
    parents, poses = keyframe_poses(rng)
    m = KeyframeMorph(parents, poses, [0, 1, 2, 3])
    topo = m.topology
    b = topo.bones

    def lengths(x):
        return np.linalg.norm(x[..., b, :] - x[..., topo.parents[b], :], axis=-1)

    u = np.linspace(0, 1, 7)
    got = lengths(m(1.0 + u))
    want = (1 - u)[:, None] * lengths(poses[1]) + u[:, None] * lengths(poses[2])
    np.testing.assert_allclose(got, want, rtol=1e-9)


def test_smooth_keyframes_are_c1_and_piecewise_are_not():
    rng = np.random.default_rng(8)
    parents, poses = keyframe_poses(rng)
    key_times = np.array([0.0, 0.4, 0.7, 1.0])
    h = 1e-6
    jumps = {}
    for smooth in (False, True):
        m = KeyframeMorph(parents, poses, key_times, smooth=smooth)
        left = (m([0.4]) - m([0.4 - h])) / h
        right = (m([0.4 + h]) - m([0.4])) / h
        jumps[smooth] = np.abs(left - right).max() / np.abs(left).max()
    assert jumps[True] < 1e-3 < jumps[False]


def test_keyframe_orientations_and_errors():
    rng = np.random.default_rng(2)
    parents, poses = keyframe_poses(rng, keys=3)
    rots = np.stack([Rotation.random(12, random_state=i).as_quat() for i in range(3)])
    m = KeyframeMorph(parents, poses, rotations=rots)
    o = m.orientations(np.array([0.0, 0.5, 1.0]))
    for k in range(3):
        assert (Rotation.from_quat(o[k]) * Rotation.from_quat(rots[k]).inv()).magnitude().max() < 1e-9
    with pytest.raises(InputShapeError, match=r"key_times must increase strictly: key_times\[2\] = 0\.5 <= 0\.5") as info:
        KeyframeMorph(parents, poses, [0, 0.5, 0.5])
    assert info.value.field == "key_times" and info.value.index == 2
    with pytest.raises(TimeRangeError, match=r"times\[0\] is outside the keyframes' range \[0\.0, 1\.0\]") as info:
        m([1.5])
    assert info.value.field == "times" and info.value.index == 0
    with pytest.raises(InputShapeError, match="joint rotations are interpolated piecewise only; use smooth=False") as info:
        KeyframeMorph(parents, poses, smooth=True, rotations=rots)
    assert info.value.field == "rotations"
    with pytest.raises(InputShapeError, match=r"poses to have shape \(keys >= 2, 12, 3\), got \(1, 12, 3\)") as info:
        KeyframeMorph(parents, poses[:1])
    assert info.value.field == "poses"
