"""HTTP requests to core jobs: validate a body, make its spec, hand it to `shapespace.jobs`.

JSON bodies are validated by the pydantic models of `app.schemas` straight from their bytes and
become a `MeshSpec` / `SkeletonSpec`; multipart uploads go through the file inputs of
`shapespace.io.inputs`, the same readers the command line uses. The format is negotiated
here (`choose_format`, an HTTP matter); limits, output size and the compute budget are checked
by the job layer, which raises domain errors that `app.problems` maps to problem+json. Every
function here is synchronous CPU work for a worker thread.
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace
from typing import Any

import numpy as np
from pydantic import BaseModel, ValidationError

from app import schemas
from app.faces_text import process_texts
from app.problems import Problem, field_error, from_validation, invalid
from app.settings import Settings
from shapespace import jobs
from shapespace.cache import process_cache
from shapespace.errors import ChoiceError, LimitExceededError, MissingInputError
from shapespace.io.inputs import Upload, max_faces, read_faces_file, read_input
from shapespace.io.registry import DEFAULT_OUTPUT, media_types, output
from shapespace.methods import OPTIONS
from shapespace.specs import MeshSpec, SkeletonSpec, Timing
from shapespace.topologies import FaceStore, check_faces, process_store, topology_id

# Accept media ranges -> format: every registered media type and alias, then the wildcards.
MEDIA_TO_FORMAT = media_types() | {"application/*": "json", "model/*": "glb", "*/*": DEFAULT_OUTPUT}
OnDecode = Callable[[int], None] | None


def parse_json(model: type[BaseModel], body: bytes) -> Any:
    """Validate a JSON body straight from its bytes, or raise the problem (400 or 422)."""
    try:
        return model.model_validate_json(body)
    except ValidationError as exc:
        raise from_validation(exc.errors(include_url=False)) from None


def parse_form(model: type[BaseModel], fields: dict[str, str]) -> Any:
    """Validate multipart text fields, or raise the problem (422)."""
    try:
        return model.model_validate(fields)
    except ValidationError as exc:
        raise from_validation(exc.errors(include_url=False), what="form") from None


def choose_format(explicit: str | None, accept: str | None) -> str:
    """`explicit` if given, else the best supported media range of the Accept header, else json.

    406 when Accept lists only types the service cannot produce.
    """
    if explicit is not None:
        return explicit
    if accept is None or not accept.strip():
        return DEFAULT_OUTPUT
    ranges = []
    for order, item in enumerate(accept.split(",")):
        parts = [p.strip() for p in item.split(";")]
        media = parts[0].lower()
        q = 1.0
        for param in parts[1:]:
            key, _, value = param.partition("=")
            if key.strip().lower() == "q":
                try:
                    q = float(value)
                except ValueError:
                    q = 0.0
        if media and q > 0:
            ranges.append((-q, order, media))
    for _, _, media in sorted(ranges):
        if media in MEDIA_TO_FORMAT:
            return MEDIA_TO_FORMAT[media]
    detail = (f"none of the types in Accept ({accept[:200]}) can be produced; accepted: "
              f"{', '.join(sorted(set(MEDIA_TO_FORMAT)))} (or set the format field)")
    raise Problem(406, "Not Acceptable", detail, slug="not-acceptable", errors=[field_error("format", detail)])


def _timing(req: Any) -> Timing:
    return Timing(req.frames, None if req.times is None else tuple(req.times), req.fps, req.timeline,
                  req.interpolation, req.name)


def _points(value: list) -> np.ndarray:
    return np.asarray(value, dtype=np.float64).reshape(-1, 3)


def _quaternions(value: list | None) -> np.ndarray | None:
    return None if value is None else np.asarray(value, dtype=np.float64).reshape(-1, 4)


def _options(req: Any) -> dict[str, Any]:
    return {name: getattr(req, name) for name in OPTIONS}


# -- skeletons --------------------------------------------------------------------------------


def skeleton_hierarchy(req: Any) -> tuple[np.ndarray, list[str]]:
    """Parent indices and joint names from `parents` (+ `names`) or named `joints`."""
    if (req.parents is None) == (req.joints is None):
        raise ChoiceError("give exactly one of parents (indices) and joints (named)", fields=("parents", "joints"))
    if req.joints is not None:
        if req.names is not None:
            raise invalid("names", "names go with parents; joints carry their own names")
        index: dict[str, int] = {}
        for i, joint in enumerate(req.joints):
            if joint.name in index:
                raise invalid("joints", f"joints[{i}].name {joint.name!r} is used twice (first at joints"
                              f"[{index[joint.name]}])", index=i)
            index[joint.name] = i
        parents = []
        for i, joint in enumerate(req.joints):
            if joint.parent is not None and joint.parent not in index:
                raise invalid("joints", f"joints[{i}].parent {joint.parent!r} is not the name of a joint", index=i)
            parents.append(-1 if joint.parent is None else index[joint.parent])
        return np.asarray(parents, dtype=np.int64), [j.name for j in req.joints]
    parents = np.asarray(req.parents, dtype=np.int64)
    if req.names is None:
        return parents, [f"joint_{i}" for i in range(parents.size)]
    if len(req.names) != parents.size:
        raise invalid("names", f"names has {len(req.names)} entries for {parents.size} joints (one per parent)")
    return parents, list(req.names)


def _skeleton_spec(req: Any, pose1: list | None, rotations: tuple[list | None, list | None] = (None, None)
                   ) -> SkeletonSpec:
    parents, names = skeleton_hierarchy(req)
    return SkeletonSpec(parents, names, _points(req.pose0), None if pose1 is None else _points(pose1),
                        _quaternions(rotations[0]), _quaternions(rotations[1]), align=req.align,
                        source="joints" if req.joints is not None else "parents")


def skeleton_job_from_json(body: bytes, accept: str | None, settings: Settings, on_decode: OnDecode = None
                           ) -> jobs.MorphJob:
    req = parse_json(schemas.SkeletonMorphRequest, body)
    spec = _skeleton_spec(req, req.pose1, (req.rotations0, req.rotations1))
    return jobs.skeleton_job(spec, _timing(req), choose_format(req.format, accept), settings.job_limits, on_decode)


def skeleton_job_from_upload(fields: dict[str, str], files: dict[str, Upload], accept: str | None,
                             settings: Settings, on_decode: OnDecode = None) -> jobs.MorphJob:
    form = parse_form(schemas.SkeletonUploadForm, fields)
    fmt = choose_format(form.format, accept)
    spec = replace(read_input("skeleton", files, form.model_dump(), settings.job_limits), align=form.align)
    return jobs.skeleton_job(spec, _timing(form), fmt, settings.job_limits, on_decode)


def skeleton_encoding(body: bytes, settings: Settings) -> dict[str, Any]:
    """The shape-space point of pose0 (and of the aligned pose1) of a skeleton."""
    req = parse_json(schemas.SkeletonEncodeRequest, body)
    return jobs.skeleton_encoding(_skeleton_spec(req, req.pose1), settings.job_limits)


# -- meshes -----------------------------------------------------------------------------------


# Faces by topology id: a request names stored faces instead of sending them (shapespace.topologies).


def face_store(settings: Settings) -> FaceStore:
    """This worker's store of faces, bounded by `topology_store_bytes`."""
    return process_store(settings.topology_store_bytes)


def unknown_topology(topology: str) -> Problem:
    detail = (f"the topology {topology} is not stored on this worker (never sent here, or evicted: "
              "topology_store_bytes): send the faces again, with PUT /v1/meshes/topologies or as faces instead of "
              "topology")
    return Problem(404, "Unknown topology", detail, slug="unknown-topology", errors=[field_error("topology", detail)])


def stored_faces(topology: str, settings: Settings) -> np.ndarray:
    """The (m, 3) faces stored under `topology`, or the 404 problem that says to send them again."""
    faces = face_store(settings).get(topology)
    if faces is None:
        raise unknown_topology(topology)
    return faces


def faces_key(faces: np.ndarray, topology: str | None) -> str:
    """The topology id of `faces`; 422 when the request also names a `topology` that is not theirs."""
    key = topology_id(faces)
    if topology is not None and topology != key:
        raise invalid("topology", f"the faces sent have the topology id {key}, not {topology}: send faces or "
                      "topology, or both for the same faces")
    return key


def _request_faces(req: Any, settings: Settings) -> tuple[np.ndarray, str | None]:
    """A JSON mesh request's faces (sent, or stored under its topology) and, when they were sent,
    their id (to store them once the job has checked them)."""
    if req.faces is None:
        if req.topology is None:
            raise ChoiceError("give faces (triangles) or topology (the id of faces sent before)",
                              fields=("faces", "topology"))
        return stored_faces(req.topology, settings), None
    faces = np.asarray(req.faces, dtype=np.int64).reshape(-1, 3)
    return faces, faces_key(faces, req.topology)


def _keep(faces: np.ndarray, key: str | None, settings: Settings) -> None:
    """Store faces a request sent (and its job accepted), so that later requests may name them."""
    if key is not None:
        face_store(settings).put(faces, key)


def _store_put(faces: np.ndarray, settings: Settings) -> tuple[dict[str, Any], bool]:
    F = check_faces(faces, max_vertices=settings.max_vertices, max_faces=max_faces(settings.job_limits))
    store = face_store(settings)
    key, created = store.put(F)
    if created is None:
        raise LimitExceededError(f"the faces take {F.shape[0] * 12:,} bytes, more than this worker keeps "
                                 f"({store.max_bytes:,}, topology_store_bytes): send the faces with each request",
                                 field="faces")
    return {"id": key, "face_count": int(F.shape[0])}, created


def put_topology_json(body: bytes, settings: Settings) -> tuple[dict[str, Any], bool]:
    """Store the faces of a JSON PUT /v1/meshes/topologies: (the answer, whether they are new here)."""
    req = parse_json(schemas.TopologyRequest, body)
    return _store_put(np.asarray(req.faces, dtype=np.int64).reshape(-1, 3), settings)


def put_topology_upload(fields: dict[str, str], files: dict[str, Upload], settings: Settings
                        ) -> tuple[dict[str, Any], bool]:
    """Store the faces of a multipart PUT /v1/meshes/topologies (one binary array part, faces)."""
    parse_form(schemas.TopologyUploadForm, fields)
    if "faces" not in files:
        raise MissingInputError("upload the faces as one binary array part named faces (.npy, .i32, .u32 or .i64)",
                                field="faces")
    return _store_put(read_faces_file(files["faces"], settings.job_limits), settings)


# -- meshes -----------------------------------------------------------------------------------


def _mesh_spec(req: Any, faces: np.ndarray, pose1: list | None, method: str, options: dict[str, Any],
               intersections: bool = False, avoid_intersections: bool = False) -> MeshSpec:
    return MeshSpec(faces, _points(req.pose0), None if pose1 is None else _points(pose1), method=method,
                    align=req.align, weld=req.weld, options=options, intersections=intersections,
                    avoid_intersections=avoid_intersections)


def _built_mesh_job(spec: MeshSpec, timing: Timing, fmt: str, settings: Settings, on_decode: OnDecode,
                    key: str | None) -> tuple[jobs.MorphJob, str]:
    """The job of `spec` and its faces' topology id (`key` when known), built while a thread of its
    own hashes the faces (when `key` is None; hashlib releases the GIL: 8 ms at 166,000 vertices)
    and, for a stream, writes them as the header's JSON text or finds it kept (`app.faces_text`)."""
    stream = not output(fmt).document
    texts = process_texts(settings.topology_store_bytes)

    def beside() -> tuple[str, Any]:
        known = topology_id(spec.faces) if key is None else key
        return known, texts.text(known, spec.faces) if stream else None

    with ThreadPoolExecutor(1, thread_name_prefix="shapespace-hash") as pool:
        side = pool.submit(beside)
        job = jobs.mesh_job(spec, timing, fmt, settings.job_limits, on_decode,
                            process_cache(settings.topology_cache_bytes))
        known, job.faces_text = side.result()
    return job, known


def mesh_job_from_json(body: bytes, accept: str | None, settings: Settings, on_decode: OnDecode = None
                       ) -> jobs.MorphJob:
    req = parse_json(schemas.MeshMorphRequest, body)
    fmt = choose_format(req.format, accept)
    faces, key = _request_faces(req, settings)
    spec = _mesh_spec(req, faces, req.pose1, req.method, _options(req), req.intersections,
                      req.avoid_intersections)
    job, _ = _built_mesh_job(spec, _timing(req), fmt, settings, on_decode, key or req.topology)
    _keep(faces, key, settings)
    return job


def mesh_job_from_upload(fields: dict[str, str], files: dict[str, Upload], accept: str | None,
                         settings: Settings, on_decode: OnDecode = None) -> jobs.MorphJob:
    form = parse_form(schemas.MeshUploadForm, fields)
    fmt = choose_format(form.format, accept)
    sent = "faces" in files
    known = stored_faces(form.topology, settings) if form.topology is not None and not sent else None
    spec = replace(read_input("mesh", files, form.model_dump(), settings.job_limits, faces=known),
                   method=form.method, align=form.align, weld=form.weld, options=_options(form),
                   intersections=form.intersections, avoid_intersections=form.avoid_intersections)
    # faces sent with a topology: a mismatch is refused before the build; faces sent alone: hashed beside it
    key = faces_key(spec.faces, form.topology) if sent and form.topology is not None else form.topology
    job, key = _built_mesh_job(spec, _timing(form), fmt, settings, on_decode, key)
    _keep(spec.faces, key if sent else None, settings)
    return job


def mesh_encoding(body: bytes, settings: Settings) -> dict[str, Any]:
    """The shape-space point of pose0 (and of the aligned pose1) of a mesh, in caller indices."""
    req = parse_json(schemas.MeshEncodeRequest, body)
    faces, key = _request_faces(req, settings)
    out = jobs.mesh_encoding(_mesh_spec(req, faces, req.pose1, "linear", {}), settings.job_limits)
    _keep(faces, key, settings)
    return out
