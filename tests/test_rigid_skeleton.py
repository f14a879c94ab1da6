"""Skeletons move like a rig: the bones that leave one joint and move rigidly between the poses
stay rigid at every t, the figure does not turn unless its root part turns, and Theorem 2 holds.

The oracles are the rigs' own construction and geometry computed here: angles between bones by
atan2 of the frames, rotations by scipy's `Rotation.align_vectors`, walks built by forward
kinematics from local rotations, never the morph's own parts or alignment.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from shapespace import SkeletonMorph
from shapespace.io import bvh, gltf

from .shapes import DATA, random_tree

TIMES = np.linspace(0.0, 1.0, 41)


def angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angles (...,) between (..., 3) vectors, accurate at 0 and pi."""
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1))


def children_of(parents: np.ndarray) -> list[np.ndarray]:
    return [np.flatnonzero(parents == j) for j in range(parents.size)]


def depth_first(parents: np.ndarray) -> list[int]:
    kids, order, stack = children_of(parents), [], [int(np.flatnonzero(parents < 0)[0])]
    while stack:
        j = stack.pop()
        order.append(j)
        stack.extend(kids[j].tolist())
    return order


def random_rig(seed: int, n: int):
    """A random tree whose bones are grouped per joint into random rigid clusters: pose1 turns each
    cluster's pose-0 directions by one random rotation (angle up to 180 degrees), lengths change
    at random. Returns parents, pose0, pose1 and the clusters (joint, child joints) of two or more."""
    rng = np.random.default_rng(seed)
    parents = random_tree(n, rng)
    order = depth_first(parents)
    d0 = Rotation.random(n, random_state=seed).apply([1.0, 0.0, 0.0])
    l0 = rng.uniform(0.2, 2.0, n)
    l1 = l0 * rng.uniform(0.5, 2.0, n)
    d1 = np.zeros((n, 3))
    clusters = []
    for j, kids in enumerate(children_of(parents)):
        labels = rng.integers(0, 3, kids.size)
        for label in np.unique(labels):
            members = kids[labels == label]
            turn = Rotation.from_rotvec(_unit(rng) * rng.uniform(0.0, np.pi))
            d1[members] = turn.apply(d0[members])
            if members.size > 1:
                clusters.append((j, members))
    pose0, pose1 = np.zeros((n, 3)), np.zeros((n, 3))
    pose1[order[0]] = rng.normal(size=3) * 3.0
    for j in order[1:]:
        pose0[j] = pose0[parents[j]] + l0[j] * d0[j]
        pose1[j] = pose1[parents[j]] + l1[j] * d1[j]
    return parents, pose0, pose1, clusters


def _unit(rng) -> np.ndarray:
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


@settings(max_examples=80, deadline=None)
@given(n=st.integers(3, 40), seed=st.integers(0, 2**31 - 1), align=st.booleans())
def test_rigid_clusters_stay_rigid_at_every_t(n, seed, align):
    parents, pose0, pose1, clusters = random_rig(seed, n)
    frames = SkeletonMorph(parents, pose0, pose1, align=align)(TIMES)
    for j, members in clusters:
        bones = frames[:, members] - frames[:, j][:, None]
        for a in range(members.size):
            for b in range(a + 1, members.size):
                between = angle(bones[:, a], bones[:, b])
                np.testing.assert_allclose(between, between[0], atol=1e-9, rtol=0,
                                           err_msg=f"joint {j}, bones to {members[a]} and {members[b]}")


@settings(max_examples=60, deadline=None)
@given(n=st.integers(3, 40), seed=st.integers(0, 2**31 - 1))
def test_rigid_clusters_keep_theorem_2_and_the_endpoints(n, seed):
    parents, pose0, pose1, _ = random_rig(seed, n)
    frames = SkeletonMorph(parents, pose0, pose1)(TIMES)
    child = np.flatnonzero(parents >= 0)
    lengths = np.linalg.norm(frames[:, child] - frames[:, parents[child]], axis=2)
    l0 = np.linalg.norm(pose0[child] - pose0[parents[child]], axis=1)
    l1 = np.linalg.norm(pose1[child] - pose1[parents[child]], axis=1)
    np.testing.assert_allclose(lengths, (1 - TIMES)[:, None] * l0 + TIMES[:, None] * l1, rtol=1e-12, atol=1e-12)
    scale = np.abs(pose1).max()
    np.testing.assert_allclose(frames[0], pose0, atol=1e-12 * scale, rtol=0)
    np.testing.assert_allclose(frames[-1], pose1, atol=1e-12 * scale, rtol=0)
    steps = np.linalg.norm(np.diff(frames, axis=0), axis=2).max(axis=1)
    assert steps.max() <= 8.0 * np.median(steps) + 1e-12  # continuous in t: no step is a jump


@settings(max_examples=40, deadline=None)
@given(n=st.integers(3, 30), seed=st.integers(0, 2**31 - 1))
def test_a_joint_turns_with_its_rigid_bones(n, seed):
    """Orientations follow the positions' rotations: a joint whose children are one rigid part,
    given as rotations0 and rotations1 = the part's turn times rotations0, carries its children's
    pose-0 directions onto the frame's at every t."""
    parents, pose0, pose1, clusters = random_rig(seed, n)
    kids = children_of(parents)
    whole = [(j, m) for j, m in clusters if m.size == kids[j].size]
    q0 = Rotation.random(n, random_state=seed + 1)
    q1 = []
    for j in range(n):
        if any(j == c for c, _ in whole):
            members = kids[j]
            turn, _ = Rotation.align_vectors(pose1[members] - pose1[j], pose0[members] - pose0[j])
            q1.append((turn * q0[j]).as_quat())
        else:
            q1.append(Rotation.random(random_state=seed + 2 + j).as_quat())
    m = SkeletonMorph(parents, pose0, pose1, rotations0=q0.as_quat(), rotations1=np.array(q1))
    frames, rots = m(TIMES), m.orientations(TIMES)
    for j, members in whole:
        local = q0[j].inv().apply(pose0[members] - pose0[j])
        local /= np.linalg.norm(local, axis=1, keepdims=True)
        for k in range(TIMES.size):
            want = frames[k, members] - frames[k, j]
            want /= np.linalg.norm(want, axis=1, keepdims=True)
            np.testing.assert_allclose(Rotation.from_quat(rots[k, j]).apply(local), want, atol=1e-9, rtol=0)


# -- walks: a figure whose legs swap between the poses --------------------------------------

WALK_PARENTS = np.array([-1, 0, 1, 2, 0, 4, 5, 0, 7, 8, 2, 10, 11, 2, 13, 14])
"""pelvis; spine, chest, head; left hip, knee, foot; right hip, knee, foot; left shoulder, elbow,
hand; right shoulder, elbow, hand (y up, the figure faces +z)"""
WALK_OFFSETS = np.array([[0, 0, 0], [0, 0.2, 0], [0, 0.25, 0], [0, 0.25, 0], [0.1, -0.05, 0], [0, -0.45, 0],
                         [0, -0.45, 0.05], [-0.1, -0.05, 0], [0, -0.45, 0], [0, -0.45, 0.05], [0.18, 0.05, 0],
                         [0, -0.3, 0], [0, -0.25, 0], [-0.18, 0.05, 0], [0, -0.3, 0], [0, -0.25, 0]], dtype=float)


def walk_pose(phase: float, stride: float, swing: float, heading: float, place) -> tuple[np.ndarray, np.ndarray]:
    """World positions (16, 3) and rotations (16, 4) of the walker by forward kinematics: legs
    swung by +-stride about x (phase +1: left forward), knees bent, arms against the legs, the
    pelvis turned by `heading` about y and placed at `place`."""
    local = [Rotation.identity()] * 16
    local[0] = Rotation.from_euler("y", heading)
    local[4], local[7] = Rotation.from_euler("x", -phase * stride), Rotation.from_euler("x", phase * stride)
    local[5], local[8] = Rotation.from_euler("x", 0.3 + 0.2 * phase), Rotation.from_euler("x", 0.3 - 0.2 * phase)
    local[10], local[13] = Rotation.from_euler("x", phase * swing), Rotation.from_euler("x", -phase * swing)
    world, pos = [None] * 16, np.zeros((16, 3))
    for j in range(16):
        p = WALK_PARENTS[j]
        if p < 0:
            world[j], pos[j] = local[j], np.asarray(place, dtype=float)
        else:
            world[j], pos[j] = world[p] * local[j], pos[p] + world[p].apply(WALK_OFFSETS[j])
    return pos, np.array([r.as_quat() for r in world])


def pelvis_turn(frames: np.ndarray, pose0: np.ndarray, bones=(1, 4, 7), joint: int = 0) -> Rotation:
    """The rotations (T,) that carry the pelvis's bones (to the spine and the hips) from pose0 to each frame."""
    b = list(bones)
    return Rotation.concatenate([Rotation.align_vectors(f[b] - f[joint], pose0[b] - pose0[joint])[0]
                                 for f in frames])


@settings(max_examples=60, deadline=None)
@given(stride=st.floats(0.2, 0.8), swing=st.floats(0.0, 0.6), heading=st.floats(-2.0, 2.0),
       forward=st.floats(0.0, 1.0), rotations=st.booleans())
def test_a_walk_does_not_spin_and_its_pelvis_stays_rigid(stride, swing, heading, forward, rotations):
    pose0, q0 = walk_pose(1.0, stride, swing, 0.0, [0, 1.0, 0])
    pose1, q1 = walk_pose(-1.0, stride, swing, heading, [0.3 * forward, 1.0, forward])
    kw = {"rotations0": q0, "rotations1": q1} if rotations else {}
    m = SkeletonMorph(WALK_PARENTS, pose0, pose1, **kw)
    frames = m(TIMES)
    turn = pelvis_turn(frames, pose0)
    want = Rotation.from_euler("y", TIMES[:, None] * heading)  # the pelvis turns by heading about y, evenly
    assert (turn * want.inv()).magnitude().max() <= 1e-9
    hips = angle(frames[:, 4] - frames[:, 0], frames[:, 7] - frames[:, 0])
    np.testing.assert_allclose(hips, hips[0], atol=1e-9, rtol=0)
    shoulders = angle(frames[:, 10] - frames[:, 2], frames[:, 13] - frames[:, 2])
    np.testing.assert_allclose(shoulders, shoulders[0], atol=1e-9, rtol=0)
    root = frames[:, 0]
    np.testing.assert_allclose(root, (1 - TIMES)[:, None] * pose0[0] + TIMES[:, None] * pose1[0], atol=1e-12)


# -- the walk cycles of ../shared -----------------------------------------------------------

def skin(name: str, t0: float, t1: float, animation=0):
    p = gltf.read_skin_poses((DATA / "gltf" / name).read_bytes(), filename=name, times=(t0, t1), animation=animation)
    return np.asarray(p.parents), p.positions[0], p.positions[1], p.rotations[0], p.rotations[1]


def capture(f0: int, f1: int):
    clip = bvh.read_bvh((DATA / "bvh" / "01_01.bvh").read_bytes(), filename="01_01.bvh")
    pos, rot = bvh.bvh_poses(clip, [f0, f1])
    return np.asarray(clip.parents), pos[0], pos[1], rot[0], rot[1]


WALKS = {
    "CesiumMan 0-1 s": lambda: skin("CesiumMan.glb", 0.0, 1.0),
    "Fox Walk half cycle": lambda: skin("Fox.glb", 0.0, 0.7083333134651184 / 2, "Walk"),
    "Fox Run 0-0.5 s": lambda: skin("Fox.glb", 0.0, 0.5, "Run"),
    "RiggedFigure half cycle": lambda: skin("RiggedFigure.glb", 0.0, 0.625),
    "01_01 frames 0-60": lambda: capture(0, 60),
    "01_01 frames 600-660": lambda: capture(600, 660),
    "01_01 frames 1500-1560": lambda: capture(1500, 1560),
}


def anchored_bones(parents: np.ndarray, pose0: np.ndarray, pose1: np.ndarray) -> dict[int, list[int]]:
    """Per joint, the child joints of the non-zero bones that leave it, walking through bones of
    zero length in both poses (CMU's hips reach the thighs through LHipJoint)."""
    zero = {j for j in range(parents.size) if parents[j] >= 0
            and np.linalg.norm(pose0[j] - pose0[parents[j]]) == 0 and np.linalg.norm(pose1[j] - pose1[parents[j]]) == 0}
    out: dict[int, list[int]] = {}
    for j in depth_first(parents)[1:]:
        if j in zero:
            continue
        a = parents[j]
        while a in zero:
            a = parents[a]
        out.setdefault(int(a), []).append(j)
    return out


def rigid_subset(pose0: np.ndarray, pose1: np.ndarray, joint: int, kids: list[int]) -> list[int]:
    """The largest set of the bones from `joint` to `kids` whose angles to each other are the same in
    both poses (to float32 keys): CMU's hips carry both thighs rigidly, but not the lower back,
    which turns by its own channels."""
    def same(a, b):
        u0 = angle(pose0[a] - pose0[joint], pose0[b] - pose0[joint])
        u1 = angle(pose1[a] - pose1[joint], pose1[b] - pose1[joint])
        return abs(u0 - u1) < 1e-5
    for size in range(len(kids), 1, -1):
        for subset in itertools.combinations(kids, size):
            if all(same(a, b) for a, b in itertools.combinations(subset, 2)):
                return list(subset)
    return []


@pytest.mark.parametrize("rotations", [True, False], ids=["with rotations", "positions only"])
@pytest.mark.parametrize("name", list(WALKS))
def test_real_walks_keep_rigid_parts_and_do_not_spin(name, rotations):
    parents, pose0, pose1, q0, q1 = WALKS[name]()
    kw = {"rotations0": q0, "rotations1": q1} if rotations else {}
    frames = SkeletonMorph(parents, pose0, pose1, **kw)(TIMES)
    anchored = anchored_bones(parents, pose0, pose1)
    worst = 0.0
    for j, kids in anchored.items():
        for a in range(len(kids)):
            for b in range(a + 1, len(kids)):
                u = angle(frames[:, kids[a]] - frames[:, j], frames[:, kids[b]] - frames[:, j])
                if abs(u[0] - u[-1]) < 1e-5:  # the same angle in both poses (to float32 keys)
                    worst = max(worst, float(np.max(np.maximum(u - max(u[0], u[-1]), min(u[0], u[-1]) - u))))
    assert worst <= 1e-9, f"an angle between bones of one rigid part leaves its end values by {worst:.2e} rad"
    joint = next(j for j in depth_first(parents) if len(rigid_subset(pose0, pose1, j, anchored.get(j, []))) >= 2)
    turn = pelvis_turn(frames, pose0, rigid_subset(pose0, pose1, joint, anchored[joint]), joint)
    halfway = Rotation.from_rotvec(0.5 * turn[-1].as_rotvec())
    spin = (turn[TIMES.size // 2] * halfway.inv()).magnitude()
    assert spin <= 1e-5, f"the root part turns {np.degrees(spin):.2f} degrees off its halfway rotation at t = 1/2"
