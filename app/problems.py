"""Every error response is RFC 9457 problem details (``application/problem+json``).

One `Problem` exception carries status, title, detail and a list of per-field errors
(``{"field", "loc", "message", "index"}``); `problem_of` maps everything else onto it:
pydantic validation errors, the core's `ShapeSpaceError` (which carries `.field` and `.index`),
the file readers' `FileFormatError`, Starlette's HTTP exceptions (404, 405) and, last,
unexpected exceptions, which become a 500 whose detail does not leak the traceback (the
traceback goes to the log). The same mapping feeds the error record of a stream that fails
after its first byte, so a client sees one error vocabulary everywhere.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from http import HTTPStatus
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import Response
from pydantic import ValidationError
from starlette.exceptions import HTTPException as StarletteHTTPException

from shapespace.errors import (
    BudgetExceededError,
    ChoiceError,
    IndexRangeError,
    InputShapeError,
    LimitExceededError,
    MismatchedPosesError,
    MissingInputError,
    NonFiniteError,
    OutputTooLargeError,
    ShapeSpaceError,
    TimeRangeError,
    TopologyError,
    UnknownMethodError,
    WorkLimitError,
)
from shapespace.io.errors import FileFormatError, UnsupportedFormatError

PROBLEM_MEDIA_TYPE = "application/problem+json"
TYPE_PREFIX = "urn:shapespace:problem:"
MAX_ERRORS = 20
MAX_DETAIL = 1000
"""Longest detail or error message (characters): whatever of the input a message echoes is cut."""
MAX_NAME = 80
"""Longest field name or loc part echoed back (an unknown field may have any name)."""


def clip(text: Any, limit: int = MAX_DETAIL) -> str:
    """`text` as a string of at most `limit` characters (cut with an ellipsis)."""
    text = str(text)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _clip_loc(part: Any) -> Any:
    return part if isinstance(part, int) else clip(part, MAX_NAME)

_CORE_TITLES: dict[type, tuple[str, str]] = {  # subclasses before their bases: the first match wins
    ChoiceError: ("invalid-request", "Invalid request"),
    MissingInputError: ("invalid-request", "Invalid request"),
    OutputTooLargeError: ("output-too-large", "Output too large"),
    WorkLimitError: ("work-budget-exceeded", "Work budget exceeded"),
    LimitExceededError: ("limit-exceeded", "Limit exceeded"),
    MismatchedPosesError: ("mismatched-poses", "Poses do not correspond"),
    InputShapeError: ("invalid-shape", "Arrays of the wrong shape or size"),
    IndexRangeError: ("index-out-of-range", "Index out of range"),
    NonFiniteError: ("non-finite", "Non-finite coordinate"),
    TopologyError: ("invalid-topology", "Invalid topology"),
    TimeRangeError: ("time-out-of-range", "Time outside [0, 1]"),
    BudgetExceededError: ("budget-exceeded", "Work budget exceeded"),
    UnknownMethodError: ("unknown-method", "Unknown method"),
}

_MESSAGES = {
    "float_type": "expected a number",
    "int_type": "expected an integer",
    "bool_type": "expected true or false",
    "string_type": "expected a string",
    "list_type": "expected a list",
    "tuple_type": "expected a list of 3 values",
    "model_type": "expected a JSON object",
    "finite_number": "expected a finite number (NaN and Infinity are refused)",
    "missing": "is required",
    "extra_forbidden": "is not a field of this request",
    "too_long": "has too many items",
}
_SHOW_INPUT = {"float_type", "int_type", "bool_type", "string_type", "finite_number", "literal_error",
               "greater_than", "greater_than_equal", "less_than", "less_than_equal", "int_from_float",
               "bool_parsing", "float_parsing", "int_parsing", "enum"}


class Problem(Exception):
    """An error to answer with problem details: raise it anywhere in a request."""

    def __init__(self, status: int, title: str, detail: str, *, slug: str,
                 errors: Sequence[dict] = (), headers: dict[str, str] | None = None):
        detail = clip(detail)
        super().__init__(detail)
        self.status = int(status)
        self.title = title
        self.detail = detail
        self.slug = slug
        self.errors = [_clip_error(e) for e in list(errors)[:MAX_ERRORS]]
        self.headers = headers or {}

    def body(self, instance: str | None) -> dict[str, Any]:
        return {
            "type": TYPE_PREFIX + self.slug,
            "title": self.title,
            "status": self.status,
            "detail": self.detail,
            "instance": instance,
            "errors": self.errors,
        }

    def response(self, instance: str | None) -> Response:
        return Response(
            json.dumps(self.body(instance)).encode(),
            status_code=self.status,
            media_type=PROBLEM_MEDIA_TYPE,
            headers=self.headers,
        )


def _clip_error(error: dict) -> dict:
    if not isinstance(error, dict):
        return error
    out = dict(error)
    if isinstance(out.get("message"), str):
        out["message"] = clip(out["message"])
    if isinstance(out.get("field"), str):
        out["field"] = clip(out["field"], MAX_NAME)
    if isinstance(out.get("loc"), list):
        out["loc"] = [_clip_loc(p) for p in out["loc"][:16]]
    return out


def field_error(field: str | None, message: str, index: int | None = None,
                loc: Sequence[str | int] | None = None) -> dict[str, Any]:
    """One entry of a problem's `errors` list."""
    return {"field": field, "loc": list(loc) if loc is not None else ([field] if field else []),
            "message": message, "index": index}


def invalid(field: str | None, message: str, *, index: int | None = None, slug: str = "invalid-request",
            title: str = "Invalid request", status: int = 422) -> Problem:
    """A 422 (by default) about one field, with the message as the detail."""
    return Problem(status, title, message, slug=slug, errors=[field_error(field, message, index)])


def _path(loc: Sequence[str | int]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "the body"


def _describe(value: Any) -> str:
    if isinstance(value, (dict, list, tuple)):
        kind = "an object" if isinstance(value, dict) else "a list"
        return f"{kind} of {len(value)} item{'s' if len(value) != 1 else ''}"
    if isinstance(value, bytes):
        value = value.decode("utf-8", errors="replace")
    try:
        text = json.dumps(value)
    except (TypeError, ValueError):
        text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def validation_errors(errors: Iterable[dict], *, strip: tuple[str, ...] = ()) -> tuple[list[dict], int]:
    """pydantic's error dicts as `errors` entries (at most MAX_ERRORS) and the total count."""
    out, total = [], 0
    for err in errors:
        total += 1
        if len(out) >= MAX_ERRORS:
            continue
        loc = [_clip_loc(p) for p in list(err.get("loc", ()))[:16]]
        while loc and loc[0] in strip:
            loc.pop(0)
        kind = err.get("type", "")
        message = _MESSAGES.get(kind)
        if message is None:
            raw = clip(err.get("msg", "is invalid"))
            message = raw[:1].lower() + raw[1:]
        if kind in _SHOW_INPUT and "input" in err:
            message += f", got {_describe(err['input'])}"
        if kind == "too_long" and len(loc) == 2 and loc[0] == "faces" and isinstance(err.get("input"), list):
            message = (f"has {len(err['input'])} vertex indices, but faces are triangles (3 each); split a polygon "
                       "[a, b, c, d, ...] into the fan [a, b, c], [a, c, d], ... as the mesh file readers do")
        field = str(loc[0]) if loc and isinstance(loc[0], str) else None
        index = next((p for p in loc[1:] if isinstance(p, int)), None)
        out.append(field_error(field, f"{_path(loc)}: {message}", index, loc))
    return out, total


def from_validation(errors: Iterable[dict], *, strip: tuple[str, ...] = (), what: str = "request body") -> Problem:
    """A 422 for pydantic errors; a body that is not JSON at all is a 400."""
    errors = list(errors)
    if errors and errors[0].get("type") == "json_invalid":
        reason = clip(errors[0].get("ctx", {}).get("error", errors[0].get("msg", "")), 200)
        detail = f"the {what} is not valid JSON: {reason}"
        return Problem(400, "Malformed JSON", detail, slug="malformed-json", errors=[field_error(None, detail)])
    entries, total = validation_errors(errors, strip=strip)
    if total == 1:
        detail = entries[0]["message"]
    else:
        detail = f"{total} problems in the {what}; the first: {entries[0]['message']}"
    return Problem(422, "Invalid request", detail, slug="invalid-request", errors=entries)


def problem_of(exc: BaseException) -> Problem:
    """The problem details for any exception raised while answering a request."""
    if isinstance(exc, Problem):
        return exc
    if isinstance(exc, ValidationError):
        return from_validation(exc.errors(include_url=False))
    if isinstance(exc, RequestValidationError):
        return from_validation(exc.errors(), strip=("body", "query", "path", "header"))
    if isinstance(exc, ShapeSpaceError):
        slug, title = next(((s, t) for cls, (s, t) in _CORE_TITLES.items() if isinstance(exc, cls)),
                           ("invalid-input", "Invalid input"))
        fields = exc.fields or (exc.field,)
        return Problem(422, title, str(exc), slug=slug,
                       errors=[field_error(f, str(exc), exc.index if f == exc.field else None) for f in fields])
    if isinstance(exc, FileFormatError):
        detail = f"{exc.field}: {exc}" if exc.field else str(exc)
        if isinstance(exc, UnsupportedFormatError):
            return Problem(415, "Unsupported file type", detail, slug="unsupported-file-type",
                           errors=[field_error(exc.field, detail)])
        return Problem(422, "Unreadable file", detail, slug="unreadable-file", errors=[field_error(exc.field, detail)])
    if isinstance(exc, StarletteHTTPException):
        phrase = HTTPStatus(exc.status_code).phrase if exc.status_code in HTTPStatus._value2member_map_ else "Error"
        detail = exc.detail if isinstance(exc.detail, str) else phrase
        return Problem(exc.status_code, phrase, detail, slug=phrase.lower().replace(" ", "-"),
                       headers=dict(exc.headers or {}))
    return Problem(500, "Internal Server Error",
                   "the server failed unexpectedly while answering this request; the failure has been logged",
                   slug="internal-error")


def install(app: FastAPI) -> None:
    """Register the problem-details handlers on an app.

    The handler for `Exception` runs in Starlette's ServerErrorMiddleware, which re-raises
    after answering, so the server logs the traceback of every 500.
    """

    async def handle(request: Request, exc: Exception) -> Response:
        return problem_of(exc).response(request.url.path)

    for cls in (Problem, RequestValidationError, ValidationError, StarletteHTTPException, ShapeSpaceError,
                FileFormatError, Exception):
        app.add_exception_handler(cls, handle)
