"""Every refusal is RFC 9457 problem+json saying what and where; nothing bad is a 500.

Strict numbers (no booleans, no strings, no NaN/Infinity), exactly one of frames/times, ranges,
limits from Settings (body size by Content-Length and by chunked reading, vertices, joints,
frames, output size), content negotiation (406), content types (415), malformed bodies (400),
unexpected failures (500 without a traceback), and failures after the first byte of a stream
(a final error record in each stream format).
"""

from __future__ import annotations

import numpy as np
import pytest

from app import translate
from shapespace.mesh import MeshMorph
from tests.shapes import strip

FACES = strip(5).tolist()
POSE0 = [[float(i), float(i % 2), 0.0] for i in range(5)]
POSE1 = [[float(i), 0.0, float(i % 2)] for i in range(5)]
MESH = {"faces": FACES, "pose0": POSE0, "pose1": POSE1, "frames": 3}
SKELETON = {"parents": [-1, 0, 1], "pose0": [[0, 0, 0], [1, 0, 0], [2, 0, 0]],
            "pose1": [[0, 0, 0], [0, 1, 0], [0, 2, 0]], "frames": 3}


def assert_problem(r, status: int, field: str | None = None, index: int | None = None, words: str = ""):
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == "application/problem+json"
    problem = r.json()
    assert set(problem) == {"type", "title", "status", "detail", "instance", "errors"}
    assert problem["status"] == status and problem["type"].startswith("urn:shapespace:problem:")
    assert problem["instance"] == r.request.url.path
    assert words in problem["detail"], problem["detail"]
    if field is not None:
        assert problem["errors"][0]["field"] == field, problem["errors"]
        assert problem["errors"][0]["index"] == index, problem["errors"]
    return problem


def raw(client, path: str, text: str, **kw):
    return client.post(path, content=text.encode(), headers={"content-type": "application/json"}, **kw)


@pytest.mark.parametrize("change, field, index, words", [
    ({"pose0": [[0, False, 0]] + POSE0[1:]}, "pose0", 0, "pose0[0][1]: expected a number, got false"),
    ({"pose1": POSE1[:3] + [["1.5", 0, 0]] + POSE1[4:]}, "pose1", 3, 'got "1.5"'),
    ({"faces": [[0, 1, True]] + FACES[1:]}, "faces", 0, "faces[0][2]: expected an integer, got true"),
    ({"faces": [[0, 1, 2.0]] + FACES[1:]}, "faces", 0, "expected an integer"),
    ({"faces": [[0, 1, 2**63]] + FACES[1:]}, "faces", 0, "less than or equal to 2147483647"),
    ({"frames": True}, "frames", None, "got true"),
    ({"frames": "3"}, "frames", None, 'got "3"'),
    ({"frames": 1}, "frames", None, "greater than or equal to 2"),
    ({"frames": None, "times": [0, 1.5]}, "times", 1, "times[1]"),
    ({"frames": None, "times": [0, -0.1]}, "times", 1, "times[1]"),
    ({"frames": None, "times": [0, False]}, "times", 1, "got false"),
    ({"frames": None, "times": []}, "times", None, "at least 1"),
    ({"align": 1}, "align", None, "expected true or false"),
    ({"fps": 0}, "fps", None, "greater than 0"),
    ({"fps": True}, "fps", None, "got true"),
    ({"candidates": 0}, "candidates", None, "greater than or equal to 1"),
    ({"weld": -1}, "weld", None, "weld"),
    ({"weld": "yes"}, "weld", None, "weld"),
    ({"method": "magic"}, "method", None, "'auto'"),
    ({"format": "xml"}, "format", None, "'json'"),
    ({"pose0": [[0, 0]] + POSE0[1:]}, "pose0", 0, "pose0[0][2]: is required"),
    ({"pose0": [[0, 0, 0, 0]] + POSE0[1:]}, "pose0", 0, "pose0[0]"),
    ({"pose0": [[1e16, 0, 0]] + POSE0[1:]}, "pose0", 0, "less than or equal to 1000000000000000"),
    ({"pose0": []}, "pose0", None, "at least 1"),
    ({"frame": 3}, "frame", None, "frame: is not a field"),
    ({"faces": None}, "faces", None, "faces"),
])
def test_strict_mesh_fields(client, change, field, index, words):
    request = {k: v for k, v in {**MESH, **change}.items() if v is not None}
    assert_problem(client.post("/v1/meshes/morph", json=request), 422, field, index, words)


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity", "1e999"])
def test_non_finite_tokens_are_refused(client, token):
    text = ('{"faces": [[0, 1, 2], [1, 3, 2], [2, 3, 4]], "pose0": [[0, 0, 0], [1, 1, 0], [2, %s, 0], [3, 1, 0], '
            '[4, 0, 0]], "pose1": [[0, 0, 0], [1, 0, 1], [2, 0, 0], [3, 0, 1], [4, 0, 0]], "frames": 2}' % token)
    assert_problem(raw(client, "/v1/meshes/morph", text), 422, "pose0", 2, "finite number")
    text = '{"parents": [-1, 0], "pose0": [[0, 0, 0], [1, 0, 0]], "pose1": [[0, 0, 0], [0, 1, 0]], "times": [%s]}'
    assert_problem(raw(client, "/v1/skeletons/morph", text % token), 422, "times", 0, "finite number")


@pytest.mark.parametrize("change, field, index, words", [
    ({"faces": [[0, 1, 7]] + FACES[1:]}, "faces", 0, "outside [0, 5)"),
    ({"pose1": POSE1[:4]}, "pose1", None, "5 points"),
    ({"method": "polygon", "faces": FACES + [[0, 2, 4]]}, "method", None, "triangulated polygon"),
])
def test_core_errors_become_422_with_field_and_index(client, change, field, index, words):
    assert_problem(client.post("/v1/meshes/morph", json={**MESH, **change}), 422, field, index, words)


def test_exactly_one_of_frames_and_times(client):
    both = assert_problem(client.post("/v1/meshes/morph", json={**MESH, "times": [0.5]}), 422, words="both")
    assert {e["field"] for e in both["errors"]} == {"frames", "times"}
    neither = {k: v for k, v in MESH.items() if k != "frames"}
    assert_problem(client.post("/v1/meshes/morph", json=neither), 422, words="neither")
    assert_problem(client.post("/v1/skeletons/morph", json={**SKELETON, "times": [0.5]}), 422, words="both")


def test_malformed_bodies(client):
    assert_problem(raw(client, "/v1/meshes/morph", '{"faces": [[0, 1'), 400, words="not valid JSON")
    assert_problem(raw(client, "/v1/meshes/morph", "[1, 2]"), 422, words="expected a JSON object")
    assert_problem(raw(client, "/v1/skeletons/encode", ""), 400, words="not valid JSON")
    for content_type, body in (("multipart/form-data", b"--x\r\n"),
                               ("multipart/form-data; boundary=x", b"--x\r\nno header\r\n\r\n2\r\n--x--\r\n")):
        assert_problem(client.post("/v1/meshes/morph", content=body, headers={"content-type": content_type}), 400,
                       words="the multipart body could not be parsed")
    assert_problem(client.post("/v1/meshes/morph", content=b"a=1",
                               headers={"content-type": "application/x-www-form-urlencoded"}), 415,
                   words="multipart/form-data")
    assert_problem(client.post("/v1/meshes/encode", content=b"x", headers={"content-type": "text/plain"}), 415,
                   words="application/json")


def test_unknown_paths_and_methods(client):
    assert_problem(client.get("/v1/nothing"), 404)
    r = client.get("/v1/meshes/morph")
    assert_problem(r, 405)
    assert r.headers["allow"] == "POST"


def test_not_acceptable(client):
    r = client.post("/v1/meshes/morph", json=MESH, headers={"accept": "image/png, text/html"})
    assert_problem(r, 406, "format", None, "image/png")
    assert client.post("/v1/meshes/morph", json=MESH, headers={"accept": "image/png, */*;q=0.1"}).status_code == 200
    assert client.post("/v1/meshes/morph", json={**MESH, "format": "ndjson"},
                       headers={"accept": "image/png"}).status_code == 200


def test_body_limit_from_content_length(make_client):
    small = make_client(max_body_bytes=1000)
    big = {**MESH, "pose0": POSE0 * 50}
    assert_problem(small.post("/v1/meshes/morph", json=big), 413, words="limit is 1,000 bytes")
    assert small.post("/v1/meshes/morph", json=MESH).status_code == 200


def test_body_limit_while_reading_chunked(make_client):
    small = make_client(max_body_bytes=1000)

    def chunks():
        yield b'{"faces": ['
        for _ in range(200):
            yield b"[0, 1, 2], "
        yield b"[0, 1, 2]]}"

    r = small.post("/v1/meshes/morph", content=chunks(), headers={"content-type": "application/json"})
    assert "content-length" not in r.request.headers
    assert_problem(r, 413, words="larger")
    upload = small.post("/v1/meshes/morph", files={"pose0": ("a.obj", b"v 0 0 0\n" * 500)}, data={"frames": "2"})
    assert_problem(upload, 413)


def test_count_limits(make_client):
    c = make_client(max_vertices=4, max_joints=2, max_frames=5)
    assert_problem(c.post("/v1/meshes/morph", json=MESH), 422, "pose0", None, "limit is 4 (max_vertices)")
    assert_problem(c.post("/v1/meshes/encode", json=MESH | {"frames": None}), 422)
    assert_problem(c.post("/v1/skeletons/morph", json=SKELETON), 422, "parents", None, "max_joints")
    roomy = make_client(max_frames=5)
    assert_problem(roomy.post("/v1/meshes/morph", json={**MESH, "frames": 6}), 422, "frames", None, "limit is 5")
    assert_problem(roomy.post("/v1/meshes/morph", json={**MESH, "frames": None, "times": [0.5] * 6}), 422, "times")
    assert roomy.post("/v1/meshes/morph", json={**MESH, "frames": 5}).status_code == 200


def test_output_limit_depends_on_the_format(make_client):
    c = make_client(max_output_bytes=20_000)
    many = {**MESH, "frames": 100}
    assert_problem(c.post("/v1/meshes/morph", json=many), 422, "frames", None, "max_output_bytes")
    assert c.post("/v1/meshes/morph", json={**many, "format": "f32"}).status_code == 200


def test_unexpected_failure_is_a_500_without_traceback(client, monkeypatch):
    def broken(*args, **kwargs):
        raise KeyError("secret internals")

    monkeypatch.setattr(translate, "mesh_encoding", broken)
    r = client.post("/v1/meshes/encode", json={"faces": FACES, "pose0": POSE0})
    problem = assert_problem(r, 500, words="logged")
    assert "secret" not in r.text and "Traceback" not in r.text and "KeyError" not in r.text
    assert problem["title"] == "Internal Server Error"


@pytest.mark.parametrize("fmt", ["json", "ndjson", "sse", "f32"])
def test_failure_after_the_first_byte_ends_with_an_error_record(client, decode_stream, monkeypatch, fmt):
    real = MeshMorph.frames

    def failing(self, times, walks=None):  # frames fail from t = 0.5 (the check decodes only t = 0.25 first)
        for t, frame in zip(times, real(self, times, walks)):
            if 0.4 < t < 1.0:
                raise RuntimeError("the decoded frame has non-finite coordinates")
            yield frame

    monkeypatch.setattr(MeshMorph, "frames", failing)
    r = client.post("/v1/meshes/morph", json={**MESH, "frames": 5, "format": fmt})
    assert r.status_code == 200
    header, frames, last = decode_stream(r.content, fmt)
    assert len(frames) == 2 and header["frames"] == 5
    assert last == {"type": "error", "status": 500, "title": "Internal Server Error", "detail": (
        "the server failed unexpectedly while answering this request; the failure has been logged")}
    assert b'"type":"end"' not in r.content


def test_api_keys(make_client):
    c = make_client(api_keys=["k1", "k2"])
    assert_problem(c.post("/v1/meshes/morph", json=MESH), 401, words="API key")
    assert_problem(c.post("/v1/skeletons/encode", json=SKELETON, headers={"x-api-key": "nope"}), 401)
    assert c.post("/v1/meshes/morph", json=MESH, headers={"x-api-key": "k2"}).status_code == 200
    assert c.post("/v1/meshes/morph", json=MESH, headers={"authorization": "Bearer k1"}).status_code == 200
    assert c.get("/healthz").status_code == 200
    assert_problem(c.get("/v1/info"), 401)
    r = c.get("/v1/info", headers={"authorization": "Bearer k2"})
    assert r.json()["settings"]["api_keys"] == ["********", "********"] and "k1" not in r.text
    assert c.get("/openapi.json").json()["components"]["securitySchemes"]["ApiKey"]["name"] == "X-API-Key"


def test_cors(make_client):
    c = make_client(cors_origins=["https://tool.example"])
    r = c.options("/v1/meshes/morph",
                  headers={"origin": "https://tool.example", "access-control-request-method": "POST"})
    assert r.status_code == 200 and r.headers["access-control-allow-origin"] == "https://tool.example"
    refused = c.post("/v1/meshes/morph", json={**MESH, "frames": 1}, headers={"origin": "https://tool.example"})
    assert refused.status_code == 422 and refused.headers["access-control-allow-origin"] == "https://tool.example"


def test_degenerate_but_valid_input_is_not_an_error(client):
    same = {**MESH, "pose1": POSE0}
    assert client.post("/v1/meshes/morph", json=same).status_code == 200
    flat = {"faces": [[0, 1, 2]], "pose0": [[0, 0, 0]] * 3, "pose1": [[0, 0, 0]] * 3, "frames": 2}
    r = client.post("/v1/meshes/morph", json=flat)
    assert r.status_code == 200, r.text
    assert r.json()["header"]["diagnostics"]["degenerate_faces"] == 1
    np.testing.assert_array_equal(r.json()["frames"][1]["positions"], flat["pose1"])
    zero = {"parents": [-1, 0], "pose0": [[0, 0, 0]] * 2, "pose1": [[0, 0, 0], [0, 0, 1]], "frames": 2}
    r = client.post("/v1/skeletons/morph", json=zero)
    assert r.status_code == 200 and r.json()["header"]["diagnostics"]["zero_length_bones"] == 1


def test_weld_tolerance_too_small_for_the_coordinates(client):
    assert_problem(client.post("/v1/meshes/morph", json={**MESH, "weld": 1e-300}), 422, "weld", None,
                   "too small for a mesh")
    assert client.post("/v1/meshes/morph", json={**MESH, "weld": 1e-9}).status_code == 200


@pytest.mark.parametrize("fmt", ["json", "ndjson", "sse", "f32", "glb", "gltf"])
def test_output_estimate_bounds_the_real_size(client, fmt):
    from shapespace.io.registry import output
    from tests.shapes import grid_sheet, random_tree

    verts, faces = grid_sheet(12, 12)
    mesh = {"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": (verts[:, [1, 0, 2]] * 2).tolist(),
            "frames": 40, "format": fmt}
    r = client.post("/v1/meshes/morph", json=mesh)
    assert r.status_code == 200 and len(r.content) <= output(fmt).estimate("mesh", len(verts), 40, len(faces), False)
    rng = np.random.default_rng(1)
    n = 300
    skeleton = {"parents": random_tree(n, rng).tolist(), "pose0": rng.normal(size=(n, 3)).tolist(),
                "pose1": rng.normal(size=(n, 3)).tolist(), "frames": 30, "format": fmt}
    r = client.post("/v1/skeletons/morph", json=skeleton)
    assert r.status_code == 200 and len(r.content) <= output(fmt).estimate("skeleton", n, 30, 0, False)
