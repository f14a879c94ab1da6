"""Read a triangle mesh (vertices and faces) from uploaded bytes.

Morphing needs two poses of the *same* mesh, so the one thing this reader must not do is change
the vertex order or count: vertex ``i`` of one upload corresponds to vertex ``i`` of the other.

* STL goes through ``trimesh.load(..., process=False, maintain_order=True, force='mesh')``, which
  neither merges nor drops vertices; STL has no shared vertices: every face keeps its own three, in
  file order. PLY goes through trimesh's PLY parser (``trimesh.exchange.ply.load_ply``, ASCII and
  binary) without the texture visual ``trimesh.load`` would build (it needs Pillow and splits the
  vertices at UV seams), so the file's vertices stay as they are and the UVs are read from the raw
  elements. Polygons become triangle fans ``(0, i, i + 1)``; trimesh puts the triangles of a mixed
  triangle/polygon file first, so only the vertex order is guaranteed there. Truncated ASCII PLY
  files, which trimesh reads short, are caught by comparing with the header's counts.
* OBJ and OFF are parsed here, a line at a time, vertices straight into a float64 array: trimesh
  5.2 copies the whole OBJ vertex list once per ``usemtl``/``g`` group and needs Pillow as soon
  as the file has texture coordinates, and takes an OFF face line of any declared corner count.
  Vertex lines are kept in order (unused ones included), polygons fan-triangulated as trimesh
  does (for OFF, triangles first, as trimesh orders them); an OBJ's ``vt`` are kept per face
  corner (`read_textured_mesh`), seams included.

Sizes are bounded as early as the bytes show them (``max_vertices``, given by the inputs from
the job limits): the vertex count a header declares (PLY, OFF, binary STL) or the ``v`` lines
counted before parsing (OBJ), refused before anything is allocated; while parsing, the vertex
count and the triangles (at most `FACES_PER_VERTEX` per allowed vertex) are counted.
* GLB/glTF use ``gltf.read_scene_mesh`` (the default scene's meshes, primitives concatenated in
  order, node transforms applied, as trimesh does it) because trimesh loads corrupted accessors
  without complaint and reports the rest as bare ``TypeError``/``KeyError`` texts.
"""

from __future__ import annotations

import io
import os
import re
from array import array
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..errors import LimitExceededError
from .errors import FileFormatError, guard
from .gltf import read_scene_mesh
from .texcoords import corner_uvs

Read = tuple[np.ndarray, np.ndarray, "np.ndarray | None", "np.ndarray | None"]
"""What a reader returns: vertices (n, 3), triangles (m, 3), corner UVs (m, 3, 2) or None, and the
file face each triangle comes from (m,) when the file has polygons it split, else None."""

FACES_PER_VERTEX = 8
"""Triangles a mesh file may have per allowed vertex (closed meshes have about 2)."""

__all__ = ["MESH_FORMATS", "MeshFile", "read_mesh", "read_mesh_file", "read_textured_mesh", "mesh_format"]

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
    max_vertices: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Vertices ``(n, 3)`` float64 and triangles ``(m, 3)`` int64, in the file's vertex order.

    ``file_type`` (one of ``MESH_FORMATS``) overrides the extension of ``filename``.
    ``base_dir`` only matters for glTF files whose buffers are separate files.  Raises
    ``FileFormatError`` on anything unreadable, empty, non-finite or with faces that index
    missing vertices; ``LimitExceededError`` as soon as the file shows more than
    ``max_vertices`` vertices (or more than `FACES_PER_VERTEX` triangles per allowed vertex).
    """
    vertices, faces, _ = read_textured_mesh(data, filename=filename, file_type=file_type, base_dir=base_dir,
                                            max_vertices=max_vertices)
    return vertices, faces


class MeshFile(NamedTuple):
    """A mesh file as read: `read_textured_mesh`'s three arrays and where its triangles come from."""

    vertices: np.ndarray
    faces: np.ndarray
    corner_uvs: np.ndarray | None
    face_origin: np.ndarray | None
    """(m,) int64: the file's face (0-based, in file order) that each triangle was cut from, when the
    file has polygons (OBJ and OFF faces of four or more corners, fanned); None when every face is a
    triangle or the format does not say"""

    def triangulation(self) -> dict[str, int] | None:
        """``{"file_faces", "polygons", "triangles"}`` when polygons were split, else None.

        >>> MeshFile(None, np.zeros((3, 3)), None, np.array([0, 0, 1])).triangulation()
        {'file_faces': 2, 'polygons': 1, 'triangles': 3}
        """
        if self.face_origin is None:
            return None
        per_face = np.bincount(self.face_origin)
        return {"file_faces": int(per_face.size), "polygons": int((per_face > 1).sum()),
                "triangles": int(self.faces.shape[0])}


@guard
def read_textured_mesh(
    data: bytes,
    *,
    filename: str | None = None,
    file_type: str | None = None,
    base_dir: str | Path | None = None,
    max_vertices: int | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """`read_mesh`'s vertices and triangles, and the texture coordinates of every triangle corner
    (m, 3, 2) float64 (`shapespace.io.texcoords`), or None when the file has none.

    OBJ: each face corner's ``vt`` (``f v/vt ...``), polygons fanned as their vertices are; a vertex
    may have several (a UV seam). None when the file has no ``vt`` or some corner names none. PLY: the
    vertex properties ``s``/``t``, ``u``/``v`` or ``texture_u``/``texture_v`` (ASCII and binary), or a
    face ``texcoord`` list of six values per triangle. Other formats: None.

    >>> _, _, uvs = read_textured_mesh(b"v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nvt 0 0\\nvt 1 0\\nvt 0 1\\nf 1/1 2/2 3/3\\n",
    ...                                filename="t.obj")
    >>> uvs.tolist()
    [[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]]
    """
    return read_mesh_file(data, filename=filename, file_type=file_type, base_dir=base_dir,
                          max_vertices=max_vertices)[:3]


@guard
def read_mesh_file(
    data: bytes,
    *,
    filename: str | None = None,
    file_type: str | None = None,
    base_dir: str | Path | None = None,
    max_vertices: int | None = None,
) -> MeshFile:
    """`read_textured_mesh`'s vertices, triangles and corner UVs, and which file face each triangle
    was cut from (`MeshFile.face_origin`), so that a report can name faces as the file has them.

    >>> read_mesh_file(b"v 0 0 0\\nv 1 0 0\\nv 1 1 0\\nv 0 1 0\\nf 1 2 3 4\\n", filename="q.obj").triangulation()
    {'file_faces': 1, 'polygons': 1, 'triangles': 2}
    """
    fmt = mesh_format(filename, file_type)
    data = bytes(data)
    if not data.strip():
        raise FileFormatError("the file is empty", filename=filename)
    vertices, faces, corners, origin = MESH_READERS[fmt](data, filename, base_dir, max_vertices)
    vertices, faces = _validated(vertices, faces, filename, origin)
    if corners is not None:
        corners = np.ascontiguousarray(corners, dtype=np.float64).reshape(-1, 3, 2)
        if not np.isfinite(corners).all():
            bad = int(np.flatnonzero(~np.isfinite(corners).all(axis=(1, 2)))[0])
            raise FileFormatError(f"triangle {bad} has non-finite texture coordinates {corners[bad].tolist()}",
                                  filename=filename)
    return MeshFile(vertices, faces, corners, origin)


def _check_counts(filename: str | None, vertices: int, faces: int | None, max_vertices: int | None) -> None:
    """LimitExceededError when a file shows more vertices or triangles than the limit allows."""
    if max_vertices is None:
        return
    name = filename or "the file"
    if vertices > max_vertices:
        raise LimitExceededError(f"{name} has {vertices:,} vertices or more, the limit is {max_vertices:,} "
                                 "(max_vertices)")
    if faces is not None and faces > FACES_PER_VERTEX * max_vertices:
        raise LimitExceededError(f"{name} has {faces:,} triangles or more, the limit is {FACES_PER_VERTEX} per "
                                 f"allowed vertex, {FACES_PER_VERTEX * max_vertices:,} (max_vertices)")


def _read_gltf(data: bytes, filename: str | None, base_dir: str | Path | None,
               max_vertices: int | None = None) -> Read:
    return (*read_scene_mesh(data, filename=filename, base_dir=base_dir, max_vertices=max_vertices), None, None)


def _read_ply(data: bytes, filename: str | None, base_dir: str | Path | None,
              max_vertices: int | None = None) -> Read:
    """trimesh's PLY parser (ASCII and binary), without the texture visual it would build (which needs
    Pillow and, by default, splits the vertices at UV seams): the vertex and face elements as read, and
    the UVs from the raw element data."""
    declared = _check_ply_header(data, filename, max_vertices)
    import trimesh
    from trimesh.exchange.ply import load_ply

    try:
        loaded = load_ply(io.BytesIO(data), fix_texture=False, skip_materials=True)
        raw = loaded["metadata"]["_ply_raw"]
        mesh = trimesh.Trimesh(vertices=loaded["vertices"], faces=loaded.get("faces"), process=False)
        vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    except Exception as exc:  # noqa: BLE001 - trimesh raises anything from ValueError to KeyError
        detail = str(exc).strip() or type(exc).__name__
        raise FileFormatError(f"not a readable PLY file ({detail[:300]})", filename=filename) from exc
    if declared is not None and len(vertices) != declared:
        raise FileFormatError(f"the header declares {declared} vertices but {len(vertices)} were read",
                              filename=filename)
    return vertices, faces, _ply_uvs(raw, vertices, faces), None


PLY_UV_NAMES = (("s", "t"), ("u", "v"), ("texture_u", "texture_v"))
"""Vertex property pairs PLY writers use for texture coordinates, in the order they are looked for."""


def _ply_uvs(raw: dict, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray | None:
    """Corner UVs (m, 3, 2) of a PLY's elements: a vertex property pair (`PLY_UV_NAMES`), else a face
    ``texcoord`` list of six values per triangle (all triangles); None when neither is there."""
    data = raw.get("vertex", {}).get("data")
    names = set(data.dtype.names or ()) if isinstance(data, np.ndarray) else set(data or ())
    for u, v in PLY_UV_NAMES:
        if u in names and v in names:
            uvs = np.column_stack([np.asarray(data[u], dtype=np.float64).reshape(-1),
                                   np.asarray(data[v], dtype=np.float64).reshape(-1)])
            if len(uvs) == len(vertices):
                return corner_uvs(uvs, faces)
    face = raw.get("face", {}).get("data")
    texcoord = None
    if isinstance(face, dict):
        texcoord = face.get("texcoord")
    elif isinstance(face, np.ndarray) and face.dtype.names and "texcoord" in face.dtype.names:
        texcoord = face["texcoord"]
        if texcoord.dtype.names:  # a binary list: (count, values)
            texcoord = texcoord[texcoord.dtype.names[-1]]
    if texcoord is None:
        return None
    try:
        texcoord = np.asarray(texcoord, dtype=np.float64)
    except (TypeError, ValueError):  # lists of different lengths: polygons
        return None
    if texcoord.shape != (len(faces), 6):
        return None
    return texcoord.reshape(-1, 3, 2)


def _read_stl(data: bytes, filename: str | None, base_dir: str | Path | None,
              max_vertices: int | None = None) -> Read:
    binary = _check_stl_size(data, filename)
    triangles = int.from_bytes(data[80:84], "little") if binary else data.count(b"vertex") // 3
    _check_counts(filename, 3 * triangles, triangles, max_vertices)
    return (*_read_with_trimesh(data, "stl", filename), None, None)


def _read_off(data: bytes, filename: str | None, base_dir: str | Path | None,
              max_vertices: int | None = None) -> Read:
    """ASCII OFF (``OFF``, ``COFF``, ``NOFF`` ... headers; extra values on a line, such as
    colours, are ignored): the declared counts are checked before anything is read, and every
    face's corner count against its line and the vertex count."""
    if b"\x00" in data:
        raise FileFormatError("not an ASCII OFF file (binary data)", filename=filename)
    lines = _numbered_lines(data)

    def content():
        for lineno, raw in lines:
            line = raw.split(b"#", 1)[0].strip()
            if line:
                yield lineno, line

    rows = content()

    def error(problem: str, lineno: int) -> FileFormatError:
        return FileFormatError(problem, filename=filename, where=f"line {lineno}")

    lineno, first = next(rows, (1, b""))
    keyword, _, rest = first.partition(b" ")
    if not re.fullmatch(rb"[A-Z0-9]*OFF", keyword.strip()) or b"BINARY" in rest.upper():
        raise error(f"not an ASCII OFF file: the header is {first[:40].decode('latin-1')!r}", lineno)
    counts = rest.split()
    if not counts:
        lineno, counted = next(rows, (lineno, b""))
        counts = counted.split()
    try:
        n_vertices, n_faces = int(counts[0]), int(counts[1])
    except (ValueError, IndexError):
        raise error("expected the counts line 'vertices faces edges'", lineno) from None
    if n_vertices < 0 or n_faces < 0:
        raise error(f"negative counts {n_vertices} {n_faces}", lineno)
    _check_counts(filename, n_vertices, n_faces, max_vertices)
    vertices = np.empty((n_vertices, 3))
    for i in range(n_vertices):
        lineno, line = next(rows, (lineno, None))
        if line is None:
            raise error(f"the header declares {n_vertices} vertices but only {i} follow (truncated file?)", lineno)
        parts = line.split()
        if len(parts) < 3:
            raise error(f"vertex line has {len(parts)} numbers, need 3", lineno)
        try:
            vertices[i] = (float(parts[0]), float(parts[1]), float(parts[2]))
        except ValueError:
            raise error(f"vertex coordinates are not numbers: {line[:80].decode('latin-1')!r}", lineno) from None
    triangles = array("q")
    polygons = array("q")
    polygon_faces = array("q")  # the file face of each triangle in `polygons`
    limit = None if max_vertices is None else FACES_PER_VERTEX * max_vertices
    for f in range(n_faces):
        lineno, line = next(rows, (lineno, None))
        if line is None:
            raise error(f"the header declares {n_faces} faces but only {f} follow (truncated file?)", lineno)
        parts = line.split()
        try:
            corners = int(parts[0])
        except ValueError:
            raise error(f"face corner count {parts[0][:40].decode('latin-1')!r} is not an integer", lineno) from None
        if not 3 <= corners <= len(parts) - 1 or corners > max(n_vertices, 3):
            raise error(f"face declares {corners} corners but the line has {len(parts) - 1} values and the file "
                        f"{n_vertices} vertices", lineno)
        try:
            index = [int(p) for p in parts[1:corners + 1]]
        except ValueError:
            raise error("face corners are not vertex indices", lineno) from None
        if corners == 3:
            triangles.extend(index)
        elif corners == 4:  # as trimesh splits quads
            polygons.extend((index[0], index[1], index[2], index[2], index[3], index[0]))
            polygon_faces.extend((f, f))
        else:
            for a, b in zip(index[1:-1], index[2:]):
                polygons.extend((index[0], a, b))
            polygon_faces.extend([f] * (corners - 2))
        if limit is not None and (len(triangles) + len(polygons)) // 3 > limit:
            _check_counts(filename, n_vertices, (len(triangles) + len(polygons)) // 3, max_vertices)
    faces = np.concatenate([np.frombuffer(triangles, dtype=np.int64), np.frombuffer(polygons, dtype=np.int64)])
    origin = None
    if polygon_faces:  # the triangles came first: the file faces that are triangles, in order
        is_polygon = np.zeros(n_faces, dtype=bool)
        is_polygon[np.frombuffer(polygon_faces, dtype=np.int64)] = True
        origin = np.concatenate([np.flatnonzero(~is_polygon), np.frombuffer(polygon_faces, dtype=np.int64)])
    return vertices, faces.reshape(-1, 3), None, origin


def _numbered_lines(data: bytes):
    """(line number, line) one at a time, without a list of every line (``\r``-only files too)."""
    if b"\n" not in data and b"\r" in data:
        data = data.replace(b"\r", b"\n")
    return enumerate(io.BytesIO(data), start=1)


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


def _validated(vertices: np.ndarray, faces: np.ndarray, filename: str | None,
               origin: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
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
        which = f"face {f}" if origin is None else f"face {origin[f]} (triangle {f} once its polygons are split)"
        raise FileFormatError(
            f"{which} refers to vertex indices {faces[f].tolist()} but there are {len(vertices)} vertices",
            filename=filename,
        )
    return np.ascontiguousarray(vertices), np.ascontiguousarray(faces)


def _read_obj(data: bytes, filename: str | None, max_vertices: int | None = None) -> Read:
    """Wavefront OBJ: ``v`` lines in order, ``f`` polygons as triangle fans, ``vt`` and the corners'
    texture coordinate indices when the file has any, the rest ignored.

    The ``v`` lines are counted first (a byte count, no parsing) and refused over
    ``max_vertices``; then the lines are read one at a time, coordinates straight into an array.
    """
    if b"\x00" in data:
        raise FileFormatError("not an OBJ file (binary data)", filename=filename)
    counted = sum(data.count(prefix) for prefix in (b"\nv ", b"\nv\t", b"\rv ")) + (data[:2] in (b"v ", b"v\t"))
    _check_counts(filename, counted, None, max_vertices)
    capacity = max(counted, 16)
    vertices = np.empty((capacity, 3))
    count = 0
    faces = array("q")
    origin = array("q")  # the file face of each triangle
    file_faces = 0
    textured = b"\nvt" in data or b"\rvt" in data or data.startswith(b"vt")
    texcoords = array("d")
    corner_texcoords = array("q")  # per triangle corner, -1 where the face names no vt
    face_limit = None if max_vertices is None else FACES_PER_VERTEX * max_vertices
    for lineno, raw in _numbered_lines(data):

        def error(problem: str) -> FileFormatError:
            return FileFormatError(problem, filename=filename, where=f"line {lineno}")

        line = raw.strip()
        if not line or line[:1] == b"#":
            continue
        parts = line.split()
        key = parts[0]
        if key == b"v":
            if len(parts) < 4:
                raise error(f"vertex line has {len(parts) - 1} numbers, need 3")
            try:
                xyz = (float(parts[1]), float(parts[2]), float(parts[3]))
            except ValueError as exc:
                raise error(f"vertex coordinates are not numbers: {_text(line[:80])!r}") from exc
            if not all(np.isfinite(xyz)):
                raise error(f"vertex {count + 1} has non-finite coordinates {xyz}")
            if count == capacity:
                _check_counts(filename, count + 1, None, max_vertices)
                capacity *= 2
                vertices = np.resize(vertices, (capacity, 3))
            vertices[count] = xyz
            count += 1
        elif key == b"vt" and textured:
            try:
                uv = (float(parts[1]), float(parts[2]) if len(parts) > 2 else 0.0)
            except (ValueError, IndexError) as exc:
                raise error(f"texture coordinates are not numbers: {_text(line[:80])!r}") from exc
            if not all(np.isfinite(uv)):
                raise error(f"texture coordinate {len(texcoords) // 2 + 1} is not finite {uv}")
            texcoords.extend(uv)
        elif key == b"f":
            if len(parts) < 4:
                raise error(f"face has {len(parts) - 1} corners, need at least 3")
            corners = []
            uvs = []
            for token in parts[1:]:
                fields = token.split(b"/", 2)
                try:
                    index = int(fields[0])
                except ValueError as exc:
                    raise error(f"face corner {_text(token[:40])!r} is not a vertex index") from exc
                resolved = index - 1 if index > 0 else count + index
                if index == 0 or not 0 <= resolved < count:
                    raise error(f"face corner {_text(token[:40])!r} refers to a vertex not defined yet "
                                f"({count} so far)")
                corners.append(resolved)
                if textured:
                    uvs.append(_texcoord_index(fields, len(texcoords) // 2, token, error))
            first = corners[0]
            for a, b in zip(corners[1:-1], corners[2:]):
                faces.extend((first, a, b))
            origin.extend([file_faces] * (len(corners) - 2))
            file_faces += 1
            for a, b in zip(uvs[1:-1], uvs[2:]):
                corner_texcoords.extend((uvs[0], a, b))
            if face_limit is not None and len(faces) > 3 * face_limit:
                _check_counts(filename, count, len(faces) // 3, max_vertices)
        elif not re.fullmatch(rb"[A-Za-z_][A-Za-z0-9_]*", key):
            raise error(f"not an OBJ statement: {_text(line[:80])!r}")
    if not count:
        raise FileFormatError("no vertex ('v') lines: not an OBJ mesh", filename=filename)
    corners = None
    indices = np.frombuffer(corner_texcoords, dtype=np.int64)
    if len(texcoords) and indices.size and (indices >= 0).all():
        corners = np.frombuffer(texcoords, dtype=np.float64).reshape(-1, 2)[indices].reshape(-1, 3, 2)
    triangles = np.frombuffer(faces, dtype=np.int64).reshape(-1, 3).copy()
    split = len(origin) > file_faces
    return vertices[:count].copy(), triangles, corners, np.frombuffer(origin, dtype=np.int64).copy() if split else None


def _texcoord_index(fields: list[bytes], defined: int, token: bytes, error) -> int:
    """The 0-based ``vt`` of a face corner's fields (``v/vt/vn``), -1 when it names none."""
    if len(fields) < 2 or not fields[1]:
        return -1
    try:
        index = int(fields[1])
    except ValueError as exc:
        raise error(f"face corner {_text(token[:40])!r} has a texture coordinate index that is not a number") \
            from exc
    resolved = index - 1 if index > 0 else defined + index
    if index == 0 or not 0 <= resolved < defined:
        raise error(f"face corner {_text(token[:40])!r} refers to a texture coordinate not defined yet "
                    f"({defined} so far)")
    return resolved


def _text(data: bytes) -> str:
    return data.decode("utf-8", errors="replace")


def _check_stl_size(data: bytes, filename: str | None) -> bool:
    """A binary STL must be exactly 84 + 50 * triangles bytes; trimesh reads anything else as an
    (empty) ASCII STL, which would hide a truncated upload. True for a binary STL."""
    if len(data) >= 84 and 84 + 50 * int.from_bytes(data[80:84], "little") == len(data):
        return True
    if data.lstrip()[:5].lower() == b"solid":
        return False
    if len(data) < 84:
        raise FileFormatError(f"not an STL file: {len(data)} bytes, no 'solid' header", filename=filename)
    triangles = int.from_bytes(data[80:84], "little")
    raise FileFormatError(
        f"binary STL header declares {triangles} triangles ({84 + 50 * triangles} bytes) but the file has "
        f"{len(data)} bytes (truncated?)",
        filename=filename,
    )


def _check_ply_header(data: bytes, filename: str | None, max_vertices: int | None = None) -> int | None:
    """The declared vertex count (checked against the limit); catches truncated ASCII PLY files,
    which trimesh reads short."""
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
    declared = dict(counts)
    _check_counts(filename, declared.get("vertex", 0), declared.get("face"), max_vertices)
    if fmt == "ascii":
        body = data[end + len(b"end_header"):]
        lines = sum(1 for _, line in _numbered_lines(body) if line.strip())
        needed = sum(count for _, count in counts)
        if lines < needed:
            declared = ", ".join(f"{count} {name}" for name, count in counts)
            raise FileFormatError(
                f"the header declares {declared} but only {lines} data lines follow (truncated file?)",
                filename=filename,
            )
    return dict(counts).get("vertex")


def _read_obj_file(data: bytes, filename: str | None, base_dir: str | Path | None,
                   max_vertices: int | None = None) -> Read:
    return _read_obj(data, filename, max_vertices)


MESH_READERS = {"obj": _read_obj_file, "ply": _read_ply, "off": _read_off, "stl": _read_stl, "glb": _read_gltf,
                "gltf": _read_gltf}
"""Mesh file suffix -> reader of (bytes, file name, base folder, max vertices) -> `Read`: one entry a format."""
MESH_FORMATS = tuple(MESH_READERS)
