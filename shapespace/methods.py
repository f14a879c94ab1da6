"""The mesh methods and their options: one registry that every front end reads.

`MeshMorph` checks its options here; the HTTP request schemas, the command line's flags, the
service's `/v1/info` and the documentation tables are built from `METHODS` and `OPTIONS`, so a
method or an option added here is reachable everywhere without another list to update.

>>> [o.name for o in METHODS["lsq"].options]
['iterations', 'first_edges']
>>> OPTIONS["candidates"].default
4
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import InputShapeError, UnknownMethodError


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


@dataclass(frozen=True)
class Method:
    """A mesh decoding method: its name, what it does, and the options it reads."""

    name: str
    summary: str
    options: tuple[Option, ...] = ()


CANDIDATES = Option("candidates", 4, 1, 64,
                    "averaging budget K: candidates kept per vertex and paired per arc (Section 6)")
BUDGET = Option("budget", 2_000_000, 1, 10_000_000,
                "most candidate coordinates the exponential algorithm may compute before it refuses the mesh")
ITERATIONS = Option("iterations", 0, 0, 50,
                    "local/global refinement iterations of the least-squares fit (0: the plain fit)")
FIRST_EDGES = Option("first_edges", 1, 1, 64,
                     "root faces per component, chosen by farthest-point sampling, whose decodings are averaged "
                     "(the paper's remedy for order dependence)")

OPTIONS: dict[str, Option] = {o.name: o for o in (CANDIDATES, BUDGET, ITERATIONS, FIRST_EDGES)}

METHODS: dict[str, Method] = {m.name: m for m in (
    Method("auto", "polygon for a triangulated polygon, else lsq", (ITERATIONS, FIRST_EDGES)),
    Method("polygon", "Section 3: the dual graph is a tree, every edge length is exactly interpolated",
           (FIRST_EDGES,)),
    Method("lsq", "every face placed by the walk of the minimum spanning tree, then the vertex positions that "
           "agree best with all placed faces (a sparse least-squares fit factorised once per morph)",
           (ITERATIONS, FIRST_EDGES)),
    Method("averaging", "Section 6, with the candidate budget K", (CANDIDATES, FIRST_EDGES)),
    Method("exponential", "Section 5, every candidate pair, refused beyond an explicit budget",
           (BUDGET, FIRST_EDGES)),
    Method("linear", "plain vertex interpolation, the baseline"),
)}

DEFAULT_METHOD = "auto"


def method(name: str) -> Method:
    """The registered method called `name`, or UnknownMethodError listing the known ones."""
    try:
        return METHODS[name]
    except (KeyError, TypeError):
        raise UnknownMethodError(f"unknown method {name!r}; expected one of {', '.join(METHODS)}",
                                 field="method") from None


def resolve_options(given: dict[str, Any]) -> dict[str, int]:
    """Every option with its value: the given ones checked against their ranges, the rest defaults.

    >>> resolve_options({"iterations": 2})["iterations"], resolve_options({})["candidates"]
    (2, 4)
    """
    unknown = sorted(set(given) - set(OPTIONS))
    if unknown:
        raise InputShapeError(f"unknown mesh option {unknown[0]!r}; expected one of {', '.join(OPTIONS)}",
                              field=unknown[0])
    return {name: option.check(given[name]) if name in given else option.default
            for name, option in OPTIONS.items()}
