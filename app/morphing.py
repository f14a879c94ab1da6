"""From a request to a ready morph: parse, check limits, build the core object, once.

A morph request becomes a `MorphJob` before the response starts: the body is validated
(`app.schemas`), the output format negotiated, the frame times resolved, the vertex, joint
and frame counts and the estimated output size checked against `Settings`, and the core's
`MeshMorph` / `SkeletonMorph` built, which validates everything else (indices, cycles,
finiteness, method). Any of these failing is a 4xx with nothing streamed yet. What is left for
the response is `MorphJob.decode_frames` (or `decode`), the per-frame work.

Uploaded files are read with `shapespace.io` (meshes, glTF morph targets and skins, BVH) into the
same arrays a JSON body gives. Everything here is synchronous and CPU-bound; the routes run it
in a worker thread.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import PurePath
from typing import Any

import numpy as np
from pydantic import BaseModel, ValidationError

from app import schemas, streaming
from shapespace.io import bvh as bvh_files
from shapespace.io import gltf as gltf_files
from shapespace.io import meshes as mesh_files
from shapespace.io.errors import FileFormatError
from shapespace.io.gltf_writer import mesh_animation, skeleton_animation
from app.problems import Problem, field_error, from_validation, invalid
from app.settings import Settings
from shapespace import MeshMorph, SkeletonMorph
from shapespace.errors import ShapeSpaceError

GLTF_TYPES = ("glb", "gltf")
SKELETON_BATCH_POINTS = 20_000


@dataclass(frozen=True)
class Upload:
    """One file of a multipart request, already read into memory."""

    field: str
    filename: str | None
    data: bytes


@dataclass(eq=False)
class MorphJob:
    """A validated morph and how to answer with it; decoding is the only per-frame work.

    `morph` is a core `MeshMorph` or `SkeletonMorph`; frames come out in the caller's vertex
    or joint order. `on_decode(count)` is called after every decoded batch (the stats counter).
    A skeleton morph built with joint rotations also has `orientations`, which `decode_frames`
    computes in the same (worker-thread) step as the positions.
    """

    kind: str
    morph: MeshMorph | SkeletonMorph
    times: np.ndarray
    fps: float
    format: str
    stem: str
    names: list[str] | None = None
    on_decode: Callable[[int], None] | None = None

    @property
    def count(self) -> int:
        return int(self.morph.pose0.shape[0])

    @property
    def orientations(self) -> bool:
        """True for a skeleton morph with joint orientations (built with rotations0 and rotations1)."""
        return self.kind == "skeleton" and bool(self.morph.has_orientations)

    @property
    def batch(self) -> int:
        """Frames per decoding step: one mesh frame, or enough skeleton frames for a few ms."""
        if self.kind == "mesh":
            return 1
        return int(min(64, max(1, SKELETON_BATCH_POINTS // self.count)))

    def header(self) -> dict[str, Any]:
        """The header record (also the `header` of a JSON document and of an f32 stream)."""
        head: dict[str, Any] = {
            "type": "header",
            "kind": self.kind,
            "count": self.count,
            "frames": int(self.times.size),
            "times": self.times.tolist(),
            "fps": self.fps,
        }
        if self.kind == "mesh":
            head["method"] = self.morph.method
            head["faces"] = self.morph.faces
        else:
            head["method"] = None
            head["names"] = self.names
            head["parents"] = self.morph.topology.parents
            head["orientations"] = self.orientations
        head["diagnostics"] = self.morph.diagnostics
        return head

    def decode(self, times: np.ndarray) -> np.ndarray:
        """Positions (T, n, 3) at `times`; a non-finite result is an error, never output."""
        frames = np.ascontiguousarray(self.morph(np.asarray(times, dtype=np.float64)))
        if self.on_decode is not None:
            self.on_decode(int(frames.shape[0]))
        if not np.isfinite(frames).all():
            raise RuntimeError("the decoded frame has non-finite coordinates")
        return frames

    def decode_frames(self, times: np.ndarray, previous: np.ndarray | None = None
                      ) -> tuple[np.ndarray, np.ndarray | None]:
        """Positions (T, n, 3) (by `decode`) and, when the morph has them, orientations
        (T, n, 4) unit quaternions xyzw (else None), both at `times` and in one step: CPU work
        for a worker thread, never the event loop. Non-finite results are an error.

        The core's orientations are sign-continuous within one call; `previous` (n, 4), the
        last orientations of the batch before, keeps them so across batches: a joint whose
        first quaternion here points away from its previous one is negated for the whole batch.
        """
        frames = self.decode(times)
        if not self.orientations:
            return frames, None
        rotations = np.ascontiguousarray(self.morph.orientations(np.asarray(times, dtype=np.float64)))
        if not np.isfinite(rotations).all():
            raise RuntimeError("the decoded frame has non-finite joint orientations")
        if previous is not None and rotations.shape[0]:
            flip = np.einsum("ij,ij->i", rotations[0], previous) < 0.0
            rotations[:, flip] *= -1.0
        return frames, rotations

    def document(self, frames: np.ndarray, rotations: np.ndarray | None = None) -> bytes:
        """The whole animation as GLB or embedded glTF (`format` glb or gltf); `rotations`
        (k, n, 4) are the skeleton's world joint orientations (None: identity joints)."""
        binary = self.format == "glb"
        if self.kind == "mesh":
            return mesh_animation(self.morph.faces, self.morph.pose0, frames, fps=self.fps, binary=binary,
                                  name=self.stem)
        return skeleton_animation(self.morph.topology.parents, self.names, frames, frames_rotations=rotations,
                                  fps=self.fps, binary=binary, name=self.stem)


# -- shared checks ----------------------------------------------------------------------------


def parse_json(model: type[BaseModel], body: bytes) -> Any:
    """Validate a JSON body straight from its bytes, or raise the problem (400 or 422)."""
    try:
        return model.model_validate_json(body)
    except ValidationError as exc:
        raise from_validation(exc.errors(include_url=False)) from None


def parse_form(model: type[BaseModel], fields: dict[str, str]) -> Any:
    try:
        return model.model_validate(fields)
    except ValidationError as exc:
        raise from_validation(exc.errors(include_url=False), what="form") from None


def resolve_times(frames: int | None, times: list[float] | None, settings: Settings) -> np.ndarray:
    """Frame times (k,): i / (k - 1) for `frames`, else `times`; exactly one must be given."""
    if (frames is None) == (times is None):
        both = "both were given" if frames is not None else "neither was given"
        raise Problem(422, "Invalid request",
                      f"give exactly one of frames (an integer >= 2) and times (numbers in [0, 1]); {both}",
                      slug="invalid-request",
                      errors=[field_error("frames", "give frames or times", None),
                              field_error("times", "give frames or times", None)])
    k = frames if frames is not None else len(times)
    if k > settings.max_frames:
        field = "frames" if frames is not None else "times"
        raise invalid(field, f"{field}: {k} frames asked for, the limit is {settings.max_frames} (max_frames)",
                      slug="limit-exceeded", title="Limit exceeded")
    if frames is not None:
        return np.linspace(0.0, 1.0, frames)
    return np.asarray(times, dtype=np.float64)


def check_count(field: str, what: str, n: int, limit: int, setting: str) -> None:
    if n > limit:
        raise invalid(field, f"{field} has {n:,} {what}, the limit is {limit:,} ({setting})",
                      slug="limit-exceeded", title="Limit exceeded")


def check_output(fmt: str, kind: str, n: int, k: int, faces: int, settings: Settings, *,
                 orientations: bool = False) -> None:
    size = streaming.estimate_bytes(fmt, kind, n, k, faces, orientations=orientations)
    if size > settings.max_output_bytes:
        raise invalid("frames", f"the {fmt} output would be about {size:,} bytes ({k} frames of {n:,} points), "
                      f"more than the limit of {settings.max_output_bytes:,} (max_output_bytes); "
                      "ask for fewer frames or a more compact format", slug="output-too-large",
                      title="Output too large")


def _stem(filename: str | None, default: str) -> str:
    stem = PurePath(filename).stem if filename else ""
    stem = re.sub(r"[^A-Za-z0-9._-]+", "_", stem).strip("._")[:64]
    return f"{stem}-morph" if stem else default


def _points(value: list) -> np.ndarray:
    return np.asarray(value, dtype=np.float64).reshape(-1, 3)


def _quaternions(value: list | None) -> np.ndarray | None:
    return None if value is None else np.asarray(value, dtype=np.float64).reshape(-1, 4)


def _core(build: Callable[[], Any], rename: dict[str, str] | None = None) -> Any:
    """Build a core object; a core error on a renamed input names the caller's field."""
    try:
        return build()
    except ShapeSpaceError as exc:
        if rename and exc.field in rename:
            exc.field = rename[exc.field]
        raise


# -- skeletons --------------------------------------------------------------------------------


def skeleton_hierarchy(req: Any) -> tuple[np.ndarray, list[str]]:
    """Parent indices and joint names from `parents` (+ `names`) or named `joints`."""
    if (req.parents is None) == (req.joints is None):
        raise Problem(422, "Invalid request", "give exactly one of parents (indices) and joints (named)",
                      slug="invalid-request",
                      errors=[field_error("parents", "give parents or joints"),
                              field_error("joints", "give parents or joints")])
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


def _skeleton_morph(parents, pose0, pose1, align: bool, renamed: bool, rotations0=None,
                    rotations1=None) -> SkeletonMorph:
    """The core morph; with both rotations (n, 4) it also interpolates joint orientations (the
    core refuses one without the other, a wrong count, and zero or non-finite quaternions)."""
    rename = {"parents": "joints"} if renamed else None
    return _core(lambda: SkeletonMorph(parents, pose0, pose1, align=align, rotations0=rotations0,
                                       rotations1=rotations1), rename)


def skeleton_job_from_json(body: bytes, accept: str | None, settings: Settings,
                           on_decode: Callable[[int], None] | None = None) -> MorphJob:
    req = parse_json(schemas.SkeletonMorphRequest, body)
    parents, names = skeleton_hierarchy(req)
    check_count("joints" if req.joints is not None else "parents", "joints", parents.size, settings.max_joints,
                "max_joints")
    fmt = streaming.choose_format(req.format, accept)
    times = resolve_times(req.frames, req.times, settings)
    if (req.rotations0 is None) != (req.rotations1 is None):
        given, missing = ("rotations0", "rotations1") if req.rotations1 is None else ("rotations1", "rotations0")
        raise invalid(missing, f"{missing} is missing: {given} was given, and joint rotations go with both poses "
                      "(give rotations0 and rotations1, or neither)")
    check_output(fmt, "skeleton", parents.size, times.size, 0, settings, orientations=req.rotations0 is not None)
    morph = _skeleton_morph(parents, _points(req.pose0), _points(req.pose1), req.align, req.joints is not None,
                            _quaternions(req.rotations0), _quaternions(req.rotations1))
    return MorphJob("skeleton", morph, times, req.fps, fmt, "skeleton-morph", names, on_decode)


def skeleton_job_from_upload(fields: dict[str, str], files: dict[str, Upload], accept: str | None,
                             settings: Settings, on_decode: Callable[[int], None] | None = None) -> MorphJob:
    form = parse_form(schemas.SkeletonUploadForm, fields)
    fmt = streaming.choose_format(form.format, accept)
    times = resolve_times(form.frames, form.times, settings)
    if ("bvh" in files) == ("model" in files):
        raise Problem(422, "Invalid request", "upload exactly one file: bvh (with frame0, frame1) or model "
                      "(glTF/GLB with a skin, with time0, time1)", slug="invalid-request",
                      errors=[field_error("bvh", "give bvh or model"), field_error("model", "give bvh or model")])
    if "bvh" in files:
        upload = files["bvh"]
        _require(form, ("frame0", "frame1"), "a bvh upload")
        _file_type(upload, None, ("bvh",))
        clip = _read(upload, lambda: bvh_files.read_bvh(upload.data, filename=upload.filename))
        check_count("bvh", "joints", len(clip.names), settings.max_joints, "max_joints")
        positions, rotations = _read(upload, lambda: bvh_files.bvh_poses(clip, [form.frame0, form.frame1]))
        names, parents = list(clip.names), np.asarray(clip.parents)
    else:
        upload = files["model"]
        _require(form, ("time0", "time1"), "a model upload")
        _file_type(upload, None, GLTF_TYPES)
        poses = _read(upload, lambda: gltf_files.read_skin_poses(
            upload.data, filename=upload.filename, times=(form.time0, form.time1), animation=form.animation))
        check_count("model", "joints", len(poses.names), settings.max_joints, "max_joints")
        positions, rotations = poses.positions, poses.rotations
        names, parents = list(poses.names), np.asarray(poses.parents)
    check_output(fmt, "skeleton", len(names), times.size, 0, settings, orientations=True)
    morph = _skeleton_morph(parents, positions[0], positions[1], form.align, False, rotations[0], rotations[1])
    return MorphJob("skeleton", morph, times, form.fps, fmt, _stem(upload.filename, "skeleton-morph"), names,
                    on_decode)


def skeleton_encoding(body: bytes, settings: Settings) -> dict[str, Any]:
    """The shape-space point of pose0 (and of the aligned pose1) of a skeleton."""
    req = parse_json(schemas.SkeletonEncodeRequest, body)
    parents, names = skeleton_hierarchy(req)
    check_count("joints" if req.joints is not None else "parents", "joints", parents.size, settings.max_joints,
                "max_joints")
    pose0 = _points(req.pose0)
    pose1 = pose0 if req.pose1 is None else _points(req.pose1)
    morph = _skeleton_morph(parents, pose0, pose1, req.align and req.pose1 is not None, req.joints is not None)
    topo = morph.topology

    def point(p) -> dict[str, Any]:
        return {"root": p.root, "lengths": p.lengths, "directions": p.directions, "spherical": p.spherical}

    return {
        "kind": "skeleton",
        "root": topo.root,
        "bones": topo.bones,
        "bone_parents": topo.parents[topo.bones],
        "names": names,
        "point0": point(morph.point0),
        "point1": None if req.pose1 is None else point(morph.point1),
        "alignment": None if req.pose1 is None else _alignment(morph.alignment),
        "diagnostics": morph.diagnostics,
    }


# -- meshes -----------------------------------------------------------------------------------


def _mesh_morph(faces, pose0, pose1, *, method: str, align: bool, weld: bool | float,
                candidates: int | None) -> MeshMorph:
    options: dict[str, Any] = {"method": method, "align": align, "weld": weld}
    if candidates is not None:
        options["candidates"] = candidates
    return _core(lambda: MeshMorph(faces, pose0, pose1, **options))


def mesh_job_from_json(body: bytes, accept: str | None, settings: Settings,
                       on_decode: Callable[[int], None] | None = None) -> MorphJob:
    req = parse_json(schemas.MeshMorphRequest, body)
    check_count("pose0", "vertices", len(req.pose0), settings.max_vertices, "max_vertices")
    fmt = streaming.choose_format(req.format, accept)
    times = resolve_times(req.frames, req.times, settings)
    check_output(fmt, "mesh", len(req.pose0), times.size, len(req.faces), settings)
    faces = np.asarray(req.faces, dtype=np.int64).reshape(-1, 3)
    morph = _mesh_morph(faces, _points(req.pose0), _points(req.pose1), method=req.method, align=req.align,
                        weld=req.weld, candidates=req.candidates)
    return MorphJob("mesh", morph, times, req.fps, fmt, "mesh-morph", None, on_decode)


def mesh_job_from_upload(fields: dict[str, str], files: dict[str, Upload], accept: str | None,
                         settings: Settings, on_decode: Callable[[int], None] | None = None) -> MorphJob:
    form = parse_form(schemas.MeshUploadForm, fields)
    fmt = streaming.choose_format(form.format, accept)
    times = resolve_times(form.frames, form.times, settings)
    pair = "pose0" in files or "pose1" in files
    if pair == ("model" in files) or (pair and not ("pose0" in files and "pose1" in files)):
        raise Problem(422, "Invalid request", "upload either two mesh files pose0 and pose1, or one glTF/GLB "
                      "file model with morph targets", slug="invalid-request",
                      errors=[field_error(f, "give pose0 and pose1, or model") for f in ("pose0", "pose1", "model")])
    if pair:
        first, second = files["pose0"], files["pose1"]
        for upload in (first, second):
            _mesh_type(upload, form.file_type)
        v0, f0 = _read(first, lambda: mesh_files.read_mesh(first.data, filename=first.filename,
                                                           file_type=form.file_type))
        check_count("pose0", "vertices", len(v0), settings.max_vertices, "max_vertices")
        v1, f1 = _read(second, lambda: mesh_files.read_mesh(second.data, filename=second.filename,
                                                            file_type=form.file_type))
        _same_mesh(first, v0, f0, second, v1, f1)
        faces, pose0, pose1, stem_of = f0, v0, v1, first
    else:
        model = files["model"]
        _file_type(model, form.file_type, GLTF_TYPES)
        faces, pose0, pose1, _ = _read(model, lambda: gltf_files.read_morph_targets(
            model.data, filename=model.filename, target=form.target))
        check_count("model", "vertices", len(pose0), settings.max_vertices, "max_vertices")
        stem_of = model
    check_output(fmt, "mesh", len(pose0), times.size, len(faces), settings)
    morph = _mesh_morph(faces, pose0, pose1, method=form.method, align=form.align, weld=form.weld,
                        candidates=form.candidates)
    return MorphJob("mesh", morph, times, form.fps, fmt, _stem(stem_of.filename, "mesh-morph"), None, on_decode)


def mesh_encoding(body: bytes, settings: Settings) -> dict[str, Any]:
    """The shape-space point of pose0 (and of the aligned pose1) of a mesh, in caller indices.

    Built as a 'linear' morph: encoding does not depend on the method, and 'linear' skips the
    method's own precomputation (the least-squares factorisation of 'lsq').
    """
    req = parse_json(schemas.MeshEncodeRequest, body)
    check_count("pose0", "vertices", len(req.pose0), settings.max_vertices, "max_vertices")
    pose0 = _points(req.pose0)
    pose1 = pose0 if req.pose1 is None else _points(req.pose1)
    faces = np.asarray(req.faces, dtype=np.int64).reshape(-1, 3)
    morph = _mesh_morph(faces, pose0, pose1, method="linear", align=req.align and req.pose1 is not None,
                        weld=req.weld, candidates=None)
    space, keep = morph.space, morph.keep

    def point(p) -> dict[str, Any]:
        return {
            "first_vertices": p.first_vertices,
            "first_directions": p.first_directions,
            "spherical_directions": p.spherical_directions,
            "edge_lengths": p.edge_lengths,
            "normals": p.normals,
            "spherical_normals": p.spherical_normals,
        }

    diagnostics = {k: v for k, v in morph.diagnostics.items() if k != "method"}
    return {
        "kind": "mesh",
        "edges": keep[space.edges],
        "first_edges": np.stack([keep[space.root_u], keep[space.root_w]], axis=1),
        "point0": point(morph.point0),
        "point1": None if req.pose1 is None else point(morph.point1),
        "alignment": None if req.pose1 is None else _alignment(morph.alignment),
        "diagnostics": diagnostics,
    }


# -- helpers for uploads ----------------------------------------------------------------------


def _alignment(alignment) -> dict[str, Any]:
    return {"rotation": alignment.rotation.as_quat(), "center0": alignment.center0, "center1": alignment.center1}


def _require(form: Any, names: tuple[str, ...], what: str) -> None:
    missing = [n for n in names if getattr(form, n) is None]
    if missing:
        raise Problem(422, "Invalid request", f"{what} needs the form fields {' and '.join(names)}; missing: "
                      f"{', '.join(missing)}", slug="invalid-request",
                      errors=[field_error(n, f"{n} is required with {what}") for n in missing])


def _unsupported(upload: Upload, detail: str) -> Problem:
    detail = f"{upload.field}: {detail}"
    return Problem(415, "Unsupported file type", detail, slug="unsupported-file-type",
                   errors=[field_error(upload.field, detail)])


def _mesh_type(upload: Upload, file_type: str | None) -> None:
    """415 unless the mesh reader knows the format (from `file_type` or the file name)."""
    try:
        mesh_files.mesh_format(upload.filename, file_type)
    except FileFormatError as exc:
        raise _unsupported(upload, str(exc)) from None


def _file_type(upload: Upload, file_type: str | None, allowed: tuple[str, ...]) -> None:
    """415 unless the format (from `file_type` or the file name's extension) is one of `allowed`."""
    if file_type is not None:
        fmt, where = file_type.strip().lower().lstrip("."), "file_type"
    else:
        fmt, where = PurePath(upload.filename or "").suffix.lower().lstrip("."), "the file name"
    if fmt not in allowed:
        told = f"{fmt!r} (from {where})" if fmt else f"a file without an extension ({upload.filename or 'unnamed'})"
        raise _unsupported(upload, f"cannot read {told}; this field takes {', '.join(allowed)} "
                           "(name the file with its extension or set file_type)")


def _read(upload: Upload, reader: Callable[[], Any]) -> Any:
    """Run a file reader; its `FileFormatError` becomes a 422 naming the form field."""
    try:
        return reader()
    except FileFormatError as exc:
        detail = f"{upload.field}: {exc}"
        raise Problem(422, "Unreadable file", detail, slug="unreadable-file",
                      errors=[field_error(upload.field, detail)]) from None


def _same_mesh(a: Upload, v0: np.ndarray, f0: np.ndarray, b: Upload, v1: np.ndarray, f1: np.ndarray) -> None:
    """The two uploads must be one mesh in two poses: same vertex count, same faces."""
    name0, name1 = a.filename or "pose0", b.filename or "pose1"
    if len(v0) != len(v1):
        detail = (f"pose0 ({name0}) has {len(v0):,} vertices but pose1 ({name1}) has {len(v1):,}; "
                  "the two files must be the same mesh in two poses")
        raise Problem(422, "Poses do not correspond", detail, slug="mismatched-poses",
                      errors=[field_error("pose1", detail)])
    if f0.shape != f1.shape:
        detail = (f"pose0 ({name0}) has {len(f0):,} triangles but pose1 ({name1}) has {len(f1):,}; "
                  "the two files must have the same faces")
        raise Problem(422, "Poses do not correspond", detail, slug="mismatched-poses",
                      errors=[field_error("pose1", detail)])
    differ = np.flatnonzero((f0 != f1).any(axis=1))
    if differ.size:
        i = int(differ[0])
        detail = (f"pose0 ({name0}) and pose1 ({name1}) have different faces: {differ.size:,} of {len(f0):,} "
                  f"differ, the first is face {i}: {f0[i].tolist()} vs {f1[i].tolist()}")
        raise Problem(422, "Poses do not correspond", detail, slug="mismatched-poses",
                      errors=[field_error("pose1", detail, i)])
