"""A glTF file's meshes: their primitives' positions and triangles, held to the vertex limit.

A primitive is read as its POSITION accessor (float, normalized or integer) and its triangles:
``TRIANGLES``, ``TRIANGLE_STRIP`` and ``TRIANGLE_FAN`` are accepted, indexed or not, and every
index is checked against the vertices.  With ``max_vertices`` every POSITION accessor, and the
sum over the primitives a reader draws, is held to that limit from the declared counts, before
anything is read.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ...errors import LimitExceededError
from .accessors import UNSIGNED_INDEX_TYPES, Accessors
from .container import Container
from .model import is_int

_PRIMITIVE_MODES = {
    0: "POINTS",
    1: "LINES",
    2: "LINE_LOOP",
    3: "LINE_STRIP",
    4: "TRIANGLES",
    5: "TRIANGLE_STRIP",
    6: "TRIANGLE_FAN",
}


class Meshes:
    """The meshes of ``file``, read through ``accessors``; ``max_vertices`` is the vertex limit
    (None: no limit)."""

    def __init__(self, file: Container, accessors: Accessors, max_vertices: int | None = None):
        self._file = file
        self._accessors = accessors
        self.max_vertices = max_vertices

    def get(self, value: Any, where: str = "mesh") -> tuple[int, Any]:
        """The index and the model of mesh ``value``, which must have primitives."""
        i = self._file.index(value, "meshes", where)
        mesh = self._file.items("meshes")[i]
        primitives = getattr(mesh, "primitives", None)
        if not isinstance(primitives, list) or not primitives:
            raise self._file.error("has no primitives", self.label(i))
        return i, mesh

    def label(self, i: int) -> str:
        """How errors name mesh ``i``: ``mesh 3`` or ``mesh 3 ('Body')``."""
        name = getattr(self._file.items("meshes")[i], "name", None)
        return f"mesh {i}" + (f" ({name!r})" if isinstance(name, str) else "")

    def attributes(self, mesh: int, primitive: int) -> dict:
        """The JSON ``attributes`` object of a primitive (name -> accessor index), as in the file."""
        try:
            attributes = self._file.raw["meshes"][mesh]["primitives"][primitive]["attributes"]
        except (KeyError, IndexError, TypeError) as exc:
            raise self._file.error("has no attributes object", f"{self.label(mesh)} primitive {primitive}") from exc
        if not isinstance(attributes, dict):
            raise self._file.error("attributes is not an object", f"{self.label(mesh)} primitive {primitive}")
        return attributes

    def position_count(self, accessor: Any, where: str) -> int:
        """The declared count of a POSITION accessor, held to the vertex limit before it is read."""
        i = self._file.index(accessor, "accessors", where)
        count = getattr(self._file.items("accessors")[i], "count", None)
        count = count if is_int(count) else 0
        if self.max_vertices is not None and count > self.max_vertices:
            raise LimitExceededError(f"{where}: accessor {i} has {count:,} vertices, the limit is "
                                     f"{self.max_vertices:,} (max_vertices)")
        return count

    def check_vertex_total(self, meshes: Sequence[int], label: str) -> None:
        """The vertices of every primitive of `meshes` (counted from the accessors, nothing read)
        held to the vertex limit."""
        if self.max_vertices is None:
            return
        total = 0
        for m in meshes:
            for p, prim in enumerate(getattr(self._file.items("meshes")[m], "primitives", None) or []):
                position = getattr(getattr(prim, "attributes", None), "POSITION", None)
                if position is not None:
                    total += self.position_count(position, f"{self.label(m)} primitive {p} POSITION")
        if total > self.max_vertices:
            raise LimitExceededError(f"{label} has {total:,} vertices in all, the limit is {self.max_vertices:,} "
                                     "(max_vertices)")

    def positions(self, accessor: Any, where: str) -> np.ndarray:
        """``(n, 3)`` positions (or displacements) of a VEC3 accessor, held to the vertex limit:
        float64, or int64 for unnormalized integers (``KHR_mesh_quantization``)."""
        self.position_count(accessor, where)
        return self._accessors.typed(accessor, where, types=("VEC3",), floats=True, integers=(5120, 5121, 5122, 5123))

    def geometry(self, mesh: int, p: int) -> tuple[np.ndarray, np.ndarray]:
        """Base positions ``(n, 3)`` (as `positions`) and triangles ``(m, 3)`` int64 of primitive
        ``p`` of mesh ``mesh``."""
        prim = self._file.items("meshes")[mesh].primitives[p]
        here = f"{self.label(mesh)} primitive {p}"
        attributes = getattr(prim, "attributes", None)
        position = getattr(attributes, "POSITION", None)
        if position is None:
            raise self._file.error("has no POSITION attribute", here)
        vertices = self.positions(position, f"{here} POSITION")
        mode = prim.mode if prim.mode is not None else 4
        if mode not in (4, 5, 6):
            name = _PRIMITIVE_MODES.get(mode, repr(mode)) if is_int(mode) else repr(mode)
            raise self._file.error(f"mode {name} is not a triangle mode", here)
        if prim.indices is None:
            corners = np.arange(len(vertices), dtype=np.int64)
        else:
            corners = self._accessors.typed(
                prim.indices, f"{here} indices", types=("SCALAR",), floats=False, integers=UNSIGNED_INDEX_TYPES
            )[:, 0]
        faces = triangles(corners, mode)
        if faces is None:
            mode_name = _PRIMITIVE_MODES[mode]
            raise self._file.error(f"{len(corners)} indices do not make whole triangles in mode {mode_name}", here)
        if len(faces) and faces.max() >= len(vertices):
            raise self._file.error(f"index {int(faces.max())} is beyond the {len(vertices)} vertices", here)
        return vertices, faces


def triangles(corners: np.ndarray, mode: int) -> np.ndarray | None:
    """The ``(m, 3)`` triangles that ``(k,)`` vertex indices make in primitive mode 4
    (TRIANGLES), 5 (TRIANGLE_STRIP, every other one flipped to keep the winding) or 6
    (TRIANGLE_FAN); None when they make no whole triangles.

    >>> triangles(np.arange(5), 5).tolist()
    [[0, 1, 2], [1, 3, 2], [2, 3, 4]]
    >>> triangles(np.arange(4), 6).tolist()
    [[0, 1, 2], [0, 2, 3]]
    >>> triangles(np.arange(4), 4) is None
    True
    """
    n = len(corners)
    if mode == 4:
        return corners.reshape(-1, 3) if n % 3 == 0 else None
    if n < 3:
        return None
    k = np.arange(n - 2)
    if mode == 5:
        even = k % 2 == 0
        a = corners[k]
        b = np.where(even, corners[k + 1], corners[k + 2])
        c = np.where(even, corners[k + 2], corners[k + 1])
        return np.stack([a, b, c], axis=1)
    return np.stack([np.full(n - 2, corners[0]), corners[k + 1], corners[k + 2]], axis=1)
