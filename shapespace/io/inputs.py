"""File inputs: which files make which spec, read the same way for the service and the CLI.

An input is chosen by the fields its files come in (``pose0`` and ``pose1``; ``model``; ``bvh``)
and the morph's kind (`choose_input`), and read by `read_with` (`read_input` does both). Each
reader turns `Upload`s and parameters into a `MeshSpec` or `SkeletonSpec` with the library's
defaults for everything the files do not say (method, alignment, welding), which the caller
then replaces with what its user asked for. The parameters carry their command-line flags'
help and parsers too (`Parameter.flag`, `Parameter.parse`).

A file the reader cannot take is an `UnsupportedFormatError`, one it cannot read a
`FileFormatError`; both carry the field the file came in.
"""

from __future__ import annotations

import io
import re
import zipfile
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, replace
from pathlib import Path, PurePath
from typing import Any

import numpy as np

from ..errors import ChoiceError, LimitExceededError, MismatchedPosesError, MissingInputError, ShapeSpaceError
from ..specs import Limits, MeshSpec, SkeletonSpec, check_count
from .bvh import bvh_poses, read_bvh
from .entries import Input, Parameter, seconds, whole_number
from .errors import FileFormatError, UnsupportedFormatError
from .arrays import ARRAY_SUFFIXES, read_array
from .gltf import FIRST_MORPHED, read_morph_targets, read_skin_poses, read_source, resource_name
from .meshes import MESH_FORMATS, MeshFile, mesh_format, read_mesh, read_mesh_file

GLTF_SUFFIXES = ("glb", "gltf")


@dataclass(frozen=True)
class Upload:
    """One input file in memory: the field it came in, its name (for its format and for
    messages), its bytes, and the folder its external resources are read from (a .gltf's .bin
    and images beside it on disk, for the command line; None for uploads, which must embed them)."""

    field: str
    filename: str | None
    data: bytes
    base_dir: Path | None = None
    resources: Mapping[str, bytes] | None = None
    """Uploaded resources by `resource_name` (the ``resources`` parts, or the files of a zip): a
    .gltf's external URIs are looked up here by name, never on disk; None: ``base_dir`` (or none)."""

    @property
    def origin(self) -> Path | Mapping[str, bytes] | None:
        """Where the glTF readers resolve external URIs (their ``base_dir`` argument)."""
        return self.resources if self.resources is not None else self.base_dir


MAX_RESOURCES = 64
"""Most resource files one glTF upload may bring (``resources`` parts, or members of a zip)."""
ARCHIVE_SUFFIXES = ("zip",)
_CHUNK = 1 << 20


def is_archive(upload: Upload) -> bool:
    return PurePath(upload.filename or "").suffix.lower().lstrip(".") in ARCHIVE_SUFFIXES


def unpack_archive(upload: Upload, max_bytes: int, max_members: int = MAX_RESOURCES) -> Upload:
    """The .gltf (or .glb) inside a zip upload, with the zip's other files as its `resources`
    (paths relative to the model's folder in the zip).

    Bounded before anything is inflated: at most `max_members` + 1 files, and a declared
    uncompressed total of at most `max_bytes`; while inflating, the bytes actually read are
    counted against the same budget (a member longer than it declares fails its check). Member
    paths are normalised; absolute ones and ``..`` are refused, as are encrypted members.
    """
    def fail(problem: str) -> FileFormatError:
        return FileFormatError(problem, filename=upload.filename, field=upload.field)

    try:
        archive = zipfile.ZipFile(io.BytesIO(upload.data))
    except (zipfile.BadZipFile, zipfile.LargeZipFile, ValueError, OSError) as exc:
        raise fail(f"not a readable zip file ({exc})") from None
    with archive:
        infos = archive.infolist()
        if len(infos) > max_members + 1:
            raise LimitExceededError(f"{upload.filename} holds {len(infos):,} entries; a zip may hold the model and at "
                                     f"most {max_members} resources", field=upload.field)
        members: dict[str, zipfile.ZipInfo] = {}
        for info in infos:
            if info.is_dir() or info.filename.startswith("__MACOSX/"):
                continue
            try:
                name = resource_name(info.filename)
            except ValueError as exc:
                raise fail(f"the member {info.filename[:100]!r} {exc}; members must be relative paths") from None
            if name in members:
                raise fail(f"the member {name[:100]!r} is stored twice")
            if info.flag_bits & 0x1:
                raise fail(f"the member {name[:100]!r} is encrypted")
            members[name] = info
        declared = sum(info.file_size for info in members.values())
        if declared > max_bytes:
            raise LimitExceededError(f"{upload.filename} declares {declared:,} bytes uncompressed; the limit is "
                                     f"{max_bytes:,} (max_body_bytes)", field=upload.field)
        models = [name for name in members if PurePath(name).suffix.lower().lstrip(".") in GLTF_SUFFIXES]
        if len(models) != 1:
            found = ", ".join(models[:5]) if models else "none"
            raise fail(f"a zip upload must hold exactly one .gltf or .glb (found {found})")
        model = models[0]
        folder = model.rsplit("/", 1)[0] + "/" if "/" in model else ""
        left = max_bytes
        contents: dict[str, bytes] = {}
        for name, info in members.items():
            if name != model and not name.startswith(folder):
                continue
            chunks = []
            try:
                with archive.open(info) as member:
                    while chunk := member.read(min(_CHUNK, left + 1)):
                        left -= len(chunk)
                        if left < 0:
                            raise LimitExceededError(f"{upload.filename} inflates to more than {max_bytes:,} bytes "
                                                     "(max_body_bytes)", field=upload.field)
                        chunks.append(chunk)
            except (zipfile.BadZipFile, zipfile.LargeZipFile, NotImplementedError, EOFError, OSError,
                    RuntimeError, ValueError) as exc:
                raise fail(f"cannot inflate the member {name[:100]!r} ({exc})") from None
            contents[name if name == model else name[len(folder):]] = b"".join(chunks)
    data = contents.pop(model)
    return Upload(upload.field, PurePath(model).name, data, None, resources=contents)


def output_name(filename: str | None, default: str) -> str:
    """`<stem>-morph` from an input file's name (safe characters only), else `default`."""
    stem = PurePath(filename).stem if filename else ""
    stem = re.sub(r"[^A-Za-z0-9._-]+", "_", stem).strip("._")[:64]
    return f"{stem}-morph" if stem else default


def _read(upload: Upload, reader: Callable[[], Any]) -> Any:
    """Run a reader; its FileFormatError is tagged with the upload's field, and a limit it
    enforced while reading (wrapped by the readers' guard) is raised as itself."""
    try:
        return reader()
    except FileFormatError as exc:
        cause = exc.__cause__
        if isinstance(cause, ShapeSpaceError):
            cause.field = upload.field
            cause.fields = (upload.field,)
            raise cause from None
        exc.field = upload.field
        raise
    except ShapeSpaceError as exc:
        exc.field = upload.field
        exc.fields = (upload.field,)
        raise


def _suffix(upload: Upload, file_type: str | None, allowed: tuple[str, ...]) -> str:
    """The format of `upload` (from `file_type`, else its name), or UnsupportedFormatError."""
    if file_type is not None:
        fmt, where = file_type.strip().lower().lstrip("."), "file_type"
    else:
        fmt, where = PurePath(upload.filename or "").suffix.lower().lstrip("."), "the file name"
    if fmt not in allowed:
        told = f"{fmt!r} (from {where})" if fmt else f"a file without an extension ({upload.filename or 'unnamed'})"
        raise UnsupportedFormatError(f"cannot read {told}; this field takes {', '.join(allowed)} "
                                     "(name the file with its extension or set file_type)",
                                     filename=upload.filename, field=upload.field)
    return fmt


def _mesh_file(upload: Upload, file_type: str | None, limits: Limits) -> MeshFile:
    """Vertices, triangles, corner UVs (or None) and the triangles' file faces of a mesh file (`read_mesh_file`)."""
    try:
        mesh_format(upload.filename, file_type)
    except FileFormatError as exc:
        raise UnsupportedFormatError(exc.problem, filename=upload.filename, field=upload.field) from None
    return _read(upload, lambda: read_mesh_file(upload.data, filename=upload.filename, file_type=file_type,
                                                base_dir=upload.origin, max_vertices=limits.max_vertices))


def _faces_as_read(mesh: MeshFile) -> str:
    """The faces of a mesh file as the file has them: "2 faces (2 polygons of them, split into 4 triangles)"."""
    def count(n: int, what: str) -> str:
        return f"{n:,} {what}{'' if n == 1 else 's'}"

    split = mesh.triangulation()
    if split is None:
        return count(len(mesh.faces), "face")
    return (f"{count(split['file_faces'], 'face')} ({count(split['polygons'], 'polygon')} of them, split into "
            f"{count(split['triangles'], 'triangle')})")


def _same_mesh(a: Upload, m0: MeshFile, b: Upload, m1: MeshFile) -> None:
    """The two uploads must be one mesh in two poses: same vertex count, same faces (named as the
    files have them: a polygon is one face, whatever triangles it was split into)."""
    name0, name1 = a.filename or a.field, b.filename or b.field
    if len(m0.vertices) != len(m1.vertices):
        raise MismatchedPosesError(f"pose0 ({name0}) has {len(m0.vertices):,} vertices but pose1 ({name1}) has "
                                   f"{len(m1.vertices):,}; the two files must be the same mesh in two poses",
                                   field=b.field)
    f0, f1 = m0.faces, m1.faces
    same_split = (m0.face_origin is None) == (m1.face_origin is None) and (
        m0.face_origin is None or np.array_equal(m0.face_origin, m1.face_origin))
    if f0.shape != f1.shape or not same_split:
        raise MismatchedPosesError(f"pose0 ({name0}) has {_faces_as_read(m0)} but pose1 ({name1}) has "
                                   f"{_faces_as_read(m1)}; the two files must have the same faces", field=b.field)
    differ = np.flatnonzero((f0 != f1).any(axis=1))
    if differ.size:
        i = int(differ[0])
        if m0.face_origin is None:
            which, count = f"face {i}: {f0[i].tolist()} vs {f1[i].tolist()}", f"{differ.size:,} of {len(f0):,}"
        else:
            face = int(m0.face_origin[i])
            which = (f"face {face} (split into triangles; the first that differs: {f0[i].tolist()} vs "
                     f"{f1[i].tolist()})")
            count = f"{np.unique(m0.face_origin[differ]).size:,} of {m0.triangulation()['file_faces']:,}"
            i = face
        raise MismatchedPosesError(f"pose0 ({name0}) and pose1 ({name1}) have different faces: {count} differ, "
                                   f"the first is {which}", field=b.field, index=i)


def max_faces(limits: Limits) -> int:
    """Most triangles a mesh within `limits` may have (8 per vertex, generously)."""
    return 8 * limits.max_vertices


def _array_file(upload: Upload, what: str, rows: int) -> np.ndarray:
    _suffix(upload, None, ARRAY_SUFFIXES)
    return _read(upload, lambda: read_array(upload.data, filename=upload.filename, what=what, max_rows=rows))


def read_faces_file(upload: Upload, limits: Limits) -> np.ndarray:
    """(m, 3) int64 faces from one binary array part (.npy, .i32, .u32, .i64)."""
    return _array_file(upload, "faces", max_faces(limits))


def read_array_files(files: Mapping[str, Upload], params: Mapping[str, Any], limits: Limits,
                     faces: np.ndarray | None = None) -> MeshSpec:
    """Faces and poses as binary arrays (`shapespace.io.arrays`): no text to parse (pose1 absent: one pose);
    `faces` given: known already (a stored topology), no faces part."""
    def read(name: str, what: str, rows: int) -> np.ndarray:
        return _array_file(files[name], what, rows)

    pose0 = read("pose0", "points", limits.max_vertices)
    if faces is None:
        faces = read_faces_file(files["faces"], limits)
    pose1 = read("pose1", "points", limits.max_vertices) if "pose1" in files else None
    if pose1 is not None and pose1.shape != pose0.shape:
        raise MismatchedPosesError(f"pose0 has {len(pose0):,} points but pose1 has {len(pose1):,}; the two arrays "
                                   "must be the same mesh in two poses", field="pose1")
    return MeshSpec(faces, pose0, pose1, name=output_name(files["pose0"].filename, "mesh-morph"), source="pose0")


def read_mesh_files(files: Mapping[str, Upload], params: Mapping[str, Any], limits: Limits) -> MeshSpec:
    """Two mesh files of one connectivity (pose1 absent: one pose, for encoding)."""
    first = files["pose0"]
    mesh0 = _mesh_file(first, params.get("file_type"), limits)
    check_count(first.field, "vertices", len(mesh0.vertices), limits.max_vertices, "max_vertices")
    pose1 = None
    if "pose1" in files:
        second = files["pose1"]
        mesh1 = _mesh_file(second, params.get("file_type"), limits)
        _same_mesh(first, mesh0, second, mesh1)
        pose1 = mesh1.vertices
    split = mesh0.triangulation()
    return MeshSpec(mesh0.faces, mesh0.vertices, pose1, name=output_name(first.filename, "mesh-morph"),
                    source=first.field, corner_uvs=mesh0.corner_uvs,
                    diagnostics={} if split is None else {"triangulated": split})


def read_targets_file(files: Mapping[str, Upload], params: Mapping[str, Any], limits: Limits) -> MeshSpec:
    """A glTF/GLB mesh and one of its morph targets (`target` None: the mesh alone, one pose)."""
    model = files["model"]
    _suffix(model, params.get("file_type"), GLTF_SUFFIXES)
    name = output_name(model.filename, "mesh-morph")
    if params.get("target") is None:
        v0, f0 = _read(model, lambda: read_mesh(model.data, filename=model.filename, file_type=params.get("file_type"),
                                                base_dir=model.origin, max_vertices=limits.max_vertices))
        check_count(model.field, "vertices", len(v0), limits.max_vertices, "max_vertices")
        return MeshSpec(f0, v0, None, name=name, source=model.field)
    mesh = _mesh_choice(params)
    faces, pose0, pose1, _ = _read(model, lambda: read_morph_targets(model.data, filename=model.filename,
                                                                      target=params["target"], mesh=mesh,
                                                                      base_dir=model.origin,
                                                                      max_vertices=limits.max_vertices))
    check_count(model.field, "vertices", len(pose0), limits.max_vertices, "max_vertices")
    document = _read(model, lambda: read_source(model.data, filename=model.filename,
                                                mesh=FIRST_MORPHED if mesh is None else mesh, base_dir=model.origin))
    return MeshSpec(faces, pose0, pose1, name=name, source=model.field, document=document)


def _mesh_choice(params: Mapping[str, Any]) -> str | None:
    mesh = params.get("mesh")
    return None if mesh is None or str(mesh).strip().lower() == "auto" else str(mesh)


def read_bvh_file(files: Mapping[str, Upload], params: Mapping[str, Any], limits: Limits) -> SkeletonSpec:
    """A BVH clip posed at `frame0` and `frame1` (None: one pose, for encoding)."""
    upload = files["bvh"]
    _suffix(upload, None, ("bvh",))
    clip = _read(upload, lambda: read_bvh(upload.data, filename=upload.filename, max_joints=limits.max_joints))
    check_count(upload.field, "joints", len(clip.names), limits.max_joints, "max_joints")
    frames = [params["frame0"]] + ([params["frame1"]] if params.get("frame1") is not None else [])
    positions, rotations = _read(upload, lambda: bvh_poses(clip, frames))
    return replace(_skeleton(clip.parents, clip.names, positions, rotations, upload), diagnostics=dict(clip.diagnostics),
                   bvh=clip)


def read_skin_file(files: Mapping[str, Upload], params: Mapping[str, Any], limits: Limits) -> SkeletonSpec:
    """The joints of a glTF/GLB skin at the animation times `time0` and `time1` (None: one pose)."""
    model = files["model"]
    _suffix(model, params.get("file_type"), GLTF_SUFFIXES)
    t0, t1 = params["time0"], params.get("time1")
    poses = _read(model, lambda: read_skin_poses(model.data, filename=model.filename,
                                                 times=(t0, t0 if t1 is None else t1),
                                                 animation=params["animation"], base_dir=model.origin,
                                                 max_joints=limits.max_joints))
    check_count(model.field, "joints", len(poses.names), limits.max_joints, "max_joints")
    keep = 1 if t1 is None else 2
    spec = _skeleton(poses.parents, poses.names, poses.positions[:keep], poses.rotations[:keep], model)
    if t1 is None:
        return spec
    document = _read(model, lambda: read_source(model.data, filename=model.filename, skin=0, base_dir=model.origin))
    return replace(spec, document=document)


def _skeleton(parents, names, positions: np.ndarray, rotations: np.ndarray, upload: Upload) -> SkeletonSpec:
    two = positions.shape[0] > 1
    return SkeletonSpec(np.asarray(parents, dtype=np.int64), list(names), positions[0],
                        positions[1] if two else None, rotations[0], rotations[1] if two else None,
                        name=output_name(upload.filename, "skeleton-morph"), source=upload.field)


FILE_TYPE = Parameter("file_type", str, None, "format of the files when their names do not tell it",
                      flag="mesh format of both files when the names do not tell", choices=MESH_FORMATS)
_TARGET = "one glTF/GLB with morph targets: target name or 0-based index (pose 1 = base + target"
_MESH = "the mesh: a name or a 0-based index; auto: the first mesh that has morph targets"
_FRAME1 = "BVH: 0-based frame of pose 1"
FILE_INPUTS: dict[str, Input] = {i.name: i for i in (
    Input("mesh-arrays", "mesh", ("faces", "pose0", "pose1"), ARRAY_SUFFIXES,
          "faces (m, 3) integers and two poses (n, 3) floats as binary arrays: .npy, or raw little-endian "
          ".f32/.f64 poses and .i32/.u32/.i64 faces", read_array_files),
    Input("mesh-files", "mesh", ("pose0", "pose1"), MESH_FORMATS,
          "two files of one mesh in two poses (same vertex count and faces)", read_mesh_files, (FILE_TYPE,)),
    Input("morph-targets", "mesh", ("model",), GLTF_SUFFIXES,
          "one glTF/GLB mesh with morph targets: pose0 the base, pose1 the base plus the target", read_targets_file,
          (Parameter("target", str, "0", "morph target: a name or a 0-based index", required=True,
                     flag=f"{_TARGET}; default 0)", one_pose=f"{_TARGET})"),
           Parameter("mesh", str, "auto", _MESH, flag=f"one glTF/GLB with morph targets: {_MESH} (default auto)"),
           FILE_TYPE)),
    Input("bvh", "skeleton", ("bvh",), ("bvh",), "a BVH clip posed at two frames", read_bvh_file,
          (Parameter("frame0", int, 0, "0-based BVH frame of pose0", flag="BVH: 0-based frame of pose 0 (default 0)",
                     parse=whole_number(0)),
           Parameter("frame1", int, None, "0-based BVH frame of pose1", required=True, flag=f"{_FRAME1} (required)",
                     one_pose=f"{_FRAME1} (omit to encode one pose)", parse=whole_number(0)))),
    Input("skin", "skeleton", ("model",), GLTF_SUFFIXES,
          "one glTF/GLB with a skin and an animation, its joints at two times", read_skin_file,
          (Parameter("time0", float, 0.0, "animation time of pose0, seconds",
                     flag="skinned glTF/GLB: animation time of pose 0, seconds (default 0)", parse=seconds),
           Parameter("time1", float, None, "animation time of pose1, seconds", required=True,
                     flag="skinned glTF/GLB: animation time of pose 1, seconds; giving it (or --time0) reads a glTF "
                     "as a skeleton", parse=seconds),
           Parameter("animation", str, "0", "animation: a name or a 0-based index",
                     flag="skinned glTF/GLB: animation name or 0-based index (default 0)"), FILE_TYPE)),
)}


def choose_input(kind: str, files: Collection[str]) -> Input:
    """The input of `kind` ('mesh' or 'skeleton') whose file fields the given ones are (its
    first field at least), or ChoiceError naming every way. `files`: the fields given (a mapping
    of fields to their uploads will do)."""
    given = set(files)
    matches = [i for i in FILE_INPUTS.values() if i.kind == kind and i.files[0] in given and given <= set(i.files)]
    if len(matches) != 1:
        fields = tuple(dict.fromkeys(f for i in FILE_INPUTS.values() if i.kind == kind for f in i.files))
        ways = "; or ".join(f"{' and '.join(i.files)} ({i.summary})" for i in FILE_INPUTS.values() if i.kind == kind)
        raise ChoiceError(f"upload the files of exactly one input: {ways}", fields=fields)
    return matches[0]


def read_input(kind: str, files: Mapping[str, Upload], params: Mapping[str, Any], limits: Limits, *,
               need_pose1: bool = True, faces: np.ndarray | None = None) -> MeshSpec | SkeletonSpec:
    """The spec of the files: the input chosen by `choose_input`, read by `read_with`. `need_pose1`
    False allows one pose (encoding).

    `faces` given (the faces of a stored topology): the files are the binary array poses of
    ``mesh-arrays`` without its faces part, pose0 (and pose1)."""
    if faces is not None:
        return _read_known_faces(kind, files, faces, limits, need_pose1)
    return read_with(choose_input(kind, files), files, params, limits, need_pose1=need_pose1)


def read_with(chosen: Input, files: Mapping[str, Upload], params: Mapping[str, Any], limits: Limits, *,
              need_pose1: bool = True) -> MeshSpec | SkeletonSpec:
    """The spec of the files read by the input `chosen` (`choose_input`'s): its parameters with
    their defaults, read by its reader; MissingInputError when a file or a required parameter
    is absent. `need_pose1` False allows one pose (encoding): a required parameter absent is
    then None, not its default."""
    values = {p.name: params[p.name] if params.get(p.name) is not None else
              p.default if need_pose1 or not p.required else None for p in chosen.parameters}
    if need_pose1:
        needed = [*chosen.files, *(p.name for p in chosen.parameters if p.required)]
        absent = [name for name in needed if name not in files and values.get(name) is None]
        if absent:
            raise MissingInputError(f"{chosen.summary}: give {' and '.join(needed)}; missing: {', '.join(absent)}",
                                    fields=tuple(absent))
    return chosen.read(files, values, limits)


def _read_known_faces(kind: str, files: Mapping[str, Upload], faces: np.ndarray, limits: Limits,
                      need_pose1: bool) -> MeshSpec:
    arrays = FILE_INPUTS["mesh-arrays"]
    poses = tuple(name for name in arrays.files if name != "faces")
    other = sorted(set(files) - set(poses))
    if kind != arrays.kind or other:
        raise ChoiceError(f"a topology goes with binary array poses ({' and '.join(poses)}: "
                          f"{', '.join('.' + s for s in ARRAY_SUFFIXES)}); mesh files and models carry their own "
                          f"faces (got {', '.join(other) or kind})", fields=("topology", *other))
    absent = [name for name in (poses if need_pose1 else poses[:1]) if name not in files]
    if absent:
        raise MissingInputError(f"with a topology, give the poses as binary arrays: {' and '.join(poses)}; missing: "
                                f"{', '.join(absent)}", fields=tuple(absent))
    return read_array_files(files, {}, limits, faces=faces)
