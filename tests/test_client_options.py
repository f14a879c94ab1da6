"""Every mesh option of every method, through the Python client, against the real uvicorn.

`shapespace_client.MESH_OPTIONS` must be the option registry (`shapespace.methods.OPTIONS`)
and what the live service reports in ``/v1/info`` ``method_options``, so an option added to the
registry fails here until the client carries it. Then each option is shown to reach the core:
the service's frames with the option differ from its frames without, and equal the frames of
`shapespace.MeshMorph` run here with the same option, for arrays (JSON body, sync and async)
and for files (multipart form).
"""

from __future__ import annotations

import asyncio
import inspect
import sys
from pathlib import Path

import numpy as np
import pytest

import shapespace
from shapespace.errors import BudgetExceededError
from shapespace.io import read_mesh
from shapespace.methods import METHODS, OPTIONS
from tests.shapes import icosphere

ROOT = Path(__file__).resolve().parents[1]
try:
    import shapespace_client
except ImportError:  # not installed: use the checkout (as tests/test_client.py does)
    sys.path.insert(0, str(ROOT / "clients" / "python"))
    import shapespace_client

from shapespace_client import MESH_OPTIONS, APIError, AsyncClient, Client  # noqa: E402

FRAMES = 4
TIMES = np.linspace(0, 1, FRAMES)
#: (method, option, value): a value that changes the frames of that method on `sphere()`.
EFFECTS = [("lsq", "iterations", 3), ("lsq", "first_edges", 4), ("averaging", "candidates", 1),
           ("averaging", "first_edges", 4)]


def sphere() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed icosphere (42 vertices, 80 faces: not a polygon) and a stretched, noisy pose."""
    verts, faces = icosphere(1)
    rng = np.random.default_rng(0)
    return faces, verts, verts * [1.0, 1.3, 0.8] + rng.normal(scale=0.02, size=verts.shape)


def octahedron() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed octahedron with two vertices moved: small enough for method exponential."""
    verts = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.float64)
    faces = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    moved = verts.copy()
    moved[4] = [0.3, 0.2, 0.4]
    moved[0] = [1.2, 0.1, -0.3]
    return faces, verts, moved


def core(faces, pose0, pose1, **options) -> np.ndarray:
    return shapespace.MeshMorph(faces, pose0, pose1, **options)(TIMES)


def morph(server: str, mode: str, faces, pose0, pose1, **options) -> np.ndarray:
    """The frames (k, n, 3) float64 of ``morph_mesh`` over NDJSON, with Client or AsyncClient."""
    if mode == "sync":
        with Client(server) as client:
            with client.morph_mesh(faces, pose0, pose1, frames=FRAMES, format="ndjson", **options) as stream:
                return stream.collect()

    async def go():
        async with AsyncClient(server) as client:
            async with client.morph_mesh(faces, pose0, pose1, frames=FRAMES, format="ndjson", **options) as stream:
                return await stream.collect()

    return asyncio.run(go())


def write_obj(path: Path, faces: np.ndarray, verts: np.ndarray) -> Path:
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in verts.tolist()]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces.tolist()]
    path.write_text("\n".join(lines) + "\n")
    return path


def obj_pair(tmp_path: Path, shape) -> tuple[Path, Path, np.ndarray, np.ndarray, np.ndarray]:
    """The shape as two OBJ files, and the faces and poses the core reads back from them."""
    faces, p0, p1 = shape()
    path0, path1 = write_obj(tmp_path / "pose0.obj", faces, p0), write_obj(tmp_path / "pose1.obj", faces, p1)
    v0, f0 = read_mesh(path0.read_bytes(), filename=path0.name)
    v1, f1 = read_mesh(path1.read_bytes(), filename=path1.name)
    np.testing.assert_array_equal(f0, faces)
    np.testing.assert_array_equal(f1, faces)
    np.testing.assert_array_equal(v0, p0)
    np.testing.assert_array_equal(v1, p1)
    return path0, path1, f0, v0, v1


def differ(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and float(np.abs(a - b).max()) > 1e-6


# -- one list of option names ------------------------------------------------------------------


def test_mesh_options_are_the_registry_and_what_the_service_reports(server):
    assert isinstance(MESH_OPTIONS, tuple) and len(set(MESH_OPTIONS)) == len(MESH_OPTIONS)
    assert set(MESH_OPTIONS) == set(OPTIONS)
    assert shapespace_client.MESH_OPTIONS is MESH_OPTIONS
    with Client(server) as client:
        reported = client.info()["method_options"]
    assert set(reported) == set(METHODS)
    assert set(MESH_OPTIONS) == set().union(*(set(options) for options in reported.values()))
    for name in MESH_OPTIONS:
        option = OPTIONS[name]
        for method, options in reported.items():
            if name in options:
                assert {k: options[name][k] for k in ("default", "minimum", "maximum")} == {
                    "default": option.default, "minimum": option.minimum, "maximum": option.maximum}, (method, name)


@pytest.mark.parametrize("cls", [Client, AsyncClient])
@pytest.mark.parametrize("call", ["morph_mesh", "morph_mesh_files"])
def test_every_option_is_a_documented_keyword_of_the_mesh_calls(cls, call):
    function = getattr(cls, call)
    parameters = inspect.signature(function).parameters
    doc = inspect.getdoc(function)
    for name in MESH_OPTIONS:
        assert parameters[name].kind is inspect.Parameter.KEYWORD_ONLY, name
        assert parameters[name].default is None, name
        assert f"\n{name} : int, optional\n" in doc, name


def _requests(client, tmp_path: Path, **options):
    """The request bodies (JSON) and forms (multipart) that the two mesh calls of `client` build."""
    faces, p0, p1 = sphere()
    path0, path1 = write_obj(tmp_path / "a.obj", faces, p0), write_obj(tmp_path / "b.obj", faces, p1)
    json_body = client.morph_mesh(faces, p0, p1, frames=2, **options)._request.json
    form = client.morph_mesh_files(path0, path1, frames=2, **options)._request.fields
    return json_body, form


@pytest.mark.parametrize("cls", [Client, AsyncClient])
def test_each_option_is_sent_by_both_calls_only_when_given(cls, tmp_path):
    client = cls("http://127.0.0.1:1")
    try:
        json_body, form = _requests(client, tmp_path)
        assert not set(MESH_OPTIONS) & set(json_body) and not set(MESH_OPTIONS) & set(form)
        for value, name in enumerate(MESH_OPTIONS, start=2):
            json_body, form = _requests(client, tmp_path, **{name: np.int64(value)})
            assert {k: json_body[k] for k in MESH_OPTIONS if k in json_body} == {name: value}
            assert type(json_body[name]) is int
            assert {k: form[k] for k in MESH_OPTIONS if k in form} == {name: str(value)}
        json_body, form = _requests(client, tmp_path, **{name: i + 1 for i, name in enumerate(MESH_OPTIONS)})
        assert [json_body[name] for name in MESH_OPTIONS] == list(range(1, len(MESH_OPTIONS) + 1))
        for bad in (True, 2.5, "3"):
            with pytest.raises(TypeError, match="iterations must be an integer"):
                _requests(client, tmp_path, iterations=bad)
    finally:
        if isinstance(client, AsyncClient):
            asyncio.run(client.aclose())
        else:
            client.close()


# -- each option reaches the core ----------------------------------------------------------------


@pytest.mark.parametrize("mode", ["sync", "async"])
@pytest.mark.parametrize(("method", "name", "value"), EFFECTS)
def test_option_reaches_the_core_from_arrays(server, mode, method, name, value):
    faces, p0, p1 = sphere()
    default = morph(server, mode, faces, p0, p1, method=method)
    chosen = morph(server, mode, faces, p0, p1, method=method, **{name: value})
    np.testing.assert_array_equal(default, core(faces, p0, p1, method=method))
    np.testing.assert_array_equal(chosen, core(faces, p0, p1, method=method, **{name: value}))
    assert differ(default, chosen), f"{name}={value} did not change method {method}"


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_budget_reaches_the_core(server, mode):
    faces, p0, p1 = octahedron()
    frames = morph(server, mode, faces, p0, p1, method="exponential")
    np.testing.assert_array_equal(frames, core(faces, p0, p1, method="exponential"))
    with pytest.raises(BudgetExceededError):
        core(faces, p0, p1, method="exponential", budget=1)
    with pytest.raises(APIError) as caught:
        morph(server, mode, faces, p0, p1, method="exponential", budget=1)
    err = caught.value
    assert (err.status, err.field, err.slug) == (422, "method", "budget-exceeded")
    assert "more than 1 candidate coordinates" in err.detail


@pytest.mark.parametrize(("method", "name", "value"), EFFECTS)
def test_option_reaches_the_core_from_files(server, tmp_path, method, name, value):
    path0, path1, faces, v0, v1 = obj_pair(tmp_path, sphere)
    with Client(server) as client:
        default = client.morph_mesh_files(path0, path1, frames=FRAMES, method=method, format="ndjson").collect()
        chosen = client.morph_mesh_files(path0, path1, frames=FRAMES, method=method, format="ndjson",
                                         **{name: value}).collect()
    np.testing.assert_array_equal(default, core(faces, v0, v1, method=method, weld=True))
    np.testing.assert_array_equal(chosen, core(faces, v0, v1, method=method, weld=True, **{name: value}))
    assert differ(default, chosen), f"{name}={value} did not change method {method}"


def test_iterations_reach_the_core_from_files_async(server, tmp_path):
    path0, path1, faces, v0, v1 = obj_pair(tmp_path, sphere)

    async def go():
        async with AsyncClient(server) as client:
            stream = client.morph_mesh_files(path0, path1, frames=FRAMES, method="lsq", iterations=3, format="ndjson")
            return await stream.collect()

    chosen = asyncio.run(go())
    np.testing.assert_array_equal(chosen, core(faces, v0, v1, method="lsq", weld=True, iterations=3))
    assert differ(chosen, core(faces, v0, v1, method="lsq", weld=True))


def test_budget_reaches_the_core_from_files(server, tmp_path):
    path0, path1, faces, v0, v1 = obj_pair(tmp_path, octahedron)
    with Client(server) as client:
        frames = client.morph_mesh_files(path0, path1, frames=FRAMES, method="exponential", format="ndjson").collect()
        with pytest.raises(APIError) as caught:
            client.morph_mesh_files(path0, path1, frames=FRAMES, method="exponential", budget=1).collect()
    np.testing.assert_array_equal(frames, core(faces, v0, v1, method="exponential", weld=True))
    err = caught.value
    assert (err.status, err.field, err.slug) == (422, "method", "budget-exceeded")
    assert "more than 1 candidate coordinates" in err.detail


@pytest.mark.parametrize("name", sorted(OPTIONS))
def test_an_option_out_of_range_is_a_422_naming_it(server, tmp_path, name):
    faces, p0, p1 = octahedron()
    path0, path1, *_ = obj_pair(tmp_path, octahedron)
    option = OPTIONS[name]
    with Client(server) as client:
        for value in (option.minimum - 1, option.maximum + 1):
            for call in (lambda: client.morph_mesh(faces, p0, p1, frames=2, **{name: value}),
                         lambda: client.morph_mesh_files(path0, path1, frames=2, **{name: value})):
                with pytest.raises(APIError) as caught:
                    call().collect()
                assert (caught.value.status, caught.value.field) == (422, name), (name, value)
