"""Read Biovision BVH motion capture and pose its skeleton at chosen frames.

A BVH clip gives skeleton poses for the skeleton morphing endpoints: ``read_bvh`` parses the
hierarchy and the motion table, and ``bvh_poses`` checks the chosen frames and poses them with
``shapespace.kinematics.forward_kinematics``.

Conventions, as in the usual readers of CMU and Biovision data:

* Each joint's rotation channels are applied in the order listed, as intrinsic rotations in
  degrees: ``CHANNELS 3 Zrotation Yrotation Xrotation`` means ``R = Rz(z) Ry(y) Rx(x)``, the
  child frame expressed in the parent frame.
* Position channels (on any joint, usually only the root) replace the corresponding component
  of the joint's OFFSET; axes without a position channel keep the OFFSET value.
* ``End Site`` blocks become joints named ``<parent>_end`` with no channels: they carry the
  position of the last bone's tip, which the skeleton needs.
* Several ROOT hierarchies are allowed (their roots all have parent ``-1``).

Frames are 0-based.  Every problem raises ``FileFormatError`` with the line number.

Reading is linear in the file and bounded as it goes: the hierarchy is tokenised a line at a
time, joint names are looked up in a set and are at most `MAX_JOINT_NAME` characters (as in
the JSON API), more than ``max_joints`` joints stop the parse (``LimitExceededError``), and the
motion rows are parsed straight into one float64 array. A header whose ``Frames:`` count is
below the number of motion rows (CMU files are often one short) is read with every row, and the
disagreement is reported in ``BVHClip.diagnostics``; fewer rows than declared is a truncated
file.
"""

from __future__ import annotations

import io
import re
import warnings
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from ..errors import LimitExceededError
from ..kinematics import forward_kinematics
from .errors import FileFormatError, guard

__all__ = ["BVHClip", "read_bvh", "bvh_poses"]

_CHANNELS = ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")
_CHANNEL_BY_LOWER = {name.lower(): name for name in _CHANNELS}
_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
_MOTION = re.compile(r"^[ \t\f\v]*MOTION(?=\s|$)", re.MULTILINE)
MAX_JOINT_NAME = 256
"""Longest joint name (characters), as in the JSON API."""


@dataclass(frozen=True, eq=False)
class BVHClip:
    """A parsed BVH file.

    ``names``, ``parents`` (``-1`` for roots), ``offsets`` ``(n, 3)`` and ``channels`` (channel
    names per joint, empty for end sites) are in hierarchy order, parents before children.
    ``motion`` is ``(frame_count, total channels)`` with the columns of joint ``j`` forming one
    contiguous block in the order of ``channels[j]``.  Arrays are read-only.
    """

    names: list[str]
    parents: np.ndarray
    offsets: np.ndarray
    frame_time: float
    frame_count: int
    channels: tuple[tuple[str, ...], ...]
    motion: np.ndarray
    filename: str | None = None
    diagnostics: dict[str, Any] = field(default_factory=dict)
    """what the reader found and repaired (``bvh_frames_declared`` / ``bvh_frame_rows``)"""

    def channel_start(self, joint: int) -> int:
        """Index of the first motion column of ``joint``."""
        return sum(len(c) for c in self.channels[:joint])


class _Tokens:
    """Whitespace tokens of the hierarchy section with their line numbers, read a line at a time
    (no list of every token)."""

    def __init__(self, hierarchy: str, motion_line: int | None, filename: str | None):
        self.filename = filename
        self.motion_line = motion_line
        self._lines = enumerate(io.StringIO(hierarchy), start=1)
        self._queue: list[tuple[str, int]] = []
        self._last_line = 1
        self._fill()

    def _fill(self) -> None:
        while not self._queue:
            line = next(self._lines, None)
            if line is None:
                return
            lineno, text = line
            self._last_line = lineno
            self._queue = [(part, lineno) for part in reversed(text.split())]

    @property
    def more(self) -> bool:
        return bool(self._queue)

    def error(self, problem: str, lineno: int | None = None) -> FileFormatError:
        if lineno is None:
            lineno = self._queue[-1][1] if self._queue else self._last_line
        return FileFormatError(problem, filename=self.filename, where=f"line {lineno}")

    def next(self, what: str) -> tuple[str, int]:
        if not self._queue:
            where = self.motion_line if self.motion_line is not None else self._last_line
            raise self.error(f"the hierarchy ends early, expected {what}", where)
        item = self._queue.pop()
        if not self._queue:
            self._fill()
        return item

    def expect(self, word: str) -> int:
        token, lineno = self.next(repr(word))
        if token != word:
            raise self.error(f"expected {word!r}, found {token[:40]!r}", lineno)
        return lineno

    def numbers(self, count: int, what: str) -> list[float]:
        values = []
        for _ in range(count):
            token, lineno = self.next(what)
            if not _NUMBER.fullmatch(token):
                raise self.error(f"{what}: {token[:40]!r} is not a number", lineno)
            values.append(float(token))
        return values

    def rest_of_line(self, lineno: int) -> list[str]:
        words = []
        while self._queue and self._queue[-1][1] == lineno and self._queue[-1][0] != "{":
            words.append(self._queue.pop()[0])
        if not self._queue:
            self._fill()
        return words


@guard
def read_bvh(data: bytes, *, filename: str | None = None, max_joints: int | None = None) -> BVHClip:
    """Parse a BVH file from bytes; raises ``FileFormatError`` naming the line of any problem,
    ``LimitExceededError`` as soon as the hierarchy has more than ``max_joints`` joints."""
    if b"\x00" in data:
        raise FileFormatError("not a BVH file (binary data)", filename=filename)
    text = bytes(data).decode("utf-8", errors="replace")
    if "\n" not in text and "\r" in text:
        text = text.replace("\r", "\n")
    found = _MOTION.search(text)
    hierarchy = text if found is None else text[:found.start()]
    motion_line = None if found is None else hierarchy.count("\n") + 1
    tokens = _Tokens(hierarchy, motion_line, filename)
    if not tokens.more:
        if found is None or not text.strip():
            raise FileFormatError("the file is empty", filename=filename)
    first, lineno = tokens.next("HIERARCHY")
    if first != "HIERARCHY":
        raise tokens.error(f"not a BVH file: expected 'HIERARCHY', found {first[:40]!r}", lineno)

    names: list[str] = []
    parents: list[int] = []
    offsets: list[list[float] | None] = []
    channels: list[tuple[str, ...]] = []
    declared_at: list[int] = []  # first motion column of each joint, in declaration order of CHANNELS
    column = 0
    stack: list[int] = []
    seen: set[str] = set()
    while tokens.more:
        token, lineno = tokens.next("a joint")
        if token in ("ROOT", "JOINT"):
            if token == "ROOT" and stack:
                raise tokens.error("ROOT inside another joint", lineno)
            if token == "JOINT" and not stack:
                raise tokens.error("JOINT outside any ROOT", lineno)
            name = " ".join(tokens.rest_of_line(lineno))
            if not name:
                raise tokens.error(f"{token} without a name", lineno)
            _add_joint(tokens, names, seen, name, lineno, max_joints)
            parents.append(stack[-1] if stack else -1)
            offsets.append(None)
            channels.append(())
            declared_at.append(-1)
            stack.append(len(names) - 1)
            tokens.expect("{")
        elif token == "End":
            site_line = tokens.expect("Site")
            if not stack:
                raise tokens.error("End Site outside any joint", site_line)
            _add_joint(tokens, names, seen, f"{names[stack[-1]]}_end", site_line, max_joints, given=False)
            parents.append(stack[-1])
            tokens.expect("{")
            tokens.expect("OFFSET")
            offsets.append(tokens.numbers(3, "End Site OFFSET"))
            channels.append(())
            declared_at.append(-1)
            tokens.expect("}")
        elif token == "OFFSET":
            if not stack:
                raise tokens.error("OFFSET outside any joint", lineno)
            if offsets[stack[-1]] is not None:
                raise tokens.error(f"second OFFSET for joint {names[stack[-1]]!r}", lineno)
            offsets[stack[-1]] = tokens.numbers(3, "OFFSET")
        elif token == "CHANNELS":
            if not stack:
                raise tokens.error("CHANNELS outside any joint", lineno)
            joint = stack[-1]
            if declared_at[joint] >= 0:
                raise tokens.error(f"second CHANNELS for joint {names[joint]!r}", lineno)
            count_token, count_line = tokens.next("the channel count")
            if not count_token.isdigit() or int(count_token) > 6:
                raise tokens.error(f"channel count must be 0..6, found {count_token[:40]!r}", count_line)
            listed = []
            for _ in range(int(count_token)):
                name, name_line = tokens.next("a channel name")
                canonical = _CHANNEL_BY_LOWER.get(name.lower())
                if canonical is None:
                    expected = ", ".join(_CHANNELS)
                    raise tokens.error(f"unknown channel {name[:40]!r}; expected one of {expected}", name_line)
                if canonical in listed:
                    raise tokens.error(f"channel {canonical} listed twice for joint {names[joint]!r}", name_line)
                listed.append(canonical)
            channels[joint] = tuple(listed)
            declared_at[joint] = column
            column += len(listed)
        elif token == "}":
            if not stack:
                raise tokens.error("unmatched '}'", lineno)
            joint = stack.pop()
            if offsets[joint] is None:
                raise tokens.error(f"joint {names[joint]!r} has no OFFSET", lineno)
        else:
            raise tokens.error(f"unexpected {token[:40]!r} in the hierarchy", lineno)
    if stack:
        raise tokens.error(f"joint {names[stack[-1]]!r} is not closed before MOTION", tokens.motion_line)
    if not names:
        raise tokens.error("no ROOT joint in the hierarchy")
    if tokens.motion_line is None:
        raise FileFormatError("no MOTION section (truncated file?)", filename=filename,
                              where=f"line {max(1, text.count(chr(10)) + (not text.endswith(chr(10))))}")

    frame_count, frame_time, motion, diagnostics = _read_motion(text[found.end():], tokens.motion_line, column,
                                                                filename)
    order = np.concatenate(
        [np.arange(declared_at[j], declared_at[j] + len(channels[j])) for j in range(len(names)) if channels[j]]
        or [np.zeros(0, dtype=np.int64)]
    ).astype(np.int64)
    motion = np.ascontiguousarray(motion[:, order])
    parents_array = np.asarray(parents, dtype=np.int64)
    offsets_array = np.asarray(offsets, dtype=np.float64).reshape(-1, 3)
    for array in (parents_array, offsets_array, motion):
        array.setflags(write=False)
    return BVHClip(
        names=names,
        parents=parents_array,
        offsets=offsets_array,
        frame_time=frame_time,
        frame_count=frame_count,
        channels=tuple(channels),
        motion=motion,
        filename=filename,
        diagnostics=diagnostics,
    )


def _add_joint(tokens: _Tokens, names: list[str], seen: set[str], name: str, lineno: int,
               max_joints: int | None, given: bool = True) -> None:
    """Add a joint's name: a `given` one (ROOT, JOINT) of at most `MAX_JOINT_NAME` characters; an End
    Site's, made from its joint's, may have the 4 of ``_end`` more."""
    if given and len(name) > MAX_JOINT_NAME:
        raise tokens.error(f"joint name {name[:40]!r}... has {len(name):,} characters, at most {MAX_JOINT_NAME}",
                           lineno)
    if name in seen:
        raise tokens.error(f"joint name {name!r} is used twice", lineno)
    if max_joints is not None and len(names) >= max_joints:
        raise LimitExceededError(f"{tokens.filename or 'the file'}: line {lineno}: more than {max_joints:,} joints "
                                 "(End Sites included), the limit is max_joints")
    seen.add(name)
    names.append(name)


def _read_motion(text: str, motion_line: int, width: int, filename: str | None
                 ) -> tuple[int, float, np.ndarray, dict[str, Any]]:
    """The motion section after its MOTION keyword: the frame count, the frame time, the rows
    (parsed straight into one array) and the diagnostics of a count that disagrees."""
    def error(problem: str, lineno: int) -> FileFormatError:
        return FileFormatError(problem, filename=filename, where=f"line {lineno}")

    lines = io.StringIO(text)
    lineno = motion_line
    first = lines.readline()  # the rest of the MOTION line
    if first.strip():
        raise error(f"unexpected {first.strip()[:40]!r} after MOTION", lineno)
    header: list[tuple[int, str]] = []
    while len(header) < 2:
        line = lines.readline()
        if not line:
            break
        lineno += 1
        if line.strip():
            header.append((lineno, line))
    if len(header) < 2:
        raise error("MOTION needs 'Frames:' and 'Frame Time:' lines (truncated file?)", motion_line)
    (frames_line, frames_text), (time_line, time_text) = header
    match = re.fullmatch(r"\s*Frames:\s*(\d+)\s*", frames_text)
    if not match:
        raise error(f"expected 'Frames: <count>', found {frames_text.strip()[:60]!r}", frames_line)
    frame_count = int(match.group(1))
    match = re.fullmatch(r"\s*Frame\s+Time:\s*(\S+)\s*", time_text)
    if not match or not _NUMBER.fullmatch(match.group(1)):
        raise error(f"expected 'Frame Time: <seconds>', found {time_text.strip()[:60]!r}", time_line)
    frame_time = float(match.group(1))
    if not frame_time > 0:
        raise error(f"frame time must be positive, found {frame_time}", time_line)
    if frame_count < 1:
        raise error("the clip has no frames", frames_line)
    body = text[lines.tell():]
    rows = 0
    last = time_line
    for offset, line in enumerate(io.StringIO(body), start=time_line + 1):
        values = len(line.split())
        if values:
            rows += 1
            last = offset
            if values != width:
                raise error(f"frame line has {values} values, the hierarchy has {width} channels", offset)
    if rows < frame_count:
        raise error(f"'Frames: {frame_count}' but {rows} frame lines follow (truncated file?)", last)
    diagnostics: dict[str, Any] = {}
    if rows != frame_count:
        diagnostics = {"bvh_frames_declared": frame_count, "bvh_frame_rows": rows}
        frame_count = rows
    if width == 0:
        return frame_count, frame_time, np.zeros((frame_count, 0)), diagnostics
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            motion = np.fromstring(body, dtype=np.float64, sep=" ")
        if motion.size != rows * width:
            raise ValueError("unmatched data")
    except (ValueError, DeprecationWarning):
        motion = None
    bad_token = None
    if motion is None or not np.isfinite(motion).all():
        for offset, line in enumerate(io.StringIO(body), start=time_line + 1):
            for value in line.split():
                try:
                    number = float(value)
                except ValueError:
                    bad_token = (value, offset)
                    break
                if not np.isfinite(number):
                    raise error("frame has non-finite values", offset)
            if bad_token:
                break
        if bad_token is not None:
            raise error(f"{bad_token[0][:40]!r} is not a number", bad_token[1])
        if motion is None:
            raise error("the motion rows are not numbers", time_line)
    return frame_count, frame_time, motion.reshape(rows, width), diagnostics


@guard
def bvh_poses(clip: BVHClip, frames: Sequence[int], *, filename: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """World joint positions ``(k, n, 3)`` and rotations ``(k, n, 4)`` (quaternions xyzw) at the
    0-based ``frames``; a frame outside ``0 .. frame_count - 1`` raises ``FileFormatError``."""
    name = filename if filename is not None else clip.filename
    picked = []
    for frame in frames:
        if not isinstance(frame, (int, np.integer)) or isinstance(frame, bool) or not 0 <= frame < clip.frame_count:
            raise FileFormatError(
                f"frame {frame!r} is out of range: frames are numbered 0 to {clip.frame_count - 1}",
                filename=name,
            )
        picked.append(int(frame))
    if not picked:
        raise FileFormatError("no frames requested", filename=name)
    return forward_kinematics(clip.parents, clip.offsets, clip.channels, clip.motion[np.asarray(picked)])
