"""What a mesh method is: a `Decoder`, built on a prepared `MeshMorph`, that turns t into frames.

`MeshMorph` prepares what every method shares (the weld, the repairs, the dual graph, the
spanning forest, the alignment and the two shape-space points); the decoder named by the
`method` option then owns the rest: its own precomputation, its threads and the lifetime of
what it builds (`prepare`, in its constructor), the first frame a job checks (`first_frame`) and
the frames of a stream (`frames`). A method is one module with one `Decoder` subclass, and one
entry in `shapespace.methods.METHODS`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Iterator
from concurrent.futures import Future
import weakref
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from ..cache import Precompute, PrecomputeCache
from ..mesh_space import MeshSpace
from ..options import Option


@dataclass(eq=False)
class FirstFrame:
    """The first frame a job computes, as `Decoder.first_frame` gives it: `check` (n, 3), the frame
    to check before anything is answered, and `answer`, a Future of the frame the stream sends
    (the same frame, or one still being finished from it). `settle(passed)` says how the check
    ended, so work queued behind it runs (passed) or is dropped."""

    check: np.ndarray
    answer: Future
    verdict: Future | None = None

    def settle(self, passed: bool) -> None:
        if self.verdict is not None and not self.verdict.done():
            self.verdict.set_result(passed)


class Decoder(ABC):
    """A mesh method: `name`, `summary` and the options it reads, and how it decodes a morph.

    Parameters
    ----------
    morph : the `shapespace.mesh.MeshMorph` whose shared preparation is done (its spaces, points,
        alignment); a decoder is handed its morph and never builds one, so it does not import it
    options : {option name: value}, every option in `options`, checked
    begun : what `begin` started for this morph, or None
    cached : the topology cache's entry for this morph's faces (`shapespace.cache.Precompute`), or None
    cache : the topology cache, when the morph has one (a decoder that builds what the cache keeps
        builds it where the cache can free it)
    """

    name: ClassVar[str]
    summary: ClassVar[str]
    options: ClassVar[tuple[Option, ...]] = ()
    collapses: ClassVar[bool] = False
    """True when a frame between the ends may be a point for sound poses (`linear`: half way
    between a shape and its point reflection), so a job does not refuse such a frame"""

    def __init__(self, morph: Any, options: dict[str, int], begun: Any = None,
                 cached: Precompute | None = None, cache: PrecomputeCache | None = None):
        self.morph = weakref.proxy(morph)
        """the morph, held weakly: it owns its decoder, and a cycle would keep what the decoder
        built (a factorisation) alive past the morph until the garbage collector ran"""
        self.values = options

    @property
    def diagnostics(self) -> dict[str, int]:
        """What the decoder adds to the morph's diagnostics (none by default)."""
        return {}

    @classmethod
    def chosen(cls, space: MeshSpace) -> "type[Decoder]":
        """The decoder that decodes `space` under this method: this one (a method that needs a
        kind of mesh raises TopologyError for another; `auto` chooses)."""
        return cls

    @classmethod
    def begin(cls, faces: np.ndarray, valid: np.ndarray, n_vertices: int, cached: Precompute | None,
              options: dict[str, int]) -> Any:
        """Work to start on a thread of its own before the shared preparation, given the welded
        faces (m, 3), their valid mask (m,) and the vertex count: handed to the constructor as
        `begun`. None (nothing) by default."""
        return None

    @classmethod
    def weight(cls, options: dict[str, int]) -> float:
        """The work of one frame per vertex in the compute budget's unit (one walk of the mesh: 1), from
        the options alone, before anything is built (`shapespace.jobs.check_work`): by default one walk
        from each of the `first_edges` root faces."""
        return float(options["first_edges"])

    def frame_work(self) -> float:
        """The work of one frame in vertex-frames, once built: `weight` times the vertices, unless the
        built decoder knows better (`Exponential`: its candidate count)."""
        return self.weight(self.values) * self.morph.pose0.shape[0]

    def cached_part(self) -> Any:
        """What the topology cache keeps of this decoder for the next morph of the same faces
        (`Precompute.solver`), or None."""
        return None

    @abstractmethod
    def decode(self, t: float) -> np.ndarray:
        """The welded vertex positions (k, 3) at scalar t strictly between 0 and 1, in the
        aligned frame (the morph maps them back and into the caller's order)."""

    def frames(self, times: np.ndarray, walks: dict[float, Future]) -> Iterator[np.ndarray]:
        """Each frame (n, 3) at `times` in turn, in the caller's vertex order, equal to the
        morph's `morph(t)`; `walks` holds work for some t begun elsewhere (`first_frame`)."""
        for t in times.tolist():
            yield self.morph(t)

    def first_frame(self, t: float, after: float | None, walks: dict[float, Future]) -> FirstFrame:
        """The first frame a job computes, at t (not an end), to be checked before anything is
        answered; `after` is the next time the job computes (or None) and `walks` where work
        for it may be begun. By default the decoded frame, checked and answered as it is."""
        with np.errstate(all="ignore"):
            frame = self.morph(t)
        done: Future = Future()
        done.set_result(frame)
        return FirstFrame(frame, done)
