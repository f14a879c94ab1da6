"""shapespace.normals.vertex_normals against hand-worked normals and a plain loop that sums the face
normals one by one in the order each writer uses (so the last bits are pinned, as the outputs need)."""

import doctest

import numpy as np
import pytest

from shapespace import normals
from shapespace.normals import vertex_normals


def looped(faces: np.ndarray, positions: np.ndarray, face_order: bool) -> np.ndarray:
    """Unit normals (n, 3), zero where none: each face's cross product added to its corners' sums one
    at a time, face by face (each face's three corners) or corner by corner (every face's first corner,
    then the second, then the third)."""
    summed = [[0.0, 0.0, 0.0] for _ in positions]
    cross = [np.cross(positions[b] - positions[a], positions[c] - positions[a]) for a, b, c in faces]
    pairs = ([(f, i) for f in range(len(faces)) for i in range(3)] if face_order
             else [(f, i) for i in range(3) for f in range(len(faces))])
    for f, i in pairs:
        v = faces[f][i]
        summed[v] = [float(np.float64(s) + np.float64(x)) for s, x in zip(summed[v], cross[f])]
    summed = np.array(summed)
    length = np.linalg.norm(summed, axis=1, keepdims=True)
    return np.divide(summed, length, out=np.zeros_like(summed), where=length > 0)


def test_doctests_pass():
    assert doctest.testmod(normals).failed == 0


def test_normals_by_hand_are_area_weighted():
    # face 0 (0, 1, 2) in the xy plane: twice its area along +z, (0, 0, 1); face 1 (0, 3, 1) in the xz plane,
    # its edge to vertex 3 twice as long: (0, 0, 2) x (1, 0, 0) = (0, 2, 0). Vertices 0 and 1 share both:
    # (0, 2, 1) / sqrt 5; vertex 2 has face 0 alone, vertex 3 face 1 alone.
    faces = np.array([[0, 1, 2], [0, 3, 1]])
    p = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 2]])
    s = 1 / np.sqrt(5)
    np.testing.assert_allclose(vertex_normals(faces, p), [[0, 2 * s, s], [0, 2 * s, s], [0, 0, 1], [0, 1, 0]],
                               rtol=0, atol=1e-15)


def test_a_vertex_without_a_normal_gets_the_fallback():
    # vertex 3 is only on a face of no area, vertex 4 on none
    faces = np.array([[0, 1, 2], [2, 3, 3]])
    p = np.array([[0.0, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 1], [5, 5, 5]])  # face 0 faces +x
    lone = [3, 4]
    np.testing.assert_array_equal(vertex_normals(faces, p)[lone], [[0, 0, 1], [0, 0, 1]])  # +Z
    np.testing.assert_array_equal(vertex_normals(faces, p, np.zeros(3))[lone], np.zeros((2, 3)))
    own = np.arange(15.0).reshape(5, 3)
    np.testing.assert_array_equal(vertex_normals(faces, p, own)[lone], own[lone])
    np.testing.assert_allclose(vertex_normals(faces, p, np.zeros(3))[:3], [[1, 0, 0]] * 3, rtol=0, atol=0)


@pytest.mark.parametrize("face_order", [False, True])
def test_the_sums_run_in_the_documented_order_bit_for_bit(face_order):
    rng = np.random.default_rng(7)
    faces = rng.integers(0, 40, size=(150, 3))
    p = rng.normal(size=(42, 3))
    expected = looped(faces, p, face_order)
    assert not np.array_equal(expected, looped(faces, p, not face_order))  # the orders differ in the last bits
    got = vertex_normals(faces, p, np.zeros(3), face_order=face_order)
    np.testing.assert_array_equal(got, expected)
    other = vertex_normals(faces, p, np.zeros(3), face_order=not face_order)
    np.testing.assert_allclose(other, got, rtol=0, atol=1e-14)  # the same normals, to rounding


@pytest.mark.parametrize("face_order", [False, True])
def test_many_poses_at_once_are_each_pose(face_order):
    rng = np.random.default_rng(8)
    faces = rng.integers(0, 30, size=(80, 3))
    poses = rng.normal(size=(2, 3, 31, 3))
    many = vertex_normals(faces, poses, face_order=face_order)
    assert many.shape == poses.shape
    for index in np.ndindex(2, 3):
        np.testing.assert_array_equal(many[index], vertex_normals(faces, poses[index], face_order=face_order))


def test_no_faces_is_all_fallback():
    p = np.zeros((2, 4, 3))
    np.testing.assert_array_equal(vertex_normals(np.zeros((0, 3), dtype=np.int64), p), np.tile([0.0, 0, 1], (2, 4, 1)))
