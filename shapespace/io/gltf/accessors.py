"""Typed reads of a glTF file's accessors, decoded per the glTF 2.0 specification.

An accessor's elements are read from its bufferView with the view's byte stride and matrix
column padding, sparse substitutions are applied, and normalized integers become floats in
[-1, 1] or [0, 1]; integer positions (``KHR_mesh_quantization``) are read too.  An accessor
without a bufferView is zero-filled, and held to a cap (a few values per allowed vertex when the
vertex limit is given), so a forged count cannot exhaust memory; a buffer-backed one is bounded
by the bytes of the file. Both bounds hold for all the accessors a document decodes together, not
only for each: many accessors over the same bytes decode to at most `DECODED_PER_BYTE` times the
file's bytes, and all the zero-filled ones to the one cap.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from .container import Container
from .model import is_int

_COMPONENT_TYPES = {
    5120: np.dtype("<i1"),
    5121: np.dtype("<u1"),
    5122: np.dtype("<i2"),
    5123: np.dtype("<u2"),
    5125: np.dtype("<u4"),
    5126: np.dtype("<f4"),
}
_NORMALIZE_DIVISOR = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}
_ACCESSOR_TYPES = {  # type -> (rows, columns)
    "SCALAR": (1, 1),
    "VEC2": (2, 1),
    "VEC3": (3, 1),
    "VEC4": (4, 1),
    "MAT2": (2, 2),
    "MAT3": (3, 3),
    "MAT4": (4, 4),
}
UNSIGNED_INDEX_TYPES = (5121, 5123, 5125)
"""The component types of indices: unsigned byte, short and int."""
# Accessors without a bufferView are zero-filled; cap them so a forged count cannot exhaust memory: all of
# a document's together, at 4M values (32 MB as float64) without a vertex limit, as 16 a vertex is at 250,000.
_MAX_ZERO_FILLED = 1 << 22
_ZERO_FILLED_PER_VERTEX = 16  # values per allowed vertex, when a vertex limit is given
DECODED_PER_BYTE = 16
"""Most decoded bytes (float64 or int64) per byte of the file, over all its buffer-backed accessors: a
byte becomes at most 8 (a normalized unsigned byte as a float64), twice that is left for accessors
that share bytes as files do (interleaved attributes)."""


class Accessors:
    """The accessors of ``file``, each decoded once (read-only arrays, kept).

    ``max_vertices`` (the job's vertex limit, or None) bounds the accessors without a bufferView.
    """

    def __init__(self, file: Container, max_vertices: int | None = None):
        self._file = file
        self.max_zero_filled = _MAX_ZERO_FILLED if max_vertices is None else \
            min(_MAX_ZERO_FILLED, _ZERO_FILLED_PER_VERTEX * max_vertices)
        self._decoded: dict[int, np.ndarray] = {}
        self._zero_filled = 0  # values of the zero-filled accessors decoded so far
        self._spent = 0  # bytes decoded from buffer-backed accessors so far

    def read(self, index: Any, where: str) -> np.ndarray:
        """``(count, components)`` values: float64 for float and normalized data, else int64.

        Matrices come as 16 (9, 4) column-major numbers per element.
        """
        file = self._file
        i = file.index(index, "accessors", where)
        if i in self._decoded:
            return self._decoded[i]
        acc = file.items("accessors")[i]
        here = f"accessor {i}" + (f" ({acc.name!r})" if isinstance(getattr(acc, "name", None), str) else "")
        ctype = acc.componentType
        if not is_int(ctype) or ctype not in _COMPONENT_TYPES:
            raise file.error(f"unknown componentType {ctype!r}", here)
        if not isinstance(acc.type, str) or acc.type not in _ACCESSOR_TYPES:
            raise file.error(f"unknown type {acc.type!r}", here)
        count = acc.count
        if not is_int(count) or count < 1:
            raise file.error(f"count must be a positive integer, got {count!r}", here)
        dtype = _COMPONENT_TYPES[ctype]
        shape = _ACCESSOR_TYPES[acc.type]
        width = shape[0] * shape[1]
        offset = acc.byteOffset if acc.byteOffset is not None else 0
        if not is_int(offset) or offset < 0:
            raise file.error(f"bad byteOffset {offset!r}", here)
        if acc.bufferView is None:
            if count * width > self.max_zero_filled:
                raise file.error(f"count {count} is too large for an accessor without a bufferView", here)
            if self._zero_filled + count * width > self.max_zero_filled:
                raise file.error(f"the accessors without a bufferView read so far hold more than "
                                 f"{self.max_zero_filled:,} values together", here)
            self._zero_filled += count * width
            values = np.zeros((count, width), dtype=dtype)
        else:
            view, stride = file.buffer_view(acc.bufferView, here)
            values = self._elements(view, offset, count, stride, dtype, shape, here)
        if acc.sparse is not None:
            values = self._apply_sparse(acc.sparse, values, dtype, shape, here)
        if acc.normalized not in (None, True, False):
            raise file.error(f"normalized must be true or false, got {acc.normalized!r}", here)
        if acc.normalized:
            if ctype not in _NORMALIZE_DIVISOR:
                raise file.error(f"normalized is not allowed for componentType {ctype}", here)
            result = np.maximum(values.astype(np.float64) / _NORMALIZE_DIVISOR[ctype], -1.0)
        elif ctype == 5126:
            result = values.astype(np.float64)
            bad = np.flatnonzero(~np.isfinite(result).all(axis=1))
            if len(bad):
                raise file.error(f"element {bad[0]} is not finite ({result[bad[0]].tolist()})", here)
        else:
            result = values.astype(np.int64)
        if acc.bufferView is not None:
            self._spent += result.nbytes
            if self._spent > DECODED_PER_BYTE * file.size + (1 << 20):
                raise file.error(f"the accessors read so far decode to {self._spent:,} bytes, more than "
                                 f"{DECODED_PER_BYTE} times the file's {file.size:,}: many accessors over the same "
                                 "bytes", here)
        result.setflags(write=False)
        self._decoded[i] = result
        return result

    def typed(
        self,
        index: Any,
        where: str,
        *,
        types: Sequence[str],
        floats: bool | None = None,
        integers: Sequence[int] = (),
    ) -> np.ndarray:
        """An accessor that must have one of ``types``; ``floats=True`` wants float/normalized
        data, ``integers`` lists allowed non-normalized integer component types."""
        values = self.read(index, where)
        acc = self._file.items("accessors")[int(index)]
        here = f"{where}: accessor {int(index)}"
        if acc.type not in types:
            raise self._file.error(f"has type {acc.type}, expected {' or '.join(types)}", here)
        is_float = acc.componentType == 5126 or acc.normalized is True
        if floats is True and not is_float and acc.componentType not in integers:
            raise self._file.error(f"componentType {acc.componentType} is not float or normalized", here)
        if floats is False and (is_float or acc.componentType not in integers):
            allowed = list(integers)
            raise self._file.error(f"componentType {acc.componentType} is not one of {allowed} (unnormalized)", here)
        return values

    def _elements(
        self,
        view: memoryview,
        offset: int,
        count: int,
        stride: int | None,
        dtype: np.dtype,
        shape: tuple[int, int],
        where: str,
    ) -> np.ndarray:
        """``(count, rows * cols)`` elements of ``dtype`` from byte ``offset`` of ``view``, each
        ``stride`` bytes apart (tightly packed when None), matrix columns 4-byte aligned."""
        rows, cols = shape
        column_bytes = rows * dtype.itemsize
        if cols > 1:
            column_bytes = (column_bytes + 3) // 4 * 4
        element = cols * column_bytes
        step = element if stride is None else stride
        if step < element:
            raise self._file.error(f"byteStride {step} is smaller than one element ({element} bytes)", where)
        needed = offset + step * (count - 1) + element
        if needed > len(view):
            raise self._file.error(
                f"{count} elements from byte {offset} need {needed} bytes but the bufferView has {len(view)}", where
            )
        raw = np.ndarray((count, element), dtype=np.uint8, buffer=view, offset=offset, strides=(step, 1)).copy()
        if cols > 1 and column_bytes != rows * dtype.itemsize:
            raw = np.ascontiguousarray(raw.reshape(count, cols, column_bytes)[:, :, : rows * dtype.itemsize])
        return raw.reshape(count, -1).view(dtype).reshape(count, rows * cols)

    def _apply_sparse(
        self, sparse: Any, values: np.ndarray, dtype: np.dtype, shape: tuple[int, int], where: str
    ) -> np.ndarray:
        """``values`` with the sparse substitutions of an accessor's ``sparse`` object applied."""
        file = self._file
        here = f"{where} sparse"
        count = getattr(sparse, "count", None)
        if not is_int(count) or not 1 <= count <= len(values):
            raise file.error(f"sparse count must be in 1..{len(values)}, got {count!r}", here)
        indices, values_spec = getattr(sparse, "indices", None), getattr(sparse, "values", None)
        if indices is None or values_spec is None:
            raise file.error("sparse storage needs both indices and values", here)
        ictype = indices.componentType
        if ictype not in UNSIGNED_INDEX_TYPES:
            raise file.error(f"sparse indices componentType must be unsigned, got {ictype!r}", here)
        ioffset = indices.byteOffset if indices.byteOffset is not None else 0
        voffset = values_spec.byteOffset if values_spec.byteOffset is not None else 0
        if not is_int(ioffset) or ioffset < 0 or not is_int(voffset) or voffset < 0:
            raise file.error("bad sparse byteOffset", here)
        iview, _ = file.buffer_view(indices.bufferView, f"{here} indices")
        index_type = _COMPONENT_TYPES[ictype]
        positions = self._elements(iview, ioffset, count, None, index_type, (1, 1), f"{here} indices")[:, 0]
        positions = positions.astype(np.int64)
        if (np.diff(positions) <= 0).any():
            raise file.error("sparse indices must strictly increase", here)
        if positions[-1] >= len(values):
            raise file.error(f"sparse index {positions[-1]} is beyond the accessor's {len(values)} elements", here)
        vview, _ = file.buffer_view(values_spec.bufferView, f"{here} values")
        substitutes = self._elements(vview, voffset, count, None, dtype, shape, f"{here} values")
        values = values.copy()
        values[positions] = substitutes
        return values
