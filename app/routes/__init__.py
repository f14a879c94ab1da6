"""What the resource routers share: dependencies, body reading, and OpenAPI fragments.

The morph endpoints take JSON or multipart at one path, so they read the body themselves
(`body_kind`, `json_body`, `read_form`) instead of declaring a body parameter; their request
schemas are declared with `request_body` and added to the OpenAPI components by
`app.main` (`OPENAPI_MODELS`, `UPLOAD_SCHEMAS`).

`require_api_key` guards every /v1 route when keys are configured. The morph dependency takes a
back-pressure slot (`app.admission`) after the key check and before the body is read; the job
layer refuses work over the compute budget (`max_work`) before the morph is built.
"""

from __future__ import annotations

import hmac
from collections.abc import Awaitable, Callable
from typing import Annotated, Any

import orjson
from fastapi import Depends, Request
from fastapi.responses import Response
from pydantic import BaseModel
from starlette.concurrency import run_in_threadpool
from starlette.datastructures import UploadFile
from starlette.exceptions import HTTPException
from starlette.formparsers import MultiPartException

from app import admission, schemas
from app.problems import PROBLEM_MEDIA_TYPE, Problem, field_error, invalid
from app.settings import SettingsDep
from app.streaming import Stats
from shapespace.io.inputs import Upload
from shapespace.io.registry import INPUTS, OUTPUTS
from shapespace.jobs import MorphJob

MAX_FORM_FIELDS = 32
MAX_FORM_FILES = 8


def get_stats(request: Request) -> Stats:
    return request.app.state.stats


StatsDep = Annotated[Stats, Depends(get_stats)]


def _presented_key(request: Request) -> str | None:
    scheme, _, token = request.headers.get("authorization", "").partition(" ")
    if scheme.lower() == "bearer" and token.strip():
        return token.strip()
    return request.headers.get("x-api-key") or None


def require_api_key(request: Request, settings: SettingsDep) -> None:
    """401 unless the request carries one of the configured API keys (none configured: open).

    The key is ``Authorization: Bearer <key>`` (or ``X-API-Key: <key>``). It is compared with
    every configured key, each in constant time (`hmac.compare_digest`), so neither the timing
    nor the number of comparisons tells which key, or how much of one, matched.
    """
    if not settings.api_keys:
        return
    given = _presented_key(request)
    if given is not None:
        presented = given.encode("latin-1")  # the header bytes as sent (Starlette decodes latin-1)
        matched = False
        for key in settings.api_keys:
            matched |= hmac.compare_digest(presented, key.get_secret_value().encode("utf-8"))
        if matched:
            return
    challenge = 'Bearer realm="shapespace"' + (', error="invalid_token"' if given is not None else "")
    detail = ("the API key is not valid" if given is not None else "an API key is required") + \
        ": send it as Authorization: Bearer <key> (or X-API-Key: <key>)"
    raise Problem(401, "Unauthorized", detail, slug="unauthorized", headers={"WWW-Authenticate": challenge})


def body_kind(request: Request, *, multipart: bool) -> str:
    """'json' or 'multipart' from the Content-Type; 415 for anything else."""
    content_type = request.headers.get("content-type", "")
    media = content_type.split(";")[0].strip().lower()
    if media == "application/json" or (media.startswith("application/") and media.endswith("+json")):
        return "json"
    if multipart and media == "multipart/form-data":
        return "multipart"
    accepted = "application/json" + (" or multipart/form-data" if multipart else "")
    detail = f"send the body as {accepted}; got Content-Type {content_type or 'none'!r}"
    raise Problem(415, "Unsupported Media Type", detail, slug="unsupported-media-type",
                  errors=[field_error(None, detail, loc=["content-type"])])


async def json_body(request: Request) -> bytes:
    body_kind(request, multipart=False)
    return await request.body()


async def read_form(request: Request, file_fields: tuple[str, ...]) -> tuple[dict[str, str], dict[str, Upload]]:
    """A multipart body as (text fields, files read into memory); 400 if it does not parse."""
    try:
        form = await request.form(max_files=MAX_FORM_FILES, max_fields=MAX_FORM_FIELDS)
    except (MultiPartException, HTTPException) as exc:
        reason = exc.message if isinstance(exc, MultiPartException) else exc.detail
        raise Problem(400, "Malformed multipart body", f"the multipart body could not be parsed: {reason}",
                      slug="malformed-multipart") from None
    fields: dict[str, str] = {}
    files: dict[str, Upload] = {}
    try:
        for key, value in form.multi_items():
            if key in fields or key in files:
                raise invalid(key, f"{key} is given twice")
            if isinstance(value, UploadFile):
                if key not in file_fields:
                    raise invalid(key, f"{key} is a file, but files go only in {', '.join(file_fields)}")
                files[key] = Upload(key, value.filename, await value.read())
            elif key in file_fields:
                raise invalid(key, f"{key} must be a file upload (with curl: -F '{key}=@path')")
            else:
                fields[key] = value
    finally:
        await form.close()
    return fields, files


def morph_job_dependency(from_json: Callable[..., MorphJob], from_upload: Callable[..., MorphJob],
                         file_fields: tuple[str, ...]) -> Callable[..., Awaitable[MorphJob]]:
    """A dependency that turns a JSON or multipart morph request into a `MorphJob`.

    A wrong Content-Type is refused first; then the request waits for a slot (503 if none within
    the queue's bounds) and only then reads its body. Body validation and the core's
    precomputation are CPU work: they run on the slot's build thread (`Admission.build`, which
    also frees the job when the request ends).
    """

    async def morph_job(request: Request, settings: SettingsDep, stats: StatsDep) -> MorphJob:
        accept = request.headers.get("accept")
        kind = body_kind(request, multipart=True)
        gate = request.app.state.admission
        ticket = await admission.admit(request)  # released when the request ends (AdmissionMiddleware)
        try:
            if kind == "json":
                body = await request.body()
                return await gate.build(ticket, request, from_json, body, accept, settings, stats.decoded)
            fields, files = await read_form(request, file_fields)
            return await gate.build(ticket, request, from_upload, fields, files, accept, settings, stats.decoded)
        except BaseException:
            ticket.release()
            raise

    return morph_job


async def encoding_response(request: Request, settings: SettingsDep,
                            encode: Callable[..., dict[str, Any]]) -> Response:
    """Answer an encode request: JSON body in, the encoding as JSON out."""
    body = await json_body(request)
    out = await run_in_threadpool(encode, body, settings)
    return Response(orjson.dumps(out, option=orjson.OPT_SERIALIZE_NUMPY), media_type="application/json")


# -- OpenAPI ----------------------------------------------------------------------------------

OPENAPI_MODELS: list[type[BaseModel]] = [
    schemas.SkeletonMorphRequest, schemas.SkeletonEncodeRequest, schemas.MeshMorphRequest,
    schemas.MeshEncodeRequest, schemas.MorphDocument, schemas.MorphHeader, schemas.StreamError, schemas.Problem,
]


def upload_fields(kind: str) -> dict[str, str]:
    """The multipart file fields of the file inputs of `kind`, described from the registry."""
    fields: dict[str, str] = {}
    for entry in INPUTS.values():
        if entry.kind == kind:
            for name in entry.files:
                also = f"{fields[name]}; or " if name in fields else ""
                fields[name] = f"{also}{entry.summary} ({', '.join(entry.suffixes)}; with {' and '.join(entry.files)})"
    return fields


UPLOAD_SCHEMAS: dict[str, tuple[type[BaseModel], dict[str, str]]] = {
    "MeshMorphUpload": (schemas.MeshUploadForm, upload_fields("mesh")),
    "SkeletonMorphUpload": (schemas.SkeletonUploadForm, upload_fields("skeleton")),
}


def _ref(name: str) -> dict[str, str]:
    return {"$ref": f"#/components/schemas/{name}"}


def request_body(json_model: type[BaseModel], upload: str | None = None) -> dict[str, Any]:
    """`openapi_extra` declaring a JSON body (and a multipart alternative)."""
    content: dict[str, Any] = {"application/json": {"schema": _ref(json_model.__name__)}}
    if upload is not None:
        content["multipart/form-data"] = {"schema": _ref(upload)}
    return {"requestBody": {"required": True, "content": content}}


_PROBLEM = {"content": {PROBLEM_MEDIA_TYPE: {"schema": _ref("Problem")}}}
ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    400: {"description": "Malformed JSON or multipart body", **_PROBLEM},
    401: {"description": "API key missing or wrong (only when keys are configured)", **_PROBLEM},
    413: {"description": "Request body larger than max_body_bytes", **_PROBLEM},
    415: {"description": "Unsupported Content-Type or upload file type", **_PROBLEM},
    422: {"description": "Invalid input: the detail and errors say what and where", **_PROBLEM},
    500: {"description": "Unexpected failure (logged)", **_PROBLEM},
}
MORPH_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {
        "description": "The frames, in the negotiated format (see docs/api.md): "
        + "; ".join(f"{o.name}: {o.summary}" for o in OUTPUTS.values()),
        "content": {o.media_type: {"schema": o.openapi} for o in OUTPUTS.values()},
    },
    406: {"description": "No format in Accept can be produced", **_PROBLEM},
    **ERROR_RESPONSES,
    503: {"description": "Too many morphs at once: the queue is full or the wait ran out (see Retry-After)",
          "headers": {"Retry-After": {"description": "seconds to wait before retrying",
                                      "schema": {"type": "integer", "minimum": 1}}}, **_PROBLEM},
}
AUTH_RESPONSES: dict[int | str, dict[str, Any]] = {401: ERROR_RESPONSES[401]}
