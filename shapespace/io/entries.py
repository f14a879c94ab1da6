"""What an entry of the input and output registries (`shapespace.io.registry`) holds.

Each format module builds its own entries (`streams.STREAM_OUTPUTS`,
`documents.DOCUMENT_OUTPUTS`, `obj_stream.OBJ_OUTPUTS`, `inputs.FILE_INPUTS`); the registry merges them, and every list
of names elsewhere (the service's format enum and OpenAPI responses, `/v1/info`, the command
line's choices, the docs' tables) is read from the merged tables.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

Estimate = Callable[[str, int, int, int, bool], int]
"""(kind, points n, frames k, faces, orientations) -> an upper estimate of the output bytes."""


@dataclass(frozen=True)
class Output:
    """An output format: a stream written record by record, or a document written at the end.

    Exactly one of `encoder` (a `streams.Encoder` class) and `write` (a function of the job,
    its (k, n, 3) positions and (k, n, 4) orientations or None, returning bytes) is set.
    `aliases` are further media types a client may ask for by Accept; `suffixes` the file
    name endings that mean this format; `openapi` the response body's OpenAPI schema.
    """

    name: str
    media_type: str
    summary: str
    estimate: Estimate
    openapi: dict[str, Any]
    encoder: type | None = None
    write: Callable[..., bytes] | None = None
    aliases: tuple[str, ...] = ()
    suffixes: tuple[str, ...] = ()
    header: Callable[..., dict] | None = None
    """for an encoder that draws a mesh's UVs: corner UVs (m, 3, 2) -> what the header record it gets adds
    (`MorphJob.header`; the encoder keeps it out of the bytes of its header)"""

    @property
    def document(self) -> bool:
        """True for a whole file written after the last frame (glTF), False for a stream."""
        return self.write is not None


@dataclass(frozen=True)
class Parameter:
    """A value an input takes besides its files (a frame number, a target name, ...).

    `default` None with `required` True: the morph needs it (encoding one pose does not)."""

    name: str
    kind: type
    default: Any
    help: str
    required: bool = False


@dataclass(frozen=True)
class Input:
    """A way files become a spec: the file fields it takes, the suffixes each accepts, its
    parameters, and `read(files, parameters, limits)` returning a `MeshSpec` or `SkeletonSpec`."""

    name: str
    kind: str
    files: tuple[str, ...]
    suffixes: tuple[str, ...]
    summary: str
    read: Callable[..., Any]
    parameters: tuple[Parameter, ...] = field(default=())
