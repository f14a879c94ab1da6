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

__all__ = ["FileFormatError", "display_name", "guard"]

_F = TypeVar("_F", bound=Callable)


def display_name(filename: str | None) -> str:
    """The name used for a file in messages (uploads may come without a name)."""
    return filename if filename else "<upload>"


class FileFormatError(ValueError):
    """Bad input file: ``str(err)`` is ``"<file>: <where>: <problem>"``.

    ``filename``, ``where`` and ``problem`` are also kept as attributes so that the service can
    put them into structured error responses.
    """

    def __init__(self, problem: str, *, filename: str | None = None, where: str | None = None):
        self.filename = display_name(filename)
        self.where = where
        self.problem = problem
        text = f"{self.filename}: {where}: {problem}" if where else f"{self.filename}: {problem}"
        super().__init__(text)

    def __reduce__(self):
        return (_rebuild, (self.problem, self.filename, self.where))


def _rebuild(problem: str, filename: str, where: str | None) -> FileFormatError:
    return FileFormatError(problem, filename=filename, where=where)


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
