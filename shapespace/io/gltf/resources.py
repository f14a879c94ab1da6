"""Where a .gltf's relative URIs (external buffers and images) are read from, and what may be read.

Only when the reader is given a place: ``base_dir`` a directory (files already on the server),
read relative to it, and a URI that leaves it is refused; or a mapping of uploaded resources
(`resource_name` of each uploaded file -> its bytes, as `shapespace.io.inputs.Upload.resources`),
where a relative URI is looked up by name, never on disk (absolute URIs and ``..`` are refused,
and a URI that names no resource is an error naming the missing file).  Remote URIs are never
fetched.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path
from urllib.parse import unquote, urlparse

from .model import ErrorFactory


def resource_name(path: str) -> str:
    """A relative resource path normalised (``/`` separators, no ``.`` or empty segments), or
    ValueError for an absolute path, one with ``..``, or an empty one.

    >>> resource_name("textures\\\\./wood.png")
    'textures/wood.png'
    >>> resource_name("../secret")
    Traceback (most recent call last):
    ValueError: contains '..'
    """
    text = path.replace("\\", "/")
    if text.startswith("/") or re.match(r"^[A-Za-z]:", text):
        raise ValueError("is absolute")
    parts = [part for part in text.split("/") if part not in ("", ".")]
    if ".." in parts:
        raise ValueError("contains '..'")
    if not parts or any("\x00" in part for part in parts):
        raise ValueError("names no file")
    return "/".join(parts)


class ExternalFiles:
    """The files a .gltf's relative URIs name: from ``base_dir`` (a directory, or a mapping of
    uploaded resources by `resource_name`), or none when it is None.

    ``error(problem, where)`` makes the `FileFormatError` of the file whose URIs these are.
    """

    def __init__(self, base_dir: str | Path | Mapping[str, bytes] | None, error: ErrorFactory):
        self.resources: Mapping[str, bytes] | None = base_dir if isinstance(base_dir, Mapping) else None
        self.base_dir = None if base_dir is None or self.resources is not None else Path(base_dir)
        self._error = error
        self._read: dict[Path, bytes] = {}  # files already read from base_dir: a file named twice is read once

    @property
    def readable(self) -> bool:
        """Whether external files may be read at all (a directory or resources were given)."""
        return self.base_dir is not None or self.resources is not None

    def read(self, uri: str, where: str) -> bytes:
        """The bytes of the file a (non-``data:``) URI names; ``where`` is the object that names it."""
        parsed = urlparse(uri)
        if parsed.netloc or (parsed.scheme and len(parsed.scheme) > 1):
            raise self._error(f"refers to the remote resource {uri[:100]!r}, which is not fetched", where)
        if self.resources is not None:
            return self._resource(uri, where)
        if self.base_dir is None:
            raise self._error(
                f"is stored in the external file {uri[:100]!r}; upload a .glb or a .gltf with embedded (data:) buffers",
                where,
            )
        base = self.base_dir.resolve()
        path = (base / unquote(uri)).resolve()
        if not path.is_relative_to(base):
            raise self._error(f"the file {uri[:100]!r} lies outside the base directory {str(base)!r}", where)
        try:
            if path not in self._read:
                self._read[path] = path.read_bytes()
            return self._read[path]
        except OSError as exc:
            raise self._error(f"cannot read the external file {uri[:100]!r} ({exc.strerror or exc})", where) from exc

    def _resource(self, uri: str, where: str) -> bytes:
        """The uploaded resource a relative URI names: by its normalised path, else by its file
        name when exactly one resource has it (browsers and curl send base names)."""
        assert self.resources is not None
        try:
            name = resource_name(unquote(uri))
        except ValueError as exc:
            raise self._error(f"the URI {uri[:100]!r} {exc}; only relative paths inside the upload are read",
                              where) from None
        if name in self.resources:
            return self.resources[name]
        base = name.rsplit("/", 1)[-1]
        same = [k for k in self.resources if k.rsplit("/", 1)[-1] == base]
        if len(same) == 1:
            return self.resources[same[0]]
        given = ", ".join(sorted(self.resources)[:10]) or "none"
        raise self._error(f"is stored in the external file {name[:100]!r}, which was not uploaded (resources given: "
                          f"{given[:300]}); send it as a resources part (curl -F 'resources=@{base[:100]}'), "
                          "zip the .gltf with its files, or upload a .glb", where)
