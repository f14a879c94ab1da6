"""No drift: what is fixed in both poses stays fixed in between.

Meshes: the rigid part of a morph is interpolated as a screw motion, so a mesh moved rigidly
morphs along exactly that motion (vertices on the axis of a rotation never move, every frame
is a rigid copy). Skeletons: the root follows the straight line between its two positions,
the alignment a rotation about it.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from shapespace import MeshMorph, SkeletonMorph
from shapespace.alignment import RigidAlignment

from .shapes import fan, grid_sheet, icosphere, random_tree

TIMES = np.linspace(0.0, 1.0, 9)


def unit(v):
    return v / np.linalg.norm(v)


def screw(points, axis, point, angle, slide, t):
    """Points (n, 3) moved by t of the screw motion: rotation by t angle about the line
    through `point` along unit `axis`, then t slide along it."""
    return Rotation.from_rotvec(t * angle * axis).apply(points - point) + point + t * slide * axis


def assert_rigid_copy(frame, pose, atol):
    """frame (n, 3) is pose (n, 3) moved rigidly: every pairwise distance kept."""
    d_frame = np.linalg.norm(frame[:, None] - frame[None], axis=-1)
    d_pose = np.linalg.norm(pose[:, None] - pose[None], axis=-1)
    np.testing.assert_allclose(d_frame, d_pose, atol=atol)


def meshes():
    sphere_v, sphere_f = icosphere(1)
    sheet_v, sheet_f = grid_sheet(5, 4)
    n = 9
    ang = np.linspace(0, np.pi, n - 1)
    fan_v = np.concatenate([[[0.0, 0.0, 0.0]], np.stack([np.cos(ang), np.sin(ang), 0.3 * ang], 1)])
    return {"sphere": (sphere_v, sphere_f), "sheet": (sheet_v, sheet_f), "fan": (fan_v, fan(n))}


MESHES = meshes()


@settings(max_examples=40, deadline=None)
@given(shape=st.sampled_from(sorted(MESHES)), method=st.sampled_from(["auto", "lsq", "averaging"]),
       seed=st.integers(0, 2**31), angle=st.floats(-3.0, 3.0), on_axis=st.booleans())
def test_a_rigid_rotation_about_any_axis_is_morphed_along_itself(shape, method, seed, angle, on_axis):
    """The axis runs through two vertices of the mesh (or through one vertex and a random
    direction): those never move, and every frame is the given rotation at t."""
    verts, faces = MESHES[shape]
    rng = np.random.default_rng(seed)
    a, b = rng.choice(verts.shape[0], 2, replace=False)
    axis = unit(verts[b] - verts[a]) if on_axis else unit(rng.normal(size=3))
    moved = screw(verts, axis, verts[a], angle, 0.0, 1.0)
    m = MeshMorph(faces, verts, moved, method=method)
    frames = m(TIMES)
    np.testing.assert_allclose(frames[:, a], np.broadcast_to(verts[a], (TIMES.size, 3)), atol=1e-9)
    if on_axis:
        np.testing.assert_allclose(frames[:, b], np.broadcast_to(verts[b], (TIMES.size, 3)), atol=1e-9)
    expected = np.stack([screw(verts, axis, verts[a], angle, 0.0, t) for t in TIMES])
    np.testing.assert_allclose(frames, expected, atol=1e-9)
    for frame in frames:
        assert_rigid_copy(frame, verts, 1e-9)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), angle=st.floats(-3.0, 3.0), slide=st.floats(-2.0, 2.0))
def test_a_screw_motion_is_morphed_along_itself(seed, angle, slide):
    verts, faces = MESHES["sphere"]
    rng = np.random.default_rng(seed)
    axis, point = unit(rng.normal(size=3)), rng.normal(size=3) * 2
    moved = screw(verts, axis, point, angle, slide, 1.0)
    frames = MeshMorph(faces, verts, moved)(TIMES)
    expected = np.stack([screw(verts, axis, point, angle, slide, t) for t in TIMES])
    np.testing.assert_allclose(frames, expected, atol=1e-9)


def test_screw_interpolation_is_stable_near_the_identity():
    """A tiny rotation (theta -> 0) and a pure translation stay finite and exact."""
    rng = np.random.default_rng(3)
    pts = rng.normal(size=(10, 3))
    for angle in (0.0, 1e-14, 1e-8):
        moved = screw(pts, unit([1.0, 2.0, 3.0]), [1.0, 0.0, 0.0], angle, 0.0, 1.0) + [0.5, -1.0, 2.0]
        a = RigidAlignment.fit(pts, moved, motion="screw")
        out = a.unalign(np.repeat(a.apply(moved)[None], TIMES.size, 0), TIMES)
        assert np.isfinite(out).all()
        np.testing.assert_allclose(out[-1], moved, atol=1e-12)
        np.testing.assert_allclose(out[0], pts, atol=1e-12)


def test_docs_example_root_stays_at_the_origin():
    """docs/api.md's skeleton: the root is at the origin in both poses, so in every frame."""
    m = SkeletonMorph([-1, 0, 1], [[0, 0, 0], [0, 1, 0], [0, 2, 0]], [[0, 0, 0], [0, 1, 0], [1, 1, 0]])
    frames = m(np.linspace(0, 1, 11))
    np.testing.assert_array_equal(frames[:, 0], 0.0)
    np.testing.assert_allclose(frames[-1], [[0, 0, 0], [0, 1, 0], [1, 1, 0]], atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(n=st.integers(2, 30), seed=st.integers(0, 2**31), align=st.booleans())
def test_skeleton_root_follows_the_straight_line(n, seed, align):
    rng = np.random.default_rng(seed)
    parents = random_tree(n, rng)
    root = int(np.flatnonzero(parents == -1)[0])
    pose0, pose1 = rng.normal(size=(n, 3)), rng.normal(size=(n, 3)) + rng.normal(size=3) * 3
    frames = SkeletonMorph(parents, pose0, pose1, align=align)(TIMES)
    expected = (1 - TIMES)[:, None] * pose0[root] + TIMES[:, None] * pose1[root]
    np.testing.assert_allclose(frames[:, root], expected, atol=1e-12)


@pytest.mark.parametrize("angle", [0.4, 2.0, 3.0])
def test_skeleton_moved_rigidly_turns_about_its_root(angle):
    """A skeleton rotated about its root morphs by exactly that rotation at t."""
    rng = np.random.default_rng(7)
    parents = random_tree(15, rng)
    root = int(np.flatnonzero(parents == -1)[0])
    pose0 = rng.normal(size=(15, 3))
    axis = unit(rng.normal(size=3))
    pose1 = screw(pose0, axis, pose0[root], angle, 0.0, 1.0)
    frames = SkeletonMorph(parents, pose0, pose1)(TIMES)
    expected = np.stack([screw(pose0, axis, pose0[root], angle, 0.0, t) for t in TIMES])
    np.testing.assert_allclose(frames, expected, atol=1e-9)
