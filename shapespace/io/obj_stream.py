"""The OBJ sequence output: every frame as one object of a Wavefront OBJ text, streamed.

Frame i is the object ``o frame_<i>`` with its vertex lines and, for a mesh, its triangles
(``f``), for a skeleton its bones (``l``), indices 1-based and counted over the whole file as
OBJ wants, so an importer that splits objects gets one per frame. Comment lines carry the
rest: ``# shapespace`` and the header record as JSON (faces left out: they are the ``f``
lines), ``# t`` before each frame's object, ``# end`` or ``# error`` and its record last.
`frame_text` is also what the command line writes to one file per frame.
"""

from __future__ import annotations

import numpy as np
import orjson

from .entries import Output
from .streams import FRAME_OVERHEAD, HEADER_OVERHEAD, TEXT_POINT, Encoder

OBJ_INDEX = 12  # a 1-based index up to 10^10 and its separator


def frame_text(index: int, t: float, positions: np.ndarray, header: dict, offset: int = 0) -> str:
    """One frame as an OBJ object: `positions` (n, 3) as ``v`` lines, then the mesh's ``f`` or the
    skeleton's ``l`` lines from the header's faces or parents, vertex numbers after `offset`."""
    lines = [f"o frame_{index}", f"# t {t!r}"]
    if positions.dtype == np.float32:  # shortest text that reads back as the same float32
        lines += [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in positions.tolist()]
    else:
        lines += [f"v {x!r} {y!r} {z!r}" for x, y, z in positions.tolist()]
    base = offset + 1
    if header["kind"] == "mesh":
        faces = np.asarray(header["faces"], dtype=np.int64).reshape(-1, 3) + base
        lines += [f"f {a} {b} {c}" for a, b, c in faces.tolist()]
    else:
        lines += [f"l {p + base} {j + base}" for j, p in enumerate(np.asarray(header["parents"]).tolist()) if p >= 0]
    return "\n".join(lines) + "\n"


class OBJEncoder(Encoder):
    """The frames of one morph as the objects of one OBJ text (see the module docstring)."""

    def header(self, head: dict) -> bytes:
        self.head = head
        self.count = int(head["count"])
        shown = {k: v for k, v in head.items() if k != "faces"}
        return b"# shapespace " + orjson.dumps(shown, option=orjson.OPT_SERIALIZE_NUMPY) + b"\n"

    def frame(self, index: int, t: float, positions: np.ndarray, orientations: np.ndarray | None = None) -> bytes:
        """Positions only: OBJ has no joint orientations."""
        return frame_text(index, t, np.asarray(positions), self.head, index * self.count).encode()

    def end(self, frames: int) -> bytes:
        return f"# end {frames} frames\n".encode()

    def error(self, record: dict) -> bytes:
        return b"# error " + orjson.dumps(record) + b"\n"


def obj_bytes(kind: str, n: int, k: int, faces: int, orientations: bool) -> int:
    """Upper estimate of an OBJ sequence: per frame n vertex lines and the faces' or bones' lines."""
    per_frame = n * (TEXT_POINT + 2) + (faces if kind == "mesh" else n) * (3 * OBJ_INDEX + 2) + FRAME_OVERHEAD
    return HEADER_OVERHEAD + 32 * n * (kind == "skeleton") + k * per_frame


OBJ_OUTPUTS: dict[str, Output] = {"obj": Output(
    "obj", "model/obj", "a Wavefront OBJ text with one object per frame (o frame_<i>), streamed; positions only",
    obj_bytes, {"type": "string", "description": "OBJ text, one object per frame"}, encoder=OBJEncoder,
    suffixes=(".obj",))}
