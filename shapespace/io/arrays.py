"""Binary arrays: poses and faces as ``.npy`` files or raw little-endian numbers, read without text.

A 166k-vertex pose is 2 MB of float32 here against 10 MB of JSON, and it is read with one
`numpy.frombuffer`: the shape is known from the ``.npy`` header (or the byte count) before any
data is touched, so the row limit is checked first. Points are ``(n, 3)`` floats (``.npy`` of
float32 or float64, raw ``.f32`` or ``.f64``); faces are ``(m, 3)`` integers (``.npy`` of any
integer type, raw ``.i32``, ``.u32`` or ``.i64``). Points come back as float64, faces as int64.

>>> import numpy as np
>>> read_array(np.arange(6, dtype="<f4").tobytes(), filename="p.f32", what="points", max_rows=10)
array([[0., 1., 2.],
       [3., 4., 5.]])
"""

from __future__ import annotations

import ast

import numpy as np

from .errors import FileFormatError, guard

RAW = {"f32": "<f4", "f64": "<f8", "i32": "<i4", "u32": "<u4", "i64": "<i8"}
ARRAY_SUFFIXES = ("npy", *RAW)
_KINDS = {"points": "f", "faces": "iu"}
_NPY_MAGIC = b"\x93NUMPY"


def _suffix(filename: str | None) -> str:
    return (filename or "").rsplit(".", 1)[-1].lower() if filename and "." in filename else ""


def _npy_header(data: bytes, filename: str | None) -> tuple[np.dtype, tuple[int, ...], int]:
    """(dtype, shape, data offset) from a .npy header, checked before any data is read."""
    if data[:6] != _NPY_MAGIC or len(data) < 10:
        raise FileFormatError("not a .npy file (no NUMPY magic)", filename=filename)
    major = data[6]
    if major == 1:
        length, start = int.from_bytes(data[8:10], "little"), 10
    elif major in (2, 3):
        length, start = int.from_bytes(data[8:12], "little"), 12
    else:
        raise FileFormatError(f".npy format version {major} is not supported", filename=filename)
    if length > 65536 or start + length > len(data):
        raise FileFormatError("the .npy header is truncated or too long", filename=filename)
    try:
        header = ast.literal_eval(data[start:start + length].decode("latin-1"))
        dtype = np.dtype(header["descr"])
        shape = tuple(int(s) for s in header["shape"])
        fortran = bool(header["fortran_order"])
    except (ValueError, SyntaxError, KeyError, TypeError) as exc:
        raise FileFormatError(f"the .npy header does not parse ({exc})", filename=filename) from None
    if fortran:
        raise FileFormatError("a Fortran-ordered .npy array is not supported; save it C-ordered",
                              filename=filename)
    return dtype, shape, start + length


@guard
def read_array(data: bytes, *, filename: str | None, what: str, max_rows: int) -> np.ndarray:
    """The (rows, 3) array of `what` ('points' or 'faces') in `data`, at most `max_rows` rows."""
    suffix = _suffix(filename)
    if suffix == "npy":
        dtype, shape, offset = _npy_header(data, filename)
    elif suffix in RAW:
        dtype, offset = np.dtype(RAW[suffix]), 0
        if len(data) % (3 * dtype.itemsize):
            raise FileFormatError(f"{len(data):,} bytes are not whole rows of three {dtype.name} values",
                                  filename=filename)
        shape = (len(data) // (3 * dtype.itemsize), 3)
    else:
        raise FileFormatError(f"cannot tell the array format from {filename!r}; name it .npy or one of "
                              f"{', '.join('.' + s for s in RAW)}", filename=filename)
    if dtype.kind not in _KINDS[what] or dtype.byteorder == ">":
        kinds = "floats" if what == "points" else "integers"
        raise FileFormatError(f"{what} must be little-endian {kinds}, got {dtype.str}", filename=filename)
    if len(shape) != 2 or shape[1] != 3 or shape[0] < 1:
        raise FileFormatError(f"{what} must have shape (rows, 3) with rows >= 1, got {shape}", filename=filename)
    if shape[0] > max_rows:
        raise FileFormatError(f"{shape[0]:,} rows of {what}, more than the {max_rows:,} allowed", filename=filename)
    if len(data) != offset + shape[0] * 3 * dtype.itemsize:
        raise FileFormatError(f"the file holds {len(data) - offset:,} bytes of data, not the "
                              f"{shape[0] * 3 * dtype.itemsize:,} its shape {shape} needs", filename=filename)
    array = np.frombuffer(data, dtype=dtype, count=shape[0] * 3, offset=offset).reshape(shape)
    return array.astype(np.float64) if what == "points" else array.astype(np.int64)
