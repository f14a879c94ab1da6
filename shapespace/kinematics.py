"""Kinematics of joint hierarchies: the one place for rotations, transforms and skinning.

Readers (glTF skins, BVH clips), writers (glTF joint animations, the joint nodes of a glTF
written back) and the morphs share these array functions, so a convention (quaternions xyzw as
scipy's `Rotation`, world = parent * local, 4x4 matrices acting on column vectors) is written once.  The file modules keep the
parsing and the checks of what they read, and call these for the geometry.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
from scipy.spatial.transform import Rotation, Slerp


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


def forward_kinematics(
    parents: np.ndarray, offsets: np.ndarray, channels: Sequence[Sequence[str]], motion: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """World positions and rotations of a hierarchy posed by BVH-style Euler channels.

    Parameters
    ----------
    parents : (n,) int, ``-1`` for a root; every parent comes before its children.
    offsets : (n, 3) float, each joint's position in its parent's frame at rest.
    channels : n sequences of channel names (``"Xposition"`` ... ``"Zrotation"``), one per joint.
    motion : (k, c) float, c the total channel count; the columns of joint j form one
        contiguous block in the order of ``channels[j]``, rotations in degrees.

    Returns
    -------
    positions : (k, n, 3) world joint positions.
    rotations : (k, n, 4) world joint rotations, unit quaternions xyzw.

    A joint's rotation channels are intrinsic rotations in the listed order (``Zrotation
    Xrotation`` is ``Rz @ Rx``, the child frame in the parent frame); a position channel
    replaces that component of the joint's offset.  World = parent world * local.

    >>> p, q = forward_kinematics([-1, 0], [[0, 0, 0], [1, 0, 0]], [("Zrotation",), ()], [[90.0]])
    >>> np.round(p[0, 1], 12).tolist()
    [0.0, 1.0, 0.0]
    """
    parents = np.asarray(parents, dtype=np.int64)
    offsets = np.asarray(offsets, dtype=np.float64)
    motion = np.asarray(motion, dtype=np.float64)
    n = parents.shape[0]
    if offsets.shape != (n, 3) or len(channels) != n:
        raise ValueError(f"expected offsets (n, 3) and n channel lists for n = {n} parents, got {offsets.shape}, "
                         f"{len(channels)}")
    width = sum(len(names) for names in channels)
    if motion.ndim != 2 or motion.shape[1] != width:
        raise ValueError(f"expected motion of shape (k, {width}) for {width} channels, got {motion.shape}")
    late = np.flatnonzero(parents >= np.arange(n))
    if late.size:
        j = int(late[0])
        raise ValueError(f"joint {j} has parent {int(parents[j])}; every parent must come before its children")
    k = motion.shape[0]
    positions = np.empty((k, n, 3))
    rotations = np.empty((k, n, 4))
    world: list[Rotation] = []
    start = 0
    for j in range(n):
        columns = motion[:, start : start + len(channels[j])]
        start += len(channels[j])
        translation, local = _channel_transform(offsets[j], channels[j], columns)
        parent = int(parents[j])
        if parent < 0:
            world.append(local)
            positions[:, j] = translation
        else:
            world.append(world[parent] * local)
            positions[:, j] = positions[:, parent] + world[parent].apply(translation)
        rotations[:, j] = world[j].as_quat()
    return positions, rotations


def _channel_transform(offset: np.ndarray, names: Sequence[str], columns: np.ndarray) -> tuple[np.ndarray, Rotation]:
    """One joint's local translations (k, 3) and stacked local Rotation (k,) from its channel
    columns (k, len(names)): positions replace offset components, rotations compose in order."""
    k = columns.shape[0]
    translation = np.repeat(offset[None, :], k, axis=0)
    axes, angles = "", []
    for c, channel in enumerate(names):
        axis, kind = channel[:1], channel[1:]
        if axis not in ("X", "Y", "Z") or kind not in ("position", "rotation"):
            raise ValueError(f"unknown channel {channel!r}; expected X, Y or Z followed by 'position' or 'rotation'")
        if kind == "position":
            translation[:, "XYZ".index(axis)] = columns[:, c]
        else:
            axes += axis
            angles.append(columns[:, c])
    local = Rotation.from_euler(axes, np.stack(angles, axis=1), degrees=True) if axes else Rotation.identity(k)
    return translation, local


def trs_matrix(translation: np.ndarray, rotation: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """The 4x4 matrix T * R * S of a scene node (glTF order: scale first, translation last).

    Parameters
    ----------
    translation : (3,) ; rotation : (4,) xyzw quaternion of any non-zero length (it is
        normalised); scale : (3,) per-axis factors.

    Returns
    -------
    (4, 4) float64 affine matrix acting on column vectors.

    >>> trs_matrix([1.0, 2, 3], [0, 0, 0, 2.0], [2.0, 1, 1])[:3].tolist()
    [[2.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 2.0], [0.0, 0.0, 1.0, 3.0]]
    """
    rotation = np.asarray(rotation, dtype=np.float64)
    norm = float(np.linalg.norm(rotation))
    matrix = np.eye(4)
    matrix[:3, :3] = Rotation.from_quat(rotation / norm).as_matrix() * np.asarray(scale, dtype=np.float64)[None, :]
    matrix[:3, 3] = translation
    return matrix


def node_transform(
    matrix: np.ndarray | None = None,
    translation: np.ndarray | None = None,
    rotation: np.ndarray | None = None,
    scale: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A scene node's local transform both ways: its 4x4 matrix and its translation, rotation, scale.

    Parameters
    ----------
    matrix : (4, 4) affine matrix acting on column vectors, or None for a node given by TRS; with a
        matrix, its columns' lengths are the scale and its polar rotation (`polar_rotations`) the
        rotation: the TRS that replaces the matrix of a node to be animated (glTF animates TRS only).
    translation : (3,), rotation : (4,) xyzw of any non-zero length, scale : (3,); glTF's defaults
        (none, identity, one) where None. Ignored when `matrix` is given.

    Returns
    -------
    matrix (4, 4) T * R * S (`trs_matrix`) or the given one; translation (3,); rotation (4,) unit xyzw;
    scale (3,).

    >>> m, t, r, s = node_transform(translation=[1.0, 2, 3], rotation=[0, 0, 0, 2.0])
    >>> m[:3, 3].tolist(), r.tolist(), s.tolist()
    ([1.0, 2.0, 3.0], [0.0, 0.0, 0.0, 1.0], [1.0, 1.0, 1.0])
    >>> node_transform(matrix=np.diag([2.0, 3, 4, 1]))[3].tolist()
    [2.0, 3.0, 4.0]
    """
    if matrix is not None:
        matrix = np.asarray(matrix, dtype=np.float64)
        scale = np.linalg.norm(matrix[:3, :3], axis=0)
        return matrix, matrix[:3, 3].copy(), polar_rotations(matrix[None, :3, :3])[0], scale
    t = np.asarray([0.0, 0.0, 0.0] if translation is None else translation, dtype=np.float64)
    r = np.asarray([0.0, 0.0, 0.0, 1.0] if rotation is None else rotation, dtype=np.float64)
    s = np.asarray([1.0, 1.0, 1.0] if scale is None else scale, dtype=np.float64)
    return trs_matrix(t, r, s), t, r / np.linalg.norm(r), s


def tree_order(parents: np.ndarray, nodes: Sequence[int] | None = None) -> list[int]:
    """`nodes` (all of them when None) and their ancestors, each once, every parent before its children:
    by depth, then by index.

    parents : (n,) int, ``-1`` for a root, in any index order (a parent may come after its child);
        a cycle raises ValueError.

    >>> tree_order(np.array([2, -1, 1, -1]), [0])
    [1, 2, 0]
    """
    parents = np.asarray(parents, dtype=np.int64)
    depth: dict[int, int] = {}
    for node in range(len(parents)) if nodes is None else nodes:
        chain: list[int] = []
        on_chain: set[int] = set()
        node = int(node)
        while node >= 0 and node not in depth:
            if node in on_chain:
                raise ValueError(f"the parents have a cycle through node {node}")
            chain.append(node)
            on_chain.add(node)
            node = int(parents[node])
        below = depth[node] if node >= 0 else -1
        for up in reversed(chain):
            below += 1
            depth[up] = below
    return sorted(depth, key=lambda n: (depth[n], n))


def world_matrices(parents: np.ndarray, local: np.ndarray, order: Sequence[int]) -> np.ndarray:
    """World matrices (n, 4, 4) of a node hierarchy: world = parent world @ local.

    Parameters
    ----------
    parents : (n,) int, ``-1`` for a root.
    local : (n, 4, 4) each node's matrix in its parent's frame.
    order : the n node indices, every parent before its children (parents need not have
        smaller indices than their children).

    >>> shift = np.eye(4); shift[0, 3] = 1.0
    >>> float(world_matrices([1, -1], np.stack([shift, shift]), [1, 0])[0, 0, 3])
    2.0
    """
    parents = np.asarray(parents, dtype=np.int64)
    world = np.empty((len(parents), 4, 4))
    done = np.zeros(len(parents), dtype=bool)
    for n in order:
        parent = parents[n]
        if parent >= 0 and not done[parent]:
            raise ValueError(f"node {n} comes before its parent {int(parent)} in the order")
        world[n] = local[n] if parent < 0 else world[parent] @ local[n]
        done[n] = True
    if not done.all():
        raise ValueError(f"the order leaves out nodes {np.flatnonzero(~done)[:10].tolist()}")
    return world


def joint_locals(
    parents: np.ndarray,
    rest: np.ndarray,
    joints: Sequence[int],
    positions: np.ndarray,
    rotations: np.ndarray,
    scales: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Local translations and rotations of the joint nodes of a node tree that put each joint at its
    world position with its world rotation, in every frame: a skin's joints posed from world poses.

    Parameters
    ----------
    parents : (N,) int, ``-1`` for a root, any index order.
    rest : (N, 4, 4) each node's local matrix; the nodes that are not joints keep it in every frame
        (only the rows of the joints' ancestors are read).
    joints : the J joint node indices.
    positions : (k, J, 3) world joint positions; rotations : (k, J, 4) world joint rotations, xyzw.
    scales : (J, 3) each joint's own scale, kept.

    Returns
    -------
    translations : (k, J, 3), the world position in the parent node's world frame of that frame
        (its inverse matrix, so a scaled or sheared ancestor is undone exactly).
    local_rotations : (k, J, 4) xyzw, inv(polar rotation of the parent's world matrix) * rotation,
        not made sign-continuous.

    Only the joints and their ancestors are visited, parents first (`tree_order`).

    >>> shift = np.eye(4); shift[:3, 3] = [0.0, 1.0, 0.0]
    >>> t, q = joint_locals(np.array([-1, 0]), np.stack([shift, np.eye(4)]), [1],
    ...                     np.array([[[0.0, 3.0, 0.0]]]), np.array([[[0, 0, 0, 1.0]]]), np.ones((1, 3)))
    >>> t.tolist(), q.tolist()
    ([[[0.0, 2.0, 0.0]]], [[[0.0, 0.0, 0.0, 1.0]]])
    """
    k = positions.shape[0]
    joint_of = {int(node): j for j, node in enumerate(joints)}
    world: dict[int, np.ndarray] = {}
    translations = np.empty((k, len(joints), 3))
    local_rotations = np.empty((k, len(joints), 4))
    for node in tree_order(parents, list(joint_of)):
        parent = int(parents[node])
        parent_world = world[parent] if parent >= 0 else np.broadcast_to(np.eye(4), (k, 4, 4))
        if node not in joint_of:
            world[node] = parent_world @ rest[node]
            continue
        j = joint_of[node]
        inverse = np.linalg.inv(parent_world)
        translations[:, j] = np.einsum("kij,kj->ki", inverse[:, :3, :3], positions[:, j]) + inverse[:, :3, 3]
        parent_rotation = Rotation.from_quat(polar_rotations(parent_world[:, :3, :3]))
        local = parent_rotation.inv() * Rotation.from_quat(rotations[:, j])
        local_rotations[:, j] = local.as_quat()
        own = np.zeros((k, 4, 4))
        own[:, :3, :3] = local.as_matrix() * scales[j][None, None, :]
        own[:, :3, 3] = translations[:, j]
        own[:, 3, 3] = 1.0
        world[node] = parent_world @ own
    return translations, local_rotations


def transform_points(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Points (m, 3) mapped by an affine (4, 4) matrix: ``points @ A.T + t``.

    >>> transform_points(np.diag([2.0, 2, 2, 1]), np.array([[1.0, 0, 0]])).tolist()
    [[2.0, 0.0, 0.0]]
    """
    return points @ matrix[:3, :3].T + matrix[:3, 3]


def polar_rotations(linear: np.ndarray) -> np.ndarray:
    """Unit quaternions (n, 4), xyzw, of the rotation parts of linear maps (n, 3, 3).

    The rotation is the orthogonal polar factor U V^T of the SVD U S V^T, which removes scale
    and shear.  When that factor is a mirror (det -1, from a negative scale), the singular
    vector of the smallest singular value is flipped, giving the nearest proper rotation.

    >>> polar_rotations(np.diag([2.0, 3.0, 4.0])[None]).tolist()
    [[0.0, 0.0, 0.0, 1.0]]
    """
    u, _, vt = np.linalg.svd(linear)
    flip = np.linalg.det(u @ vt) < 0
    u[flip, :, 2] *= -1.0
    return Rotation.from_matrix(u @ vt).as_quat()


def slerp(q0: np.ndarray, q1: np.ndarray, fraction: float) -> np.ndarray:
    """The rotation (4,) xyzw a ``fraction`` of the shortest way from q0 to q1 (4,) xyzw.

    Both keys are normalised first and must have non-zero length; q and -q are the same
    rotation, so the result does not depend on the keys' signs.

    >>> np.round(slerp(np.array([0, 0, 0, 1.0]), np.array([0, 0, 1.0, 0]), 0.5), 12).tolist()
    [0.0, 0.0, 0.707106781187, 0.707106781187]
    """
    pair = np.stack([q0, q1])
    unit = pair / np.linalg.norm(pair, axis=1)[:, None]
    return Slerp([0.0, 1.0], Rotation.from_quat(unit))([fraction]).as_quat()[0]


def skin_vertices(
    vertices: np.ndarray,
    joints: np.ndarray,
    weights: np.ndarray,
    joint_worlds: np.ndarray,
    inverse_binds: np.ndarray,
) -> np.ndarray:
    """Linear blend skinning: each vertex moved by the weighted sum of its joints' matrices.

    Parameters
    ----------
    vertices : (m, 3) bind-pose positions.
    joints : (m, w) int joint indices per vertex; weights : (m, w), rows summing to 1.
    joint_worlds : (J, 4, 4) current world matrices of the joints.
    inverse_binds : (J, 4, 4) inverses of the joints' bind-pose world matrices.

    Returns
    -------
    (m, 3) skinned positions, sum_i weights[v, i] * (W @ B^-1)[joints[v, i]] applied to v.

    >>> move = np.eye(4); move[:3, 3] = [0.0, 2.0, 0.0]
    >>> skin_vertices(np.zeros((1, 3)), np.array([[0, 1]]), np.array([[0.5, 0.5]]),
    ...               np.stack([np.eye(4), move]), np.stack([np.eye(4), np.eye(4)])).tolist()
    [[0.0, 1.0, 0.0]]
    """
    homogeneous = np.hstack([vertices, np.ones((len(vertices), 1))])
    joint_matrices = joint_worlds @ inverse_binds
    blended = np.einsum("ni,nijk->njk", weights, joint_matrices[joints])
    return np.einsum("njk,nk->nj", blended, homogeneous)[:, :3]


def world_to_local(
    parents: np.ndarray, positions: np.ndarray, rotations: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Joint transforms relative to the parent joint, from world poses.

    Parameters
    ----------
    parents : (n,) int, ``-1`` for a root (any index order).
    positions : (k, n, 3) world joint positions; rotations : (k, n, 4) world rotations xyzw.

    Returns
    -------
    translations : (k, n, 3), inv(parent rotation) applied to (p - p_parent).
    local_rotations : (k, n, 4) xyzw, inv(parent rotation) * rotation.
    A root's local transform is its world transform.

    >>> t, q = world_to_local(np.array([-1, 0]), np.array([[[0, 0, 0], [0, 1.0, 0]]]),
    ...                       np.array([[[0, 0, np.sqrt(0.5), np.sqrt(0.5)]] * 2]))
    >>> np.round(t[0, 1], 12).tolist(), np.round(q[0, 1], 12).tolist()
    ([1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0])
    """
    parents = np.asarray(parents, dtype=np.int64)
    k, n = positions.shape[:2]
    parent_or_self = np.where(parents < 0, np.arange(n), parents)
    is_root = parents < 0
    parent_pos = np.where(is_root[None, :, None], 0.0, positions[:, parent_or_self])
    world = Rotation.from_quat(rotations.reshape(-1, 4))
    parent_quat = rotations[:, parent_or_self]
    parent_quat[:, is_root] = (0.0, 0.0, 0.0, 1.0)
    parent_inv = Rotation.from_quat(parent_quat.reshape(-1, 4)).inv()
    translations = parent_inv.apply((positions - parent_pos).reshape(-1, 3)).reshape(k, n, 3)
    local_rotations = (parent_inv * world).as_quat().reshape(k, n, 4)
    return translations, local_rotations


def inverse_bind_matrices(rotations: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Inverses (n, 4, 4) of the rigid bind matrices [R | p], in closed form [R^T | -R^T p].

    Parameters
    ----------
    rotations : (n, 4) xyzw world joint rotations (normalised here); positions : (n, 3).

    >>> inverse_bind_matrices(np.array([[0, 0, 0, 1.0]]), np.array([[1.0, 2, 3]]))[0, :3, 3].tolist()
    [-1.0, -2.0, -3.0]
    """
    rot_t = Rotation.from_quat(rotations).as_matrix().transpose(0, 2, 1)
    matrices = np.zeros((rot_t.shape[0], 4, 4))
    matrices[:, :3, :3] = rot_t
    matrices[:, :3, 3] = -np.einsum("nij,nj->ni", rot_t, positions)
    matrices[:, 3, 3] = 1.0
    return matrices


def bone_octahedra(parents: np.ndarray, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A display mesh of a skeleton: one octahedron per bone, rigidly bound to its joints.

    Parameters
    ----------
    parents : (n,) int, ``-1`` for a root; positions : (n, 3) joint positions.

    Returns
    -------
    vertices : (6 b, 3), b the bone count (parent-child pairs, in child order): per bone the
        parent tip, a ring of four at a fifth of the bone (radius a tenth), the child tip.
    joints : (6 b,) the joint each vertex follows: the parent, except the child tip.
    triangles : (8 b, 3) vertex indices, wound outwards.

    A zero-length bone, or the lone joint of a skeleton without bones, gets a small octahedron
    of the skeleton's typical bone size (pointing along +y), so no vertex is computed from a
    zero direction.

    >>> v, j, f = bone_octahedra(np.array([-1, 0]), np.array([[0, 0, 0], [0, 1.0, 0]]))
    >>> v.shape, j.tolist(), f.shape
    ((6, 3), [0, 0, 0, 0, 0, 1], (8, 3))
    """
    parents = np.asarray(parents, dtype=np.int64)
    root = int(np.flatnonzero(parents < 0)[0])
    bones = [(int(p), j) for j, p in enumerate(parents) if p >= 0] or [(root, root)]
    start = np.array([a for a, _ in bones])
    end = np.array([b for _, b in bones])
    delta = positions[end] - positions[start]
    length = np.linalg.norm(delta, axis=1)
    extent = float(np.linalg.norm(positions.max(axis=0) - positions.min(axis=0)))
    tiny = 1e-9 * max(extent, 1.0)
    proper = length > tiny
    typical = float(np.median(length[proper])) if proper.any() else (extent if extent > tiny else 1.0)
    size = np.where(proper, length, 0.2 * typical)
    axis = np.zeros_like(delta)
    axis[:, 1] = 1.0
    axis[proper] = delta[proper] / length[proper, None]
    helper = np.eye(3)[np.argmin(np.abs(axis), axis=1)]
    side = np.cross(axis, helper)
    side /= np.linalg.norm(side, axis=1, keepdims=True)
    up = np.cross(axis, side)
    radius = (0.1 * size)[:, None]
    centre = positions[start] + 0.2 * size[:, None] * axis
    ring = [centre + radius * side, centre + radius * up, centre - radius * side, centre - radius * up]
    tips = [positions[start], positions[start] + size[:, None] * axis]
    vertices = np.stack([tips[0], *ring, tips[1]], axis=1).reshape(-1, 3)
    joints = np.stack([start, start, start, start, start, end], axis=1).reshape(-1)
    local = []
    for i in range(4):
        a, b = 1 + i, 1 + (i + 1) % 4
        local.append((0, b, a))
        local.append((5, a, b))
    triangles = (np.arange(len(bones))[:, None, None] * 6 + np.array(local)[None]).reshape(-1, 3)
    return vertices, joints, triangles
