"""What the resource routers share: dependencies, body reading, and OpenAPI fragments.

The morph endpoints take JSON or multipart at one path, so they read the body themselves
(`body_kind`, `json_body`, `read_form`) instead of declaring a body parameter; their request
schemas are declared with `request_body` and added to the OpenAPI components by
`app.main` (`OPENAPI_MODELS`, `UPLOAD_SCHEMAS`).
"""

from __future__ import annotations

import secrets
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

from app import schemas
from app.morphing import MorphJob, Upload
from app.problems import PROBLEM_MEDIA_TYPE, Problem, field_error, invalid
from app.settings import SettingsDep
from app.streaming import Stats

MAX_FORM_FIELDS = 32
MAX_FORM_FILES = 8


def get_stats(request: Request) -> Stats:
    return request.app.state.stats


StatsDep = Annotated[Stats, Depends(get_stats)]


def require_api_key(request: Request, settings: SettingsDep) -> None:
    """401 unless the request carries one of the configured API keys (none configured: open)."""
    if not settings.api_keys:
        return
    given = request.headers.get("x-api-key")
    if given is None:
        scheme, _, token = request.headers.get("authorization", "").partition(" ")
        given = token.strip() if scheme.lower() == "bearer" else None
    if given and any(secrets.compare_digest(given.encode(), key.get_secret_value().encode())
                     for key in settings.api_keys):
        return
    raise Problem(401, "Unauthorized", "a valid API key is required: send it as X-API-Key: <key> "
                  "or Authorization: Bearer <key>", slug="unauthorized", headers={"WWW-Authenticate": "Bearer"})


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

    Body validation and the core's precomputation are CPU work, so they run in a worker thread.
    """

    async def morph_job(request: Request, settings: SettingsDep, stats: StatsDep) -> MorphJob:
        accept = request.headers.get("accept")
        if body_kind(request, multipart=True) == "json":
            body = await request.body()
            return await run_in_threadpool(from_json, body, accept, settings, stats.decoded)
        fields, files = await read_form(request, file_fields)
        return await run_in_threadpool(from_upload, fields, files, accept, settings, stats.decoded)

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
UPLOAD_SCHEMAS: dict[str, tuple[type[BaseModel], dict[str, str]]] = {
    "MeshMorphUpload": (schemas.MeshUploadForm, {
        "pose0": "pose 0 as OBJ, PLY, OFF, STL, GLB or glTF (format from the extension or file_type)",
        "pose1": "pose 1, the same mesh (same vertex count and faces)",
        "model": "instead of pose0/pose1: a GLB/glTF whose mesh has morph targets (pose1 = `target`)",
    }),
    "SkeletonMorphUpload": (schemas.SkeletonUploadForm, {
        "bvh": "a BVH clip; poses at frame0 and frame1",
        "model": "instead of bvh: a GLB/glTF with a skin and an animation; poses at time0 and time1 (s)",
    }),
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
        "description": "The frames, streamed in the negotiated format (see docs/api.md)",
        "content": {
            "application/json": {"schema": _ref("MorphDocument")},
            "application/x-ndjson": {"schema": {"type": "string", "description": "header, frame..., end|error"}},
            "text/event-stream": {"schema": {"type": "string", "description": "events header, frame, end, error"}},
            "application/octet-stream": {"schema": {"type": "string", "format": "binary",
                                                    "description": "SSF1 little-endian float32 stream"}},
            "model/gltf-binary": {"schema": {"type": "string", "format": "binary"}},
            "model/gltf+json": {"schema": {"type": "object"}},
        },
    },
    406: {"description": "No format in Accept can be produced", **_PROBLEM},
    **ERROR_RESPONSES,
}
