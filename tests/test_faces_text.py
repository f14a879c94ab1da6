"""The header's faces as JSON text, written beside the build and kept by topology id
(`app.faces_text`): the same bytes as the header would write, made once per topology."""

from __future__ import annotations

import numpy as np
import orjson
from fastapi.testclient import TestClient

from app.faces_text import FacesJsonCache, process_texts
from app.main import create_app
from app.settings import Settings
from shapespace.io.json_text import int_rows
from shapespace.topologies import topology_id
from tests.shapes import icosphere
from tests.test_binary_inputs import npy


def test_the_text_is_the_faces_json_whatever_their_integer_type_and_is_kept():
    faces = np.array([[0, 1, 2], [2, 1, 3], [3, 4, 0]])
    texts = FacesJsonCache(1 << 20)
    small = faces.astype(np.int32)
    small.setflags(write=False)  # as an upload's array or a stored topology's
    first = texts.text("a", small)
    assert orjson.dumps(first) == orjson.dumps(faces.tolist()) == int_rows(faces)
    assert texts.text("a", small) is first and len(texts) == 1 and texts.bytes == len(int_rows(faces))


def test_the_texts_stay_within_their_bound_least_recently_used_out():
    rows = [np.full((40, 3), k) for k in range(3)]
    size = len(int_rows(rows[0]))
    texts = FacesJsonCache(2 * size)
    for k, faces in enumerate(rows):
        texts.text(str(k), faces)
    assert len(texts) == 2 and texts.bytes == 2 * size and texts.text("1", rows[1]) is texts.text("1", rows[1])
    assert FacesJsonCache(size - 1).text("x", rows[0]) is not None  # too large to keep: written, not kept
    texts.resize(size)
    assert len(texts) == 1 and texts.bytes == size


def test_a_streamed_header_lists_the_faces_it_was_sent_and_the_text_is_kept_for_the_next():
    vertices, faces = icosphere(2)
    faces = np.roll(faces, 7, axis=0)  # faces no other test sends: their text is not kept yet
    settings = Settings(topology_store_bytes=64 << 20)
    texts = process_texts(settings.topology_store_bytes)
    assert topology_id(faces) not in texts
    with TestClient(create_app(settings)) as client:
        for scale in (1.0, 1.5):
            r = client.post("/v1/meshes/morph", files={
                "faces": ("faces.npy", npy(faces.astype(np.int32))),
                "pose0": ("pose0.npy", npy(vertices)), "pose1": ("pose1.npy", npy(vertices * scale))},
                data={"frames": "3", "format": "ndjson"})
            assert r.status_code == 200, r.text
            header = orjson.loads(r.content.split(b"\n", 1)[0])
            assert header["faces"] == faces.tolist()
            assert topology_id(faces) in texts  # written beside the first build, found by the second
        json_body = {"faces": faces.tolist(), "pose0": vertices.tolist(), "pose1": (vertices * 2).tolist(),
                     "frames": 3, "format": "ndjson"}
        r = client.post("/v1/meshes/morph", json=json_body)
        assert orjson.loads(r.content.split(b"\n", 1)[0])["faces"] == faces.tolist()


def test_every_json_header_writes_the_same_bytes_from_the_written_text():
    from shapespace.io.registry import OUTPUTS

    faces = np.array([[0, 1, 2], [2, 1, 3]])
    head = {"type": "header", "kind": "mesh", "count": 4, "frames": 2, "times": [0.0, 1.0], "faces": faces}
    written = {"faces": orjson.Fragment(int_rows(faces))}
    formats = [name for name, entry in OUTPUTS.items() if not entry.document and name != "obj"]
    assert {"json", "ndjson", "sse", "f32"} <= set(formats)
    for fmt in formats:
        assert OUTPUTS[fmt].encoder().header(dict(head), written) == OUTPUTS[fmt].encoder().header(dict(head)), fmt
