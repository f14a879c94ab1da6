"""Read a triangle mesh (vertices and faces) from uploaded bytes.

Morphing needs two poses of the *same* mesh, so the one thing this reader must not do is change
the vertex order or count: vertex ``i`` of one upload corresponds to vertex ``i`` of the other.

* PLY, OFF, STL go through ``trimesh.load(..., process=False, maintain_order=True,
  force='mesh')``, which neither merges nor drops vertices.  Polygons become triangle fans
  ``(0, i, i + 1)``; trimesh puts the triangles of a mixed triangle/polygon file first, so only
  the vertex order is guaranteed there.  STL has no shared vertices: every face keeps its own
  three, in file order.  Truncated ASCII PLY files, which trimesh reads short, are caught by
  comparing with the header's counts.
* OBJ is parsed here: trimesh 5.2 copies the whole vertex list once per ``usemtl``/``g`` group
  and needs Pillow as soon as the file has texture coordinates.  Vertex lines are kept in order
  (unused ones included), polygons fan-triangulated as trimesh does.
* GLB/glTF use ``gltf.read_scene_mesh`` (the default scene's meshes, primitives concatenated in
  order, node transforms applied, as trimesh does it) because trimesh loads corrupted accessors
  without complaint and reports the rest as bare ``TypeError``/``KeyError`` texts.
"""

from __future__ import annotations

import io
import os
import re
from pathlib import Path

import numpy as np

from .errors import FileFormatError, guard
from .gltf import read_scene_mesh

__all__ = ["MESH_FORMATS", "read_mesh", "mesh_format"]

_EXTENSION_ALIASES = {"stla": "stl", "stlb": "stl"}


def mesh_format(filename: str | None, file_type: str | None) -> str:
    """The format name to use: the explicit ``file_type`` if given, else the file extension."""
    if file_type is not None:
        fmt = str(file_type).lower().lstrip(".")
        where = "file_type"
    elif filename:
        fmt = os.path.splitext(filename)[1].lower().lstrip(".")
        where = "file name extension"
        if not fmt:
            raise FileFormatError(
                f"no file extension to tell the mesh format from; give file_type, one of {', '.join(MESH_FORMATS)}",
                filename=filename,
            )
    else:
        raise FileFormatError(
            f"neither a file name nor file_type given; the mesh format must be one of {', '.join(MESH_FORMATS)}",
            filename=filename,
        )
    fmt = _EXTENSION_ALIASES.get(fmt, fmt)
    if fmt not in MESH_FORMATS:
        raise FileFormatError(
            f"unsupported mesh format {fmt!r} (from the {where}); supported: {', '.join(MESH_FORMATS)}",
            filename=filename,
        )
    return fmt


@guard
def read_mesh(
    data: bytes,
    *,
    filename: str | None = None,
    file_type: str | None = None,
    base_dir: str | Path | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Vertices ``(n, 3)`` float64 and triangles ``(m, 3)`` int64, in the file's vertex order.

    ``file_type`` (one of ``MESH_FORMATS``) overrides the extension of ``filename``.
    ``base_dir`` only matters for glTF files whose buffers are separate files.  Raises
    ``FileFormatError`` on anything unreadable, empty, non-finite or with faces that index
    missing vertices.
    """
    fmt = mesh_format(filename, file_type)
    data = bytes(data)
    if not data.strip():
        raise FileFormatError("the file is empty", filename=filename)
    vertices, faces = MESH_READERS[fmt](data, filename, base_dir)
    return _validated(vertices, faces, filename)


def _read_gltf(data: bytes, filename: str | None, base_dir: str | Path | None) -> tuple[np.ndarray, np.ndarray]:
    return read_scene_mesh(data, filename=filename, base_dir=base_dir)


def _read_ply(data: bytes, filename: str | None, base_dir: str | Path | None) -> tuple[np.ndarray, np.ndarray]:
    declared = _check_ply_header(data, filename)
    vertices, faces = _read_with_trimesh(data, "ply", filename)
    if declared is not None and len(vertices) != declared:
        raise FileFormatError(f"the header declares {declared} vertices but {len(vertices)} were read",
                              filename=filename)
    return vertices, faces


def _read_stl(data: bytes, filename: str | None, base_dir: str | Path | None) -> tuple[np.ndarray, np.ndarray]:
    _check_stl_size(data, filename)
    return _read_with_trimesh(data, "stl", filename)


def _read_off(data: bytes, filename: str | None, base_dir: str | Path | None) -> tuple[np.ndarray, np.ndarray]:
    return _read_with_trimesh(data, "off", filename)


def _read_with_trimesh(data: bytes, fmt: str, filename: str | None) -> tuple[np.ndarray, np.ndarray]:
    import trimesh

    try:
        loaded = trimesh.load(
            io.BytesIO(data), file_type=fmt, process=False, maintain_order=True, force="mesh"
        )
    except Exception as exc:  # noqa: BLE001 - trimesh raises anything from ValueError to KeyError
        detail = str(exc).strip() or type(exc).__name__
        raise FileFormatError(f"not a readable {fmt.upper()} file ({detail[:300]})", filename=filename) from exc
    vertices = getattr(loaded, "vertices", None)
    faces = getattr(loaded, "faces", None)
    if vertices is None or faces is None:
        raise FileFormatError(f"the {fmt.upper()} file holds no triangle mesh", filename=filename)
    return np.asarray(vertices), np.asarray(faces)


def _validated(vertices: np.ndarray, faces: np.ndarray, filename: str | None) -> tuple[np.ndarray, np.ndarray]:
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces)
    if vertices.ndim != 2 or vertices.shape[1] != 3 or len(vertices) == 0:
        raise FileFormatError("the mesh has no vertices", filename=filename)
    if faces.size == 0:
        raise FileFormatError("the mesh has no faces", filename=filename)
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise FileFormatError(f"faces are not triangles (shape {faces.shape})", filename=filename)
    bad = np.flatnonzero(~np.isfinite(vertices).all(axis=1))
    if len(bad):
        raise FileFormatError(
            f"{len(bad)} vertices have non-finite coordinates (first: vertex {bad[0]}, {vertices[bad[0]].tolist()})",
            filename=filename,
        )
    faces = faces.astype(np.int64, copy=False)
    out_of_range = np.flatnonzero(((faces < 0) | (faces >= len(vertices))).any(axis=1))
    if len(out_of_range):
        f = out_of_range[0]
        raise FileFormatError(
            f"face {f} refers to vertex indices {faces[f].tolist()} but there are {len(vertices)} vertices",
            filename=filename,
        )
    return np.ascontiguousarray(vertices), np.ascontiguousarray(faces)


def _read_obj(data: bytes, filename: str | None) -> tuple[np.ndarray, np.ndarray]:
    """Wavefront OBJ: ``v`` lines in order, ``f`` polygons as triangle fans, the rest ignored."""
    text = data.decode("utf-8", errors="replace")
    if "\x00" in text:
        raise FileFormatError("not an OBJ file (binary data)", filename=filename)
    vertices: list[tuple[float, float, float]] = []
    faces: list[tuple[int, int, int]] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):

        def error(problem: str) -> FileFormatError:
            return FileFormatError(problem, filename=filename, where=f"line {lineno}")

        line = raw.strip()
        if not line or line[0] == "#":
            continue
        parts = line.split()
        key = parts[0]
        if key == "v":
            if len(parts) < 4:
                raise error(f"vertex line has {len(parts) - 1} numbers, need 3")
            try:
                xyz = (float(parts[1]), float(parts[2]), float(parts[3]))
            except ValueError as exc:
                raise error(f"vertex coordinates are not numbers: {line[:80]!r}") from exc
            if not all(np.isfinite(xyz)):
                raise error(f"vertex {len(vertices) + 1} has non-finite coordinates {xyz}")
            vertices.append(xyz)
        elif key == "f":
            if len(parts) < 4:
                raise error(f"face has {len(parts) - 1} corners, need at least 3")
            corners = []
            for token in parts[1:]:
                try:
                    index = int(token.split("/", 1)[0])
                except ValueError as exc:
                    raise error(f"face corner {token[:40]!r} is not a vertex index") from exc
                count = len(vertices)
                resolved = index - 1 if index > 0 else count + index
                if index == 0 or not 0 <= resolved < count:
                    raise error(f"face corner {token[:40]!r} refers to a vertex not defined yet ({count} so far)")
                corners.append(resolved)
            first = corners[0]
            for a, b in zip(corners[1:-1], corners[2:]):
                faces.append((first, a, b))
        elif not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", key):
            raise error(f"not an OBJ statement: {line[:80]!r}")
    if not vertices:
        raise FileFormatError("no vertex ('v') lines: not an OBJ mesh", filename=filename)
    return np.array(vertices, dtype=np.float64).reshape(-1, 3), np.array(faces, dtype=np.int64).reshape(-1, 3)


def _check_stl_size(data: bytes, filename: str | None) -> None:
    """A binary STL must be exactly 84 + 50 * triangles bytes; trimesh reads anything else as an
    (empty) ASCII STL, which would hide a truncated upload."""
    if len(data) >= 84 and 84 + 50 * int.from_bytes(data[80:84], "little") == len(data):
        return
    if data.lstrip()[:5].lower() == b"solid":
        return
    if len(data) < 84:
        raise FileFormatError(f"not an STL file: {len(data)} bytes, no 'solid' header", filename=filename)
    triangles = int.from_bytes(data[80:84], "little")
    raise FileFormatError(
        f"binary STL header declares {triangles} triangles ({84 + 50 * triangles} bytes) but the file has "
        f"{len(data)} bytes (truncated?)",
        filename=filename,
    )


def _check_ply_header(data: bytes, filename: str | None) -> int | None:
    """The declared vertex count; catches truncated ASCII PLY files, which trimesh reads short."""
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise FileFormatError("not a PLY file (no 'ply' magic or no 'end_header')", filename=filename)
    header = data[:end].decode("ascii", errors="replace").splitlines()
    fmt = None
    counts: list[tuple[str, int]] = []
    for lineno, line in enumerate(header, start=1):
        parts = line.split()
        if len(parts) >= 2 and parts[0] == "format":
            fmt = parts[1]
        elif parts and parts[0] == "element":
            if len(parts) != 3 or not parts[2].isdigit():
                raise FileFormatError(f"bad element line {line!r}", filename=filename, where=f"header line {lineno}")
            counts.append((parts[1], int(parts[2])))
    if fmt is None:
        raise FileFormatError("PLY header has no 'format' line", filename=filename)
    if fmt == "ascii":
        body = data[end + len(b"end_header"):]
        lines = sum(1 for line in body.splitlines() if line.strip())
        needed = sum(count for _, count in counts)
        if lines < needed:
            declared = ", ".join(f"{count} {name}" for name, count in counts)
            raise FileFormatError(
                f"the header declares {declared} but only {lines} data lines follow (truncated file?)",
                filename=filename,
            )
    return dict(counts).get("vertex")


def _read_obj_file(data: bytes, filename: str | None, base_dir: str | Path | None) -> tuple[np.ndarray, np.ndarray]:
    return _read_obj(data, filename)


MESH_READERS = {"obj": _read_obj_file, "ply": _read_ply, "off": _read_off, "stl": _read_stl, "glb": _read_gltf,
                "gltf": _read_gltf}
"""Mesh file suffix -> reader of (bytes, file name, base folder) -> (vertices, faces): one entry a format."""
MESH_FORMATS = tuple(MESH_READERS)
