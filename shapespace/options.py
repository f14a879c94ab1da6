"""The integer options of the mesh methods: each one's name, default, closed range and help.

An option is declared once here and named by the decoders that read it
(`shapespace.decoders`); `shapespace.methods` gathers them into the registry every front end
reads (constructor keywords, cache key, request fields, command-line flags, client parameters,
/v1/info).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import InputShapeError


@dataclass(frozen=True)
class Option:
    """An integer option of one or more mesh methods: its name, default and closed range."""

    name: str
    default: int
    minimum: int
    maximum: int
    help: str

    def check(self, value: Any) -> int:
        """`value` as an int, or InputShapeError naming the option and its range."""
        if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or not (
                self.minimum <= value <= self.maximum):
            raise InputShapeError(f"{self.name} must be an integer in [{self.minimum}, {self.maximum}], "
                                  f"got {value!r}", field=self.name)
        return int(value)


CANDIDATES = Option("candidates", 4, 1, 64,
                    "averaging budget K: candidates kept per vertex and paired per arc (Section 6)")
BUDGET = Option("budget", 2_000_000, 1, 10_000_000,
                "most candidate coordinates the exponential algorithm may compute before it refuses the mesh")
ITERATIONS = Option("iterations", 0, 0, 50,
                    "local/global refinement iterations of the least-squares fit (0: the plain fit)")
FIRST_EDGES = Option("first_edges", 1, 1, 64,
                     "root faces per component, chosen by farthest-point sampling, whose decodings are averaged "
                     "(the paper's remedy for order dependence)")
