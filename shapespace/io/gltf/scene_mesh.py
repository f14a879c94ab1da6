"""The mesh a glTF scene draws, as placed in it: what `shapespace.io.meshes.read_mesh` reads from
a GLB or glTF file."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ... import kinematics
from ..errors import guard
from .document import Document


@guard
def read_scene_mesh(
    data: bytes, *, filename: str | None = None, base_dir: str | Path | Mapping[str, bytes] | None = None,
    max_vertices: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``(vertices, faces)`` of everything the default scene draws, as placed in the scene.

    The nodes of ``scene`` (else the first scene, else every root node) are walked depth first in
    the order listed; each node's mesh contributes its primitives in order, base POSITION
    transformed by the node's world matrix.  Skins and morph targets are not applied (the bind
    pose is drawn), as in trimesh.  ``meshes.read_mesh`` uses this for GLB and glTF.
    """
    doc = Document(data, filename, base_dir, max_vertices)
    nodes = doc.file.items("nodes")
    drawn = doc.nodes.drawn_by_scene()
    meshes = [getattr(nodes[n], "mesh", None) for n in drawn]
    doc.meshes.check_vertex_total([doc.file.index(m, "meshes", f"{doc.nodes.label(n)} mesh")
                                   for n, m in zip(drawn, meshes) if m is not None], "the scene")
    world = doc.nodes.world_matrices({})
    vertices, faces = [], []
    offset = 0
    for n in drawn:
        mesh = getattr(nodes[n], "mesh", None)
        if mesh is None:
            continue
        mesh_index, mesh_obj = doc.meshes.get(mesh, f"{doc.nodes.label(n)} mesh")
        for p in range(len(mesh_obj.primitives)):
            base, triangles = doc.meshes.geometry(mesh_index, p)
            vertices.append(kinematics.transform_points(world[n], base))
            faces.append(triangles + offset)
            offset += len(base)
    if not vertices:
        raise doc.file.error("the scene draws no mesh")
    return np.concatenate(vertices), np.concatenate(faces).astype(np.int64)
