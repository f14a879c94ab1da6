"""Morph jobs: a spec, a timing and an output format become a checked, built morph that yields
its header, its frames in batches, and its finished document.

The service and the command line both run morphs through here, so the checks (limits, output
size, compute), the defaults and the header are the same for both. Everything before the first
frame happens in `mesh_job` / `skeleton_job`: the counts and the estimated output size are
checked against `Limits` before the core object is built (which then checks the geometry), so
a refused job costs no precomputation. What is left is per-frame work: `MorphJob.batches`.

>>> import numpy as np
>>> spec = MeshSpec(np.array([[0, 1, 2], [0, 2, 3]]), np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.]]),
...                 np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1.]]))
>>> job = mesh_job(spec, Timing(frames=3), "ndjson")
>>> [batch.start for batch in job.batches()], job.header()["method"]
([0, 1, 2], 'polygon')
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from concurrent.futures import Future
from dataclasses import dataclass
from dataclasses import field as dataclass_field
from typing import Any

import numpy as np

from .cache import PrecomputeCache
from .contact import Avoidance, ContactReport
from .errors import (LimitExceededError, MissingInputError, NonFiniteError, OutputTooLargeError, ShapeSpaceError,
                     WorkLimitError)
from .io.registry import OUTPUTS, check_kind, output
from .io.texcoords import split_seams
from .kinematics import continuous_quaternions
from .mesh import MeshMorph
from .methods import method, resolve_options
from .skeleton import SkeletonMorph
from .specs import MAX_COORDINATE, Limits, MeshSpec, SkeletonSpec, Timing, check_count
from .topology import spans

SKELETON_BATCH_POINTS = 20_000


@dataclass(frozen=True, eq=False)
class Batch:
    """Consecutive frames `start` .. `start + len(times) - 1`: positions (b, n, 3) and, for a
    skeleton with orientations, unit quaternions (b, n, 4) xyzw, else None; `reports`: each
    frame's intersections report (`ContactReport.frame`) when the job makes one."""

    start: int
    times: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray | None
    reports: tuple[dict[str, Any], ...] | None = None


@dataclass(eq=False)
class MorphJob:
    """A built morph and what to answer with; decoding is the only work left.

    `morph` is a core `MeshMorph` or `SkeletonMorph`; frames come out in the caller's vertex or
    joint order. `on_decode(count)` is called after every decoded batch (a counter).
    """

    kind: str
    morph: MeshMorph | SkeletonMorph
    times: np.ndarray
    fps: float
    format: str
    name: str
    names: list[str] | None = None
    on_decode: Callable[[int], None] | None = None
    input_diagnostics: dict[str, Any] | None = None
    """what the input reader found (a BVH whose header frame count disagrees with its rows)"""
    timing: Timing = Timing()
    """the clip: timeline, interpolation and animation name (its frames/times are already `times`)"""
    source_document: Any = None
    """the input glTF when the spec had one (`SourceDocument`): document outputs add the morph to it"""
    source_bvh: Any = None
    """the input BVH clip when the skeleton came from one (`BVHClip`): the bvh output keeps its hierarchy"""
    corner_uvs: np.ndarray | None = None
    """(m, 3, 2) texture coordinates of the input mesh's face corners (`MeshSpec.corner_uvs`): TEXCOORD_0 of
    glb/gltf (seam vertices split, `shapespace.io.texcoords`), ``vt`` of obj"""
    checked: dict[float, Future] = dataclass_field(default_factory=dict)
    """the first mesh frame the morph computes (n, 3, caller order), by t, decoded or being decoded: what the
    decoder's `first_frame` answers (`FirstFrame.answer`). The stream answers it, not decodes it again"""
    faces_text: Any = None
    """the mesh's faces as JSON text (an `orjson.Fragment`), when written beside the build: what a JSON header
    writes for its `faces` (`header_written`)"""
    walks: dict[float, Future] = dataclass_field(default_factory=dict)
    """work the decoder began for the stream while the first frame was checked (`MeshMorph.first_frame`), by t:
    handed back to `MeshMorph.frames`"""
    contacts: ContactReport | None = None
    """the intersections report of a mesh morph that asked for one (`MeshSpec.intersections`), filled frame by
    frame as `batches` decodes them"""
    avoidance: Avoidance | None = None
    """the blend of a mesh morph that asked to avoid self-intersections (`MeshSpec.avoid_intersections`), applied
    to every frame between the ends before it is reported or answered"""

    @property
    def interpolation(self) -> str:
        """STEP or LINEAR between frames of document outputs (the timing's, else STEP for meshes)."""
        if self.timing.interpolation is not None:
            return self.timing.interpolation
        return "STEP" if self.kind == "mesh" else "LINEAR"

    @property
    def animation(self) -> str:
        """The name of the animation (clip)."""
        return self.timing.name

    def key_times(self) -> tuple[np.ndarray, float]:
        """Seconds of each frame on the clip and the clip's length, frames / fps (`Timing.key_times`)."""
        return self.timing.key_times(self.times)

    @property
    def count(self) -> int:
        """Points per frame: vertices or joints."""
        return int(self.morph.pose0.shape[0])

    @property
    def orientations(self) -> bool:
        """True for a skeleton morph with joint orientations (built with both rotations)."""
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
        seconds, duration = self.key_times()
        head.update({"name": self.animation, "timeline": self.timing.timeline, "interpolation": self.interpolation,
                     "key_times": seconds.tolist(), "duration": duration})
        if self.kind == "mesh":
            head["method"] = self.morph.method
            head["faces"] = self.morph.faces
            head["cache"] = self.morph.cache_status or "off"
            entry = output(self.format)
            if self.corner_uvs is not None and entry.header is not None:
                head.update(entry.header(self.corner_uvs))
        else:
            head["method"] = None
            head["names"] = self.names
            head["parents"] = self.morph.topology.parents
            head["orientations"] = self.orientations
        head["diagnostics"] = {**self.morph.diagnostics, **(self.input_diagnostics or {})}
        return head

    def header_written(self) -> dict[str, Any]:
        """The header's values already written as JSON text, by key, for `Encoder.header`."""
        return {} if self.faces_text is None else {"faces": self.faces_text}

    def decode(self, times: np.ndarray, previous: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray | None]:
        """Positions (T, n, 3) at `times` and, when the morph has them, orientations (T, n, 4)
        sign-continuous with `previous` (n, 4), the orientations of the frame before. CPU work:
        a worker thread's, never an event loop's. Non-finite results are an error, never output.
        """
        times = np.asarray(times, dtype=np.float64)
        frames = self._checked(self.morph(times))
        if not self.orientations:
            return frames, None
        rotations = self.morph.orientations(times)
        if not np.isfinite(rotations).all():
            raise RuntimeError("the decoded frame has non-finite joint orientations")
        return frames, continuous_quaternions(rotations, previous)

    def _checked(self, frames: np.ndarray) -> np.ndarray:
        """Decoded positions (T, n, 3), counted; non-finite ones are an error."""
        frames = np.ascontiguousarray(frames)
        if self.on_decode is not None:
            self.on_decode(int(frames.shape[0]))
        if not np.isfinite(frames).all():
            raise RuntimeError("the decoded frame has non-finite coordinates")
        return frames

    def batches(self) -> Iterator[Batch]:
        """Every frame, a step (`batch` frames) at a time, orientations continuous across steps.

        Each `next` decodes one step, so a caller can run each step on a worker thread and stop
        between steps (a client gone)."""
        if self.kind == "mesh":  # one frame a step; the frame the check decoded is reused
            decoded = self.morph.frames(np.asarray([t for t in self.times.tolist() if t not in self.checked]),
                                        self.walks)
            for k, t in enumerate(self.times.tolist()):
                early = self.checked.get(t)
                frame = self._checked((next(decoded) if early is None else early.result())[None])
                if self.avoidance is not None and not self.morph.is_end(t):
                    frame = self.avoidance(k, t, frame[0])[None]
                report = None if self.contacts is None else (
                    self.contacts.frame(k, frame[0], end=int(t) if self.morph.is_end(t) else None),)
                yield Batch(k, self.times[k:k + 1], frame, None, report)
            return
        previous = None
        for start in range(0, self.times.size, self.batch):
            times = self.times[start:start + self.batch]
            positions, rotations = self.decode(times, previous)
            if rotations is not None:
                previous = rotations[-1]
            yield Batch(start, times, positions, rotations)

    def document(self, frames: np.ndarray, rotations: np.ndarray | None = None) -> bytes:
        """The whole animation in the job's document format, from every frame (k, n, 3) and,
        for a skeleton with orientations, (k, n, 4) world joint orientations."""
        return output(self.format).write(self, frames, rotations)

    def render(self) -> bytes:
        """The document decoded and written in one call (for scripts and the command line)."""
        collected = Collected(self)
        for batch in self.batches():
            collected.add(batch)
        return collected.document()


class Collected:
    """Every frame of a job, filled in batch by batch, then written as the job's document: the one
    "drain, then write" of the service's documents and of `MorphJob.render`."""

    def __init__(self, job: MorphJob):
        self.job = job
        self.frames = np.empty((job.times.size, job.count, 3))
        self.rotations = np.empty((job.times.size, job.count, 4)) if job.orientations else None

    def add(self, batch: Batch) -> None:
        """Keep one batch's positions (and orientations) in their frames' rows."""
        rows = slice(batch.start, batch.start + batch.times.size)
        self.frames[rows] = batch.positions
        if self.rotations is not None:
            self.rotations[rows] = batch.rotations

    def document(self) -> bytes:
        """The document of every frame added (`MorphJob.document`)."""
        return self.job.document(self.frames, self.rotations)


def stream_bytes(encoder: Any, batch: Batch) -> bytes:
    """One batch's frames as a stream encoder's bytes (`shapespace.io.streams.Encoder.frame` per frame):
    the one place a batch becomes stream bytes, for the service's streams and the command line's."""
    return b"".join(encoder.frame(batch.start + i, float(t), batch.positions[i],
                                  None if batch.rotations is None else batch.rotations[i],
                                  None if batch.reports is None else batch.reports[i])
                    for i, t in enumerate(batch.times))


def stream_end(encoder: Any, job: MorphJob, frames: int) -> bytes:
    """The closing record of a stream of `frames` frames, with the job's intersections summary
    when it made one (`ContactReport.summary`)."""
    return encoder.end(frames, None if job.contacts is None else job.contacts.summary())


def check_output(fmt: str, kind: str, n: int, k: int, faces: int, limits: Limits, *, orientations: bool,
                 extra: int = 0) -> None:
    """OutputTooLargeError when the format's estimate of k frames of n points (plus `extra` bytes: an input
    document the output carries) is over the limit: `max_document_bytes` for a document (glb, gltf: built
    whole in memory), else `max_output_bytes`."""
    entry = output(fmt)
    size = entry.estimate(kind, n, k, faces, orientations) + (entry.carries(extra) if entry.document else 0)
    if entry.document and size > limits.max_document_bytes:
        raise OutputTooLargeError(f"the {fmt} document would be about {size:,} bytes ({k} frames of {n:,} points), "
                                  f"more than the limit of {limits.max_document_bytes:,} for documents, which are "
                                  "built whole in memory (max_document_bytes); ask for fewer frames or a stream "
                                  "format (f32, ndjson)", field="frames")
    if size > limits.max_output_bytes:
        raise OutputTooLargeError(f"the {fmt} output would be about {size:,} bytes ({k} frames of {n:,} points), "
                                  f"more than the limit of {limits.max_output_bytes:,} (max_output_bytes); "
                                  "ask for fewer frames or a more compact format", field="frames")


def check_work(frames: int, points: int, limits: Limits, *, what: str, weight: float = 1.0,
               options: dict[str, int] | None = None) -> None:
    """WorkLimitError when frames x points x `weight` (the work of a frame per point, in walks of the
    mesh, which its method's `options` set: `Decoder.weight`) is over the compute budget `max_work`."""
    work = int(np.ceil(frames * points * weight))
    if work > limits.max_work:
        named = ", ".join(f"{name} {value}" for name, value in (options or {}).items())
        walks = f" at {weight:.3g} walks a frame ({named})" if weight != 1 else ""
        lower = f" or lower {' or '.join(options)}" if options else ""
        unit = "vertex" if what == "vertices" else what[:-1]
        raise WorkLimitError(f"{frames:,} frames of {points:,} {what}{walks} is {work:,} {unit}-frames of work, more "
                             f"than the budget of {limits.max_work:,} (max_work); ask for fewer frames{lower}",
                             field="frames")


CONTACT_WEIGHT = 25.0
"""The intersections report's check of a frame (`shapespace.contact.SelfIntersections`) in walks of the
mesh (`check_work`'s unit, an lsq frame): measured at 11 to 27 lsq frames on ../shared's hand and horse (bench.contact)."""


def check_contact_work(frames: int, points: int, limits: Limits, *, report: bool, avoid: bool) -> None:
    """WorkLimitError when the self-intersection checks of `frames` frames of `points` vertices are over
    the compute budget `max_work`: the report's (one a frame and one a pose), avoidance's (at most
    `Avoidance.CHECKS` a frame and one a pose), each at `CONTACT_WEIGHT` walks."""
    checks = (frames + 2 if report else 0) + (frames * Avoidance.CHECKS + 2 if avoid else 0)
    work = int(np.ceil(checks * points * CONTACT_WEIGHT))
    if limits.max_work < work:
        field = "avoid_intersections" if avoid else "intersections"
        raise WorkLimitError(f"{field} checks {frames:,} frames of {points:,} vertices for self-intersections (up to "
                             f"{checks:,} checks at about {CONTACT_WEIGHT:g} walks each): {work:,} vertex-frames of "
                             f"work, more than the budget of {limits.max_work:,} (max_work); ask for fewer frames or "
                             f"leave {field} off", field=field)


def check_reports(fmt: str) -> None:
    """ShapeSpaceError when the output format cannot carry the intersections report."""
    if not output(fmt).reports:
        carry = ", ".join(name for name, entry in OUTPUTS.items() if entry.reports)
        raise ShapeSpaceError(f"the {fmt} output cannot carry the intersections report; ask for one of {carry}, "
                              "or leave intersections off", field="intersections")


WALK_MEMORY = 4
"""A mesh morph's walks beyond the first (`first_edges`) each take about 1/5 of the memory of the
morph with one (peak resident growth, measured at 10,000 and 40,000 vertices); counted as 1/4."""


def check_walk_memory(n: int, first_edges: int, limits: Limits) -> None:
    """LimitExceededError when `first_edges` walks of n vertices take the memory of more vertices than
    `max_vertices` (each walk beyond the first counted as 1/`WALK_MEMORY` of the n)."""
    size = int(np.ceil(n * (1 + (first_edges - 1) / WALK_MEMORY)))
    if first_edges > 1 and size > limits.max_vertices:
        raise LimitExceededError(f"first_edges {first_edges} keeps {first_edges} walks of {n:,} vertices, the memory "
                                 f"of about {size:,} vertices (each walk beyond the first about 1/{WALK_MEMORY} of a "
                                 f"morph); the limit is {limits.max_vertices:,} (max_vertices); lower first_edges",
                                 field="first_edges")


def check_coordinates(field: str, *arrays: np.ndarray | None) -> None:
    """NonFiniteError unless every coordinate is finite and within +-MAX_COORDINATE: the same
    rule for JSON bodies, uploaded files and scripts (squared lengths and float32 stay finite)."""
    for array in arrays:
        if array is None or array.size == 0:
            continue
        bad = ~(np.abs(array) <= MAX_COORDINATE)
        if bad.any():
            row = int(np.flatnonzero(bad.reshape(len(array), -1).any(axis=1))[0])
            value = array[row].tolist()
            raise NonFiniteError(f"{field}: point {row} has a coordinate outside +-{MAX_COORDINATE:g} or non-finite "
                                 f"({value}); coordinates must be finite numbers of at most {MAX_COORDINATE:g}",
                                 field=field, index=row)


def check_key_times(fmt: str, timing: Timing, times: np.ndarray) -> None:
    """The clip's key times (and its end, frames / fps) are valid for the timeline; for a document
    they must also be finite and strictly increasing in float32."""
    seconds, duration = timing.key_times(times)
    if not output(fmt).document:
        return
    keys = np.append(seconds, duration)
    with np.errstate(over="ignore"):
        single = keys.astype(np.float32)
    if not np.isfinite(single).all() or not (np.diff(single) > 0).all():
        raise ShapeSpaceError(f"fps {timing.fps:g} gives {fmt} key times (up to {duration:g} s) that do not fit "
                              "float32 as increasing finite numbers; use a larger fps", field="fps")


def _pose1(spec: MeshSpec | SkeletonSpec) -> np.ndarray:
    if spec.pose1 is None:
        raise MissingInputError("a morph needs pose1, the second pose", field="pose1")
    return spec.pose1


def _renamed(build: Callable[[], Any], rename: dict[str, str]) -> Any:
    """Build a core object; a core error on a renamed input names the caller's field."""
    try:
        return build()
    except ShapeSpaceError as exc:
        if exc.field in rename:
            exc.field = rename[exc.field]
            exc.fields = (exc.field,)
        raise


def build_mesh(spec: MeshSpec, *, method: str | None = None, cache: PrecomputeCache | None = None) -> MeshMorph:
    """The core morph of a mesh spec (`method` overrides the spec's; encoding uses 'linear'),
    its pose-independent part looked up in and kept in `cache` when given."""
    options = resolve_options({k: v for k, v in spec.options.items() if v is not None},
                              None if method else spec.method)
    pose1 = spec.pose0 if spec.pose1 is None else spec.pose1
    return MeshMorph(spec.faces, spec.pose0, pose1, method=method or spec.method,
                     align=spec.align and spec.pose1 is not None, weld=spec.weld, cache=cache, **options)


def build_skeleton(spec: SkeletonSpec) -> SkeletonMorph:
    """The core morph of a skeleton spec; with both rotations it also interpolates orientations."""
    if (spec.rotations0 is None) != (spec.rotations1 is None):
        given, missing = ("rotations0", "rotations1") if spec.rotations1 is None else ("rotations1", "rotations0")
        raise MissingInputError(f"{missing} is missing: {given} was given, and joint rotations go with both poses "
                                "(give rotations0 and rotations1, or neither)", field=missing)
    pose1 = spec.pose0 if spec.pose1 is None else spec.pose1
    return _renamed(lambda: SkeletonMorph(spec.parents, spec.pose0, pose1, align=spec.align and spec.pose1 is not None,
                                          rotations0=spec.rotations0, rotations1=spec.rotations1),
                    {"parents": spec.source} if spec.source != "parents" else {})


def mesh_job(spec: MeshSpec, timing: Timing, fmt: str, limits: Limits = Limits(),
             on_decode: Callable[[int], None] | None = None, cache: PrecomputeCache | None = None) -> MorphJob:
    """A checked, built mesh morph that answers in `fmt` (a registered output); `cache`: the
    process's topology cache (`shapespace.cache`), None for none."""
    check_kind(fmt, "mesh")
    n = int(spec.pose0.shape[0])
    check_count(spec.source, "vertices", n, limits.max_vertices, "max_vertices")
    _pose1(spec)
    check_coordinates(spec.source if spec.source != "pose0" else "pose0", spec.pose0)
    check_coordinates("pose1" if spec.source == "pose0" else spec.source, spec.pose1)
    times = timing.resolve(limits)
    timing.check()
    check_key_times(fmt, timing, times)
    check_output(fmt, "mesh", n, times.size, int(spec.faces.shape[0]), limits, orientations=False,
                 extra=_document_bytes(spec, times.size) + (_seam_bytes(spec, times.size) if output(fmt).document
                                                            else 0))
    options = resolve_options({k: v for k, v in spec.options.items() if v is not None}, spec.method)
    decoder = method(spec.method).decoder
    named = {o.name: options[o.name] for o in decoder.options if o.name != "budget"}
    check_work(times.size, n, limits, what="vertices", weight=decoder.weight(options), options=named)
    check_walk_memory(n, options["first_edges"], limits)
    if spec.intersections:
        check_reports(fmt)
    if spec.intersections or spec.avoid_intersections:
        check_contact_work(times.size, n, limits, report=spec.intersections, avoid=spec.avoid_intersections)
    job = MorphJob("mesh", build_mesh(spec, cache=cache), times, timing.fps, fmt, spec.name, None, on_decode,
                   spec.diagnostics or None, timing, spec.document, corner_uvs=spec.corner_uvs)
    if spec.intersections:
        job.contacts = ContactReport(spec.faces, spec.pose0, spec.pose1)
    if spec.avoid_intersections:
        job.avoidance = Avoidance(spec.faces, spec.pose0, spec.pose1, report=job.contacts)
    built = job.morph.decoder  # what only the built decoder knows (the exponential walk's candidates)
    check_work(times.size, n, limits, what="vertices", weight=built.frame_work() / max(n, 1), options=named)
    _check_not_collapsed(job, spec.pose0, spec.pose1)
    return job


def skeleton_job(spec: SkeletonSpec, timing: Timing, fmt: str, limits: Limits = Limits(),
                 on_decode: Callable[[int], None] | None = None) -> MorphJob:
    """A checked, built skeleton morph that answers in `fmt` (a registered output)."""
    check_kind(fmt, "skeleton")
    n = int(spec.parents.shape[0])
    check_count(spec.source, "joints", n, limits.max_joints, "max_joints")
    _pose1(spec)
    check_coordinates(spec.source if spec.source not in ("parents", "joints") else "pose0", spec.pose0)
    check_coordinates(spec.source if spec.source not in ("parents", "joints") else "pose1", spec.pose1)
    times = timing.resolve(limits)
    timing.check()
    check_key_times(fmt, timing, times)
    check_output(fmt, "skeleton", n, times.size, 0, limits, orientations=spec.rotations0 is not None,
                 extra=_document_bytes(spec, times.size))
    check_work(times.size, n, limits, what="joints")
    job = MorphJob("skeleton", build_skeleton(spec), times, timing.fps, fmt, spec.name, spec.names, on_decode,
                   spec.diagnostics or None, timing, spec.document, spec.bvh)
    _check_not_collapsed(job, spec.pose0, spec.pose1)
    return job


def _document_bytes(spec: MeshSpec | SkeletonSpec, k: int) -> int:
    """What an input document adds to a document output: what the writer copies and pads of it
    (`SourceDocument.carried_bytes`), and for a mesh the NORMAL and TANGENT deltas of every frame
    (the POSITION deltas are in the output's own estimate)."""
    document = spec.document
    if document is None:
        return 0
    return document.carried_bytes(k) + (k * 24 * int(spec.pose0.shape[0]) if isinstance(spec, MeshSpec) else 0)


def _seam_bytes(spec: MeshSpec, k: int) -> int:
    """What the vertices a document output adds at UV seams cost (`shapespace.io.texcoords.split_seams`):
    a position, normal and UV, and per frame a POSITION and a NORMAL delta, each."""
    if spec.corner_uvs is None or spec.document is not None:
        return 0
    added = split_seams(spec.faces, spec.corner_uvs, int(spec.pose0.shape[0])).added
    return added * (32 + 24 * k)


def _extent(points: np.ndarray) -> float:
    return float(spans(points).max()) if len(points) > 1 else 0.0


def _refuse_unsound(frames: np.ndarray, poses: tuple[np.ndarray, ...], names: tuple[str, ...]) -> None:
    """NonFiniteError for decoded frames (T, n, 3) that are not finite, or that collapse to a point
    while the input pose each stands for (`poses`, named `names`, one per frame) has an extent."""
    if not np.isfinite(frames).all():
        raise NonFiniteError("the morph of these poses has non-finite coordinates (the coordinates are too large "
                             "or too small for the computation); rescale the input", field="pose0")
    for frame, pose, name in zip(frames, poses, names):
        given = _extent(pose)
        if given > 0 and _extent(frame) <= given * 1e-6:
            raise NonFiniteError(f"the morph collapses {name} (which spans {given:g}) to a point: the coordinates "
                                 "are too large or too small for the computation; rescale the input", field=name)


def _check_not_collapsed(job: MorphJob, pose0: np.ndarray, pose1: np.ndarray | None) -> None:
    """Decode a frame once before anything is answered: a morph whose frame is not finite, or
    collapses to a point while its input poses have an extent, is refused (422) rather than
    streamed as a 200 of wrong frames.

    A skeleton morph is checked on both end frames. A mesh morph answers its ends with the poses
    themselves (`MeshMorph.input_at`), so it is checked on the first frame it computes (the
    first time of the answer that is not 0 or 1; none: nothing to check), as its decoder gives
    it (`MeshMorph.first_frame`: for 'lsq' the frame of its walk before the solve, which runs
    meanwhile; refused, the solve's result is dropped); the stream answers that frame. A frame
    between the poses collapses when it spans less than 1e-6 of the smaller pose; a decoder whose
    frames may collapse for sound poses ('linear': half way between a shape and its point
    reflection) is not held to that."""
    if len(pose0) < 2:
        return
    if job.kind == "mesh":
        _check_first_computed(job, pose0, pose1)
        return
    ends = np.asarray([job.times[0], job.times[-1]], dtype=np.float64)
    with np.errstate(all="ignore"):
        frames = np.asarray(job.morph(ends))
    _refuse_unsound(frames, (pose0, pose0 if pose1 is None else pose1), ("pose0", "pose1"))


def _check_first_computed(job: MorphJob, pose0: np.ndarray, pose1: np.ndarray) -> None:
    """`_check_not_collapsed` for a mesh morph: the decoder gives the frame to check and what the
    stream answers for it (`MeshMorph.first_frame`), and is told how the check ended."""
    morph = job.morph
    computed = [t for t in job.times.tolist() if not morph.is_end(t)]
    if not computed:
        return
    t = computed[0]
    first = morph.first_frame(t, next((u for u in computed[1:] if u != t), None), job.walks)
    try:
        if morph.decoder.collapses:
            _refuse_unsound(first.check[None], (), ())
        else:
            smaller = pose0 if _extent(pose0) <= _extent(pose1) else pose1
            _refuse_unsound(first.check[None], (smaller,), ("pose0" if smaller is pose0 else "pose1",))
    except BaseException:
        first.settle(False)
        raise
    first.settle(True)
    job.checked[t] = first.answer


def _alignment(alignment) -> dict[str, Any]:
    return {"rotation": alignment.rotation.as_quat(), "center0": alignment.center0, "center1": alignment.center1}


def skeleton_encoding(spec: SkeletonSpec, limits: Limits = Limits()) -> dict[str, Any]:
    """The shape-space point of pose0 (and of the aligned pose1) of a skeleton, as plain data."""
    check_count(spec.source, "joints", int(spec.parents.shape[0]), limits.max_joints, "max_joints")
    morph = build_skeleton(SkeletonSpec(spec.parents, spec.names, spec.pose0, spec.pose1, align=spec.align,
                                        source=spec.source))
    topo = morph.topology

    def point(p) -> dict[str, Any]:
        return {"root": p.root, "lengths": p.lengths, "directions": p.directions, "spherical": p.spherical}

    return {
        "kind": "skeleton",
        "root": topo.root,
        "bones": topo.bones,
        "bone_parents": topo.parents[topo.bones],
        "names": spec.names,
        "point0": point(morph.point0),
        "point1": None if spec.pose1 is None else point(morph.point1),
        "alignment": None if spec.pose1 is None else _alignment(morph.alignment),
        "diagnostics": morph.diagnostics,
    }


def mesh_encoding(spec: MeshSpec, limits: Limits = Limits()) -> dict[str, Any]:
    """The shape-space point of pose0 (and of the aligned pose1) of a mesh, in caller indices.

    Built as a 'linear' morph: encoding does not depend on the method, and 'linear' skips the
    method's own precomputation (the least-squares factorisation of 'lsq').
    """
    check_count(spec.source, "vertices", int(spec.pose0.shape[0]), limits.max_vertices, "max_vertices")
    morph = build_mesh(spec, method="linear")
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

    return {
        "kind": "mesh",
        "edges": keep[space.edges],
        "first_edges": np.stack([keep[space.root_u], keep[space.root_w]], axis=1),
        "point0": point(morph.point0),
        "point1": None if spec.pose1 is None else point(morph.point1),
        "alignment": None if spec.pose1 is None else _alignment(morph.alignment),
        "diagnostics": {k: v for k, v in morph.diagnostics.items() if k != "method"},
    }

