"""Mesh resource: POST /v1/meshes/morph and POST /v1/meshes/encode.

A morph takes a JSON body (faces and two poses) or a multipart upload (two mesh files of one
connectivity, or one glTF/GLB with morph targets). The `MeshJobDep` dependency parses and
validates everything and builds the core `MeshMorph` before the route answers.
"""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends, Request
from fastapi.responses import Response

from app import schemas, streaming, translate
from app.routes import (
    ENCODE_RESPONSES,
    MORPH_RESPONSES,
    StatsDep,
    encoding_response,
    morph_job_dependency,
    request_body,
    require_api_key,
    upload_fields,
)
from app.settings import SettingsDep
from shapespace.jobs import MorphJob

router = APIRouter(prefix="/meshes", tags=["meshes"], dependencies=[Depends(require_api_key)])

MeshJobDep = Annotated[MorphJob, Depends(morph_job_dependency(
    translate.mesh_job_from_json, translate.mesh_job_from_upload, tuple(upload_fields("mesh")), "mesh"))]


@router.post("/morph", summary="Morph a triangle mesh between two poses",
             openapi_extra=request_body(schemas.MeshMorphRequest, "MeshMorphUpload"), responses=MORPH_RESPONSES)
async def morph(job: MeshJobDep, request: Request, stats: StatsDep) -> Response:
    return await streaming.respond(job, request, stats)


@router.post("/encode", summary="Shape-space point of a mesh pose", response_model=schemas.MeshEncoding,
             openapi_extra=request_body(schemas.MeshEncodeRequest), responses=ENCODE_RESPONSES)
async def encode(request: Request, settings: SettingsDep) -> Response:
    return await encoding_response(request, settings, "mesh", translate.mesh_encoding)
