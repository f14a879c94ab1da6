"""What an entry of the input and output registries (`shapespace.io.registry`) holds.

Each format module builds its own entries (`streams.STREAM_OUTPUTS`,
`documents.DOCUMENT_OUTPUTS`, `obj_stream.OBJ_OUTPUTS`, `inputs.FILE_INPUTS`); the registry merges them, and every list
of names elsewhere (the service's format enum and OpenAPI responses, `/v1/info`, the command
line's choices and input flags, the docs' tables) is read from the merged tables. `whole_number`
and `seconds` read a parameter's value from a flag's text.
"""

from __future__ import annotations

import math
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
    carries: Callable[[int], int] = int
    """for a document: what bytes of an input document it carries come to in it (base64 for .gltf)"""
    reports: bool = False
    """True when it carries a mesh morph's intersections report (`MeshSpec.intersections`): frame records'
    fields and the end's summary, or the animation's extras"""
    header: Callable[..., dict] | None = None
    """for an encoder that draws a mesh's UVs: corner UVs (m, 3, 2) -> what the header record it gets adds
    (`MorphJob.header`; the encoder keeps it out of the bytes of its header)"""

    @property
    def document(self) -> bool:
        """True for a whole file written after the last frame (glTF), False for a stream."""
        return self.write is not None


def whole_number(minimum: int, maximum: int | None = None) -> Callable[[str], int]:
    """A parser of text (a command-line flag): an integer >= `minimum` (and <= `maximum` when
    given), else ValueError saying why.

    >>> whole_number(0)("12"), whole_number(2, 4)("4")
    (12, 4)
    >>> whole_number(0)("-1")
    Traceback (most recent call last):
    ...
    ValueError: -1 is less than 0
    """
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise ValueError(f"{text!r} is not an integer") from None
        if value < minimum:
            raise ValueError(f"{value} is less than {minimum}")
        if maximum is not None and value > maximum:
            raise ValueError(f"{value} is more than {maximum}")
        return value
    return parse


def seconds(text: str) -> float:
    """A parser of text (a command-line flag): a finite time >= 0 in seconds, else ValueError saying why.

    >>> seconds("0.5")
    0.5
    >>> seconds("-1")
    Traceback (most recent call last):
    ...
    ValueError: -1 is not a time >= 0
    """
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{text!r} is not a number of seconds") from None
    if not (math.isfinite(value) and value >= 0):
        raise ValueError(f"{text} is not a time >= 0")
    return value


@dataclass(frozen=True)
class Parameter:
    """A value an input takes besides its files (a frame number, a target name, ...).

    `default` None with `required` True: the morph needs it (encoding one pose does not). The
    command line's flag of a parameter (``--frame0``, ``--file-type``) is read from here too: its
    help, its parser and its choices."""

    name: str
    kind: type
    default: Any
    help: str
    required: bool = False
    flag: str = ""
    """the help of its command-line flag: which file it goes with, and its default or that it is required"""
    one_pose: str | None = None
    """the flag's help where one pose is enough (``shapespace encode``), when it says something else"""
    parse: Callable[[str], Any] | None = None
    """the value from the flag's text, ValueError saying why not (`whole_number`, `seconds`); None: the text"""
    choices: tuple[str, ...] | None = None
    """the values it takes, when they are a fixed few (the flag offers these)"""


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
