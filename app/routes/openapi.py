"""The OpenAPI fragments the routers declare: request bodies, the upload schemas, and responses.

The endpoints that read their own bodies (JSON or multipart at one path, `app.routes.bodies`)
declare them with `request_body`; the schemas it refers to are added to the document's
components by `app.main` (`OPENAPI_MODELS`, and `UPLOAD_SCHEMAS`, the multipart forms with
their file fields described from the io registry). The problem+json responses every /v1 route
can give are described once here (`ERROR_RESPONSES` and the sets made from it), and the morph's
200 lists every output of the registry with its media type.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel

from app import schemas
from app.problems import PROBLEM_MEDIA_TYPE
from app.routes.bodies import RESOURCES_FIELD
from shapespace.io.inputs import MAX_RESOURCES
from shapespace.io.registry import INPUTS, OUTPUTS

OPENAPI_MODELS: list[type[BaseModel]] = [
    schemas.SkeletonMorphRequest, schemas.SkeletonEncodeRequest, schemas.MeshMorphRequest,
    schemas.MeshEncodeRequest, schemas.TopologyRequest, schemas.MorphDocument, schemas.MorphHeader,
    schemas.StreamError, schemas.Problem,
]
"""The request and record models the routes do not declare themselves, added as components."""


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
"""Each multipart schema's component name: (its form model, its file fields and their descriptions)."""


def _ref(name: str) -> dict[str, str]:
    return {"$ref": f"#/components/schemas/{name}"}


def request_body(json_model: type[BaseModel], upload: str | None = None) -> dict[str, Any]:
    """`openapi_extra` declaring a JSON body (and a multipart alternative)."""
    content: dict[str, Any] = {"application/json": {"schema": _ref(json_model.__name__)}}
    if upload is not None:
        content["multipart/form-data"] = {"schema": _ref(upload)}
    return {"requestBody": {"required": True, "content": content}}


PROBLEM_CONTENT = {"content": {PROBLEM_MEDIA_TYPE: {"schema": _ref("Problem")}}}
"""A response's content when it is a problem+json: spread into a response beside its description."""
ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    400: {"description": "Malformed JSON or multipart body", **PROBLEM_CONTENT},
    401: {"description": "API key missing or wrong (only when keys are configured)", **PROBLEM_CONTENT},
    408: {"description": "The body did not arrive within body_timeout_seconds", **PROBLEM_CONTENT},
    413: {"description": "Request body larger than max_body_bytes, or than a body within the vertex or joint "
          "limit can need", **PROBLEM_CONTENT},
    415: {"description": "Unsupported Content-Type or upload file type", **PROBLEM_CONTENT},
    422: {"description": "Invalid input: the detail and errors say what and where", **PROBLEM_CONTENT},
    500: {"description": "Unexpected failure (logged)", **PROBLEM_CONTENT},
}
MORPH_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {
        "description": "The frames, in the negotiated format (see docs/api.md): "
        + "; ".join(f"{o.name}: {o.summary}" for o in OUTPUTS.values()),
        "content": {o.media_type: {"schema": o.openapi} for o in OUTPUTS.values()},
    },
    406: {"description": "No format in Accept can be produced", **PROBLEM_CONTENT},
    **ERROR_RESPONSES,
    503: {"description": "Too many morphs at once: the queue is full or the wait ran out (see Retry-After)",
          "headers": {"Retry-After": {"description": "seconds to wait before retrying",
                                      "schema": {"type": "integer", "minimum": 1}}}, **PROBLEM_CONTENT},
}
ENCODE_RESPONSES: dict[int | str, dict[str, Any]] = {**ERROR_RESPONSES, 503: MORPH_RESPONSES[503]}
AUTH_RESPONSES: dict[int | str, dict[str, Any]] = {401: ERROR_RESPONSES[401]}
READY_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {"description": "This worker's kernels are compiled: send it traffic",
          "content": {"application/json": {"example": {"status": "ready", "warmup_seconds": 0.41}}}},
    503: {"description": "Not ready: the kernels are compiling (or their warm-up failed); retry after Retry-After",
          "headers": MORPH_RESPONSES[503]["headers"], **PROBLEM_CONTENT},
}
METRICS_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {"description": "Prometheus text exposition format (every worker's counters added up)",
          "content": {"text/plain": {"schema": {"type": "string"}}}},
}
