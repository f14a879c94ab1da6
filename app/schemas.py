"""HTTP schemas: what a request may hold and what a response holds, as pydantic models.

These are wire types only (lists of numbers, names); `app.translate` turns them into numpy
arrays and core objects. JSON request models are strict: a number field takes JSON numbers
only (``false`` and ``"1.5"`` are refused, integers are fine where floats are expected), NaN and
Infinity tokens are refused, unknown fields are refused. Points are 3-tuples validated straight
from the request bytes by pydantic-core (`model_validate_json`), which for a 166k-vertex body
costs less than `json.loads` alone. Multipart form values are strings by nature, so the
upload form models parse them (``"10"`` -> 10, ``"true"``, ``"0,0.5,1"``) but keep the same ranges.

The output formats come from `shapespace.io.registry.OUTPUTS`, the method names and their
options from `shapespace.methods`, and the upload parameters' defaults from the file inputs'
registry, when this module is imported: a format, method or option added there is accepted and
documented here without a change.
"""

from __future__ import annotations

import json
from typing import Annotated, Any, Literal

from pydantic import AllowInfNan, BaseModel, ConfigDict, Field, Strict, WithJsonSchema, create_model, field_validator

from shapespace.io.registry import OUTPUTS, parameters
from shapespace.mesh import WELD_DEFAULT
from shapespace.methods import DEFAULT_METHOD, METHODS, OPTIONS
from shapespace.specs import DEFAULT_ANIMATION, INTERPOLATIONS, TIMELINES
from shapespace.topologies import ID_PATTERN, topology_id

MAX_COORDINATE = 1e15
"""Largest coordinate magnitude accepted: squared lengths and float32 output stay finite."""
MAX_INDEX = 2**31 - 1
"""Largest vertex or joint index accepted (indices become int64 arrays and 32-bit glTF indices)."""

FORMATS: dict[str, str] = {name: entry.media_type for name, entry in OUTPUTS.items()}

FormatName = Literal[tuple(OUTPUTS)]  # type: ignore[valid-type]
MethodName = Literal[tuple(METHODS)]  # type: ignore[valid-type]

Coordinate = Annotated[float, Strict(), AllowInfNan(False), Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]
Point = tuple[Coordinate, Coordinate, Coordinate]
VertexIndex = Annotated[int, Strict(), Field(ge=0, le=MAX_INDEX)]
Triangle = tuple[VertexIndex, VertexIndex, VertexIndex]
ParentIndex = Annotated[int, Strict(), Field(ge=-1, le=MAX_INDEX)]
UnitTime = Annotated[float, Strict(), AllowInfNan(False), Field(ge=0.0, le=1.0)]
FrameCount = Annotated[int, Strict(), Field(ge=2)]
Fps = Annotated[float, Strict(), AllowInfNan(False), Field(gt=0.0, le=1000.0)]
Timeline = Literal[TIMELINES]  # type: ignore[valid-type]
InterpolationName = Literal[INTERPOLATIONS]  # type: ignore[valid-type]
AnimationName = Annotated[str, Field(min_length=1, max_length=256)]
_TIMELINE_HELP = ("where frame i sits on the clip: uniform, at i / fps; times, at times[i] * (k - 1) / fps (times "
                  "strictly increasing). The clip lasts k / fps either way: the last frame is held for 1 / fps, so a "
                  "looping player shows every frame")
_INTERPOLATION_HELP = "STEP or LINEAR between frames in glb/gltf output; default STEP for meshes, LINEAR for skeletons"
_NAME_HELP = "name of the animation (the clip) in glb/gltf output and in the header of every format"
TopologyId = Annotated[str, Strict(), Field(pattern=ID_PATTERN, examples=["sha256:" + "0" * 64])]
_TOPOLOGY_HELP = ("the id of faces stored before (PUT /v1/meshes/topologies, or the faces of an earlier mesh morph or "
                  "encode): sent instead of `faces`; unknown to the worker (never sent, or evicted): 404, send the "
                  "faces again. With `faces` too, the two must agree (else 422)")
WeldTolerance = Annotated[float, Strict(), AllowInfNan(False), Field(gt=0.0, le=MAX_COORDINATE)]
JointName = Annotated[str, Strict(), Field(min_length=1, max_length=256)]
QuaternionComponent = Annotated[float, Strict(), AllowInfNan(False), Field(ge=-MAX_COORDINATE, le=MAX_COORDINATE)]
Quaternion = Annotated[list[QuaternionComponent], Field(min_length=4, max_length=4)]
"""A rotation as [x, y, z, w] (a list, not a tuple, so a wrong length is reported as such rather
than as "a list of 3 values"); normalised by the core, which refuses zero (and near-zero) ones."""


class _Strict(BaseModel):
    model_config = ConfigDict(strict=True, extra="forbid")


class Joint(_Strict):
    """One joint of a named hierarchy; `parent` is another joint's name, null for the root."""

    name: JointName
    parent: JointName | None = None


class _Timing(_Strict):
    frames: FrameCount | None = Field(None, description="k >= 2 frames at t = i / (k - 1); give this or `times`")
    times: Annotated[list[UnitTime], Field(min_length=1)] | None = Field(
        None, description="explicit morph times in [0, 1]; give this or `frames`")
    fps: Fps = Field(30.0, description="playback rate of glTF output (frame i at i / fps seconds)")
    format: FormatName | None = Field(None, description="output format; default from the Accept header, else json")
    timeline: Timeline = Field("uniform", description=_TIMELINE_HELP)
    interpolation: InterpolationName | None = Field(None, description=_INTERPOLATION_HELP)
    name: Annotated[str, Strict(), Field(min_length=1, max_length=256)] = Field(DEFAULT_ANIMATION,
                                                                                description=_NAME_HELP)


class _Skeleton(_Strict):
    parents: Annotated[list[ParentIndex], Field(min_length=1)] | None = Field(
        None, description="parent joint index of each joint, -1 for the one root; or give `joints`")
    joints: Annotated[list[Joint], Field(min_length=1)] | None = Field(
        None, description="named joints with parent names; or give `parents`")
    names: list[JointName] | None = Field(None, description="joint names when `parents` is given")
    pose0: Annotated[list[Point], Field(min_length=1)]
    align: bool = True


_ARM0 = [[0, 0, 0], [0, 1, 0], [0, 2, 0], [0.5, 1.5, 0]]
_ARM1 = [[0, 0, 0], [0, 1, 0], [0.7, 1.7, 0], [-0.4, 1.6, 0.2]]
_SHEET = [[0, 1, 2], [0, 2, 3]]
_SHEET_ID = topology_id(_SHEET)
_FLAT = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
_FOLDED = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]]
_ROLL = [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
_IDENTITY = [0, 0, 0, 1]
_ROLL_90 = [0.7071067811865476, 0, 0, 0.7071067811865476]


class SkeletonMorphRequest(_Timing, _Skeleton):
    """Morph a skeleton between two poses (JSON body of POST /v1/skeletons/morph)."""

    model_config = ConfigDict(json_schema_extra={"examples": [
        {"parents": [-1, 0, 1, 1], "pose0": _ARM0, "pose1": _ARM1, "frames": 5},
        {"joints": [{"name": "hips", "parent": None}, {"name": "spine", "parent": "hips"},
                    {"name": "head", "parent": "spine"}, {"name": "arm", "parent": "spine"}],
         "pose0": _ARM0, "pose1": _ARM1, "times": [0, 0.25, 1], "format": "ndjson"},
        {"parents": [-1, 0, 1], "pose0": _ROLL, "pose1": _ROLL, "rotations0": [_IDENTITY] * 3,
         "rotations1": [_IDENTITY, _ROLL_90, _IDENTITY], "frames": 3, "format": "ndjson"},
    ]})

    pose1: Annotated[list[Point], Field(min_length=1)]
    rotations0: list[Quaternion] | None = Field(
        None, description="world joint orientations in pose0, quaternions [x, y, z, w], one per joint; "
        "give rotations1 too, and the frames carry interpolated `orientations`")
    rotations1: list[Quaternion] | None = Field(
        None, description="world joint orientations in pose1 (as given, before alignment); with rotations0")


class SkeletonEncodeRequest(_Skeleton):
    """Shape-space point of a skeleton pose (JSON body of POST /v1/skeletons/encode)."""

    model_config = ConfigDict(json_schema_extra={"examples": [
        {"parents": [-1, 0, 1, 1], "names": ["hips", "spine", "head", "arm"], "pose0": _ARM0, "pose1": _ARM1}]})

    pose1: Annotated[list[Point], Field(min_length=1)] | None = None


def _options_model(name: str, base: type[BaseModel], strict: bool) -> type[BaseModel]:
    """A model with one optional integer field per mesh option of `shapespace.methods.OPTIONS`,
    its range and help from the registry (absent: the option's default)."""
    def field_of(option):
        users = ", ".join(m.name for m in METHODS.values() if option in m.options)
        number = Annotated[int, Strict(), Field(ge=option.minimum, le=option.maximum)] if strict else \
            Annotated[int, Field(ge=option.minimum, le=option.maximum)]
        return (number | None, Field(None, description=f"{option.help} (methods {users}; default {option.default})"))
    return create_model(name, __base__=base, **{o.name: field_of(o) for o in OPTIONS.values()})


_JSONMeshOptions = _options_model("_JSONMeshOptions", _Strict, strict=True)


class _Mesh(_Strict):
    faces: Annotated[list[Triangle], Field(min_length=1)] | None = Field(
        None, description="triangles, 0-based vertex indices; or give `topology`")
    topology: TopologyId | None = Field(None, description=_TOPOLOGY_HELP)
    pose0: Annotated[list[Point], Field(min_length=1)]
    align: bool = True
    weld: bool | WeldTolerance = Field(
        WELD_DEFAULT, description="merge vertices coincident in both poses (UV seams); a number is the tolerance")


_INTERSECTIONS_HELP = ("report in every frame record the face pairs that pass through each other and those that "
                       "neither pose has (new_pairs), and a summary in the end record (json, ndjson, sse) or the "
                       "animation's extras (glb, gltf)")
_AVOID_HELP = ("blend each frame toward linear interpolation, around the faces where it passes through itself and "
               "linear interpolation does not, by the least amount that clears them: no frame has a face pair "
               "through each other that neither the poses nor linear interpolation has")


class MeshMorphRequest(_Timing, _Mesh, _JSONMeshOptions):
    """Morph a triangle mesh between two poses (JSON body of POST /v1/meshes/morph)."""

    model_config = ConfigDict(json_schema_extra={"examples": [
        {"faces": _SHEET, "pose0": _FLAT, "pose1": _FOLDED, "frames": 5},
        {"faces": _SHEET, "pose0": _FLAT, "pose1": _FOLDED, "times": [0, 0.5, 1], "method": "polygon",
         "format": "ndjson"},
        {"topology": _SHEET_ID, "pose0": _FLAT, "pose1": _FOLDED, "frames": 5},
    ]})

    pose1: Annotated[list[Point], Field(min_length=1)]
    intersections: bool = Field(False, description=_INTERSECTIONS_HELP)
    avoid_intersections: bool = Field(False, description=_AVOID_HELP)
    method: MethodName = DEFAULT_METHOD


class MeshEncodeRequest(_Mesh):
    """Shape-space point of a mesh pose (JSON body of POST /v1/meshes/encode)."""

    model_config = ConfigDict(json_schema_extra={"examples": [{"faces": _SHEET, "pose0": _FLAT, "pose1": _FOLDED}]})

    pose1: Annotated[list[Point], Field(min_length=1)] | None = None


# Multipart uploads: form values are strings, parsed in pydantic's lax mode.

_TRUE = {"true", "1", "yes", "on"}
_FALSE = {"false", "0", "no", "off"}


def _time_list(value: Any) -> Any:
    """A JSON list or a comma-separated string of times."""
    if isinstance(value, str):
        text = value.strip()
        if text.startswith("["):
            if text.count("[") > 1:  # nested lists are never times (and deep nesting is a RecursionError)
                raise ValueError("times must be a flat list of numbers")
            try:
                return json.loads(text, parse_constant=lambda token: token)
            except json.JSONDecodeError:
                raise ValueError("times is not a JSON list of numbers") from None
        return [item.strip() for item in text.split(",")]
    return value


_FormTime = Annotated[float, AllowInfNan(False), Field(ge=0.0, le=1.0)]
_FormSeconds = Annotated[float, AllowInfNan(False), Field(ge=0.0)]
_FormFrame = Annotated[int, Field(ge=0)]


class _Form(BaseModel):
    model_config = ConfigDict(extra="forbid")

    frames: Annotated[int, Field(ge=2)] | None = None
    times: Annotated[list[_FormTime], Field(min_length=1), WithJsonSchema(
        {"type": "string", "examples": ["0,0.5,1", "[0, 0.25, 1]"]})] | None = Field(
        None, description="one form field: comma-separated numbers in [0, 1] or a JSON list (not repeated parts)")
    fps: Annotated[float, AllowInfNan(False), Field(gt=0.0, le=1000.0)] = 30.0
    format: FormatName | None = None
    align: bool = True
    timeline: Timeline = Field("uniform", description=_TIMELINE_HELP)
    interpolation: InterpolationName | None = Field(None, description=_INTERPOLATION_HELP)
    name: AnimationName = Field(DEFAULT_ANIMATION, description=_NAME_HELP)

    @field_validator("times", mode="before")
    @classmethod
    def _split_times(cls, value: Any) -> Any:
        return _time_list(value)


def _parameter(kind: str, name: str) -> Any:
    """The form field of a file input's parameter: absent means the registry's default."""
    entry = parameters(kind)[name]
    default = "required for a morph" if entry.default is None else f"default {entry.default!r}"
    return Field(None, description=f"{entry.help} ({default})")


_FormMeshOptions = _options_model("_FormMeshOptions", _Form, strict=False)


class MeshUploadForm(_FormMeshOptions):
    """The form fields of a multipart mesh morph (besides the files)."""

    method: MethodName = DEFAULT_METHOD
    topology: Annotated[str, Field(pattern=ID_PATTERN)] | None = Field(
        None, description="with binary array poses (pose0 and pose1 parts): "
        + _TOPOLOGY_HELP.replace("`faces`", "the faces part"))
    weld: bool | Annotated[float, AllowInfNan(False), Field(gt=0.0, le=MAX_COORDINATE)] = Field(
        WELD_DEFAULT, description="true, false or a tolerance: merge vertices coincident in both poses (UV seams)")
    file_type: str | None = _parameter("mesh", "file_type")
    target: str | None = _parameter("mesh", "target")
    mesh: str | None = _parameter("mesh", "mesh")
    intersections: bool = Field(False, description=_INTERSECTIONS_HELP)
    avoid_intersections: bool = Field(False, description=_AVOID_HELP)

    @field_validator("weld", mode="before")
    @classmethod
    def _weld_word(cls, value: Any) -> Any:
        if isinstance(value, str):
            word = value.strip().lower()
            if word in _TRUE:
                return True
            if word in _FALSE:
                return False
        return value


class SkeletonUploadForm(_Form):
    """The form fields of a multipart skeleton morph (besides the file)."""

    frame0: _FormFrame | None = _parameter("skeleton", "frame0")
    frame1: _FormFrame | None = _parameter("skeleton", "frame1")
    time0: _FormSeconds | None = _parameter("skeleton", "time0")
    time1: _FormSeconds | None = _parameter("skeleton", "time1")
    animation: str | None = _parameter("skeleton", "animation")
    file_type: str | None = _parameter("skeleton", "file_type")


class TopologyRequest(_Strict):
    """Faces to store by their topology id (JSON body of PUT /v1/meshes/topologies)."""

    model_config = ConfigDict(json_schema_extra={"examples": [{"faces": _SHEET}]})

    faces: Annotated[list[Triangle], Field(min_length=1)] = Field(description="triangles, 0-based vertex indices")


class TopologyUploadForm(BaseModel):
    """A multipart PUT /v1/meshes/topologies: one file part `faces` (.npy, .i32, .u32 or .i64), no fields."""

    model_config = ConfigDict(extra="forbid")


# Responses (documentation and response-schema checks; the routes write bytes themselves).


class MorphHeader(BaseModel):
    """The first record of every morph output."""

    type: Literal["header"] = "header"
    kind: Literal["mesh", "skeleton"]
    count: int = Field(description="vertices (mesh) or joints (skeleton) per frame")
    frames: int
    times: list[float]
    fps: float
    name: str = Field(description="the animation's name (the clip of glb/gltf output)")
    timeline: Literal[TIMELINES] = Field(description="uniform or times: where frame i sits on the clip")  # type: ignore[valid-type]
    interpolation: Literal[INTERPOLATIONS] = Field(  # type: ignore[valid-type]
        description="STEP or LINEAR: between frames of glb/gltf output")
    key_times: list[float] = Field(description="seconds of each frame on the clip")
    duration: float = Field(description="the clip's length, frames / fps: the last frame is held for 1 / fps")
    method: str | None = Field(description="the mesh method used ('auto' resolved); null for skeletons")
    names: list[str] | None = Field(None, description="skeleton joint names")
    parents: list[int] | None = Field(None, description="skeleton parent indices (-1 at the root)")
    orientations: bool | None = Field(
        None, description="skeletons: whether the morph has joint orientations (json, ndjson and sse frames then "
        "carry them; f32 frames never do); absent for meshes")
    faces: list[tuple[int, int, int]] | None = Field(None, description="mesh triangles, caller's vertex order")
    cache: Literal["hit", "miss", "off"] | None = Field(
        None, description="meshes: whether the worker's topology cache had the morph's pose-independent part (hit), "
        "built and kept it (miss), or has no cache (off); absent for skeletons")
    diagnostics: dict[str, Any] = Field(description="what the core found and repaired")


class MorphFrame(BaseModel):
    index: int
    t: float
    positions: list[tuple[float, float, float]]
    orientations: list[tuple[float, float, float, float]] | None = Field(
        None, description="skeletons with orientations: world joint orientations, quaternions [x, y, z, w]")
    intersections: int | None = Field(
        None, description="with intersections: how many face pairs of this frame pass through each other")
    new_intersections: int | None = Field(None, description="with intersections: how many of them neither pose has")
    new_pairs: list[tuple[int, int]] | None = Field(
        None, description="with intersections: those pairs, face indices (lower first)")


class IntersectionsSummary(BaseModel):
    """The intersections report of the whole morph (`intersections: true`)."""

    ends: tuple[int, int] = Field(description="face pairs through each other in pose0 and in pose1")
    frames_with_new: int = Field(description="frames with a pair neither pose has")
    most_new: int = Field(description="the most such pairs in one frame")
    frame_most_new: int | None = Field(description="the first frame with that many (null: none)")


class StreamError(BaseModel):
    type: Literal["error"] = "error"
    status: int
    title: str
    detail: str


class MorphDocument(BaseModel):
    """`format=json`: the header, then the frames; `error` only if decoding failed midway."""

    header: MorphHeader
    frames: list[MorphFrame]
    intersections: IntersectionsSummary | None = Field(None, description="with intersections: the summary")
    error: StreamError | None = None


class Alignment(BaseModel):
    """pose1 aligned = rotation (quaternion x, y, z, w) applied to (pose1 - center1), plus center0."""

    rotation: tuple[float, float, float, float]
    center0: tuple[float, float, float]
    center1: tuple[float, float, float]


class SkeletonPointOut(BaseModel):
    root: tuple[float, float, float]
    lengths: list[float]
    directions: list[tuple[float, float, float]]
    spherical: list[tuple[float, float]] = Field(description="(polar v, azimuth u) per bone, radians")


class SkeletonEncoding(BaseModel):
    kind: Literal["skeleton"] = "skeleton"
    root: int = Field(description="index of the root joint")
    bones: list[int] = Field(description="child joint of each bone, depth-first; the order of every list below")
    bone_parents: list[int] = Field(description="parent joint of each bone")
    names: list[str]
    point0: SkeletonPointOut
    point1: SkeletonPointOut | None = None
    alignment: Alignment | None = None
    diagnostics: dict[str, Any]


class MeshPointOut(BaseModel):
    first_vertices: list[tuple[float, float, float]]
    first_directions: list[tuple[float, float, float]]
    spherical_directions: list[tuple[float, float]]
    edge_lengths: list[float]
    normals: list[tuple[float, float, float]]
    spherical_normals: list[tuple[float, float]]


class MeshEncoding(BaseModel):
    kind: Literal["mesh"] = "mesh"
    edges: list[tuple[int, int]] = Field(description="vertex pairs (caller's indices), the order of edge_lengths")
    first_edges: list[tuple[int, int]] = Field(description="per dual component, the vertices of its first edge")
    point0: MeshPointOut
    point1: MeshPointOut | None = None
    alignment: Alignment | None = None
    diagnostics: dict[str, Any]


class TopologyStored(BaseModel):
    """Faces kept by this worker under their content address."""

    id: str = Field(description="sha256: and the hex SHA-256 of the faces as little-endian int64, row-major (m, 3): "
                    "the same on every replica and computable by the client")
    face_count: int = Field(description="triangles stored")


class Health(BaseModel):
    status: Literal["ok"] = "ok"


class Info(BaseModel):
    name: str
    version: str
    methods: list[str]
    method_options: dict[str, dict[str, dict[str, Any]]] = Field(
        description="per method, the options it reads: default, minimum, maximum, help")
    formats: dict[str, str]
    upload_formats: dict[str, list[str]]
    limits: dict[str, int]
    settings: dict[str, Any]


class Stats(BaseModel):
    """Counters of this worker process since it started."""

    frames_decoded: int
    streams_started: int
    streams_completed: int
    streams_failed: int
    streams_disconnected: int = Field(description="streams whose client left before the end")
    documents: int


class FieldError(BaseModel):
    field: str | None
    loc: list[str | int]
    message: str
    index: int | None


class Problem(BaseModel):
    """RFC 9457 problem details."""

    type: str
    title: str
    status: int
    detail: str
    instance: str | None
    errors: list[FieldError]
