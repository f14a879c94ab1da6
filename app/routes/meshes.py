"""Mesh resource: POST /v1/meshes/morph, POST /v1/meshes/encode, PUT /v1/meshes/topologies.

A morph takes a JSON body (faces and two poses) or a multipart upload (two mesh files of one
connectivity, or one glTF/GLB with morph targets). The `MeshJobDep` dependency
(`app.routes.dependencies`) parses and validates everything and builds the core `MeshMorph`
before the route answers.

PUT /v1/meshes/topologies stores faces under their content address (`shapespace.topologies`),
so that morphs and encodes may name them (`topology`) instead of sending them; GET
/v1/meshes/topologies/{id} says whether this worker has them.
"""

from __future__ import annotations

from typing import Annotated

import orjson
from fastapi import APIRouter, Depends, Path, Request
from fastapi.responses import Response

from app import schemas, streaming, translate
from app.routes.dependencies import MeshJobDep, StatsDep, admitted_body, encoding_response, require_api_key
from app.routes.openapi import (
    AUTH_RESPONSES,
    ENCODE_RESPONSES,
    ERROR_RESPONSES,
    MORPH_RESPONSES,
    PROBLEM_CONTENT,
    request_body,
)
from app.settings import SettingsDep
from shapespace.topologies import ID_PATTERN

router = APIRouter(prefix="/meshes", tags=["meshes"], dependencies=[Depends(require_api_key)])

TOPOLOGIES = "/topologies"
_UNKNOWN = {404: {"description": "No faces with this id on this worker (never sent here, or evicted): send the "
                  "faces again", **PROBLEM_CONTENT}}


@router.post("/morph", summary="Morph a triangle mesh between two poses",
             openapi_extra=request_body(schemas.MeshMorphRequest, "MeshMorphUpload"),
             responses={**MORPH_RESPONSES, **_UNKNOWN})
async def morph(job: MeshJobDep, request: Request, stats: StatsDep) -> Response:
    return await streaming.respond(job, request, stats)


@router.post("/encode", summary="Shape-space point of a mesh pose", response_model=schemas.MeshEncoding,
             openapi_extra=request_body(schemas.MeshEncodeRequest), responses={**ENCODE_RESPONSES, **_UNKNOWN})
async def encode(request: Request, settings: SettingsDep) -> Response:
    return await encoding_response(request, settings, "mesh", translate.mesh_encoding)


def _stored(request: Request, answer: dict, status: int) -> Response:
    location = f"{request.url.path.rstrip('/')}/{answer['id']}"
    return Response(orjson.dumps(answer), status_code=status, media_type="application/json",
                    headers={"Location": location})


@router.put(TOPOLOGIES, summary="Store faces under their topology id", status_code=201,
            response_model=schemas.TopologyStored,
            openapi_extra=request_body(schemas.TopologyRequest, "TopologyUpload"),
            responses={200: {"description": "These faces were stored already", "model": schemas.TopologyStored},
                       **ENCODE_RESPONSES})
async def put_topology(request: Request, settings: SettingsDep) -> Response:
    ticket, body = await admitted_body(request, settings, "topology", multipart=True, file_fields=("faces",))
    gate = request.app.state.admission
    if isinstance(body, bytes):
        answer, created = await gate.build(ticket, request, translate.put_topology_json, body, settings)
    else:
        fields, files = body
        answer, created = await gate.build(ticket, request, translate.put_topology_upload, fields, files, settings)
    return _stored(request, answer, 201 if created else 200)


@router.get(TOPOLOGIES + "/{topology}", summary="Whether this worker stores a topology",
            response_model=schemas.TopologyStored,
            responses={**AUTH_RESPONSES, 422: ERROR_RESPONSES[422], **_UNKNOWN})
async def get_topology(topology: Annotated[str, Path(pattern=ID_PATTERN)], settings: SettingsDep) -> Response:
    count = translate.face_store(settings).peek(topology)
    if count is None:
        raise translate.unknown_topology(topology)
    return Response(orjson.dumps({"id": topology, "face_count": count}), media_type="application/json")
