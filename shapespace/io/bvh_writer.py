"""The BVH output: a skeleton morph as a Biovision BVH clip, one motion row per frame.

When the morph came from a BVH (`job.source_bvh`, the parsed `BVHClip`), the written file has
the input's hierarchy: its joint names, End Sites, OFFSETs and each joint's channels in their
order. Otherwise (a JSON skeleton, a glTF skin) the hierarchy is built from the morph's first
frame: every joint has ``Zrotation Yrotation Xrotation`` channels, the root also ``Xposition
Yposition Zposition`` first, and the OFFSETs are the bones of the first frame (in the parent
joint's frame when the morph has orientations). A JSON joint whose bone a rigid BVH cannot carry
gets position channels too, so the file still poses every joint where the morph has it: a bone
whose length changes between the poses, and a bone that does not move rigidly with its joint's
first non-zero bone (and the siblings that do) over the frames. The morph turns the bones that
leave one joint and keep their angles between the poses as one rigid part (`shapespace.rigid_parts`),
so a pelvis or a hand is carried by its joint's rotation alone; a sibling that bends against the
others needs its own position.

Rotations: each joint's world rotation is the morph's orientation (identity, or the parent's,
without orientations) turned by the least rotation that carries the OFFSETs of its children onto
the morph's bones (one bone exactly; several by a least-squares fit, exact when the morph keeps
them rigid, as two frames of one BVH clip do at joints whose siblings are zero offsets). The
local rotation ``inv(parent world) * world`` (`shapespace.kinematics.world_to_local`) is written
as Euler angles in degrees in the joint's channel order (intrinsic: ``Zrotation Yrotation
Xrotation`` is ``Rz Ry Rx``, as `shapespace.io.bvh` reads), each angle unwrapped over the
frames; position channels hold the joint's local translation. ``Frame Time`` is 1 / fps. Numbers
are written as the shortest text that reads back as the same float64.
"""

from __future__ import annotations

import unicodedata
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from ..kinematics import world_to_local
from ..sphere import least_rotations, normalize
from .bvh import MAX_JOINT_NAME
from .entries import Output
from .streams import HEADER_OVERHEAD, TEXT_COORDINATE

_POSITIONS = ("Xposition", "Yposition", "Zposition")
_ROTATIONS = ("Zrotation", "Yrotation", "Xrotation")
RIGID = 1e-9
"""largest distance (on unit directions) at which a joint's bones count as moved by one rotation: the
morph keeps a rigid part to rounding (1e-14), a bend the BVH could not carry is far larger"""
KINDS = ("skeleton",)
"""the morph kinds the BVH output is for"""


@dataclass(frozen=True, eq=False)
class Hierarchy:
    """What a BVH file declares: joints in the file's (depth-first) order, `parents` (-1 roots) as indices into
    that order, OFFSETs (n, 3), channels per joint (empty: an End Site when the joint has no children), and
    `source` (n,) the index of each joint among the morph's joints."""

    names: list[str]
    parents: np.ndarray
    offsets: np.ndarray
    channels: tuple[tuple[str, ...], ...]
    source: np.ndarray


def _clip_hierarchy(clip) -> Hierarchy:
    n = len(clip.names)
    return Hierarchy(list(clip.names), np.asarray(clip.parents, dtype=np.int64), np.asarray(clip.offsets, float),
                     tuple(tuple(c) for c in clip.channels), np.arange(n))


def _safe_names(names: list[str] | None, n: int) -> list[str]:
    """Joint names the BVH reader (`shapespace.io.bvh`) takes back: no whitespace, braces, control
    characters (a NUL makes the file binary data) or lone surrogates (not UTF-8), never empty, at most
    `MAX_JOINT_NAME` characters, unique."""
    out, seen = [], set()
    for j in range(n):
        raw = names[j] if names is not None and j < len(names) and names[j] else f"joint_{j}"
        name = "".join("_" if c.isspace() or c in "{}" or unicodedata.category(c) in ("Cc", "Cs") else c
                       for c in str(raw))[:MAX_JOINT_NAME]
        base, i = name, 1
        while name in seen:
            suffix = f"_{i}"
            name, i = base[:MAX_JOINT_NAME - len(suffix)] + suffix, i + 1
        seen.add(name)
        out.append(name)
    return out


def _built_hierarchy(parents: np.ndarray, names: list[str] | None, frames: np.ndarray,
                     rotations: np.ndarray | None) -> Hierarchy:
    """A hierarchy for a skeleton without one (see the module docstring): OFFSETs from the first frame."""
    n = parents.shape[0]
    children = [[] for _ in range(n)]
    for j, p in enumerate(parents.tolist()):
        if p >= 0:
            children[p].append(j)
    order: list[int] = []
    stack = [j for j in range(n) if parents[j] < 0][::-1]
    while stack:
        j = stack.pop()
        order.append(j)
        stack.extend(reversed(children[j]))
    first = frames[:1]
    if rotations is not None:
        local, _ = world_to_local(parents, first, rotations[:1])
        offsets = local[0]
    else:
        offsets = first[0] - np.where(parents[:, None] >= 0, first[0][np.maximum(parents, 0)], 0.0)
    lengths = np.linalg.norm(frames - np.where(parents[None, :, None] >= 0, frames[:, np.maximum(parents, 0)], 0.0),
                             axis=2)
    scale = max(float(np.ptp(frames.reshape(-1, 3), axis=0).max()), 1e-300)
    stretched = np.abs(lengths - np.linalg.norm(offsets, axis=1)).max(axis=0) > 1e-12 * scale
    moving = stretched.copy()  # carried by position channels, not by the parent's rotation
    for j in range(n):
        nonzero = [c for c in children[j] if np.linalg.norm(offsets[c]) > 1e-12 * scale and not stretched[c]]
        carried = nonzero[:1]
        for c in nonzero[1:]:
            if _rigid(frames[:, carried + [c]] - frames[:, [j]], offsets[carried + [c]]):
                carried.append(c)
            else:
                moving[c] = True
    safe = _safe_names(names, n)
    index = {j: i for i, j in enumerate(order)}
    channels = []
    for j in order:
        if parents[j] < 0 or moving[j]:
            channels.append(_POSITIONS + _ROTATIONS)
        elif not children[j] and safe[j] == f"{safe[parents[j]]}_end":
            channels.append(())  # an End Site, as the BVH reader names them
        else:
            channels.append(_ROTATIONS)
    return Hierarchy([safe[j] for j in order], np.array([index[parents[j]] if parents[j] >= 0 else -1 for j in order],
                                                        dtype=np.int64),
                     offsets[order], tuple(channels), np.asarray(order, dtype=np.int64))


def _rigid(bones: np.ndarray, offsets: np.ndarray) -> bool:
    """True when one rotation per frame carries the directions of `offsets` (d, 3) onto those of
    `bones` (k, d, 3) within `RIGID` (Kabsch per frame, stacked)."""
    a = offsets / np.linalg.norm(offsets, axis=1, keepdims=True)
    b = bones / np.linalg.norm(bones, axis=2, keepdims=True)
    u, _, vt = np.linalg.svd(np.einsum("kdi,dj->kij", b, a))
    flip = np.linalg.det(u @ vt) < 0.0
    u[flip, :, 2] *= -1.0
    carried = np.einsum("kij,dj->kdi", u @ vt, a)
    return bool(np.linalg.norm(carried - b, axis=2).max() <= RIGID)


def _swing(a: np.ndarray, b: np.ndarray) -> Rotation:
    """The least rotations (k,) carrying directions a (k, 3) onto b (k, 3) (`shapespace.sphere.least_rotations`);
    identity where either is zero; where they are opposite, about `_perpendicular` by their angle."""
    na, nb = np.linalg.norm(a, axis=1), np.linalg.norm(b, axis=1)
    ok = (na > 0) & (nb > 0)  # a zero row is replaced by the same unit vector in both: no rotation
    ua = np.where(ok[:, None], a / np.where(ok, na, 1.0)[:, None], [1.0, 0.0, 0.0])
    ub = np.where(ok[:, None], b / np.where(ok, nb, 1.0)[:, None], [1.0, 0.0, 0.0])
    return Rotation.from_rotvec(least_rotations(ua, ub, about=_perpendicular, half_turn=False))


def _perpendicular(a: np.ndarray) -> np.ndarray:
    """Unit vectors (m, 3) perpendicular to unit a (m, 3): a x X, or a x Y where a is within 26 degrees of
    the X axis; the BVH output's axis for a bone turned half round (its rotations were written so)."""
    other = np.where(np.abs(a[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    return normalize(np.cross(a, other))[0]


def world_rotations(h: Hierarchy, frames: np.ndarray, rotations: np.ndarray | None) -> list[Rotation]:
    """Per joint of `h` (file order), the world rotations (k,) that carry its children's OFFSETs onto the
    morph's bones, starting from the morph's orientations (see the module docstring)."""
    k, n = frames.shape[0], len(h.names)
    pos = frames[:, h.source]
    children = [[] for _ in range(n)]
    for j, p in enumerate(h.parents.tolist()):
        if p >= 0:
            children[p].append(j)
    world: list[Rotation] = []
    for j in range(n):
        p = int(h.parents[j])
        if rotations is not None:
            start = Rotation.from_quat(rotations[:, h.source[j]])
        else:
            start = world[p] if p >= 0 else Rotation.identity(k)
        driving = [c for c in children[j] if np.linalg.norm(h.offsets[c]) > 0
                   and not any(ch in _POSITIONS for ch in h.channels[c])]
        if not driving:
            world.append(start)
            continue
        bones = np.stack([pos[:, c] - pos[:, j] for c in driving], axis=1)  # (k, d, 3)
        offsets = h.offsets[driving]
        if len(driving) == 1 or np.linalg.matrix_rank(offsets, tol=1e-9 * np.abs(offsets).max()) < 2:
            longest = int(np.argmax(np.linalg.norm(offsets, axis=1)))
            world.append(_swing(start.apply(np.repeat(offsets[longest][None], k, axis=0)), bones[:, longest]) * start)
            continue
        fitted = []
        weights = np.linalg.norm(offsets, axis=1)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for f in range(k):
                fitted.append(Rotation.align_vectors(bones[f], offsets, weights=weights)[0].as_quat())
        world.append(Rotation.from_quat(np.asarray(fitted)))
    return world


def motion(h: Hierarchy, frames: np.ndarray, rotations: np.ndarray | None) -> np.ndarray:
    """The motion table (k, channels) of the frames in `h`'s channels."""
    k = frames.shape[0]
    pos = frames[:, h.source]
    world = world_rotations(h, frames, rotations)
    columns = []
    for j, listed in enumerate(h.channels):
        if not listed:
            continue
        p = int(h.parents[j])
        if p >= 0:
            local = world[p].inv() * world[j]
            translation = world[p].inv().apply(pos[:, j] - pos[:, p])
        else:
            local, translation = world[j], pos[:, j]
        axes = "".join(c[0] for c in listed if c.endswith("rotation"))
        if axes:
            full = axes + "".join(a for a in "XYZ" if a not in axes)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # gimbal lock: still a valid decomposition
                angles = np.unwrap(local.as_euler(full, degrees=True), period=360.0, axis=0)
        for c in listed:
            if c.endswith("position"):
                columns.append(translation[:, "XYZ".index(c[0])])
            else:
                columns.append(angles[:, axes.index(c[0])])
    return np.stack(columns, axis=1) if columns else np.zeros((k, 0))


def _number(x: float) -> str:
    return repr(float(x)) if x != 0 else "0"


def bvh_text(h: Hierarchy, table: np.ndarray, frame_time: float) -> str:
    """The BVH file of a hierarchy and its motion table."""
    children = [[] for _ in h.names]
    for j, p in enumerate(h.parents.tolist()):
        if p >= 0:
            children[p].append(j)
    lines = ["HIERARCHY"]
    # depth first with a stack of its own (no recursion: a chain may be max_joints deep); a negative
    # entry closes the block of joint ~entry at its depth
    stack = [(int(root), 0) for root in np.flatnonzero(h.parents < 0).tolist()[::-1]]
    while stack:
        j, depth = stack.pop()
        if j < 0:
            lines.append("\t" * depth + "}")
            continue
        pad = "\t" * depth
        offset = " ".join(_number(v) for v in h.offsets[j])
        if not h.channels[j] and not children[j] and h.parents[j] >= 0:
            lines.extend([f"{pad}End Site", f"{pad}{{", f"{pad}\tOFFSET {offset}", f"{pad}}}"])
            continue
        lines.append(f"{pad}{'ROOT' if h.parents[j] < 0 else 'JOINT'} {h.names[j]}")
        lines.extend([f"{pad}{{", f"{pad}\tOFFSET {offset}"])
        if h.channels[j] or h.parents[j] < 0:
            lines.append(f"{pad}\tCHANNELS {len(h.channels[j])} {' '.join(h.channels[j])}".rstrip())
        stack.append((~j, depth))
        stack.extend((c, depth + 1) for c in reversed(children[j]))
    lines += ["MOTION", f"Frames: {table.shape[0]}", f"Frame Time: {_number(frame_time)}"]
    lines += [" ".join(_number(v) for v in row) for row in table.tolist()]
    return "\n".join(lines) + "\n"


def write_bvh(job, frames: np.ndarray, rotations: np.ndarray | None = None) -> bytes:
    """The job's skeleton morph as BVH text (see the module docstring), from its (k, n, 3) frames and (k, n, 4)
    world orientations or None."""
    frames = np.asarray(frames, dtype=np.float64)
    rot = None if rotations is None else np.asarray(rotations, dtype=np.float64)
    clip = getattr(job, "source_bvh", None)
    if clip is not None and len(clip.names) == frames.shape[1]:
        h = _clip_hierarchy(clip)
    else:
        h = _built_hierarchy(np.asarray(job.morph.topology.parents, dtype=np.int64), job.names, frames, rot)
    return bvh_text(h, motion(h, frames, rot), 1.0 / float(job.fps)).encode("utf-8")


def bvh_bytes(kind: str, n: int, k: int, faces: int, orientations: bool) -> int:
    """Upper estimate of a BVH clip: the hierarchy, then per frame at most six channels a joint as text."""
    return HEADER_OVERHEAD + n * (2 * 256 + 3 * TEXT_COORDINATE + 160) + k * (6 * n * (TEXT_COORDINATE + 1) + 2)


BVH_OUTPUTS: dict[str, Output] = {"bvh": Output(
    "bvh", "text/plain", "a Biovision BVH clip (skeletons only; sent as text/plain; charset=utf-8): the input BVH's "
    "hierarchy, channels and offsets when the morph came from one, else ZYX rotation channels and root position "
    "channels; one motion row per frame, Frame Time 1 / fps", bvh_bytes,
    {"type": "string", "description": "BVH text"}, write=write_bvh, suffixes=(".bvh",))}
OUTPUT_KINDS: dict[str, tuple[str, ...]] = {"bvh": KINDS}
"""outputs that are for some kinds of morph only (every other output takes both)"""
