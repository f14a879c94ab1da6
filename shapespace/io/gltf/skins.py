"""Poses of a glTF skin at animation times: its joints as a skeleton (`read_skin_poses`), or the
mesh it deforms, skinned on the CPU (`skin_mesh`); `animation_info` lists the animations to
choose from.

Between two sampled times every `skin_mesh` keyframe is a ground-truth in-between frame for the
tests and benchmarks.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ... import kinematics
from ...errors import LimitExceededError
from ..errors import guard
from .document import Document


@dataclass(frozen=True, eq=False)
class SkinPoses:
    """A skin's joints at several animation times.

    ``names`` and ``parents`` follow ``skin.joints``; ``parents[j]`` is the position in that list
    of the nearest ancestor node that is also a joint, ``-1`` for the root.  ``positions`` is
    ``(len(times), n, 3)`` world positions and ``rotations`` ``(len(times), n, 4)`` world
    rotations as unit quaternions ``(x, y, z, w)`` (the rotation part of the world matrix, with
    scale removed).  Arrays are read-only.
    """

    names: list[str]
    parents: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray
    times: tuple[float, ...]


@guard
def read_skin_poses(
    data: bytes,
    *,
    filename: str | None = None,
    times: tuple[float, float],
    animation: int | str = 0,
    skin: int = 0,
    base_dir: str | Path | Mapping[str, bytes] | None = None,
    max_joints: int | None = None,
) -> SkinPoses:
    """The joints of ``skin`` at the two ``times`` (seconds) of ``animation`` (index or name);
    a skin of more than ``max_joints`` joints is refused before the nodes are walked."""
    doc = Document(data, filename, base_dir)
    skin_index, joints = doc.nodes.skin(skin)
    if max_joints is not None and len(joints) > max_joints:
        raise LimitExceededError(f"skin {skin_index} has {len(joints):,} joints, the limit is {max_joints:,} "
                                 "(max_joints)")
    parents = doc.nodes.joint_parents(skin_index, joints)
    anim, label = doc.animations.find(animation)
    checked = doc.animations.check_times(times, doc.animations.duration(anim, label), label, exact=2)
    channels = doc.animations.channels(anim, label)
    positions = np.empty((len(checked), len(joints), 3))
    rotations = np.empty((len(checked), len(joints), 4))
    for k, t in enumerate(checked):
        world = doc.nodes.world_matrices(doc.animations.values_at(channels, t))[joints]
        positions[k] = world[:, :3, 3]
        rotations[k] = kinematics.polar_rotations(world[:, :3, :3])
    for array in (parents, positions, rotations):
        array.setflags(write=False)
    return SkinPoses([doc.nodes.name(n) for n in joints], parents, positions, rotations, checked)


@guard
def skin_mesh(
    data: bytes,
    *,
    filename: str | None = None,
    times: Sequence[float],
    animation: int | str = 0,
    skin: int = 0,
    mesh: int | None = None,
    base_dir: str | Path | Mapping[str, bytes] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``(faces, poses)``: the mesh drawn with ``skin``, linear-blend skinned at each time.

    ``poses`` is ``(len(times), n, 3)``.  Per the glTF specification the skinned mesh node's own
    transform is ignored: vertices are placed by the joints' world matrices times the inverse
    bind matrices, weighted by every ``JOINTS_n``/``WEIGHTS_n`` set (weights normalised to sum
    1).  ``mesh`` picks the mesh when several nodes use the skin.  Morph targets of the mesh
    are not applied.
    """
    doc = Document(data, filename, base_dir)
    skin_index, joints = doc.nodes.skin(skin)
    mesh_index = _skinned_mesh(doc, skin_index, mesh)
    anim, label = doc.animations.find(animation)
    checked = doc.animations.check_times(times, doc.animations.duration(anim, label), label, exact=None)
    channels = doc.animations.channels(anim, label)
    inverse_bind = doc.nodes.inverse_bind_matrices(skin_index, len(joints))

    vertices, faces, influences, weights = [], [], [], []
    offset = 0
    for p in range(len(doc.file.items("meshes")[mesh_index].primitives)):
        base, triangles = doc.meshes.geometry(mesh_index, p)
        joint_ids, joint_weights = _influences(doc, mesh_index, p, len(base), len(joints))
        vertices.append(base)
        faces.append(triangles + offset)
        influences.append(joint_ids)
        weights.append(joint_weights)
        offset += len(base)
    width = max(w.shape[1] for w in weights)
    influences = [np.pad(a, ((0, 0), (0, width - a.shape[1]))) for a in influences]
    weights = [np.pad(a, ((0, 0), (0, width - a.shape[1]))) for a in weights]
    base = np.concatenate(vertices)
    joint_ids = np.concatenate(influences)
    joint_weights = np.concatenate(weights)

    poses = np.empty((len(checked), len(base), 3))
    for k, t in enumerate(checked):
        world = doc.nodes.world_matrices(doc.animations.values_at(channels, t))
        poses[k] = kinematics.skin_vertices(base, joint_ids, joint_weights, world[joints], inverse_bind)
    all_faces = np.concatenate(faces).astype(np.int64)
    if len(all_faces) == 0:
        raise doc.file.error("has no triangles", doc.meshes.label(mesh_index))
    return all_faces, poses


@guard
def animation_info(
    data: bytes, *, filename: str | None = None, base_dir: str | Path | Mapping[str, bytes] | None = None
) -> list[dict[str, Any]]:
    """One dict per animation: ``index``, ``name`` (``None`` if unnamed), ``duration`` (the
    largest key time, seconds) and ``channel_count``."""
    doc = Document(data, filename, base_dir)
    info = []
    for i, anim in enumerate(doc.file.items("animations")):
        _, label = doc.animations.find(i)
        channels = getattr(anim, "channels", None)
        name = getattr(anim, "name", None)
        info.append(
            {
                "index": i,
                "name": name if isinstance(name, str) else None,
                "duration": doc.animations.duration(i, label),
                "channel_count": len(channels) if isinstance(channels, list) else 0,
            }
        )
    return info


def _skinned_mesh(doc: Document, skin: int, mesh: int | None) -> int:
    """The mesh a node draws with ``skin``: ``mesh`` if one does, else the only such mesh."""
    users = [
        (n, doc.file.index(node.mesh, "meshes", f"{doc.nodes.label(n)} mesh"))
        for n, node in enumerate(doc.file.items("nodes"))
        if getattr(node, "skin", None) == skin and getattr(node, "mesh", None) is not None
    ]
    if mesh is not None:
        mesh_index, _ = doc.meshes.get(mesh)
        if not any(m == mesh_index for _, m in users):
            raise doc.file.error(f"no node draws this mesh with skin {skin}", doc.meshes.label(mesh_index))
        return mesh_index
    meshes = sorted({m for _, m in users})
    if not meshes:
        raise doc.file.error("no node draws a mesh with this skin", f"skin {skin}")
    if len(meshes) > 1:
        raise doc.file.error(f"several meshes use this skin ({meshes}); choose one with mesh=", f"skin {skin}")
    mesh_index, _ = doc.meshes.get(meshes[0])
    return mesh_index


def _influences(doc: Document, mesh: int, p: int, count: int, joint_count: int) -> tuple[np.ndarray, np.ndarray]:
    """Joint indices and weights ``(count, 4 * sets)`` of primitive ``p``'s ``count`` vertices,
    from every JOINTS_n/WEIGHTS_n set: checked against the ``joint_count`` joints, weights
    normalised to sum 1, unused joints (weight 0) set to joint 0."""
    here = f"{doc.meshes.label(mesh)} primitive {p}"
    attributes = doc.meshes.attributes(mesh, p)
    sets = 0
    while f"JOINTS_{sets}" in attributes or f"WEIGHTS_{sets}" in attributes:
        sets += 1
    if sets == 0:
        raise doc.file.error("has no JOINTS_0/WEIGHTS_0 attributes, so it is not skinned", here)
    ids, weights = [], []
    for s in range(sets):
        if f"JOINTS_{s}" not in attributes or f"WEIGHTS_{s}" not in attributes:
            raise doc.file.error(f"JOINTS_{s} and WEIGHTS_{s} must come together", here)
        j = doc.accessors.typed(
            attributes[f"JOINTS_{s}"], f"{here} JOINTS_{s}", types=("VEC4",), floats=False, integers=(5121, 5123)
        )
        w = doc.accessors.typed(attributes[f"WEIGHTS_{s}"], f"{here} WEIGHTS_{s}", types=("VEC4",), floats=True)
        if len(j) != count or len(w) != count:
            raise doc.file.error(f"JOINTS_{s}/WEIGHTS_{s} have {len(j)}/{len(w)} entries for {count} vertices", here)
        ids.append(j)
        weights.append(w)
    ids_all, weights_all = np.hstack(ids), np.hstack(weights)
    used = weights_all != 0
    bad = np.flatnonzero(((ids_all >= joint_count) & used).any(axis=1))
    if len(bad):
        joint = int(ids_all[bad[0]].max())
        raise doc.file.error(f"vertex {bad[0]} uses joint {joint} but the skin has {joint_count} joints", here)
    bad = np.flatnonzero((weights_all < 0).any(axis=1))
    if len(bad):
        raise doc.file.error(f"vertex {bad[0]} has negative skin weights {weights_all[bad[0]].tolist()}", here)
    totals = weights_all.sum(axis=1)
    bad = np.flatnonzero(totals <= 0)
    if len(bad):
        raise doc.file.error(f"vertex {bad[0]} has all skin weights zero", here)
    ids_all = np.where(used, ids_all, 0)
    return ids_all, weights_all / totals[:, None]
