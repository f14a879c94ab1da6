"""The one exception tree of the core: every error the core raises is a `ShapeSpaceError`.

    ShapeSpaceError (ValueError)
    ├── InputShapeError      arrays of the wrong shape or mismatched counts
    ├── IndexRangeError      a face or parent index outside the vertex range
    ├── NonFiniteError       NaN or infinity in an input array
    ├── TopologyError        a parent array with a cycle or several roots; a mesh that is
    │                        not what the chosen method needs
    ├── TimeRangeError       a time outside [0, 1]
    ├── BudgetExceededError  work beyond an explicit budget (the exponential algorithm)
    └── UnknownMethodError   a method name the core does not know

Each error carries `field` (the argument at fault) and `index` (the first offending
element, when there is one), so a caller such as the HTTP layer can say where.
"""

from __future__ import annotations


class ShapeSpaceError(ValueError):
    """Base of every error raised by `shapespace`; a `ValueError`."""

    def __init__(self, message: str, *, field: str | None = None, index: int | None = None):
        super().__init__(message)
        self.field = field
        self.index = index


class InputShapeError(ShapeSpaceError):
    """An array has the wrong shape, or two arrays disagree in size."""


class IndexRangeError(ShapeSpaceError):
    """An index (face corner, parent) is outside the valid range."""


class NonFiniteError(ShapeSpaceError):
    """An input array holds NaN or an infinity."""


class TopologyError(ShapeSpaceError):
    """The connectivity is invalid (cycle, several roots) or unsuited to the method asked."""


class TimeRangeError(ShapeSpaceError):
    """A morph time lies outside [0, 1] or is not finite."""


class BudgetExceededError(ShapeSpaceError):
    """The work asked for exceeds an explicit budget."""


class UnknownMethodError(ShapeSpaceError):
    """The method name is not one the core implements."""
