"""The input glTF document itself, with what `shapespace.io.gltf_roundtrip` needs to write it back
with the morph added."""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote

import numpy as np

from ..errors import guard
from .document import Document
from .morph_targets import choose_mesh

_IMAGE_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".webp": "image/webp",
                ".ktx2": "image/ktx2"}


@dataclass(frozen=True, eq=False)
class SourceDocument:
    """An input glTF as `shapespace.io.gltf_roundtrip` writes it back: its JSON (``raw``, never
    changed here), the bytes of every buffer a bufferView uses, and the external images beside a
    .gltf (index -> (bytes, media type), read only when ``base_dir`` was given).

    ``kind`` is ``"skin"`` (``skin``, its ``joints`` as node indices, in the order of the
    spec's joints) or ``"mesh"`` (``mesh``, the vertex count of each of its primitives in the
    order the spec concatenates them, each primitive's NORMAL and TANGENT as float arrays or
    None, and the outputs of the existing weights samplers on nodes of the mesh as
    ``(animation, sampler) -> (rows, targets)`` float arrays, one array per accessor: samplers that share
    an output accessor share it, and the writer pads it once).

    Shared data stays shared: buffers that name one resource (or one GLB chunk) hold the same bytes
    object, and images that name one file the same content, so the writer copies each once.
    ``size`` is what the writer copies of the input: its JSON (without the buffers' data: URIs), each
    distinct buffer content and each distinct image, in bytes.
    """

    raw: dict
    buffers: dict[int, memoryview]
    images: dict[int, tuple[bytes, str]]
    kind: str
    size: int
    filename: str | None = None
    skin: int | None = None
    joints: tuple[int, ...] = ()
    mesh: int | None = None
    vertex_counts: tuple[int, ...] = ()
    normals: tuple[np.ndarray | None, ...] = ()
    tangents: tuple[np.ndarray | None, ...] = ()
    weight_outputs: dict[tuple[int, int], np.ndarray] = dataclasses.field(default_factory=dict)

    def carried_bytes(self, k: int) -> int:
        """The bytes a document output with `k` frames carries of this input, beyond what the output's own
        estimate counts: ``size``, and for a mesh the float32 weights of its old targets in the new
        animation's key rows and the weights samplers padded for the `k` new targets (each distinct
        output once: its key rows times all the targets, old and new)."""
        if self.kind != "mesh":
            return self.size
        old = len(self.raw["meshes"][self.mesh]["primitives"][0].get("targets") or [])
        distinct = {id(values): values for values in self.weight_outputs.values()}.values()
        padded = sum(values.size // max(old, 1) * (old + k) for values in distinct)
        return self.size + 4 * (padded + (k + 1) * old)


class _FirstMorphed:
    def __repr__(self) -> str:
        return "FIRST_MORPHED"


FIRST_MORPHED = _FirstMorphed()
"""`read_source`'s ``mesh`` for the mesh `read_morph_targets` takes when given none (its ``mesh=None``)."""


@guard
def read_source(
    data: bytes,
    *,
    filename: str | None = None,
    skin: int | None = None,
    mesh: int | str | _FirstMorphed | None = None,
    base_dir: str | Path | Mapping[str, bytes] | None = None,
) -> SourceDocument:
    """The document of an upload whose skin ``skin`` or mesh ``mesh`` (give one) is morphed, with
    what writing it back needs (see `SourceDocument`); the same checks as the pose readers.

    ``mesh`` is chosen as `read_morph_targets` chooses it: a 0-based index, a name or a string of
    digits, or `FIRST_MORPHED` for the first mesh that has morph targets (its ``mesh=None``), so the
    morph is written into the mesh its poses came from."""
    doc = Document(data, filename, base_dir)
    file = doc.file
    buffers: dict[int, memoryview] = {}
    for v, view in enumerate(file.items("bufferViews")):
        b = file.index(getattr(view, "buffer", None), "buffers", f"bufferView {v}")
        if b not in buffers:
            buffers[b] = file.buffer(b, f"bufferView {v}")
    contents: dict[int, int] = {}  # id of each distinct content -> the most bytes of it any buffer uses
    for view in buffers.values():
        contents[id(view.obj)] = max(contents.get(id(view.obj), 0), view.nbytes)
    uris = sum(len(buffer.uri) for buffer in file.items("buffers") if isinstance(getattr(buffer, "uri", None), str)
               and buffer.uri.startswith("data:"))
    size = len(data) - len(file.bin_chunk or b"") - uris + sum(contents.values())
    images: dict[int, tuple[bytes, str]] = {}
    seen: set[int] = set()
    for i, image in enumerate(file.raw.get("images") or []):
        uri = image.get("uri") if isinstance(image, dict) else None
        if isinstance(uri, str) and not uri.startswith("data:") and file.external.readable:
            content = file.external.read(uri, f"image {i}")
            mime = image.get("mimeType") or _IMAGE_TYPES.get(Path(unquote(uri)).suffix.lower())
            if mime is None:
                raise file.error(f"cannot tell the media type of {uri[:100]!r}", f"image {i}")
            images[i] = (content, mime)
            size += 0 if id(content) in seen else len(content)
            seen.add(id(content))
    raw = copy.deepcopy(file.raw)
    if skin is not None:
        skin_index, joints = doc.nodes.skin(skin)
        return SourceDocument(raw, buffers, images, "skin", size, filename, skin=skin_index, joints=tuple(joints))
    if mesh is None:
        raise ValueError("give skin or mesh")
    mesh_index, mesh_obj = doc.meshes.get(choose_mesh(doc, None if mesh is FIRST_MORPHED else mesh))
    counts, normals, tangents = [], [], []
    for p in range(len(mesh_obj.primitives)):
        vertices, _ = doc.meshes.geometry(mesh_index, p)
        attributes = doc.meshes.attributes(mesh_index, p)
        here = f"{doc.meshes.label(mesh_index)} primitive {p}"
        counts.append(len(vertices))
        normals.append(None if "NORMAL" not in attributes else
                       doc.accessors.typed(attributes["NORMAL"], f"{here} NORMAL", types=("VEC3",), floats=True))
        tangents.append(None if "TANGENT" not in attributes else
                        doc.accessors.typed(attributes["TANGENT"], f"{here} TANGENT", types=("VEC4",), floats=True))
    drawing = {n for n, node in enumerate(file.items("nodes")) if getattr(node, "mesh", None) == mesh_index}
    outputs: dict[tuple[int, int], np.ndarray] = {}
    read: dict[int, np.ndarray] = {}  # one copy per accessor (`doc.accessors` decodes each once)
    for a, animation in enumerate(file.items("animations")):
        for c, channel in enumerate(getattr(animation, "channels", None) or []):
            target = getattr(channel, "target", None)
            if getattr(target, "path", None) != "weights" or getattr(target, "node", None) not in drawing:
                continue
            sampler = doc.animations.sampler_times(a, channel.sampler, f"animation {a} channel {c}")[0]
            values = doc.accessors.typed(sampler.output, f"animation {a} sampler {channel.sampler} output",
                                         types=("SCALAR",), floats=True)
            if id(values) not in read:
                read[id(values)] = np.array(values)
            outputs[(a, channel.sampler)] = read[id(values)]
    return SourceDocument(raw, buffers, images, "mesh", size, filename, mesh=mesh_index, vertex_counts=tuple(counts),
                          normals=tuple(normals), tangents=tuple(tangents), weight_outputs=outputs)
