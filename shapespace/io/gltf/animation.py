"""A glTF file's animations: their samplers and channels, sampled at given times.

A channel animates the translation, rotation or scale of one node (weights channels are not
sampled here); its sampler's key times must not decrease and its output holds one value per key
(three, in-tangent, value, out-tangent, for CUBICSPLINE).  Sampling is LINEAR (spherical for
rotations), STEP or CUBICSPLINE (Hermite, the tangents scaled by the key interval), clamped to
the first and last keys outside the sampler's range; rotations come out normalised.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ... import kinematics
from .accessors import Accessors
from .container import Container
from .model import ErrorFactory, is_int
from .nodes import Nodes

_PATH_WIDTH = {"translation": 3, "rotation": 4, "scale": 3}
_INTERPOLATIONS = ("LINEAR", "STEP", "CUBICSPLINE")
# Times may exceed the last key by float32 rounding of the key times.
_TIME_TOLERANCE = 1e-6


@dataclass(frozen=True)
class Channel:
    """One checked TRS channel: ``node``'s ``path`` (``"translation"``, ``"rotation"`` or
    ``"scale"``) at key ``times`` ``(k,)``, ``values`` ``(k, width)``, or ``(k, 3, width)`` for
    CUBICSPLINE (in-tangent, value, out-tangent); ``where`` names it in errors."""

    node: int
    path: str
    interpolation: str
    times: np.ndarray
    values: np.ndarray
    where: str


class Animations:
    """The animations of ``file``: key data read through ``accessors``, targets checked against
    ``nodes``."""

    def __init__(self, file: Container, accessors: Accessors, nodes: Nodes):
        self._file = file
        self._accessors = accessors
        self._nodes = nodes

    def find(self, value: Any) -> tuple[int, str]:
        """The index of animation ``value`` (an index, a name or a string of digits) and how
        errors name it (``animation 1 ('Walk')``)."""
        file = self._file
        animations = file.items("animations")
        if not animations:
            raise file.error("has no animations", "animation")
        names = [getattr(a, "name", None) for a in animations]
        if isinstance(value, str):
            if value in names:
                i = names.index(value)
            elif value.strip().isdigit() and int(value) < len(animations):
                i = int(value)
            else:
                listed = ", ".join(f"{k}: {n!r}" for k, n in enumerate(names))
                raise file.error(f"no animation named {value!r}; the file has {listed}", "animation")
        else:
            i = file.index(value, "animations", "animation")
        label = f"animation {i}" + (f" ({names[i]!r})" if isinstance(names[i], str) else "")
        return i, label

    def sampler_times(self, anim: int, s: Any, where: str) -> tuple[Any, np.ndarray]:
        """Sampler ``s`` of animation ``anim`` (which ``where`` refers to) and its key times ``(k,)``."""
        samplers = getattr(self._file.items("animations")[anim], "samplers", None)
        if not isinstance(samplers, list) or not is_int(s) or not 0 <= s < len(samplers):
            raise self._file.error(
                f"refers to sampler {s!r} of {len(samplers) if isinstance(samplers, list) else 0}", where)
        sampler = samplers[s]
        here = f"{where} sampler {s}"
        times = self._accessors.typed(sampler.input, f"{here} input", types=("SCALAR",), floats=True)[:, 0]
        if (np.diff(times) < 0).any():
            raise self._file.error("key times decrease", f"{here} input")
        return sampler, times

    def duration(self, anim: int, label: str) -> float:
        """The largest key time of animation ``anim`` (seconds), over all its samplers."""
        samplers = getattr(self._file.items("animations")[anim], "samplers", None)
        if not isinstance(samplers, list) or not samplers:
            raise self._file.error("has no samplers", label)
        return max(float(self.sampler_times(anim, s, label)[1][-1]) for s in range(len(samplers)))

    def channels(self, anim: int, label: str) -> list[Channel]:
        """The TRS channels of animation ``anim``, checked (at most one per node and path)."""
        file = self._file
        channels = getattr(file.items("animations")[anim], "channels", None)
        if not isinstance(channels, list) or not channels:
            raise file.error("has no channels", label)
        result: list[Channel] = []
        seen: set[tuple[int, str]] = set()
        for c, channel in enumerate(channels):
            here = f"{label} channel {c}"
            target = getattr(channel, "target", None)
            path = getattr(target, "path", None)
            if path == "weights" or (target is not None and target.node is None):
                continue
            if not isinstance(path, str) or path not in _PATH_WIDTH:
                raise file.error(f"unknown target path {path!r}", here)
            node = file.index(target.node, "nodes", f"{here} target")
            if (node, path) in seen:
                raise file.error(f"a second channel animates {path} of {self._nodes.label(node)}", here)
            seen.add((node, path))
            sampler, times = self.sampler_times(anim, channel.sampler, here)
            interpolation = sampler.interpolation if sampler.interpolation is not None else "LINEAR"
            if not isinstance(interpolation, str) or interpolation not in _INTERPOLATIONS:
                raise file.error(f"unknown interpolation {interpolation!r}", here)
            width = _PATH_WIDTH[path]
            kind = "VEC4" if path == "rotation" else "VEC3"
            values = self._accessors.typed(sampler.output, f"{here} output", types=(kind,), floats=True)
            expected = len(times) * (3 if interpolation == "CUBICSPLINE" else 1)
            if len(values) != expected:
                problem = f"{len(values)} output values for {len(times)} keys with {interpolation} interpolation"
                raise file.error(problem, here)
            if interpolation == "CUBICSPLINE":
                values = values.reshape(len(times), 3, width)
            result.append(Channel(node, path, interpolation, times, values, here))
        return result

    def values_at(self, channels: list[Channel], time: float) -> dict[int, dict[str, np.ndarray]]:
        """The TRS values of ``channels`` at ``time`` (seconds), as node -> path -> value, the
        argument `Nodes.world_matrices` takes."""
        animated: dict[int, dict[str, np.ndarray]] = {}
        for channel in channels:
            animated.setdefault(channel.node, {})[channel.path] = _sample(channel, time, self._file.error)
        return animated

    def check_times(self, times: Any, duration: float, label: str, exact: int | None) -> tuple[float, ...]:
        """``times`` as floats, each within the animation (0 to ``duration``, seconds, and a
        float32 rounding beyond); ``exact`` is how many there must be (None: at least one)."""
        file = self._file
        try:
            values = tuple(float(t) for t in times)
        except (TypeError, ValueError) as exc:
            raise file.error(f"times must be numbers, got {times!r}", label) from exc
        if exact is not None and len(values) != exact:
            raise file.error(f"need exactly {exact} times, got {len(values)}", label)
        if not values:
            raise file.error("need at least one time", label)
        for t in values:
            if not math.isfinite(t) or t < 0.0 or t > duration + _TIME_TOLERANCE:
                raise file.error(f"time {t} s is outside the animation (0 to {duration:.6g} s)", label)
        return values


def _sample(channel: Channel, time: float, error: ErrorFactory) -> np.ndarray:
    """The value of ``channel`` at ``time`` (seconds): ``(width,)`` float64, a unit quaternion
    ``(x, y, z, w)`` for rotations; ``error`` makes the error for a zero-length rotation."""
    times, values = channel.times, channel.values
    cubic = channel.interpolation == "CUBICSPLINE"
    keys = values[:, 1] if cubic else values
    if time <= times[0]:
        value = keys[0]
    elif time >= times[-1]:
        value = keys[-1]
    else:
        k = int(np.searchsorted(times, time, side="right")) - 1
        t0, t1 = float(times[k]), float(times[k + 1])
        span = t1 - t0
        s = (time - t0) / span
        if channel.interpolation == "STEP":
            value = keys[k]
        elif cubic:
            s2, s3 = s * s, s * s * s
            value = (
                (2 * s3 - 3 * s2 + 1) * values[k, 1]
                + (s3 - 2 * s2 + s) * span * values[k, 2]
                + (-2 * s3 + 3 * s2) * values[k + 1, 1]
                + (s3 - s2) * span * values[k + 1, 0]
            )
        elif channel.path == "rotation":
            norms = np.linalg.norm(np.stack([keys[k], keys[k + 1]]), axis=1)
            if not (norms > 1e-12).all():
                bad_key = k if norms[0] <= 1e-12 else k + 1
                raise error(f"zero-length rotation quaternion at key {bad_key}", channel.where)
            value = kinematics.slerp(keys[k], keys[k + 1], s)
        else:
            value = (1 - s) * keys[k] + s * keys[k + 1]
    if channel.path == "rotation":
        norm = float(np.linalg.norm(value))
        if not norm > 1e-12:
            raise error(f"the rotation at time {time} has zero length", channel.where)
        value = value / norm
    return np.asarray(value, dtype=np.float64)
