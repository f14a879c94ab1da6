"""The rigid fit (`RigidAlignment.fit`, `alignment.kabsch`): the least-squares rotation, checked
against scipy's `Rotation.align_vectors` where the rotation is unique, and by its optimality and
its choice where it is not (collinear and coincident points)."""

import numpy as np
from hypothesis import given, settings, strategies as st
from scipy.spatial.transform import Rotation

from shapespace import kernels
from shapespace.alignment import RigidAlignment, kabsch


def _objective(rotation: Rotation, a: np.ndarray, b: np.ndarray, w: np.ndarray) -> float:
    return float(w @ ((a - rotation.apply(b)) ** 2).sum(axis=1))


@settings(max_examples=60, deadline=None)
@given(st.integers(3, 40), st.integers(0, 2**31), st.booleans(), st.floats(1e-2, 1e3))
def test_the_fit_is_scipys_rotation_where_it_is_unique(n, seed, weighted, scale):
    rng = np.random.default_rng(seed)
    pose0 = rng.normal(size=(n, 3)) * scale + rng.normal(size=3) * 10 * scale
    turn = Rotation.random(random_state=seed)
    pose1 = turn.apply(pose0) + rng.normal(size=3) * scale + rng.normal(size=(n, 3)) * 0.05 * scale
    weights = rng.uniform(0.1, 1.0, n) if weighted else None
    fit = RigidAlignment.fit(pose0, pose1, weights)
    w = np.ones(n) if weights is None else weights
    w = w / w.sum()
    np.testing.assert_allclose(fit.center0, w @ pose0, rtol=1e-12, atol=1e-12 * scale)
    np.testing.assert_allclose(fit.center1, w @ pose1, rtol=1e-12, atol=1e-12 * scale)
    reference, _ = Rotation.align_vectors(pose0 - fit.center0, pose1 - fit.center1, weights=w)
    assert (fit.rotation * reference.inv()).magnitude() < 1e-9
    assert abs(np.linalg.det(fit.rotation.as_matrix()) - 1.0) < 1e-12  # proper: never a reflection


def test_a_mirror_image_is_fitted_by_a_rotation_not_a_reflection():
    rng = np.random.default_rng(3)
    pose0 = rng.normal(size=(30, 3))
    pose1 = pose0 * np.array([1.0, 1.0, -1.0])
    rotation = kabsch(kernels.cross_covariance(pose0, pose1, np.full(30, 1 / 30), np.zeros(3), np.zeros(3)))
    assert abs(np.linalg.det(rotation.as_matrix()) - 1.0) < 1e-12
    reference, _ = Rotation.align_vectors(pose0, pose1)
    w = np.full(30, 1 / 30)
    assert _objective(rotation, pose0, pose1, w) <= _objective(reference, pose0, pose1, w) + 1e-12


def test_the_covariance_kernel_is_the_weighted_sum_of_outer_products():
    rng = np.random.default_rng(5)
    pose0, pose1 = rng.normal(size=(50, 3)), rng.normal(size=(50, 3))
    w, c0, c1 = rng.uniform(size=50), rng.normal(size=3), rng.normal(size=3)
    expected = np.einsum("i,ij,ik->jk", w, pose0 - c0, pose1 - c1)
    np.testing.assert_allclose(kernels.cross_covariance(pose0, pose1, w, c0, c1), expected, rtol=1e-13, atol=1e-13)


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 20), st.integers(0, 2**31))
def test_collinear_points_turn_the_shortest_way_onto_their_line(n, seed):
    """The turn about the line is free; the fit takes none: the shortest arc from pose1's line
    to pose0's (turning by the angle between them), and optimal."""
    rng = np.random.default_rng(seed)
    line0, line1 = (v / np.linalg.norm(v) for v in rng.normal(size=(2, 3)))
    s = rng.normal(size=n)
    s[:2] = (-1.0, 1.0)  # at least two distinct points
    pose0, pose1 = s[:, None] * line0, s[:, None] * line1 * 1.7 + rng.normal(size=3)
    fit = RigidAlignment.fit(pose0, pose1)
    w = np.full(n, 1.0 / n)
    reference, _ = Rotation.align_vectors(line0, line1)  # one vector: the shortest arc
    a, b = pose0 - fit.center0, pose1 - fit.center1
    assert _objective(fit.rotation, a, b, w) <= _objective(reference, a, b, w) + 1e-9
    np.testing.assert_allclose(fit.rotation.apply(line1), line0, atol=1e-9)
    assert abs(fit.rotation.magnitude() - np.arccos(np.clip(line0 @ line1, -1.0, 1.0))) < 1e-7


def test_coincident_points_give_the_identity():
    fit = RigidAlignment.fit(np.ones((4, 3)), np.full((4, 3), 2.0))
    assert fit.rotation.magnitude() == 0.0
