"""The one exception type the file readers raise on bad input.

Uploads come from users, so every problem with the bytes (truncation, garbage, a wrong format, an
index or time that the file does not have) must reach the HTTP layer as a single, recognisable
error whose message says which file, what is wrong and where, instead of whatever trimesh, gltflib,
json or struct happened to raise.  ``FileFormatError`` subclasses ``ValueError`` so that generic
"bad value" handling keeps working.
"""

from __future__ import annotations

import functools
from typing import Callable, TypeVar

__all__ = ["FileFormatError", "UnsupportedFormatError", "display_name", "guard"]

_F = TypeVar("_F", bound=Callable)


def display_name(filename: str | None) -> str:
    """The name used for a file in messages (uploads may come without a name)."""
    return filename if filename else "<upload>"


class FileFormatError(ValueError):
    """Bad input file: ``str(err)`` is ``"<file>: <where>: <problem>"``.

    ``filename``, ``where`` and ``problem`` are also kept as attributes so that the service can
    put them into structured error responses; ``field`` is the input field the file came in
    (``pose0``, ``bvh``, ...), set by `shapespace.io.inputs`, None for a file read directly.
    """

    def __init__(self, problem: str, *, filename: str | None = None, where: str | None = None,
                 field: str | None = None):
        self.filename = display_name(filename)
        self.where = where
        self.problem = problem
        self.field = field
        text = f"{self.filename}: {where}: {problem}" if where else f"{self.filename}: {problem}"
        super().__init__(text)

    def __reduce__(self):
        return (_rebuild, (type(self), self.problem, self.filename, self.where, self.field))


class UnsupportedFormatError(FileFormatError):
    """A file whose format (from its name or an explicit file type) the input does not take."""

    def __init__(self, problem: str, *, filename: str | None = None, field: str | None = None):
        super().__init__(problem, filename=filename, field=field)
        self.args = (problem,)

    def __str__(self) -> str:
        return self.problem


def _rebuild(cls: type, problem: str, filename: str, where: str | None, field: str | None) -> FileFormatError:
    if cls is UnsupportedFormatError:
        return cls(problem, filename=filename, field=field)
    return cls(problem, filename=filename, where=where, field=field)


def guard(func: _F) -> _F:
    """Make a public reader raise only ``FileFormatError`` on bad bytes.

    The wrapped function must take the file name as the keyword argument ``filename``.  Any other
    exception escaping from the parsing libraries (or from numpy on absurd sizes) is converted,
    keeping the original as ``__cause__`` for the logs.
    """

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except FileFormatError:
            raise
        except Exception as exc:  # noqa: BLE001 - the point is to catch everything parsers raise
            detail = str(exc).strip() or "no details"
            if len(detail) > 300:
                detail = detail[:300] + "..."
            raise FileFormatError(
                f"unreadable file ({type(exc).__name__}: {detail})",
                filename=kwargs.get("filename"),
            ) from exc

    return wrapper  # type: ignore[return-value]
