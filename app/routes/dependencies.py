"""The FastAPI dependencies the routers share: the API key, the counters, the admission slot
and the morph jobs (`MeshJobDep`, `SkeletonJobDep`).

`require_api_key` guards every /v1 route when keys are configured. A morph, encode or topology
request then reads its whole body (`app.routes.bodies`) before it takes a back-pressure slot
(`admitted_body`, `app.admission`), so a slow or stalled client holds no slot. The body's
validation and the core's precomputation run on the slot's build thread (`Admission.build`):
a morph's in its job dependency, an encode's in `encoding_response`. The job layer refuses work
over the compute budget (`max_work`) before the morph is built.
"""

from __future__ import annotations

import hmac
import logging
import time
from collections.abc import Awaitable, Callable
from typing import Annotated, Any

import orjson
from fastapi import Depends, Request
from fastapi.responses import Response

from app import admission, translate
from app.problems import Problem
from app.routes.bodies import (
    body_budget,
    body_kind,
    check_json_values,
    check_multipart_end,
    input_file_fields,
    read_body,
    read_form,
)
from app.settings import Settings, SettingsDep
from app.streaming import Stats
from shapespace.jobs import MorphJob


def get_stats(request: Request) -> Stats:
    """This app's counters of decoded frames and streams (``app.state.stats``)."""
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


def say_if_warming_up(request: Request, resource: str) -> None:
    """A warning in the log when a morph arrives while this worker still compiles its kernels
    (`app.routes.health.warm_up_worker`): it waits for them, which is why it is slow."""
    state = getattr(request.app.state, "readiness", None)
    if state is None or state.ready or state.started is None or state.error is not None:
        return
    logging.getLogger("app").warning(
        "a %s morph arrived while this worker compiles its kernels (for %.1f s so far): it waits for them, about "
        "20 s the first time after an install (`shapespace warmup` fills numba's cache ahead; /readyz says when "
        "they are ready)", resource, time.monotonic() - state.started)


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
        say_if_warming_up(request, resource)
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


MeshJobDep = Annotated[MorphJob, Depends(morph_job_dependency(
    translate.mesh_job_from_json, translate.mesh_job_from_upload, input_file_fields("mesh"), "mesh"))]
"""A mesh morph request (JSON faces and poses, or mesh files) as a checked, built `MorphJob`."""
SkeletonJobDep = Annotated[MorphJob, Depends(morph_job_dependency(
    translate.skeleton_job_from_json, translate.skeleton_job_from_upload, input_file_fields("skeleton"),
    "skeleton"))]
"""A skeleton morph request (JSON joints and poses, or a BVH / glTF file) as a checked, built `MorphJob`."""


async def encoding_response(request: Request, settings: SettingsDep, resource: str,
                            encode: Callable[..., dict[str, Any]]) -> Response:
    """Answer an encode request: JSON body in, the encoding as JSON out; read like a morph's
    body, then built in a morph slot (an encode is a morph's precomputation)."""
    ticket, body = await admitted_body(request, settings, resource, multipart=False)
    gate = request.app.state.admission
    out = await gate.build(ticket, request, encode, body, settings)
    data = await gate.build(ticket, request, orjson.dumps, out, None, orjson.OPT_SERIALIZE_NUMPY)
    return Response(data, media_type="application/json")
