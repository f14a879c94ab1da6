"""The registry of inputs and outputs: every file input and every output format, in one place.

The format modules build their own tables (`streams.STREAM_OUTPUTS`,
`documents.DOCUMENT_OUTPUTS`, `obj_stream.OBJ_OUTPUTS`, `bvh_writer.BVH_OUTPUTS`, `inputs.FILE_INPUTS`, `meshes.MESH_FORMATS` for the mesh file
suffixes); this module merges them. Adding a format is one module (or one function in one)
plus one entry in its table: the service's format enum, its OpenAPI responses, `/v1/info`, the
command line's choices and input flags (`parameters`) and the documentation's tables are all
read from here.

>>> list(OUTPUTS)
['json', 'ndjson', 'sse', 'f32', 'glb', 'gltf', 'obj', 'bvh']
>>> output("glb").media_type, output("glb").document
('model/gltf-binary', True)
"""

from __future__ import annotations

from ..errors import ChoiceError, ShapeSpaceError
from .bvh_writer import BVH_OUTPUTS, OUTPUT_KINDS
from .documents import DOCUMENT_OUTPUTS
from .entries import Input, Output, Parameter
from .inputs import FILE_INPUTS
from .meshes import MESH_FORMATS
from .obj_stream import OBJ_OUTPUTS
from .streams import STREAM_OUTPUTS

OUTPUTS: dict[str, Output] = {**STREAM_OUTPUTS, **DOCUMENT_OUTPUTS, **OBJ_OUTPUTS, **BVH_OUTPUTS}
KINDS: dict[str, tuple[str, ...]] = dict(OUTPUT_KINDS)
"""outputs for some kinds of morph only (`check_kind`); every other output takes meshes and skeletons"""
INPUTS: dict[str, Input] = dict(FILE_INPUTS)
DEFAULT_OUTPUT = "json"
PLURAL = {"mesh": "meshes", "skeleton": "skeletons"}


class UnknownOutputError(ShapeSpaceError):
    """A format name that no output registers."""


def output(name: str) -> Output:
    """The registered output called `name`."""
    try:
        return OUTPUTS[name]
    except KeyError:
        raise UnknownOutputError(f"unknown output format {name!r}; expected one of {', '.join(OUTPUTS)}",
                                 field="format") from None


def check_kind(name: str, kind: str) -> None:
    """ChoiceError (field format) when the output `name` is not for morphs of `kind` ('mesh' or 'skeleton').

    >>> check_kind("bvh", "mesh")
    Traceback (most recent call last):
    ...
    shapespace.errors.ChoiceError: format bvh is for skeletons only; a mesh morph can be written as json, ndjson, sse, f32, glb, gltf, obj
    """
    kinds = KINDS.get(name)
    if kinds is not None and kind not in kinds:
        others = [o for o in OUTPUTS if kind in KINDS.get(o, (kind,))]
        wanted = " and ".join(PLURAL[k] for k in kinds)
        raise ChoiceError(f"format {name} is for {wanted} only; a {kind} morph can be written as {', '.join(others)}",
                          field="format")


def media_types() -> dict[str, str]:
    """Media type -> output name, aliases included (the first output of a media type wins)."""
    table: dict[str, str] = {}
    for entry in OUTPUTS.values():
        for media in (entry.media_type, *entry.aliases):
            table.setdefault(media, entry.name)
    return table


def upload_formats() -> dict[str, list[str]]:
    """'<kind>s.<field>' -> the suffixes that field takes, over every input (for `/v1/info`)."""
    table: dict[str, list[str]] = {}
    for entry in INPUTS.values():
        for field in entry.files:
            known = table.setdefault(f"{PLURAL[entry.kind]}.{field}", [])
            known.extend(s for s in entry.suffixes if s not in known)
    return table


def parameters(kind: str) -> dict[str, Parameter]:
    """Every parameter of the inputs of `kind` ('mesh' or 'skeleton'), by name."""
    return {p.name: p for entry in INPUTS.values() if entry.kind == kind for p in entry.parameters}


__all__ = ["DEFAULT_OUTPUT", "INPUTS", "KINDS", "check_kind", "MESH_FORMATS", "OUTPUTS", "UnknownOutputError", "media_types", "output",
           "parameters", "upload_formats"]
