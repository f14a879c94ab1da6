"""The one exception tree of the core: every error the core raises is a `ShapeSpaceError`.

    ShapeSpaceError (ValueError)
    ├── InputShapeError      arrays of the wrong shape or mismatched counts
    ├── IndexRangeError      a face or parent index outside the vertex range
    ├── NonFiniteError       NaN or infinity in an input array
    ├── TopologyError        a parent array with a cycle or several roots; a mesh that is
    │                        not what the chosen method needs
    ├── TimeRangeError       a time outside [0, 1]
    ├── BudgetExceededError  work beyond an explicit budget (the exponential algorithm)
    ├── UnknownMethodError   a method name the core does not know
    ├── ChoiceError          two alternatives given where one is wanted, or neither
    ├── MissingInputError    an input the request needs is absent
    ├── MismatchedPosesError two pose files that are not one mesh in two poses
    └── LimitExceededError   more vertices, joints or frames than a job's limits allow
        ├── OutputTooLargeError  the output would exceed the size limit
        └── WorkLimitError       frames x points beyond the compute limit

Each error carries `field` (the argument at fault), `index` (the first offending element,
when there is one) and `fields` (every argument at fault, `field` first), so a caller such
as the HTTP layer can say where. The file readers' `shapespace.io.FileFormatError` is the
one error outside this tree: it is about bytes, not shapes.
"""

from __future__ import annotations


class ShapeSpaceError(ValueError):
    """Base of every error raised by `shapespace`; a `ValueError`."""

    def __init__(self, message: str, *, field: str | None = None, index: int | None = None,
                 fields: tuple[str, ...] = ()):
        super().__init__(message)
        self.field = field if field is not None or not fields else fields[0]
        self.index = index
        self.fields = tuple(fields) or ((field,) if field is not None else ())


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


class ChoiceError(ShapeSpaceError):
    """Exactly one of several alternatives (`fields`) must be given: none or several were."""


class MissingInputError(ShapeSpaceError):
    """An input that the morph needs (`fields`) is absent."""


class MismatchedPosesError(ShapeSpaceError):
    """Two poses that should be one mesh differ in vertex count or faces."""


class LimitExceededError(ShapeSpaceError):
    """A job asks for more vertices, joints or frames than its limits allow."""


class OutputTooLargeError(LimitExceededError):
    """The output of a job would be larger than its size limit."""


class WorkLimitError(LimitExceededError):
    """A job's frames x points exceed its compute limit."""
