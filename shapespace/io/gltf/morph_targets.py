"""Two poses of one glTF mesh from its morph targets: the base, and the base displaced by a target.

Which mesh and which target are chosen here by index or name, as the service's ``mesh`` and
``target`` parameters give them; `choose_mesh` is also how `shapespace.io.gltf.source` finds the
mesh to write the morph back into.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import guard
from .document import Document
from .model import is_int


@guard
def read_morph_targets(
    data: bytes,
    *,
    filename: str | None = None,
    target: str | int = 1,
    mesh: int | str | None = None,
    base_dir: str | Path | Mapping[str, bytes] | None = None,
    max_vertices: int | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[str]]:
    """``(faces, pose0, pose1, target_names)`` for morph target ``target`` of mesh ``mesh``.

    ``mesh`` is a 0-based index, a mesh name or a string of digits; None: the first mesh that
    has morph targets.

    ``pose0`` is the base POSITION of the mesh's primitives (concatenated in order, in mesh
    coordinates), ``pose1`` is ``pose0`` plus the target's POSITION displacement.  ``target`` is a
    0-based index into the targets or a name; names come from ``mesh.extras.targetNames`` (the
    common exporter convention), else from the name of the first primitive's target POSITION
    accessor, else ``"target<i>"``.  A name matches exactly, else case-insensitively if that is
    unique; a string of digits that is not a name is an index.
    """
    doc = Document(data, filename, base_dir, max_vertices)
    if not doc.file.items("meshes"):
        raise doc.file.error("has no meshes", "mesh")
    mesh_index, mesh_obj = doc.meshes.get(choose_mesh(doc, mesh))
    label = doc.meshes.label(mesh_index)
    doc.meshes.check_vertex_total([mesh_index], label)
    primitives = mesh_obj.primitives
    target_lists = [getattr(p, "targets", None) or [] for p in primitives]
    counts = {len(t) if isinstance(t, list) else -1 for t in target_lists}
    if counts == {0}:
        if doc.file.items("skins"):
            raise doc.file.error("has no morph targets, but the file has a skin: morph its skeleton between two "
                                 "animation times (POST /v1/skeletons/morph with time0 and time1; shapespace morph "
                                 "FILE --time0 S --time1 S)", label)
        raise doc.file.error("has no morph targets", label)
    if len(counts) != 1 or -1 in counts:
        per_primitive = [len(t) for t in target_lists]
        raise doc.file.error(f"its primitives have different numbers of morph targets: {per_primitive}", label)
    count = counts.pop()
    names = _target_names(doc, mesh_obj, target_lists[0], count)
    chosen = _choose_target(doc, target, names, label)

    faces, pose0, pose1 = [], [], []
    offset = 0
    any_position = False
    for p, targets in enumerate(target_lists):
        vertices, triangles = doc.meshes.geometry(mesh_index, p)
        displacement_index = getattr(targets[chosen], "POSITION", None)
        if displacement_index is None:
            displacement = np.zeros_like(vertices)
        else:
            any_position = True
            here = f"{label} primitive {p} target {chosen} POSITION"
            displacement = doc.meshes.positions(displacement_index, here)
            if len(displacement) != len(vertices):
                raise doc.file.error(f"{len(displacement)} displacements for {len(vertices)} vertices", here)
        faces.append(triangles + offset)
        pose0.append(vertices)
        pose1.append(vertices + displacement)
        offset += len(vertices)
    if not any_position:
        raise doc.file.error(f"morph target {chosen} ({names[chosen]!r}) has no POSITION displacement", label)
    all_faces = np.concatenate(faces).astype(np.int64)
    if len(all_faces) == 0:
        raise doc.file.error("has no triangles", label)
    return all_faces, np.concatenate(pose0), np.concatenate(pose1), names


def choose_mesh(doc: Document, mesh: Any) -> int:
    """The index of the mesh asked for: an index, a name, a string of digits; None: the first
    mesh with morph targets (mesh 0 when none has any, which then says so)."""
    meshes = doc.file.items("meshes")
    if mesh is None:
        return next((i for i, m in enumerate(meshes) if _has_targets(m)), 0)
    if isinstance(mesh, str):
        names = [getattr(m, "name", None) for m in meshes]
        if mesh in names:
            return names.index(mesh)
        if mesh.strip().isdigit():
            mesh = int(mesh)
        else:
            listed = ", ".join(f"{i}: {n!r}" for i, n in enumerate(names[:20]))
            raise doc.file.error(f"no mesh named {mesh[:80]!r}; the meshes are {listed}", "mesh")
    return doc.file.index(mesh, "meshes", "mesh")


def _has_targets(mesh_obj: Any) -> bool:
    primitives = getattr(mesh_obj, "primitives", None)
    return isinstance(primitives, list) and any(isinstance(getattr(p, "targets", None), list) and p.targets
                                                for p in primitives)


def _target_names(doc: Document, mesh_obj: Any, first_targets: list, count: int) -> list[str]:
    extras = getattr(mesh_obj, "extras", None)
    listed = extras.get("targetNames") if isinstance(extras, dict) else None
    if not (isinstance(listed, list) and len(listed) == count and all(isinstance(n, str) for n in listed)):
        listed = None
    names = []
    for i in range(count):
        name = listed[i] if listed else None
        if name is None:
            accessor = getattr(first_targets[i], "POSITION", None)
            accessors = doc.file.items("accessors")
            if is_int(accessor) and 0 <= accessor < len(accessors):
                candidate = getattr(accessors[accessor], "name", None)
                name = candidate if isinstance(candidate, str) and candidate else None
        names.append(name if name is not None else f"target{i}")
    return names


def _choose_target(doc: Document, target: Any, names: list[str], label: str) -> int:
    listed = ", ".join(f"{i}: {n!r}" for i, n in enumerate(names))
    if isinstance(target, str):
        if target in names:
            return names.index(target)
        folded = [i for i, n in enumerate(names) if n.casefold() == target.casefold()]
        if len(folded) == 1:
            return folded[0]
        if target.strip().isdigit():
            target = int(target)
        else:
            raise doc.file.error(f"no morph target named {target!r}; the targets are {listed}", label)
    if not is_int(target) or not 0 <= target < len(names):
        raise doc.file.error(f"no morph target {target!r}; the targets are {listed}", label)
    return int(target)
