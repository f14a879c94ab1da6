"""What the resource routers share: dependencies, body reading, and OpenAPI fragments.

The morph endpoints take JSON or multipart at one path, so they read the body themselves
(`body_kind`, `read_body`, `read_form`) instead of declaring a body parameter; their request
schemas are declared with `request_body` and added to the OpenAPI components by
`app.main` (`OPENAPI_MODELS`, `UPLOAD_SCHEMAS`).

`require_api_key` guards every /v1 route when keys are configured. A morph or encode request
then reads its whole body (`read_body`) before it takes a back-pressure slot (`app.admission`),
so a slow or stalled client holds no slot: within `body_timeout_seconds` (else 408 and the
connection is closed) and within a body budget derived from the limits (`body_budget`: a JSON
body that cannot fit `max_vertices` / `max_joints` is refused from its Content-Length, or
while it arrives, with 413; one whose separators already count more values than the limits
allow with 422, before it is parsed). The job layer refuses work over the compute budget
(`max_work`) before the morph is built.
"""

from __future__ import annotations

import hmac
import re
import sys
from dataclasses import replace
from collections.abc import Awaitable, Callable
from typing import Annotated, Any

import anyio
import orjson
from fastapi import Depends, Request
from fastapi.responses import Response
from pydantic import BaseModel
from starlette.datastructures import UploadFile
from starlette.exceptions import HTTPException
from starlette.formparsers import MultiPartException, MultiPartParser

from app import admission, schemas
from app.problems import PROBLEM_MEDIA_TYPE, Problem, field_error, invalid
from app.settings import Settings, SettingsDep
from app.streaming import Stats
from shapespace.io.gltf import resource_name
from shapespace.io.inputs import MAX_RESOURCES, Upload, is_archive, unpack_archive
from shapespace.errors import LimitExceededError
from shapespace.io.registry import INPUTS, OUTPUTS
from shapespace.jobs import MorphJob

# A multipart body is read whole into memory first (`read_body`, within max_body_bytes), so its
# file parts are kept in memory too: past Starlette's default of 1 MB they were spooled to
# temporary files on disk and read back, 15 to 25 ms of a 166,000-vertex upload's 8 MB
# (tests/test_binary_inputs.py holds that no part rolls over to disk).
MultiPartParser.spool_max_size = sys.maxsize

MAX_FORM_FIELDS = 32
MAX_FORM_FILES = 8
RESOURCES_FIELD = "resources"
"""The repeatable file part of a .gltf's external buffers and images, each named by its URI."""
MIB = 1 << 20
# Bytes a legitimate JSON body needs per vertex or joint, generously: numbers of up to ~48
# characters with their separators and indentation; faces up to 4 per vertex.
JSON_BYTES_PER_VERTEX_FACES = 4 * 3 * 16
JSON_BYTES_PER_VERTEX = 2 * 3 * 48 + JSON_BYTES_PER_VERTEX_FACES
JSON_BYTES_PER_JOINT = 2 * 3 * 48 + 2 * 4 * 48 + 2 * 300 + 64
# Separators (commas) a legitimate JSON body has per vertex or joint, at most.
JSON_VALUES_PER_VERTEX_FACES = 4 * 3
JSON_VALUES_PER_VERTEX = 2 * 3 + JSON_VALUES_PER_VERTEX_FACES
JSON_VALUES_PER_JOINT = 2 * 3 + 2 * 4 + 4
BODY_SLACK = MIB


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


def body_budget(resource: str, kind: str, settings: Settings) -> int:
    """The largest body a `resource` ('mesh', 'skeleton' or 'topology': faces alone) request of
    `kind` ('json' or 'multipart') can need within the limits: JSON bodies from the vertex or
    joint limit (plus the times and some slack), uploads (which may carry textures and any number
    of motion rows) `max_body_bytes`."""
    if kind != "json":
        return settings.max_body_bytes
    if resource == "topology":
        return min(settings.max_body_bytes, JSON_BYTES_PER_VERTEX_FACES * settings.max_vertices + BODY_SLACK)
    if resource == "mesh":
        need = JSON_BYTES_PER_VERTEX * settings.max_vertices
    else:
        need = JSON_BYTES_PER_JOINT * settings.max_joints
    return min(settings.max_body_bytes, need + 32 * settings.max_frames + BODY_SLACK)


def _too_large(budget: int, size: int | None, settings: Settings) -> Problem:
    told = f"declares {size:,} bytes" if size is not None else "is larger"
    detail = (f"the request body {told}; the limit for this request is {budget:,} bytes (max_body_bytes, or "
              "what a body within max_vertices / max_joints and max_frames can need)")
    return Problem(413, "Content Too Large", detail, slug="body-too-large", headers={"Connection": "close"})


async def read_body(request: Request, settings: Settings, budget: int) -> bytes:
    """The whole body, read within `body_timeout_seconds` and `budget` bytes.

    Over the budget: 413 (from Content-Length at once, else as soon as the bytes arrive); too
    slow: 408. Both close the connection. The body is kept on the request, so that
    `request.form()` parses it without reading again.
    """
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > budget:
        raise _too_large(budget, int(declared), settings)
    chunks: list[bytes] = []
    size = 0
    try:
        with anyio.fail_after(settings.body_timeout_seconds):
            async for chunk in request.stream():
                size += len(chunk)
                if size > budget:
                    raise _too_large(budget, None, settings)
                chunks.append(chunk)
    except TimeoutError:
        detail = (f"the request body did not arrive within {settings.body_timeout_seconds:g} s "
                  f"(body_timeout_seconds; {size:,} bytes came)")
        raise Problem(408, "Request Timeout", detail, slug="request-timeout", headers={"Connection": "close"}) from None
    body = b"".join(chunks)
    chunks.clear()
    request._body = body  # Starlette's cache of the body: request.body() and request.form() use it
    return body


def check_json_values(resource: str, body: bytes, settings: Settings) -> None:
    """422 when the body's separators already count more values than the limits allow: a body of
    millions of short points is refused before it is parsed into millions of objects."""
    commas = body.count(b",")
    if resource in ("mesh", "topology"):
        per_vertex = JSON_VALUES_PER_VERTEX if resource == "mesh" else JSON_VALUES_PER_VERTEX_FACES
        allowed = per_vertex * settings.max_vertices
        limit = f"max_vertices ({settings.max_vertices:,})"
        field = "pose0" if resource == "mesh" else "faces"
    else:
        allowed = JSON_VALUES_PER_JOINT * settings.max_joints
        limit = f"max_joints ({settings.max_joints:,})"
        field = "pose0"
    allowed += settings.max_frames + 1024
    if commas > allowed:
        raise LimitExceededError(f"the body holds {commas:,} comma-separated values, more than a request within "
                                 f"{limit} and max_frames can have ({allowed:,}); send fewer points", field=field)


def _boundary(request: Request) -> bytes | None:
    match = re.search(r'boundary=(?:"([^"]+)"|([^;\s]+))', request.headers.get("content-type", ""), re.IGNORECASE)
    return None if match is None else (match.group(1) or match.group(2)).encode("latin-1")


def check_multipart_end(request: Request, body: bytes) -> None:
    """400 unless the multipart body ends with its closing delimiter (a cut body would silently
    lose its last part)."""
    boundary = _boundary(request)
    if boundary is None:
        return  # the form parser refuses it
    close = b"--" + boundary + b"--"
    # searched from the end, where it is (only an epilogue may follow it): 4 ms less at 8 MB
    if not (body.startswith(close) or body.rfind(b"\n" + close) >= 0):
        raise Problem(400, "Malformed multipart body", "the multipart body could not be parsed: it ends without "
                      "its closing delimiter (--boundary--); the upload was cut or is incomplete",
                      slug="malformed-multipart")


async def read_form(request: Request, file_fields: tuple[str, ...], *,
                    max_unpacked: int | None = None) -> tuple[dict[str, str], dict[str, Upload]]:
    """A multipart body as (text fields, files read into memory); 400 if it does not parse.

    Every field is given once, except `RESOURCES_FIELD`: up to `MAX_RESOURCES` files, each named
    by the URI a .gltf upload refers to (``-F resources=@model.bin``), attached to every upload as
    its `Upload.resources` (the readers resolve external URIs there, never on disk). A ``.zip``
    upload is unpacked (`unpack_archive`, within `max_unpacked` bytes, default max_body_bytes)
    into its .gltf/.glb and the files beside it.
    """
    try:
        form = await request.form(max_files=MAX_FORM_FILES + MAX_RESOURCES, max_fields=MAX_FORM_FIELDS)
    except (MultiPartException, HTTPException) as exc:
        reason = exc.message if isinstance(exc, MultiPartException) else exc.detail
        raise Problem(400, "Malformed multipart body", f"the multipart body could not be parsed: {reason}",
                      slug="malformed-multipart") from None
    fields: dict[str, str] = {}
    files: dict[str, Upload] = {}
    resources: dict[str, bytes] = {}
    try:
        for key, value in form.multi_items():
            if key == RESOURCES_FIELD:
                if not isinstance(value, UploadFile):
                    raise invalid(key, f"{key} must be file uploads, each named by the URI the .gltf refers to "
                                  f"(with curl: -F '{key}=@model.bin')")
                if len(resources) >= MAX_RESOURCES:
                    raise invalid(key, f"more than {MAX_RESOURCES} {key} parts; pack the files in a .glb")
                try:
                    name = resource_name(value.filename or "")
                except ValueError as exc:
                    raise invalid(key, f"the {key} part named {(value.filename or '')[:100]!r} {exc}; name each "
                                  "part by the relative URI the .gltf refers to") from None
                if name in resources:
                    raise invalid(key, f"the {key} part {name[:100]!r} is given twice")
                resources[name] = await value.read()
                continue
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
    archives = [k for k, upload in files.items() if is_archive(upload)]
    if archives and resources:
        raise invalid(RESOURCES_FIELD, f"{archives[0]} is a zip: put the resources inside it, not in {RESOURCES_FIELD} "
                      "parts")
    if max_unpacked is None:
        max_unpacked = request.app.state.settings.max_body_bytes
    for key, upload in files.items():
        if is_archive(upload):
            files[key] = await anyio.to_thread.run_sync(unpack_archive, upload, max_unpacked)
        else:
            files[key] = replace(upload, resources=resources)
    return fields, files


def morph_job_dependency(from_json: Callable[..., MorphJob], from_upload: Callable[..., MorphJob],
                         file_fields: tuple[str, ...], resource: str) -> Callable[..., Awaitable[MorphJob]]:
    """A dependency that turns a JSON or multipart morph request into a `MorphJob`.

    A wrong Content-Type is refused first; then the whole body is read (`read_body`: a timeout
    and a budget), counted (JSON) or checked for its end (multipart), and only then does the
    request wait for a slot (503 if none within the queue's bounds; a waiter whose client
    leaves gives up its place). Body validation and the core's precomputation are CPU work: they
    run on the slot's build thread (`Admission.build`, which also frees the job when the
    request ends).
    """

    async def morph_job(request: Request, settings: SettingsDep, stats: StatsDep) -> MorphJob:
        accept = request.headers.get("accept")
        ticket, body = await admitted_body(request, settings, resource, multipart=True, file_fields=file_fields)
        gate = request.app.state.admission
        try:
            if isinstance(body, bytes):
                return await gate.build(ticket, request, from_json, body, accept, settings, stats.decoded)
            fields, files = body
            return await gate.build(ticket, request, from_upload, fields, files, accept, settings, stats.decoded)
        except BaseException:
            ticket.release()
            raise

    return morph_job


async def encoding_response(request: Request, settings: SettingsDep, resource: str,
                            encode: Callable[..., dict[str, Any]]) -> Response:
    """Answer an encode request: JSON body in, the encoding as JSON out; read like a morph's
    body, then built in a morph slot (an encode is a morph's precomputation)."""
    ticket, body = await admitted_body(request, settings, resource, multipart=False)
    gate = request.app.state.admission
    out = await gate.build(ticket, request, encode, body, settings)
    data = await gate.build(ticket, request, orjson.dumps, out, None, orjson.OPT_SERIALIZE_NUMPY)
    return Response(data, media_type="application/json")


async def admitted_body(request: Request, settings: Settings, resource: str, *, multipart: bool,
                        file_fields: tuple[str, ...] = ()) -> tuple[admission.Ticket, Any]:
    """Read, check and admit a JSON (or multipart) body, for every route that builds in a slot
    (morph, encode, topologies): refuse a wrong Content-Type, read the whole body (`read_body`: a
    timeout and a budget), count its JSON values or check the multipart end, and only then wait
    for a slot. Returns (the slot's ticket, the body bytes or the multipart (fields, files))."""
    kind = body_kind(request, multipart=multipart)
    body = await read_body(request, settings, body_budget(resource, kind, settings))
    if kind == "json":
        check_json_values(resource, body, settings)
    else:
        check_multipart_end(request, body)
    ticket = await admission.admit(request, len(body))  # released when the request ends
    if kind == "json":
        return ticket, body
    try:
        return ticket, await read_form(request, file_fields, max_unpacked=settings.max_body_bytes)
    except BaseException:
        ticket.release()
        raise


# -- OpenAPI ----------------------------------------------------------------------------------

OPENAPI_MODELS: list[type[BaseModel]] = [
    schemas.SkeletonMorphRequest, schemas.SkeletonEncodeRequest, schemas.MeshMorphRequest,
    schemas.MeshEncodeRequest, schemas.TopologyRequest, schemas.MorphDocument, schemas.MorphHeader,
    schemas.StreamError, schemas.Problem,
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


RESOURCES_DOC = (f"a file a .gltf upload refers to (an external buffer or image), named by its URI; repeat the part "
                 f"for each file, at most {MAX_RESOURCES} (or send the .gltf and its files as one .zip in model)")
UPLOAD_SCHEMAS: dict[str, tuple[type[BaseModel], dict[str, str]]] = {
    "MeshMorphUpload": (schemas.MeshUploadForm, {**upload_fields("mesh"), RESOURCES_FIELD: RESOURCES_DOC}),
    "TopologyUpload": (schemas.TopologyUploadForm, {"faces": "faces (m, 3) integers as a binary array: .npy, or raw "
                                                    "little-endian .i32/.u32/.i64"}),
    "SkeletonMorphUpload": (schemas.SkeletonUploadForm, {**upload_fields("skeleton"), RESOURCES_FIELD: RESOURCES_DOC}),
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
    408: {"description": "The body did not arrive within body_timeout_seconds", **_PROBLEM},
    413: {"description": "Request body larger than max_body_bytes, or than a body within the vertex or joint "
          "limit can need", **_PROBLEM},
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
ENCODE_RESPONSES: dict[int | str, dict[str, Any]] = {**ERROR_RESPONSES, 503: MORPH_RESPONSES[503]}
AUTH_RESPONSES: dict[int | str, dict[str, Any]] = {401: ERROR_RESPONSES[401]}
