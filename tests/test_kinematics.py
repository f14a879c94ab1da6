"""shapespace.kinematics against independent oracles.

Expected values are worked out by hand in the comments, or computed here with the textbook
formulas (Hamilton product of xyzw quaternions, the quaternion rotation matrix, plain matrix
chains) rather than with scipy's Rotation, which the module uses.
"""

import doctest

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shapespace import kinematics
from shapespace.kinematics import (
    bone_octahedra,
    continuous_quaternions,
    forward_kinematics,
    inverse_bind_matrices,
    joint_locals,
    node_transform,
    polar_rotations,
    skin_vertices,
    slerp,
    transform_points,
    tree_order,
    trs_matrix,
    world_matrices,
    world_to_local,
)

H = np.sqrt(0.5)
RZ90 = np.array([0.0, 0.0, H, H])  # xyzw, 90 degrees about z
RX90 = np.array([H, 0.0, 0.0, H])


def qmul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product p * q of xyzw quaternions (..., 4)."""
    pv, pw = p[..., :3], p[..., 3:]
    qv, qw = q[..., :3], q[..., 3:]
    return np.concatenate([pw * qv + qw * pv + np.cross(pv, qv), pw * qw - np.sum(pv * qv, -1, keepdims=True)], -1)


def qmatrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of unit xyzw quaternions (..., 4), the textbook formula."""
    x, y, z, w = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )


def rigid(q: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The 4x4 matrix [R(q) | p]."""
    m = np.eye(4)
    m[:3, :3] = qmatrix(q)
    m[:3, 3] = p
    return m


def unit_quaternions(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    q = rng.normal(size=shape + (4,))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def assert_same_rotation(q: np.ndarray, expected: np.ndarray, atol: float = 1e-12) -> None:
    """q equals expected or -expected, key by key (both describe the same rotation)."""
    q, expected = np.asarray(q), np.asarray(expected)
    apart = np.minimum(np.abs(q - expected).max(axis=-1), np.abs(q + expected).max(axis=-1))
    assert apart.max() <= atol, apart.max()


def random_hierarchy(rng: np.random.Generator, n: int) -> np.ndarray:
    """Parents (n,) of a random forest whose indices are shuffled (parents may come after children)."""
    parents_in_order = np.array([-1] + [int(rng.integers(-1, j)) for j in range(1, n)])
    label = rng.permutation(n)
    parents = np.empty(n, dtype=np.int64)
    parents[label] = np.where(parents_in_order < 0, -1, label[np.maximum(parents_in_order, 0)])
    return parents


def test_doctests_pass():
    assert doctest.testmod(kinematics).failed == 0


# -- forward kinematics from Euler channels ---------------------------------------------------


def test_forward_kinematics_chain_with_quarter_turns():
    # root turns 90 degrees about z; the child at offset (1, 0, 0) lands at Rz90 (1, 0, 0) = (0, 1, 0)
    # and turns 90 degrees about its x; the tip at offset (0, 1, 0) lands at (0, 1, 0) + Rz90 Rx90 (0, 1, 0)
    # = (0, 1, 0) + Rz90 (0, 0, 1) = (0, 1, 1).  Rz90 * Rx90 = (0.5, 0.5, 0.5, 0.5) by the Hamilton product.
    parents = [-1, 0, 1]
    offsets = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    channels = [("Zrotation",), ("Xrotation",), ()]
    positions, rotations = forward_kinematics(parents, offsets, channels, [[0.0, 0.0], [90.0, 90.0]])
    assert positions.shape == (2, 3, 3) and rotations.shape == (2, 3, 4)
    np.testing.assert_allclose(positions[0], [[0, 0, 0], [1, 0, 0], [1, 1, 0]], rtol=0, atol=1e-12)
    np.testing.assert_allclose(rotations[0], np.tile([0, 0, 0, 1.0], (3, 1)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(positions[1], [[0, 0, 0], [0, 1, 0], [0, 1, 1]], rtol=0, atol=1e-12)
    assert_same_rotation(rotations[1], [RZ90, [0.5, 0.5, 0.5, 0.5], [0.5, 0.5, 0.5, 0.5]])


@pytest.mark.parametrize(
    ("names", "values", "child"),
    [
        # Rz90 Ry90 (1, 0, 0) = Rz90 (0, 0, -1) = (0, 0, -1)
        (("Zrotation", "Yrotation", "Xrotation"), [90.0, 90.0, 0.0], [0, 0, -1]),
        # Rx0 Ry90 Rz90 (1, 0, 0) = Ry90 (0, 1, 0) = (0, 1, 0)
        (("Xrotation", "Yrotation", "Zrotation"), [0.0, 90.0, 90.0], [0, 1, 0]),
    ],
)
def test_forward_kinematics_applies_rotation_channels_in_listed_order(names, values, child):
    positions, _ = forward_kinematics([-1, 0], [[0, 0, 0], [1, 0, 0]], [names, ()], [values])
    np.testing.assert_allclose(positions[0, 1], child, rtol=0, atol=1e-12)


def test_forward_kinematics_position_channels_replace_offset_components():
    # root: offset (1, 2, 3) with Yposition 7 -> (1, 7, 3); child: offset (0, 0, 1) with Xposition 5 ->
    # local (5, 0, 1), world (6, 7, 4), turned 90 degrees about z; tip (1, 0, 0) -> (6, 7, 4) + (0, 1, 0).
    parents = [-1, 0, 1]
    offsets = [[1, 2, 3], [0, 0, 1], [1, 0, 0]]
    channels = [("Yposition",), ("Xposition", "Zrotation"), ()]
    positions, rotations = forward_kinematics(parents, offsets, channels, [[7.0, 5.0, 90.0]])
    np.testing.assert_allclose(positions[0], [[1, 7, 3], [6, 7, 4], [6, 8, 4]], rtol=0, atol=1e-12)
    assert_same_rotation(rotations[0], [[0, 0, 0, 1.0], RZ90, RZ90])


def test_forward_kinematics_rejects_bad_hierarchies_and_channels():
    with pytest.raises(ValueError, match=r"joint 0 has parent 1; every parent must come before its children"):
        forward_kinematics([1, -1], np.zeros((2, 3)), [(), ()], np.zeros((1, 0)))
    with pytest.raises(ValueError, match=r"expected motion of shape \(k, 2\) for 2 channels, got \(1, 3\)"):
        forward_kinematics([-1], np.zeros((1, 3)), [("Xrotation", "Yrotation")], np.zeros((1, 3)))
    with pytest.raises(ValueError, match=r"unknown channel 'Wrotation'"):
        forward_kinematics([-1], np.zeros((1, 3)), [("Wrotation",)], np.zeros((1, 1)))
    with pytest.raises(ValueError, match=r"expected offsets \(n, 3\) and n channel lists for n = 2"):
        forward_kinematics([-1, 0], np.zeros((1, 3)), [(), ()], np.zeros((1, 0)))


# -- scene-graph matrices ----------------------------------------------------------------------


def test_trs_matrix_scales_then_rotates_then_translates():
    # Rz90 = [[0, -1, 0], [1, 0, 0], [0, 0, 1]], its columns scaled by (2, 3, 4); the quaternion is given at length 2
    expected = [[0, -3, 0, 1], [2, 0, 0, 2], [0, 0, 4, 3], [0, 0, 0, 1]]
    np.testing.assert_allclose(trs_matrix([1.0, 2, 3], 2 * RZ90, [2.0, 3, 4]), expected, rtol=0, atol=1e-12)


def test_world_matrices_compose_parent_first_in_any_index_order():
    # node 2 is the root, node 0 its child, node 1 the child of node 0
    parents = np.array([2, 0, -1])
    local = np.stack([rigid(RZ90, [1, 0, 0]), rigid([0, 0, 0, 1.0], [1, 0, 0]), rigid([0, 0, 0, 1.0], [0, 0, 5])])
    world = world_matrices(parents, local, [2, 0, 1])
    np.testing.assert_array_equal(world[2], local[2])
    np.testing.assert_allclose(world[0], local[2] @ local[0], rtol=0, atol=1e-12)
    # node 1 sits one unit along node 0's turned x axis: (1, 0, 5) + (0, 1, 0)
    np.testing.assert_allclose(world[1][:3, 3], [1, 1, 5], rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match=r"node 0 comes before its parent 2 in the order"):
        world_matrices(parents, local, [0, 2, 1])
    with pytest.raises(ValueError, match=r"the order leaves out nodes \[1\]"):
        world_matrices(parents, local, [2, 0])


def test_node_transform_of_trs_fills_glTF_defaults_and_normalises_the_rotation():
    matrix, t, r, s = node_transform(rotation=2 * RZ90, scale=[2.0, 3, 4])
    # no translation: the origin; Rz90's columns scaled by (2, 3, 4), as in the trs_matrix test
    np.testing.assert_allclose(matrix, [[0, -3, 0, 0], [2, 0, 0, 0], [0, 0, 4, 0], [0, 0, 0, 1]], rtol=0, atol=1e-12)
    assert t.tolist() == [0.0, 0.0, 0.0] and s.tolist() == [2.0, 3.0, 4.0]
    np.testing.assert_allclose(r, RZ90, rtol=0, atol=1e-15)
    identity = node_transform()
    np.testing.assert_array_equal(identity[0], np.eye(4))
    assert identity[2].tolist() == [0.0, 0.0, 0.0, 1.0] and identity[3].tolist() == [1.0, 1.0, 1.0]


def test_node_transform_of_a_matrix_keeps_it_and_splits_it_into_trs():
    # R = Rz90 (textbook matrix) times the scale (2, 3, 4) on the columns, translation (1, 2, 3)
    given = rigid(RZ90, [1.0, 2, 3]) @ np.diag([2.0, 3, 4, 1])
    matrix, t, r, s = node_transform(given)
    np.testing.assert_array_equal(matrix, given)
    np.testing.assert_allclose(t, [1, 2, 3], rtol=0, atol=0)
    np.testing.assert_allclose(s, [2, 3, 4], rtol=0, atol=1e-12)
    assert_same_rotation(r, RZ90)
    # the TRS rebuilds the matrix
    np.testing.assert_allclose(rigid(r, t) @ np.diag([*s, 1.0]), given, rtol=0, atol=1e-12)


def test_tree_order_puts_parents_first_and_walks_only_the_ancestors():
    # node 3 is a root; 2 its child; 0 the child of 2; 1 the child of 0; 4 a root alone
    parents = np.array([2, 0, 3, -1, -1])
    assert tree_order(parents) == [3, 4, 2, 0, 1]  # depth 0: 3, 4; depth 1: 2; depth 2: 0; depth 3: 1
    assert tree_order(parents, [0]) == [3, 2, 0]
    assert tree_order(parents, [1, 4, 0]) == [3, 4, 2, 0, 1]
    assert tree_order(parents, []) == []
    with pytest.raises(ValueError, match=r"the parents have a cycle through node"):
        tree_order(np.array([1, 2, 0, -1]), [3, 0])


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), n=st.integers(1, 9), k=st.integers(1, 3))
def test_tree_order_is_parents_first_in_random_forests(seed, n, k):
    rng = np.random.default_rng(seed)
    parents = random_hierarchy(rng, n)
    nodes = [int(v) for v in rng.choice(n, size=int(rng.integers(1, n + 1)), replace=False)]
    order = tree_order(parents, nodes)
    expected = set()
    for node in nodes:  # the nodes and every ancestor, by walking up
        while node >= 0:
            expected.add(node)
            node = int(parents[node])
    assert sorted(order) == sorted(expected) and len(order) == len(expected)
    place = {node: i for i, node in enumerate(order)}
    assert all(parents[node] < 0 or place[int(parents[node])] < place[node] for node in order)


def test_joint_locals_by_hand():
    # node 0: a static root scaled by 2 and shifted by (0, 0, 1); node 1: a joint under it; node 2: a joint
    # under node 1. World pose of joint 1: (2, 0, 1) turned by Rz90; of joint 2: (2, 2, 1), unturned.
    # Joint 1's local translation undoes the root: ((2, 0, 1) - (0, 0, 1)) / 2 = (1, 0, 0); its rotation is
    # Rz90 (the root's polar rotation is the identity). Joint 2's parent world is root @ [Rz90 | (1, 0, 0)] with
    # joint 1's own scale (1, 1, 1): the point (2, 2, 1) is (2, 2, 0) / 2 = (1, 1, 0) in the root, and
    # Rz90^-1 ((1, 1, 0) - (1, 0, 0)) = Rz90^-1 (0, 1, 0) = (1, 0, 0); its rotation Rz90^-1 * identity.
    root = np.diag([2.0, 2, 2, 1])
    root[2, 3] = 1.0
    rest = np.stack([root, np.eye(4), np.eye(4)])
    positions = np.array([[[2.0, 0, 1], [2, 2, 1]]])
    rotations = np.array([[RZ90, [0, 0, 0, 1.0]]])
    t, q = joint_locals(np.array([-1, 0, 1]), rest, [1, 2], positions, rotations, np.ones((2, 3)))
    np.testing.assert_allclose(t[0], [[1, 0, 0], [1, 0, 0]], rtol=0, atol=1e-12)
    assert_same_rotation(q[0, 0], RZ90)
    assert_same_rotation(q[0, 1], [0, 0, -H, H])


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), n=st.integers(2, 8), k=st.integers(1, 3))
def test_joint_locals_put_every_joint_at_its_world_pose(seed, n, k):
    """World matrices chained by hand from the returned locals (static nodes with their rest matrices,
    scaled and turned) place each joint at its position with its rotation (the polar rotation of its
    matrix without its own scale), in every frame."""
    rng = np.random.default_rng(seed)
    parents = random_hierarchy(rng, n)
    rest = np.stack([rigid(q, p) @ np.diag([*rng.uniform(0.5, 2.0, 3), 1.0])
                     for q, p in zip(unit_quaternions(rng, (n,)), rng.normal(size=(n, 3)))])
    joints = [int(v) for v in rng.choice(n, size=int(rng.integers(1, n + 1)), replace=False)]
    positions = rng.normal(size=(k, len(joints), 3))
    rotations = unit_quaternions(rng, (k, len(joints)))
    scales = rng.uniform(0.5, 2.0, size=(len(joints), 3))
    t, q = joint_locals(parents, rest, joints, positions, rotations, scales)
    joint_of = {node: j for j, node in enumerate(joints)}
    for f in range(k):
        def world(node: int) -> np.ndarray:
            if node in joint_of:
                j = joint_of[node]
                local = rigid(q[f, j], t[f, j]) @ np.diag([*scales[j], 1.0])
            else:
                local = rest[node]
            return local if parents[node] < 0 else world(int(parents[node])) @ local
        for node, j in joint_of.items():
            matrix = world(node)
            np.testing.assert_allclose(matrix[:3, 3], positions[f, j], rtol=0, atol=1e-9)
            # without its own scale the joint's matrix is P R_local, P its parent's world matrix; with P = Q H
            # (polar), P R_local = (Q R_local)(R_local^T H R_local), so its polar factor is Q R_local: the pose's
            u, _, vt = np.linalg.svd(matrix[:3, :3] @ np.diag(1.0 / scales[j]))
            np.testing.assert_allclose(u @ vt, qmatrix(rotations[f, j]), rtol=0, atol=1e-9)


def test_transform_points_applies_the_affine_map():
    matrix = rigid(RZ90, [1, 2, 3])
    # Rz90 (1, 0, 0) = (0, 1, 0) and Rz90 (0, 0, 2) = (0, 0, 2), then shifted by (1, 2, 3)
    np.testing.assert_allclose(transform_points(matrix, np.array([[1.0, 0, 0], [0, 0, 2]])),
                               [[1, 3, 3], [1, 2, 5]], rtol=0, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_polar_factor_of_rotation_times_symmetric_positive_is_the_rotation(seed):
    rng = np.random.default_rng(seed)
    r = unit_quaternions(rng, (5,))
    basis = qmatrix(unit_quaternions(rng, (5,)))
    stretch = rng.uniform(0.5, 3.0, size=(5, 3))
    s = basis @ (stretch[:, :, None] * basis.transpose(0, 2, 1))  # symmetric, eigenvalues in [0.5, 3]
    q = polar_rotations(qmatrix(r) @ s)
    assert_same_rotation(q, r, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_polar_factor_of_a_mirror_is_the_nearest_proper_rotation(seed):
    rng = np.random.default_rng(seed)
    r = unit_quaternions(rng, (5,))
    # R diag(2, 3, -1): the mirrored axis has the smallest singular value, so flipping it back gives R
    q = polar_rotations(qmatrix(r) @ np.diag([2.0, 3.0, -1.0]))
    assert_same_rotation(q, r, atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(qmatrix(q)), 1.0, rtol=0, atol=1e-12)


def test_slerp_halfway_and_independent_of_key_signs():
    # halfway from the identity to Rz90 is Rz45 = (0, 0, sin 22.5, cos 22.5)
    half = np.array([0, 0, np.sin(np.pi / 8), np.cos(np.pi / 8)])
    identity = np.array([0, 0, 0, 1.0])
    assert_same_rotation(slerp(identity, RZ90, 0.5), half)
    assert_same_rotation(slerp(3 * identity, -2 * RZ90, 0.5), half)
    assert_same_rotation(slerp(identity, RZ90, 0.0), identity)
    assert_same_rotation(slerp(identity, RZ90, 1.0), RZ90)


# -- skinning ----------------------------------------------------------------------------------


def skinning_case(seed: int):
    rng = np.random.default_rng(seed)
    vertices = rng.normal(size=(6, 3))
    worlds = np.stack([rigid(q, p) for q, p in zip(unit_quaternions(rng, (3,)), rng.normal(size=(3, 3)))])
    binds = [(q, p) for q, p in zip(unit_quaternions(rng, (3,)), rng.normal(size=(3, 3)))]
    # inverse of [Rb | pb] by hand: x -> Rb^T (x - pb)
    inverse_binds = np.stack([np.block([[qmatrix(q).T, -(qmatrix(q).T @ p)[:, None]], [np.zeros((1, 3)), 1]])
                              for q, p in binds])
    return rng, vertices, worlds, binds, inverse_binds


def moved(world: np.ndarray, bind: tuple[np.ndarray, np.ndarray], v: np.ndarray) -> np.ndarray:
    """v carried rigidly from the bind pose to `world`: R (Rb^T (v - pb)) + t."""
    q, p = bind
    return world[:3, :3] @ (qmatrix(q).T @ (v - p)) + world[:3, 3]


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_skinning_with_one_joint_per_vertex_is_that_joints_rigid_motion(seed):
    rng, vertices, worlds, binds, inverse_binds = skinning_case(seed)
    joints = np.stack([rng.integers(0, 3, size=6), rng.integers(0, 3, size=6)], axis=1)
    weights = np.tile([1.0, 0.0], (6, 1))
    skinned = skin_vertices(vertices, joints, weights, worlds, inverse_binds)
    expected = [moved(worlds[j], binds[j], v) for v, j in zip(vertices, joints[:, 0])]
    np.testing.assert_allclose(skinned, expected, rtol=0, atol=1e-12)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_skinning_with_blended_weights_is_the_weighted_sum(seed):
    rng, vertices, worlds, binds, inverse_binds = skinning_case(seed)
    joints = np.tile([0, 2, 1], (6, 1))
    weights = rng.dirichlet([1.0, 1.0, 1.0], size=6)
    skinned = skin_vertices(vertices, joints, weights, worlds, inverse_binds)
    expected = [sum(w[i] * moved(worlds[joints[0, i]], binds[joints[0, i]], v) for i in range(3))
                for v, w in zip(vertices, weights)]
    np.testing.assert_allclose(skinned, expected, rtol=0, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31), n=st.integers(1, 6))
def test_inverse_bind_matrix_times_world_matrix_is_identity(seed, n):
    rng = np.random.default_rng(seed)
    q, p = unit_quaternions(rng, (n,)), rng.uniform(-10, 10, size=(n, 3))
    inverse = inverse_bind_matrices(q, p)
    world = np.stack([rigid(q[j], p[j]) for j in range(n)])
    np.testing.assert_allclose(inverse @ world, np.broadcast_to(np.eye(4), (n, 4, 4)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(world @ inverse, np.broadcast_to(np.eye(4), (n, 4, 4)), rtol=0, atol=1e-12)


# -- world <-> local joint transforms ------------------------------------------------------------


def test_world_to_local_by_hand():
    # both joints turned 90 degrees about z; the child one unit along world y from the root, which
    # is one unit along the root's own x axis; the child is not turned relative to the root.
    positions = np.array([[[1.0, 0, 0], [1, 1, 0]]])
    rotations = np.array([[RZ90, RZ90]])
    t, q = world_to_local(np.array([-1, 0]), positions, rotations)
    np.testing.assert_allclose(t[0], [[1, 0, 0], [1, 0, 0]], rtol=0, atol=1e-12)
    assert_same_rotation(q[0], [RZ90, [0, 0, 0, 1.0]])


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 2**31), n=st.integers(1, 9), k=st.integers(1, 3))
def test_world_to_local_to_world_round_trip(seed, n, k):
    rng = np.random.default_rng(seed)
    parents = random_hierarchy(rng, n)
    positions = rng.uniform(-1, 1, size=(k, n, 3))
    rotations = unit_quaternions(rng, (k, n))
    t, q = world_to_local(parents, positions, rotations)
    # rebuild the world poses root first: p = p_parent + R_parent t, q = q_parent * q_local
    world_p, world_q = np.empty_like(positions), np.empty_like(rotations)
    pending = list(np.flatnonzero(parents < 0))
    while pending:
        j = pending.pop()
        parent = parents[j]
        if parent < 0:
            world_p[:, j], world_q[:, j] = t[:, j], q[:, j]
        else:
            world_p[:, j] = world_p[:, parent] + np.einsum("kij,kj->ki", qmatrix(world_q[:, parent]), t[:, j])
            world_q[:, j] = qmul(world_q[:, parent], q[:, j])
        pending.extend(np.flatnonzero(parents == j))
    np.testing.assert_allclose(world_p, positions, rtol=0, atol=1e-12)
    assert_same_rotation(world_q, rotations, atol=1e-12)


# -- quaternion continuity ----------------------------------------------------------------------


def test_continuity_by_hand():
    keys = np.array([[[0, 0, 0, 2.0]], [[0, 0, 0, -1.0]], [[0, 0, 1.0, -1.0]], [[0, 0, -1.0, 0]]])
    out = continuous_quaternions(keys)
    # normalised: (0, 0, 0, 1); the second key has dot -1 with it and flips to (0, 0, 0, 1); the third,
    # (0, 0, h, -h), has dot -h and flips to (0, 0, -h, h); the fourth has dot +h with that and stays.
    np.testing.assert_allclose(out[:, 0], [[0, 0, 0, 1], [0, 0, 0, 1], [0, 0, -H, H], [0, 0, -1, 0]], rtol=0,
                               atol=1e-15)
    previous = np.array([[0, 0, 0, -1.0]])
    np.testing.assert_allclose(continuous_quaternions(keys[:1], previous)[0, 0], [0, 0, 0, -1], rtol=0, atol=0)


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 2**31), steps=st.integers(1, 8), n=st.integers(1, 5), with_previous=st.booleans())
def test_continuity_keeps_each_rotation_and_never_flips_hemisphere(seed, steps, n, with_previous):
    rng = np.random.default_rng(seed)
    keys = unit_quaternions(rng, (steps, n)) * rng.uniform(0.5, 2.0, size=(steps, n, 1))
    previous = unit_quaternions(rng, (n,)) if with_previous else None
    out = continuous_quaternions(keys, previous)
    assert out.shape == keys.shape
    assert_same_rotation(out, keys / np.linalg.norm(keys, axis=-1, keepdims=True), atol=1e-15)
    assert (np.sum(out[1:] * out[:-1], axis=-1) >= 0).all()
    if previous is not None:
        assert (np.sum(out[0] * previous, axis=-1) >= 0).all()
    else:
        np.testing.assert_allclose(out[0], keys[0] / np.linalg.norm(keys[0], axis=-1, keepdims=True), rtol=0,
                                   atol=0)


# -- bone display mesh ---------------------------------------------------------------------------


def signed_volume(vertices: np.ndarray, triangles: np.ndarray) -> float:
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    return float(np.sum(a * np.cross(b, c)) / 6.0)


def test_bone_octahedron_by_hand():
    # bone of length 2 along +y from (1, 1, 1): helper axis x, side = y x x = (0, 0, -1), up = y x side =
    # (-1, 0, 0); ring at a fifth (0.4) with radius a tenth (0.2); volume = base area 0.08 * height 2 / 3,
    # positive when every face is wound outwards (no vertex at the origin, so every face counts)
    vertices, joints, triangles = bone_octahedra(np.array([-1, 0]), np.array([[1.0, 1, 1], [1, 3, 1]]))
    expected = np.array([[0, 0, 0], [0, 0.4, -0.2], [-0.2, 0.4, 0], [0, 0.4, 0.2], [0.2, 0.4, 0], [0, 2, 0]]) + 1
    np.testing.assert_allclose(vertices, expected, rtol=0, atol=1e-12)
    assert joints.tolist() == [0, 0, 0, 0, 0, 1]
    assert triangles.shape == (8, 3) and sorted(set(triangles.ravel().tolist())) == list(range(6))
    np.testing.assert_allclose(signed_volume(vertices, triangles), 0.16 / 3, rtol=0, atol=1e-12)


def test_bone_octahedra_for_zero_length_bones_and_a_lone_joint():
    # the zero-length bone 1 -> 2 gets size 0.2 * 3 (the median proper bone), pointing along +y
    vertices, joints, _ = bone_octahedra(np.array([-1, 0, 1]), np.array([[0.0, 0, 0], [3, 0, 0], [3, 0, 0]]))
    np.testing.assert_allclose(vertices[11], [3, 0.6, 0], rtol=0, atol=1e-12)
    assert joints[6:].tolist() == [1, 1, 1, 1, 1, 2]
    # a lone joint has no bone length and no extent: size 0.2
    vertices, joints, triangles = bone_octahedra(np.array([-1]), np.array([[1.0, 1, 1]]))
    np.testing.assert_allclose(vertices[[0, 5]], [[1, 1, 1], [1, 1.2, 1]], rtol=0, atol=1e-12)
    assert joints.tolist() == [0] * 6
    assert signed_volume(vertices, triangles) > 0
