"""Typed descriptions of a morph: what to morph (a spec), when (a timing), within what (limits).

A spec is plain data, arrays plus options, made by whoever read the input: the HTTP layer from
a JSON body, `shapespace.io.inputs` from files, a script from its own arrays. `shapespace.jobs`
turns a spec into a running morph. Specs check nothing themselves: the job checks the limits,
the core checks the geometry.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from .errors import ChoiceError, LimitExceededError
from .mesh import WELD_DEFAULT
from .methods import DEFAULT_METHOD

MIB, GIB = 1 << 20, 1 << 30
TIMELINES = ("uniform", "times")
INTERPOLATIONS = ("STEP", "LINEAR")
DEFAULT_ANIMATION = "shapespace-morph"


@dataclass(frozen=True)
class Limits:
    """What one job may ask for; over a limit is a `LimitExceededError` naming the setting."""

    max_vertices: int = 250_000
    max_joints: int = 10_000
    max_frames: int = 2_000
    max_output_bytes: int = 2 * GIB
    max_work: int = 200_000_000
    """frames x points (vertices or joints): the compute budget of one morph"""
    max_document_bytes: int = 128 * MIB
    """estimated size of a glb/gltf document, which is built whole in memory (writing one takes up to about 3x
    its size for a mesh, 7x for a skeleton: docs/operations.md)"""

    @classmethod
    def local(cls, environ: Mapping[str, str]) -> Limits:
        """The limits of a run on the user's own machine (the command line): none (`UNLIMITED`)
        but those set in `environ` as the service's settings are, ``SHAPESPACE_MAX_VERTICES=400000``.

        >>> Limits.local({"SHAPESPACE_MAX_FRAMES": "50"}).max_frames, Limits.local({}).max_vertices == UNLIMITED
        (50, True)
        """
        values = {}
        for name in (f.name for f in fields(cls)):
            variable = setting_variable(name)
            text = environ.get(variable)
            if text is None:
                continue
            try:
                values[name] = int(text)
            except ValueError:
                values[name] = 0
            if values[name] < 1:
                raise ChoiceError(f"{variable}={text!r} is not a positive integer", field=variable)
        return cls(**{f.name: UNLIMITED for f in fields(cls)} | values)


UNLIMITED = 2**53
"""A limit no run reaches (exact as a float, and 8 times it still an int64): local runs' default."""


def setting_variable(name: str) -> str:
    """The environment variable of a limit (or any service setting): SHAPESPACE_ and its name in capitals."""
    return "SHAPESPACE_" + name.upper()


MAX_COORDINATE = 1e15
"""Largest coordinate magnitude of any input (JSON or file): squared lengths and float32 output
stay finite."""


@dataclass(frozen=True)
class Timing:
    """The frames wanted: `frames` evenly spaced times in [0, 1], or explicit `times`; `fps` is
    the playback rate of document outputs (frame i at i / fps seconds)."""

    frames: int | None = None
    times: tuple[float, ...] | None = None
    fps: float = 30.0
    timeline: str = "uniform"
    """where frame i sits on the clip: "uniform", at i / fps; "times", at times[i] * (k - 1) / fps (the morph
    time scaled so t = 1 is the last frame's uniform place). Either way the clip lasts k / fps: the last frame is
    held for 1 / fps, so a looping player shows every frame, pose 1 included."""
    interpolation: str | None = None
    """"STEP" or "LINEAR" between frames in document outputs; None: STEP for meshes, LINEAR for skeletons"""
    name: str = DEFAULT_ANIMATION
    """the name of the animation (clip) in document outputs and in the header of every output"""

    def check(self) -> None:
        """ChoiceError for a timeline or interpolation that is not one of the known ones."""
        if self.timeline not in TIMELINES:
            raise ChoiceError(f"timeline {self.timeline!r} is not one of {', '.join(TIMELINES)}", field="timeline")
        if self.interpolation is not None and self.interpolation not in INTERPOLATIONS:
            raise ChoiceError(f"interpolation {self.interpolation!r} is not one of {', '.join(INTERPOLATIONS)}",
                              field="interpolation")
        if not isinstance(self.name, str) or not self.name or len(self.name) > 256:
            raise ChoiceError("name must be 1 to 256 characters", field="name")

    def key_times(self, times: np.ndarray) -> tuple[np.ndarray, float]:
        """Seconds of each frame on the clip (k,) and the clip's length k / fps (see `timeline`).

        >>> Timing(frames=3, fps=10).key_times(np.linspace(0, 1, 3))
        (array([0. , 0.1, 0.2]), 0.3)
        >>> Timing(times=(0, 0.25, 1), fps=10, timeline="times").key_times(np.array([0, 0.25, 1]))
        (array([0.  , 0.05, 0.2 ]), 0.3)
        """
        k = int(times.size)
        if self.timeline == "times":
            if k > 1 and not (np.diff(times) > 0).all():
                raise ChoiceError("timeline 'times' places the frames at their times, so times must be strictly "
                                  "increasing; use timeline 'uniform' for repeated or unordered times",
                                  fields=("times", "timeline"))
            seconds = np.asarray(times, dtype=np.float64) * (max(k - 1, 0) / self.fps)
        else:
            seconds = np.arange(k, dtype=np.float64) / self.fps
        return seconds, k / self.fps

    def resolve(self, limits: Limits) -> np.ndarray:
        """Frame times (k,): i / (k - 1) for `frames`, else `times`; exactly one must be given."""
        if (self.frames is None) == (self.times is None):
            both = "both were given" if self.frames is not None else "neither was given"
            raise ChoiceError(f"give exactly one of frames (an integer >= 2) and times (numbers in [0, 1]); {both}",
                              fields=("frames", "times"))
        name = "frames" if self.frames is not None else "times"
        k = self.frames if self.frames is not None else len(self.times)
        if k > limits.max_frames:
            raise LimitExceededError(f"{name}: {k} frames asked for, the limit is {limits.max_frames} (max_frames)",
                                     field=name)
        if self.frames is not None:
            return np.linspace(0.0, 1.0, self.frames)
        return np.asarray(self.times, dtype=np.float64)


@dataclass(frozen=True, eq=False)
class MeshSpec:
    """A triangle mesh in two poses and how to morph it.

    faces (m, 3) int vertex indices; pose0, pose1 (n, 3) float64 positions (pose1 None: one
    pose, for encoding only); `method` and `options` name a registered method and its options
    (`shapespace.methods`); `name` names the output; `source` is the input field that holds the
    vertices, for error messages.
    """

    faces: np.ndarray
    pose0: np.ndarray
    pose1: np.ndarray | None
    method: str = DEFAULT_METHOD
    align: bool = True
    weld: bool | float = WELD_DEFAULT
    options: dict[str, Any] = field(default_factory=dict)
    intersections: bool = False
    """report every frame's self-intersecting face pairs and those neither pose has (`shapespace.contact`)"""
    avoid_intersections: bool = False
    """blend each frame toward linear interpolation where it passes through itself and linear interpolation does
    not (`shapespace.contact.Avoidance`)"""
    name: str = "mesh-morph"
    source: str = "pose0"
    diagnostics: dict[str, Any] = field(default_factory=dict)
    document: Any = None
    """the input glTF (`shapespace.io.gltf.SourceDocument`) when the mesh came from one: the glb/gltf output is
    then that document with the morph added"""
    corner_uvs: np.ndarray | None = None
    """(m, 3, 2) float64 texture coordinates of every face corner when the mesh file has them (OBJ ``vt``, PLY
    ``s``/``t``; `shapespace.io.texcoords`), else None: TEXCOORD_0 of the glb/gltf output (seam vertices split)
    and the ``vt`` of the obj output"""


@dataclass(frozen=True, eq=False)
class SkeletonSpec:
    """A joint tree in two poses and how to morph it.

    parents (n,) int, -1 at the root; names n joint names; pose0, pose1 (n, 3) float64 world
    joint positions (pose1 None: one pose, for encoding only); rotations0, rotations1 (n, 4)
    world joint orientations, quaternions xyzw, both or neither; `source` is the input field
    that holds the hierarchy, for error messages.
    """

    parents: np.ndarray
    names: list[str]
    pose0: np.ndarray
    pose1: np.ndarray | None
    rotations0: np.ndarray | None = None
    rotations1: np.ndarray | None = None
    align: bool = True
    name: str = "skeleton-morph"
    source: str = "parents"
    diagnostics: dict[str, Any] = field(default_factory=dict)
    """what the reader of the input found (reported in the header's diagnostics)"""
    document: Any = None
    """the input glTF (`shapespace.io.gltf.SourceDocument`) when the skin came from one: the glb/gltf output is
    then that document with the morph added on its joint nodes"""
    bvh: Any = None
    """the parsed input clip (`shapespace.io.bvh.BVHClip`) when the skeleton came from a BVH: the bvh output then
    has its hierarchy, channel order and offsets"""


def check_count(field: str, what: str, n: int, limit: int, setting: str) -> None:
    """LimitExceededError when `n` `what` (vertices, joints) of `field` exceed `limit`."""
    if n > limit:
        raise LimitExceededError(f"{field} has {n:,} {what}, the limit is {limit:,} ({setting})", field=field)
