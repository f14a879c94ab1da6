"""Reading a request body: its kind, its budget, the whole body, and a multipart body's parts.

The morph, encode and topology endpoints take JSON or multipart at one path, so they read the
body themselves instead of declaring a body parameter. A body is read whole (`read_body`)
before it takes a back-pressure slot (`app.routes.dependencies.admitted_body`), so a slow or
stalled client holds no slot: within `body_timeout_seconds` (else 408 and the connection is
closed) and within a body budget derived from the limits (`body_budget`: a JSON body that
cannot fit `max_vertices` / `max_joints` is refused from its Content-Length, or while it
arrives, with 413; one whose separators already count more values than the limits allow with
422, before it is parsed: `check_json_values`). A multipart body must end with its closing
delimiter (`check_multipart_end`) and is then split into its text fields and files
(`read_form`).
"""

from __future__ import annotations

import re
import sys
from dataclasses import replace

import anyio
from fastapi import Request
from starlette.datastructures import UploadFile
from starlette.exceptions import HTTPException
from starlette.formparsers import MultiPartException, MultiPartParser

from app.problems import Problem, field_error, invalid
from app.settings import Settings
from shapespace.errors import LimitExceededError
from shapespace.io.gltf import resource_name
from shapespace.io.inputs import MAX_RESOURCES, Upload, is_archive, unpack_archive
from shapespace.io.registry import INPUTS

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


def input_file_fields(kind: str) -> tuple[str, ...]:
    """The multipart file fields of the file inputs of `kind` ('mesh' or 'skeleton'), in the
    registry's order: the parts `read_form` takes as files."""
    return tuple(dict.fromkeys(name for entry in INPUTS.values() if entry.kind == kind for name in entry.files))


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


def _too_large(budget: int, size: int | None) -> Problem:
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
        raise _too_large(budget, int(declared))
    chunks: list[bytes] = []
    size = 0
    try:
        with anyio.fail_after(settings.body_timeout_seconds):
            async for chunk in request.stream():
                size += len(chunk)
                if size > budget:
                    raise _too_large(budget, None)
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
