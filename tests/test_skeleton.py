"""Theorem 2 (skeleton shape space) and the skeleton morph's behaviour."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import shapespace
from shapespace import SkeletonMorph, SkeletonTopology, decode_skeleton, encode_skeleton

from .shapes import random_tree


def bone_lengths(frames, topology):
    b = topology.bones
    return np.linalg.norm(frames[..., b, :] - frames[..., topology.parents[b], :], axis=-1)


@settings(max_examples=60, deadline=None)
@given(n=st.integers(2, 60), seed=st.integers(0, 2**31), align=st.booleans())
def test_theorem2_bone_lengths_interpolate_linearly(n, seed, align):
    rng = np.random.default_rng(seed)
    parents = random_tree(n, rng)
    pose0, pose1 = rng.normal(size=(n, 3)), rng.normal(size=(n, 3)) * 2.0
    m = SkeletonMorph(parents, pose0, pose1, align=align)
    t = np.linspace(0.0, 1.0, 11)
    got = bone_lengths(m(t), m.topology)
    l0, l1 = bone_lengths(pose0, m.topology), bone_lengths(pose1, m.topology)
    want = (1 - t)[:, None] * l0 + t[:, None] * l1
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(n=st.integers(2, 40), seed=st.integers(0, 2**31))
def test_isometric_poses_give_isometric_frames(n, seed):
    rng = np.random.default_rng(seed)
    parents = random_tree(n, rng)
    topo = SkeletonTopology.from_parents(parents)
    pose0 = rng.normal(size=(n, 3))
    point = encode_skeleton(topo, pose0)
    dirs = Rotation.random(n - 1, random_state=seed % 2**32).apply(point.directions)
    pose1 = decode_skeleton(topo, (point.root + 5.0)[None], point.lengths[None], dirs[None])[0]
    m = SkeletonMorph(parents, pose0, pose1)
    frames = m(np.linspace(0, 1, 17))
    np.testing.assert_allclose(bone_lengths(frames, topo), np.broadcast_to(point.lengths, (17, n - 1)),
                               rtol=1e-9, atol=1e-12)


@settings(max_examples=30, deadline=None)
@given(n=st.integers(2, 30), seed=st.integers(0, 2**31), align=st.booleans())
def test_endpoints_reproduced_and_continuous(n, seed, align):
    rng = np.random.default_rng(seed)
    parents = random_tree(n, rng)
    pose0, pose1 = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    m = SkeletonMorph(parents, pose0, pose1, align=align)
    f = m(np.array([0.0, 1.0]))
    np.testing.assert_allclose(f[0], pose0, atol=1e-9)
    np.testing.assert_allclose(f[1], pose1, atol=1e-9)
    t = rng.uniform(0, 1 - 1e-6, size=8)
    jump = np.abs(m(t + 1e-7) - m(t)).max()
    assert jump < 1e-4


def test_lengths_are_the_frames_bone_lengths_lerped_from_pose_0_to_pose_1():
    """`lengths(t)` is what the frames have (Theorem 2): a bone going 1 -> 3 is 1.5 long at t = 1/4."""
    m = SkeletonMorph([-1, 0], [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 3, 0]])
    t = np.array([0.0, 0.25, 0.5, 1.0])
    np.testing.assert_array_equal(m.lengths(t), [[1.0], [1.5], [2.0], [3.0]])
    np.testing.assert_allclose(bone_lengths(m(t), m.topology), [[1.0], [1.5], [2.0], [3.0]], rtol=1e-15)  # 1 ulp
    rng = np.random.default_rng(7)
    parents = random_tree(30, rng)
    pose0, pose1 = rng.normal(size=(30, 3)), rng.normal(size=(30, 3)) * 2.0
    t = np.linspace(0.0, 1.0, 9)
    for align in (True, False):
        m = SkeletonMorph(parents, pose0, pose1, align=align)
        frames = bone_lengths(m(t), m.topology)
        # 8e-16 of the longest bone measured (200 random trees, both alignments)
        np.testing.assert_allclose(m.lengths(t), frames, rtol=0, atol=1e-14 * frames.max())


def test_encode_decode_round_trip():
    rng = np.random.default_rng(1)
    parents = random_tree(25, rng)
    topo = SkeletonTopology.from_parents(parents)
    pose = rng.normal(size=(25, 3))
    p = encode_skeleton(topo, pose)
    back = decode_skeleton(topo, p.root[None], p.lengths[None], p.directions[None])[0]
    np.testing.assert_allclose(back, pose, atol=1e-9)
    assert p.spherical.shape == (24, 2)
    v, u = p.spherical[:, 0], p.spherical[:, 1]
    np.testing.assert_allclose(np.stack([np.sin(v) * np.cos(u), np.sin(v) * np.sin(u), np.cos(v)], 1),
                               p.directions, atol=1e-12)


def test_depth_first_order_is_fixed_and_points_away_from_root():
    topo = SkeletonTopology.from_parents([1, -1, 1, 0, 0, 2])
    assert topo.root == 1
    assert topo.bones.tolist() == [0, 3, 4, 2, 5]


def test_scalar_time_gives_one_frame_and_array_gives_stack():
    m = SkeletonMorph([-1, 0], [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 1, 0]], align=False)
    assert m(0.5).shape == (2, 3)
    assert m([0.25, 0.5]).shape == (2, 2, 3)
    assert shapespace.morph_skeleton([-1, 0], [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 1, 0]], [0.5]).shape == (1, 2, 3)


def test_slerp_moves_bone_along_great_circle():
    m = SkeletonMorph([-1, 0], [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 1, 0]], align=False)
    np.testing.assert_allclose(m(0.5)[1], [np.sqrt(0.5), np.sqrt(0.5), 0], atol=1e-12)


def test_antipodal_bone_is_finite_deterministic_and_continuous():
    parents = [-1, 0, 1]
    pose0 = [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
    pose1 = [[0, 0, 0], [-1, 0, 0], [-1, 1, 0]]
    m = SkeletonMorph(parents, pose0, pose1, align=False)
    t = np.linspace(0, 1, 2001)
    f = m(t)
    assert np.isfinite(f).all()
    np.testing.assert_array_equal(f, SkeletonMorph(parents, pose0, pose1, align=False)(t))
    np.testing.assert_allclose(np.linalg.norm(f[:, 1] - f[:, 0], axis=1), 1.0, rtol=1e-12)
    assert np.abs(np.diff(f, axis=0)).max() < 5e-3
    np.testing.assert_allclose(f[-1], pose1, atol=1e-12)


def test_zero_length_bone_in_both_poses_keeps_child_on_parent():
    pose0 = np.array([[0, 0, 0], [1, 0, 0], [1, 0, 0], [1, 1, 0]], float)
    pose1 = np.array([[0, 0, 0], [0, 1, 0], [0, 1, 0], [0, 1, 1]], float)
    m = SkeletonMorph([-1, 0, 1, 2], pose0, pose1)
    f = m(np.linspace(0, 1, 9))
    np.testing.assert_allclose(f[:, 2], f[:, 1], atol=1e-12)
    assert np.isfinite(f).all()
    assert m.diagnostics["zero_length_bones"] == 1


def test_zero_length_bone_in_one_pose_takes_the_other_direction():
    pose0 = np.array([[0, 0, 0], [0, 0, 0]], float)
    pose1 = np.array([[0, 0, 0], [0, 2, 0]], float)
    m = SkeletonMorph([-1, 0], pose0, pose1, align=False)
    f = m(np.linspace(0, 1, 5))
    np.testing.assert_allclose(f[:, 1], np.outer(np.linspace(0, 1, 5), [0, 2, 0]), atol=1e-12)


def test_alignment_switch():
    rng = np.random.default_rng(5)
    parents = random_tree(12, rng)
    pose0 = rng.normal(size=(12, 3))
    pose1 = Rotation.from_euler("z", 170, degrees=True).apply(pose0) + [3, 0, 0]
    aligned = SkeletonMorph(parents, pose0, pose1, align=True)
    raw = SkeletonMorph(parents, pose0, pose1, align=False)
    mid_a, mid_r = aligned(0.5), raw(0.5)
    # with alignment the rigid motion is interpolated about the root, which moves on a straight
    # line, so the middle frame is pose0 turned half way about its root, the root half way along
    rot = Rotation.from_euler("z", 85, degrees=True)
    root = int(np.flatnonzero(parents == -1)[0])
    r0, r1 = pose0[root], pose1[root]
    np.testing.assert_allclose(mid_a, rot.apply(pose0 - r0) + r0 + 0.5 * (r1 - r0), atol=1e-9)
    # without it every direction is SLERPed in place: still isometric, but a different frame
    assert np.abs(mid_r - mid_a).max() > 1e-3
    for m in (aligned, raw):
        np.testing.assert_allclose(m(1.0), pose1, atol=1e-9)


def test_thousand_joints_thousand_frames():
    """Pose 1 is pose 0 turned 170 degrees and moved, so with `align` every frame is pose 0 turned by
    t times that rotation about its root, the root on the straight line between its two positions;
    without it each bone is SLERPed in place, a different answer."""
    rng = np.random.default_rng(0)
    parents = random_tree(1000, rng)
    pose0 = rng.normal(size=(1000, 3))
    turn = np.radians(170.0) * np.array([1.0, 2.0, 2.0]) / 3.0
    pose1 = Rotation.from_rotvec(turn).apply(pose0) + [3.0, -1.0, 2.0]
    t = np.linspace(0, 1, 1000)
    root = int(np.flatnonzero(parents == -1)[0])
    r0, r1 = pose0[root], pose1[root]
    want = np.stack([Rotation.from_rotvec(tk * turn).apply(pose0 - r0) + r0 + tk * (r1 - r0) for tk in t])
    scale = float(np.ptp(pose0, axis=0).max())
    frames = SkeletonMorph(parents, pose0, pose1)(t)
    assert frames.shape == (1000, 1000, 3)
    assert np.abs(frames - want).max() <= 1e-14 * scale  # 8.5e-16 measured
    assert np.abs(SkeletonMorph(parents, pose0, pose1, align=False)(t) - want).max() > 0.1 * scale
