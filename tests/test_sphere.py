"""shapespace.sphere's least rotations against independent oracles.

Expected rotations are built here with the textbook Rodrigues matrix from an axis and an angle
(I + sin t K + (1 - cos t) K^2, K the cross-product matrix of the unit axis), with the angle from
arccos of the dot product; the module uses arctan2 and scipy's rotation vectors, or the closed form
in a x b without any angle.
"""

import doctest

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from shapespace import sphere
from shapespace.sphere import least_rotations, perpendicular, turn


def rodrigues(axis: np.ndarray, angle: float) -> np.ndarray:
    """The rotation matrix (3, 3) of `angle` radians about the unit `axis` (3,)."""
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


def units(rng: np.random.Generator, k: int) -> np.ndarray:
    v = rng.normal(size=(k, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def test_doctests_pass():
    assert doctest.testmod(sphere).failed == 0


def test_least_rotation_by_hand():
    # x onto y: a quarter turn about z; x onto (1, 1, 0)/sqrt 2: an eighth about z; z onto z: none
    a = np.array([[1.0, 0, 0], [1.0, 0, 0], [0, 0, 1.0]])
    b = np.array([[0, 1.0, 0], [np.sqrt(0.5), np.sqrt(0.5), 0], [0, 0, 1.0]])
    np.testing.assert_allclose(least_rotations(a, b), [[0, 0, np.pi / 2], [0, 0, np.pi / 4], [0, 0, 0]],
                               rtol=0, atol=1e-15)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31), k=st.integers(1, 20))
def test_least_rotation_carries_a_onto_b_about_their_common_normal(seed, k):
    rng = np.random.default_rng(seed)
    a, b = units(rng, k), units(rng, k)
    rotvec = least_rotations(a, b)
    for i in range(k):
        axis = np.cross(a[i], b[i])
        axis /= np.linalg.norm(axis)
        expected = rodrigues(axis, np.arccos(np.clip(a[i] @ b[i], -1.0, 1.0)))
        np.testing.assert_allclose(Rotation.from_rotvec(rotvec[i]).as_matrix(), expected, rtol=0, atol=1e-7)
        np.testing.assert_allclose(expected @ a[i], b[i], rtol=0, atol=1e-7)


def test_opposite_directions_turn_half_round_about_a_perpendicular():
    rng = np.random.default_rng(4)
    a = units(rng, 6)
    noise = np.zeros_like(a)
    noise[3:] = 1e-16 * rng.normal(size=(3, 3))  # opposite to rounding: the axis a x b is noise
    b = -a + noise
    rotvec = least_rotations(a, b)
    np.testing.assert_array_equal(rotvec, np.pi * perpendicular(a))  # exactly half a turn, about a unit axis
    np.testing.assert_allclose(np.linalg.norm(rotvec, axis=1), np.pi, rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.einsum("ij,ij->i", rotvec, a), 0.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(Rotation.from_rotvec(rotvec).apply(a), -a, rtol=0, atol=1e-15)


def test_opposite_directions_can_take_their_own_perpendicular_and_their_measured_angle():
    a = np.array([[0.6, 0.8, 0.0], [0.0, 0.6, 0.8]])
    b = -a
    b[1] += [1e-13, 0.0, 0.0]  # sine 1e-13: opposite, its angle pi less about 1e-13
    z = np.array([0.0, 0.0, 1.0])

    def about(rows: np.ndarray) -> np.ndarray:
        p = np.cross(rows, z)
        p[np.linalg.norm(p, axis=1) == 0] = [1.0, 0.0, 0.0]
        return p / np.linalg.norm(p, axis=1, keepdims=True)

    rotvec = least_rotations(a, b, about=about, half_turn=False)
    measured = np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.einsum("ij,ij->i", a, b))
    np.testing.assert_allclose(np.linalg.norm(rotvec, axis=1), measured, rtol=0, atol=0)
    assert measured[0] == np.pi and np.pi - 2e-13 < measured[1] < np.pi
    np.testing.assert_allclose(rotvec / measured[:, None], about(a), rtol=0, atol=1e-15)


def test_equal_and_zero_directions_do_not_turn():
    a = np.array([[0.0, 0, 1], [0.0, 0, 0], [0.6, 0.8, 0], [0.6, 0.8, 0]])
    b = np.array([[0.0, 0, 1], [0.0, 1, 0], [0.0, 0, 0], [0.6, 0.8, 1e-14]])  # last: a sine of 1e-14
    np.testing.assert_array_equal(least_rotations(a, b), np.zeros((4, 3)))


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31), k=st.integers(1, 20))
def test_turn_applies_the_least_rotation(seed, k):
    rng = np.random.default_rng(seed)
    start, end, vectors = units(rng, k), units(rng, k), rng.normal(size=(k, 3))
    turned = turn(vectors, start, end)
    for i in range(k):
        axis = np.cross(start[i], end[i])
        axis /= np.linalg.norm(axis)
        expected = rodrigues(axis, np.arccos(np.clip(start[i] @ end[i], -1.0, 1.0))) @ vectors[i]
        np.testing.assert_allclose(turned[i], expected, rtol=0, atol=1e-7 * (1 + np.linalg.norm(vectors[i])))
    np.testing.assert_allclose(turn(start, start, end), end, rtol=0, atol=1e-12)


def test_turn_is_exact_as_the_turn_goes_to_zero():
    # a turn by eps about z changes v = (1, 0, 0) by (cos eps - 1, sin eps, 0) ~ (-eps^2 / 2, eps, 0):
    # the change keeps its digits where a rotation vector's axis would be lost (sine below 1e-12)
    start = np.array([[0.0, 1.0, 0.0]])
    for eps in (1e-6, 1e-13, 1e-15):
        end = np.array([[-np.sin(eps), np.cos(eps), 0.0]])
        change = turn(np.array([[1.0, 0.0, 0.0]]), start, end) - [1.0, 0.0, 0.0]
        np.testing.assert_allclose(change[0, 1], np.sin(eps), rtol=1e-9, atol=0)
    assert np.all(least_rotations(start, end) == 0.0)  # the rotation vector sees no turn at eps = 1e-15


def test_turn_keeps_vectors_without_a_direction_and_flips_onto_an_opposite_end():
    vectors = np.array([[1.0, 2, 3], [1.0, 2, 3], [3.0, 0, 4]])
    start = np.array([[0.0, 0, 0], [0.0, 0, 1], [0.0, 0, 1]])
    end = np.array([[0.0, 1, 0], [0.0, 0, 0], [0.0, 0, -1]])
    np.testing.assert_array_equal(turn(vectors, start, end), [[1, 2, 3], [1, 2, 3], [0, 0, -5]])


@pytest.mark.parametrize("shape", [(3,), (2, 4)])
def test_turn_takes_any_leading_shape(shape):
    rng = np.random.default_rng(0)
    start = units(rng, int(np.prod(shape))).reshape(*shape, 3)
    end = units(rng, int(np.prod(shape))).reshape(*shape, 3)
    vectors = rng.normal(size=(*shape, 3))
    flat = turn(vectors.reshape(-1, 3), start.reshape(-1, 3), end.reshape(-1, 3))
    np.testing.assert_array_equal(turn(vectors, start, end), flat.reshape(*shape, 3))
