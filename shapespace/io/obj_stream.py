"""The OBJ sequence output: every frame as one object of a Wavefront OBJ text, streamed.

Frame i is the object ``o frame_<i>`` with its vertex lines and, for a mesh, its smooth vertex normals
(``vn``, area-weighted, `shapespace.normals`) and triangles (``f v//vn``), for a skeleton its bones
(``l``), indices 1-based and counted over the whole file as OBJ wants, so an importer that splits
objects gets one per frame. A mesh whose input file had texture coordinates (`MorphJob.corner_uvs`)
gets its distinct UVs as ``vt`` lines once, before the first object, and faces ``f v/vt/vn``: OBJ
indexes UVs apart from positions, so a UV seam needs no extra vertices and the ``v`` lines stay the
geometric vertices, the JSON frames' positions. Comment lines carry the rest: ``# shapespace`` and the
header record as JSON (faces and UVs left out: they are the ``f`` and ``vt`` lines), ``# t`` before each
frame's object, ``# end`` or ``# error`` and its record last. `frame_text` is also what the command line
writes to one file per frame (each file with its own ``vt`` lines).
"""

from __future__ import annotations

import numpy as np
import orjson

from ..normals import vertex_normals
from .entries import Output
from .streams import FRAME_OVERHEAD, HEADER_OVERHEAD, TEXT_POINT, Encoder
from .texcoords import texcoord_table

OBJ_INDEX = 12  # a 1-based index up to 10^10 and its separator
TEXT_NORMAL = 3 * 16 + 4  # "vn" and three %.9g numbers
UVS = "uvs"
"""The key of the header record that carries a textured mesh's UVs to this encoder (`header_uvs`)."""


def header_uvs(corner_uvs: np.ndarray) -> dict:
    """What `MorphJob.header` adds for this output: under `UVS`, the distinct UVs (u, 2) and each face
    corner's index among them (m, 3) (`shapespace.io.texcoords.texcoord_table`)."""
    table, index = texcoord_table(corner_uvs)
    return {UVS: {"texcoords": table, "corners": index}}


def texcoord_lines(header: dict) -> str:
    """The ``vt`` lines of a header's UVs (empty without them)."""
    uvs = header.get(UVS)
    if uvs is None:
        return ""
    return "".join(f"vt {u!r} {v!r}\n" for u, v in np.asarray(uvs["texcoords"], dtype=np.float64).tolist())


def frame_text(index: int, t: float, positions: np.ndarray, header: dict, offset: int = 0, *,
               texcoords: bool = True) -> str:
    """One frame as an OBJ object: `positions` (n, 3) as ``v`` lines, then the mesh's normals and ``f``
    lines or the skeleton's ``l`` lines from the header's faces or parents, vertex numbers after
    `offset`; with `texcoords` (and UVs in the header) the ``vt`` lines first, so the text stands alone."""
    lines = [f"o frame_{index}", f"# t {t!r}"]
    if positions.dtype == np.float32:  # shortest text that reads back as the same float32
        lines += [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in positions.tolist()]
    else:
        lines += [f"v {x!r} {y!r} {z!r}" for x, y, z in positions.tolist()]
    base = offset + 1
    if header["kind"] == "mesh":
        faces = np.asarray(header["faces"], dtype=np.int64).reshape(-1, 3)
        normals = vertex_normals(faces, np.asarray(positions, dtype=np.float64))
        lines += [f"vn {x:.9g} {y:.9g} {z:.9g}" for x, y, z in normals.tolist()]
        corners = (faces + base).tolist()
        uvs = header.get(UVS)
        if uvs is None:
            lines += [f"f {a}//{a} {b}//{b} {c}//{c}" for a, b, c in corners]
        else:
            uv_corners = (np.asarray(uvs["corners"], dtype=np.int64) + 1).tolist()
            lines += [f"f {a}/{ta}/{a} {b}/{tb}/{b} {c}/{tc}/{c}"
                      for (a, b, c), (ta, tb, tc) in zip(corners, uv_corners)]
    else:
        lines += [f"l {p + base} {j + base}" for j, p in enumerate(np.asarray(header["parents"]).tolist()) if p >= 0]
    text = "\n".join(lines) + "\n"
    return texcoord_lines(header) + text if texcoords else text


class OBJEncoder(Encoder):
    """The frames of one morph as the objects of one OBJ text (see the module docstring)."""

    def header(self, head: dict, written: dict | None = None) -> bytes:
        """The header as an OBJ comment (its faces are each object's, from the array: `written`
        is not needed here) and the texture coordinates' lines."""
        self.head = head
        self.count = int(head["count"])
        shown = {k: v for k, v in head.items() if k not in ("faces", UVS)}
        return (b"# shapespace " + orjson.dumps(shown, option=orjson.OPT_SERIALIZE_NUMPY) + b"\n"
                + texcoord_lines(head).encode())

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None,
              report: dict | None = None) -> bytes:
        """Positions (and a mesh's normals) only: OBJ has no joint orientations and no reports."""
        return frame_text(index, t, np.asarray(positions), self.head, index * self.count, texcoords=False).encode()

    def end(self, frames: int, summary: dict | None = None) -> bytes:
        return f"# end {frames} frames\n".encode()

    def error(self, record: dict) -> bytes:
        return b"# error " + orjson.dumps(record) + b"\n"


def obj_bytes(kind: str, n: int, k: int, faces: int, orientations: bool) -> int:
    """Upper estimate of an OBJ sequence: per frame n vertex lines and, for a mesh, n normal lines and the
    faces' lines (three indices a corner), for a skeleton the bones' lines; a mesh's ``vt`` lines once."""
    if kind == "mesh":
        per_frame = n * (TEXT_POINT + 2 + TEXT_NORMAL) + faces * (9 * OBJ_INDEX + 2) + FRAME_OVERHEAD
        return HEADER_OVERHEAD + 3 * faces * TEXT_POINT + k * per_frame
    per_frame = n * (TEXT_POINT + 2) + n * (3 * OBJ_INDEX + 2) + FRAME_OVERHEAD
    return HEADER_OVERHEAD + 32 * n + k * per_frame


OBJ_OUTPUTS: dict[str, Output] = {"obj": Output(
    "obj", "model/obj", "a Wavefront OBJ text with one object per frame (o frame_<i>), streamed; meshes with smooth normals "
    "(vn) and the input file's UVs (vt)",
    obj_bytes, {"type": "string", "description": "OBJ text, one object per frame"}, encoder=OBJEncoder,
    suffixes=(".obj",), header=header_uvs)}
