"""The mesh methods and their options: one registry that every front end reads.

A method is a decoder (`shapespace.decoders`) and one entry in `METHODS`; an option is one
`Option` (`shapespace.options`) in `OPTIONS` and in the `options` of the decoders that read it.
`MeshMorph` builds the decoder of its method and checks its options here; the topology cache's
key, the HTTP request schemas, the command line's flags, the clients' option lists, the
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

from .decoders.auto import Auto
from .decoders.least_squares import LeastSquares
from .decoders.linear import Linear
from .decoders.walks import Averaging, Exponential, Polygon
from .errors import InputShapeError, UnknownMethodError
from .options import BUDGET, CANDIDATES, FIRST_EDGES, ITERATIONS, Option

__all__ = ["BUDGET", "CANDIDATES", "DEFAULT_METHOD", "FIRST_EDGES", "ITERATIONS", "METHODS", "OPTIONS", "Method",
           "Option", "method", "resolve_options"]


@dataclass(frozen=True)
class Method:
    """A mesh decoding method: its name, what it does, the options it reads and its decoder (a
    `shapespace.decoders.base.Decoder` class, or `Auto`, which chooses one per mesh)."""

    name: str
    summary: str
    options: tuple[Option, ...]
    decoder: Any


OPTIONS: dict[str, Option] = {o.name: o for o in (CANDIDATES, BUDGET, ITERATIONS, FIRST_EDGES)}

METHODS: dict[str, Method] = {d.name: Method(d.name, d.summary, d.options, d) for d in (
    Auto, Polygon, LeastSquares, Averaging, Exponential, Linear)}

DEFAULT_METHOD = "auto"


def method(name: str) -> Method:
    """The registered method called `name`, or UnknownMethodError listing the known ones."""
    try:
        return METHODS[name]
    except (KeyError, TypeError):
        raise UnknownMethodError(f"unknown method {name!r}; expected one of {', '.join(METHODS)}",
                                 field="method") from None


def resolve_options(given: dict[str, Any], method_name: str | None = None) -> dict[str, int]:
    """Every option with its value: the given ones checked against their ranges, the rest defaults.

    With `method_name`, an option given that the method does not read is refused (InputShapeError
    naming the method and the options it reads), so no option is ever silently ignored.

    >>> resolve_options({"iterations": 2})["iterations"], resolve_options({})["candidates"]
    (2, 4)
    >>> resolve_options({"candidates": 8}, "lsq")
    Traceback (most recent call last):
    ...
    shapespace.errors.InputShapeError: candidates is not read by method 'lsq' (it reads iterations, first_edges); drop it or choose a method that reads it (candidates: averaging)
    """
    unknown = sorted(set(given) - set(OPTIONS))
    if unknown:
        raise InputShapeError(f"unknown mesh option {unknown[0]!r}; expected one of {', '.join(OPTIONS)}",
                              field=unknown[0])
    if method_name is not None:
        reads = method(method_name).options
        ignored = [name for name in OPTIONS if name in given and OPTIONS[name] not in reads]
        if ignored:
            name = ignored[0]
            readers = ", ".join(m.name for m in METHODS.values() if OPTIONS[name] in m.options)
            raise InputShapeError(f"{name} is not read by method {method_name!r} (it reads "
                                  f"{', '.join(o.name for o in reads) or 'no option'}); drop it or choose a method "
                                  f"that reads it ({name}: {readers})", field=name)
    return {name: option.check(given[name]) if name in given else option.default
            for name, option in OPTIONS.items()}
