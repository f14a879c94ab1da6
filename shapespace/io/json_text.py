"""Integer arrays as JSON text, compiled.

A mesh stream's header lists the faces: 332,000 triangles are a million integers, about 7 MB of
JSON. orjson's numpy path writes them in about 40 ms, under the GIL; `int_rows` writes the same
bytes in a few milliseconds, without it, and `rows_fragment` hands them to orjson as a
`orjson.Fragment`, so the header around them is still orjson's.

>>> int_rows(np.array([[0, 1, 2], [-3, 40, 500]])).decode()
'[[0,1,2],[-3,40,500]]'
"""

from __future__ import annotations

import numpy as np
import orjson
from numba import njit


_MOST_NEGATIVE = np.iinfo(np.int64).min
_MOST_NEGATIVE_TEXT = np.frombuffer(str(_MOST_NEGATIVE).encode(), dtype=np.uint8)


@njit(cache=True, nogil=True)
def _width(value):
    """Characters of an int64 in decimal (its sign included), for any value but the most
    negative (written from `_MOST_NEGATIVE_TEXT`)."""
    sign = 0
    if value < 0:
        value = -value
        sign = 1
    digits = 1
    bound = 10
    while digits < 19 and value >= bound:  # 19 digits at most (10**19 is past int64)
        digits += 1
        bound *= 10
    return digits + sign


@njit(cache=True, nogil=True)
def _rows_text(values, most_negative):
    """UTF-8 bytes (as uint8) of the JSON list of lists of an int64 (r, c) array;
    most_negative: the text of the most negative int64 (int64 arithmetic cannot negate it)."""
    rows, cols = values.shape
    lowest = np.iinfo(np.int64).min
    ten = np.uint64(10)
    size = 2 + 2 * rows + max(rows - 1, 0) + rows * max(cols - 1, 0)
    for i in range(rows):
        for j in range(cols):
            size += most_negative.size if values[i, j] == lowest else _width(values[i, j])
    out = np.empty(size, dtype=np.uint8)
    out[0] = 91  # [
    at = 1
    for i in range(rows):
        if i > 0:
            out[at] = 44  # ,
            at += 1
        out[at] = 91
        at += 1
        for j in range(cols):
            if j > 0:
                out[at] = 44
                at += 1
            value = values[i, j]
            if value == lowest:
                for k in range(most_negative.size):
                    out[at + k] = most_negative[k]
                at += most_negative.size
                continue
            end = at + _width(value)
            if value < 0:
                out[at] = 45  # -
                value = -value
            k = end
            digits = np.uint64(value)  # unsigned: C's division, not Python's floor for signed ints
            while True:
                k -= 1
                out[k] = 48 + digits % ten
                digits //= ten
                if digits == 0:
                    break
            at = end
        out[at] = 93  # ]
        at += 1
    out[at] = 93
    return out


def int_rows(values: np.ndarray) -> bytes:
    """The JSON text of an integer (r, c) array, byte for byte what
    ``orjson.dumps(values.tolist())`` writes."""
    array = np.asarray(values)
    if array.ndim != 2 or not np.issubdtype(array.dtype, np.integer) or array.dtype == np.uint64:
        raise TypeError(f"int_rows takes a 2-d array of int64 or narrower integers, not {array.dtype} {array.shape}")
    return _rows_text(np.ascontiguousarray(array, dtype=np.int64), _MOST_NEGATIVE_TEXT).tobytes()


def rows_fragment(values: np.ndarray) -> orjson.Fragment:
    """`int_rows` as an `orjson.Fragment`, to place in a document orjson writes."""
    return orjson.Fragment(int_rows(values))
