"""Skeleton resource: POST /v1/skeletons/morph and POST /v1/skeletons/encode.

A morph takes a JSON body (parents or named joints, two poses) or a multipart upload (a BVH
clip with two frame numbers, or a skinned glTF/GLB with two times). The `SkeletonJobDep`
dependency (`app.routes.dependencies`) parses and validates everything and builds the core
`SkeletonMorph` before the route answers.
"""

from __future__ import annotations

from fastapi import APIRouter, Depends, Request
from fastapi.responses import Response

from app import schemas, streaming, translate
from app.routes.dependencies import SkeletonJobDep, StatsDep, encoding_response, require_api_key
from app.routes.openapi import ENCODE_RESPONSES, MORPH_RESPONSES, request_body
from app.settings import SettingsDep

router = APIRouter(prefix="/skeletons", tags=["skeletons"], dependencies=[Depends(require_api_key)])


@router.post("/morph", summary="Morph a skeleton between two poses",
             openapi_extra=request_body(schemas.SkeletonMorphRequest, "SkeletonMorphUpload"),
             responses=MORPH_RESPONSES)
async def morph(job: SkeletonJobDep, request: Request, stats: StatsDep) -> Response:
    return await streaming.respond(job, request, stats)


@router.post("/encode", summary="Shape-space point of a skeleton pose", response_model=schemas.SkeletonEncoding,
             openapi_extra=request_body(schemas.SkeletonEncodeRequest), responses=ENCODE_RESPONSES)
async def encode(request: Request, settings: SettingsDep) -> Response:
    return await encoding_response(request, settings, "skeleton", translate.skeleton_encoding)
