"""The client's one exception tree.

::

    ShapespaceError                 every error the client raises on purpose
    ├── APIError                    the service answered with an error status (problem+json)
    ├── TransportError              the service could not be reached, or a request failed in
    │                               transit (wraps the httpx error, kept as ``__cause__``)
    └── StreamError                 a frame stream ended without its end record, with an error
                                    record, or with bytes that break the format

Misuse of the client itself (both ``frames`` and ``times``, an unknown format name, a
non-finite coordinate that JSON cannot carry) raises ``ValueError`` / ``TypeError`` at the
call, before anything is sent.
"""

from __future__ import annotations

import json
from typing import Any

__all__ = ["APIError", "ShapespaceError", "StreamError", "TransportError"]


class ShapespaceError(Exception):
    """Root of the client's exception tree: catch this to catch every service failure."""


class APIError(ShapespaceError):
    """The service answered with an error status, usually an RFC 9457 problem.

    Attributes
    ----------
    status : int
        HTTP status (422 for invalid input, 401 without a valid key, 503 when retries ran out, ...).
    title, detail : str
        The problem's title and its detail (what is wrong and where).
    type : str or None
        The problem type, ``urn:shapespace:problem:<slug>``; ``slug`` is the last part.
    field : str or None
        The offending request field: ``errors[0].field`` of the problem, else the first element
        of ``errors[0].loc``.
    index : int or None
        The offending element (point, face, joint) of that field, when the service names one.
    errors : list of dict
        Every ``{"field", "loc", "message", "index"}`` entry of the problem.
    problem : dict or None
        The problem document as received; None when the body was not problem JSON (a proxy's
        HTML error page, say).
    url : str or None
        The request URL.
    """

    def __init__(self, status: int, title: str, detail: str, *, type: str | None = None,
                 field: str | None = None, index: int | None = None, errors: list[dict] | None = None,
                 problem: dict | None = None, url: str | None = None):
        super().__init__(f"{status} {title}: {detail}" if detail else f"{status} {title}")
        self.status = int(status)
        self.title = title
        self.detail = detail
        self.type = type
        self.field = field
        self.index = index
        self.errors = list(errors or [])
        self.problem = problem
        self.url = url

    @property
    def slug(self) -> str | None:
        """The problem type without its ``urn:shapespace:problem:`` prefix (``invalid-request``...)."""
        return self.type.rsplit(":", 1)[-1] if self.type else None

    @property
    def is_client_error(self) -> bool:
        """True for a 4xx: the request itself was refused (fix the input, do not retry)."""
        return 400 <= self.status < 500

    @classmethod
    def from_response(cls, status: int, reason: str, content_type: str, body: bytes,
                      url: str | None = None) -> APIError:
        """Build the error from a response's status, reason phrase, Content-Type and body."""
        problem: Any = None
        if "json" in content_type.lower():
            try:
                problem = json.loads(body)
            except ValueError:
                problem = None
        if not isinstance(problem, dict):
            text = body.decode("utf-8", errors="replace").strip()
            return cls(status, reason or "HTTP error", text[:500], url=url)
        errors = [e for e in problem.get("errors") or [] if isinstance(e, dict)]
        field = index = None
        if errors:
            first = errors[0]
            field = first.get("field")
            loc = first.get("loc") or []
            if field is None and loc and isinstance(loc[0], str):
                field = loc[0]
            index = first.get("index")
        return cls(int(problem.get("status", status)), str(problem.get("title") or reason or "HTTP error"),
                   str(problem.get("detail") or ""), type=problem.get("type"), field=field, index=index,
                   errors=errors, problem=problem, url=url)


class TransportError(ShapespaceError):
    """The request did not get an answer: connection refused, DNS failure, timeout, reset.

    The httpx exception is ``__cause__`` (and ``cause``). ``attempts`` counts the tries made,
    retries included (connection failures are retried with backoff before this is raised).
    """

    def __init__(self, message: str, *, attempts: int = 1, url: str | None = None,
                 cause: BaseException | None = None):
        super().__init__(message)
        self.attempts = attempts
        self.url = url
        self.cause = cause


class StreamError(ShapespaceError):
    """A frame stream that did not end well: never silently short.

    Raised when the response ends (or the connection breaks, or goes idle past the read
    timeout) before the end record, when the service sends an error record (decoding failed
    after the stream started: ``status``, ``title``, ``detail`` are the record's), or when the
    bytes break the format. ``frames`` is the number of frames received before.
    """

    def __init__(self, message: str, *, frames: int = 0, status: int | None = None, title: str | None = None,
                 detail: str | None = None, record: dict | None = None):
        super().__init__(message)
        self.frames = frames
        self.status = status
        self.title = title
        self.detail = detail
        self.record = record
