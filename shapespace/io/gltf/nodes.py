"""A glTF file's scene graph: the node tree, world transforms, the default scene and the skins.

The node tree is walked once (each node's parent and an order with parents first, refusing
shared children and cycles): linear in the nodes.  A node's local transform is its ``matrix`` or
its TRS (translation, rotation quaternion, scale), and world matrices compose them over the whole
hierarchy, with animated TRS values in place of the static ones.  A skin's joints are nodes; the
skeleton they make has each joint's nearest joint ancestor as its parent.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ... import kinematics
from .accessors import Accessors
from .container import Container


class Nodes:
    """The nodes and skins of ``file`` (inverse bind matrices read through ``accessors``)."""

    def __init__(self, file: Container, accessors: Accessors):
        self._file = file
        self._accessors = accessors
        self._parents: np.ndarray | None = None
        self._order: list[int] | None = None

    def hierarchy(self) -> tuple[np.ndarray, list[int]]:
        """Parent of every node (``-1`` for roots) and an order with parents before children."""
        if self._parents is not None and self._order is not None:
            return self._parents, self._order
        file = self._file
        nodes = file.items("nodes")
        parents = np.full(len(nodes), -1, dtype=np.int64)
        for n, node in enumerate(nodes):
            children = getattr(node, "children", None) or []
            if not isinstance(children, list):
                raise file.error("children is not an array", f"node {n}")
            for c in children:
                c = file.index(c, "nodes", f"node {n} children")
                if c == n or parents[c] != -1:
                    problem = f"node {c} has more than one parent (or is its own child)"
                    raise file.error(problem, f"node {n} children")
                parents[c] = n
        children_of: list[list[int]] = [[] for _ in nodes]
        for n, p in enumerate(parents):
            if p >= 0:
                children_of[p].append(n)
        order = [n for n in range(len(nodes)) if parents[n] == -1]
        k = 0
        while k < len(order):
            order.extend(children_of[order[k]])
            k += 1
        if len(order) != len(nodes):
            cyclic = sorted(set(range(len(nodes))) - set(order))
            raise file.error(f"the node hierarchy has a cycle through nodes {cyclic[:10]}")
        self._parents, self._order = parents, order
        return parents, order

    def label(self, n: int) -> str:
        """How errors name node ``n``: ``node 4`` or ``node 4 ('Hips')``."""
        name = getattr(self._file.items("nodes")[n], "name", None)
        return f"node {n}" + (f" ({name!r})" if isinstance(name, str) else "")

    def name(self, n: int) -> str:
        """The name of node ``n``, or ``node<n>`` when it has none (a joint's name in a skeleton)."""
        name = getattr(self._file.items("nodes")[n], "name", None)
        return name if isinstance(name, str) and name else f"node{n}"

    def local_matrix(self, n: int, animated: dict[str, np.ndarray]) -> np.ndarray:
        """The ``(4, 4)`` local transform of node ``n``, with the ``animated`` TRS values (path ->
        value) in place of its own."""
        node = self._file.items("nodes")[n]
        here = self.label(n)
        if node.matrix is not None:
            if animated:
                raise self._file.error("is animated but has a matrix (glTF allows animating TRS nodes only)", here)
            return self._file.number_list(node.matrix, 16, f"{here} matrix").reshape(4, 4).T
        t = self._trs(animated, "translation", node.translation, [0.0, 0.0, 0.0], here)
        r = self._trs(animated, "rotation", node.rotation, [0.0, 0.0, 0.0, 1.0], here)
        s = self._trs(animated, "scale", node.scale, [1.0, 1.0, 1.0], here)
        if not float(np.linalg.norm(r)) > 1e-12:
            raise self._file.error(f"rotation quaternion {r.tolist()} has zero length", here)
        return kinematics.trs_matrix(t, r, s)

    def _trs(
        self, animated: dict[str, np.ndarray], path: str, static: Any, default: list[float], where: str
    ) -> np.ndarray:
        if path in animated:
            return animated[path]
        if static is None:
            return np.array(default)
        return self._file.number_list(static, len(default), f"{where} {path}")

    def world_matrices(self, animated: dict[int, dict[str, np.ndarray]]) -> np.ndarray:
        """World matrices ``(nodes, 4, 4)`` with the ``animated`` TRS values (node -> path -> value)
        replacing the static ones; local matrices are read parents first, so the first bad node
        in that order is the one reported."""
        parents, order = self.hierarchy()
        local = np.empty((len(parents), 4, 4))
        for n in order:
            local[n] = self.local_matrix(n, animated.get(n, {}))
        return kinematics.world_matrices(parents, local, order)

    def drawn_by_scene(self) -> list[int]:
        """The nodes of the default scene, depth first in the order listed: the roots of
        ``scene`` (else of the first scene, else every root node) and their descendants (the
        node tree is checked first)."""
        file = self._file
        parents, _ = self.hierarchy()
        scenes = file.items("scenes")
        if scenes:
            chosen = file.model.scene if file.model.scene is not None else 0
            scene = file.item("scenes", chosen, "scene")
            roots = getattr(scene, "nodes", None) or []
            if not isinstance(roots, list):
                raise file.error("nodes is not an array", f"scene {chosen}")
            roots = [file.index(r, "nodes", f"scene {chosen} nodes") for r in roots]
        else:
            roots = [n for n in range(len(parents)) if parents[n] < 0]
        order: list[int] = []
        seen: set[int] = set()
        stack = list(reversed(roots))
        while stack:
            n = stack.pop()
            if n in seen:
                continue
            seen.add(n)
            order.append(n)
            stack.extend(reversed(getattr(file.items("nodes")[n], "children", None) or []))
        return order

    # -- skins -----------------------------------------------------------------------------

    def skin(self, value: Any) -> tuple[int, list[int]]:
        """The index of skin ``value`` and its joints (node indices, in the skin's order)."""
        file = self._file
        if not file.items("skins"):
            targets = any(getattr(p, "targets", None) for m in file.items("meshes") for p in m.primitives or [])
            raise file.error("has no skins" + (
                ", but its mesh has morph targets: morph the mesh to one of them (POST /v1/meshes/morph with the file as "
                "model; shapespace morph FILE, --target NAME to choose one)" if targets else
                ", so no skeleton to morph: morph its mesh between two files of it (POST /v1/meshes/morph with pose0 "
                "and pose1; shapespace morph FILE0 FILE1)"), "skin")
        i = file.index(value, "skins", "skin")
        joints = getattr(file.items("skins")[i], "joints", None)
        here = f"skin {i}"
        if not isinstance(joints, list) or not joints:
            raise file.error("has no joints", here)
        joints = [file.index(j, "nodes", f"{here} joints") for j in joints]
        if len(set(joints)) != len(joints):
            raise file.error("lists a node twice", f"{here} joints")
        return i, joints

    def inverse_bind_matrices(self, skin: int, count: int) -> np.ndarray:
        """The ``(count, 4, 4)`` inverse bind matrices of a skin of ``count`` joints (identities
        when the skin has none)."""
        accessor = self._file.items("skins")[skin].inverseBindMatrices
        if accessor is None:
            return np.broadcast_to(np.eye(4), (count, 4, 4))
        here = f"skin {skin} inverseBindMatrices"
        values = self._accessors.typed(accessor, here, types=("MAT4",), floats=True)
        if len(values) < count:
            raise self._file.error(f"{len(values)} matrices for {count} joints", here)
        return values[:count].reshape(count, 4, 4).transpose(0, 2, 1)

    def joint_parents(self, skin: int, joints: list[int]) -> np.ndarray:
        """Each joint's nearest ancestor among the joints (its position in `joints`, -1 for none):
        one pass over the nodes, parents first (a deep chain of nodes costs its length, once).
        Joints that make more than one tree are refused."""
        node_parents, order = self.hierarchy()
        position = {node: j for j, node in enumerate(joints)}
        nearest = np.full(len(node_parents), -1, dtype=np.int64)  # per node: the nearest joint above it
        for n in order:
            p = int(node_parents[n])
            if p >= 0:
                nearest[n] = position.get(p, nearest[p])
        parents = np.asarray([nearest[node] for node in joints], dtype=np.int64)
        roots = [j for j in range(len(joints)) if parents[j] < 0]
        if len(roots) > 1:
            listed = ", ".join(f"{self.name(joints[j])!r} (node {joints[j]})" for j in roots)
            problem = f"the joints form {len(roots)} separate trees with roots {listed}; a skeleton needs one root"
            raise self._file.error(problem, f"skin {skin}")
        return parents
