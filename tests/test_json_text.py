"""The compiled JSON writer of integer tables (`shapespace.io.json_text`) against orjson, and the
stream headers it writes the faces of."""

from __future__ import annotations

import numpy as np
import orjson
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from shapespace.io.json_text import int_rows
from shapespace.io.registry import output
from shapespace.jobs import mesh_job
from shapespace.specs import MeshSpec, Timing
from tests.shapes import fold, grid_sheet

INT64 = np.iinfo(np.int64)


@settings(max_examples=200, deadline=None)
@given(hnp.arrays(np.int64, hnp.array_shapes(min_dims=2, max_dims=2, min_side=0, max_side=6),
                  elements=st.integers(INT64.min, INT64.max)))
def test_int_rows_writes_what_orjson_writes_of_the_lists(values):
    assert int_rows(values) == orjson.dumps(values.tolist())


def test_int_rows_at_every_width_and_the_int64_bounds():
    powers = [10**k for k in range(19)]
    values = np.array([[p - 1, p, -p, 1 - p] for p in powers] + [[INT64.min, INT64.max, 0, -1]], dtype=np.int64)
    assert int_rows(values) == orjson.dumps(values.tolist())
    for dtype in (np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32):
        narrow = np.arange(12, dtype=dtype).reshape(4, 3)
        assert int_rows(narrow) == orjson.dumps(narrow.tolist())


@pytest.mark.parametrize("bad", [np.zeros((2, 3)), np.zeros(3, dtype=np.int64), np.zeros((2, 3), dtype=np.uint64)])
def test_int_rows_refuses_what_it_cannot_write_exactly(bad):
    with pytest.raises(TypeError, match="int_rows takes a 2-d array"):
        int_rows(bad)


@pytest.mark.parametrize("fmt", ["json", "ndjson", "sse", "f32"])
def test_every_stream_header_lists_the_faces_as_orjson_would(fmt):
    verts, faces = grid_sheet(6, 5)
    job = mesh_job(MeshSpec(faces, verts, fold(verts, 0.5, 1.0)), Timing(frames=3), fmt)
    head = job.header()
    expected = orjson.dumps({**head, "faces": head["faces"].tolist()}, option=orjson.OPT_SERIALIZE_NUMPY)
    written = output(fmt).encoder().header(head)
    assert expected in written
    assert expected.count(b'"faces":[[') == 1
