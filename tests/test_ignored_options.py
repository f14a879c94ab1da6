"""A mesh option the chosen method does not read is refused, never silently ignored.

One rule everywhere (`shapespace.methods.resolve_options` with the method's name): the core's
jobs, the service's JSON body and multipart form (422 naming the option and the method), the
command line (exit 2, one line), and the Python client (APIError carrying the service's problem);
the TypeScript client's side is clients/typescript/test/options.test.ts. Which options a method
reads comes from the decoders' own `options` tuples, so the expected refusals below are every
(method, option) pair outside them, checked against a hand-written table of what each reads.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from shapespace.errors import InputShapeError
from shapespace.methods import METHODS, OPTIONS, resolve_options
from tests.shapes import DATA
from tests.test_cli import bad_input, ok, shapespace

ROOT = Path(__file__).resolve().parents[1]
try:
    import shapespace_client
except ImportError:  # not installed: use the checkout (as tests/test_client.py does)
    sys.path.insert(0, str(ROOT / "clients" / "python"))
    import shapespace_client

from shapespace_client import APIError, Client  # noqa: E402

HAND0 = DATA / "meshes" / "hand" / "0.off"
HAND10 = DATA / "meshes" / "hand" / "10.off"
SQUARE = {"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
          "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]], "frames": 3}
#: what each method reads, by hand from the decoders' docstrings (auto chooses polygon or lsq)
READS = {"auto": {"iterations", "first_edges"}, "polygon": {"first_edges"}, "lsq": {"iterations", "first_edges"},
         "averaging": {"candidates", "first_edges"}, "exponential": {"budget", "first_edges"}, "linear": set()}
IGNORED = [(m, o) for m in READS for o in sorted(set(OPTIONS) - READS[m])]


def test_the_table_is_the_registry():
    assert {name: {o.name for o in m.options} for name, m in METHODS.items()} == READS


@pytest.mark.parametrize(("method", "option"), IGNORED)
def test_the_core_refuses_an_option_its_method_ignores(method, option):
    with pytest.raises(InputShapeError) as caught:
        resolve_options({option: OPTIONS[option].default}, method)
    assert caught.value.field == option
    assert f"{option} is not read by method {method!r}" in str(caught.value)


@pytest.mark.parametrize("method", READS)
def test_options_a_method_reads_are_taken(method):
    given = {o: OPTIONS[o].minimum for o in READS[method]}
    assert {k: v for k, v in resolve_options(given, method).items() if k in given} == given


@pytest.mark.parametrize(("body", "option", "method"), [
    ({"method": "lsq", "candidates": 8, "budget": 5}, "candidates", "lsq"),
    ({"candidates": 8}, "candidates", "auto"),
    ({"method": "polygon", "iterations": 2}, "iterations", "polygon"),
    ({"method": "linear", "first_edges": 2}, "first_edges", "linear"),
])
def test_the_service_answers_422_naming_the_method(client, body, option, method):
    r = client.post("/v1/meshes/morph", json={**SQUARE, **body})
    assert r.status_code == 422, r.text
    problem = r.json()
    assert problem["errors"][0]["field"] == option
    assert f"{option} is not read by method {method!r}" in problem["detail"]


def test_the_service_refuses_it_in_a_form_too(client):
    with HAND0.open("rb") as a, HAND10.open("rb") as b:
        r = client.post("/v1/meshes/morph", files={"pose0": a, "pose1": b},
                        data={"frames": "3", "method": "averaging", "iterations": "2"})
    assert r.status_code == 422, r.text
    assert "iterations is not read by method 'averaging'" in r.json()["detail"]
    assert r.json()["errors"][0]["field"] == "iterations"


def test_the_command_line_refuses_it_locally_and_with_the_server(server):
    for where in ((), ("--server", server)):
        bad_input(shapespace("morph", HAND0, HAND10, "--frames", 3, "--candidates", 8, *where),
                  "candidates is not read by method 'auto'")
    ok("morph", HAND0, HAND10, "--frames", 3, "--iterations", 1)


def test_the_python_client_raises_the_services_refusal(server):
    with Client(server) as c:
        with pytest.raises(APIError) as caught:
            c.morph_mesh(SQUARE["faces"], SQUARE["pose0"], SQUARE["pose1"], frames=3, method="lsq",
                         candidates=8).download()
        assert caught.value.status == 422 and caught.value.field == "candidates"
        assert "method 'lsq'" in caught.value.detail
        with pytest.raises(APIError) as caught:
            with c.morph_mesh_files(HAND0, HAND10, frames=3, method="polygon", budget=5):
                pass
        assert caught.value.field == "budget" and "method 'polygon'" in caught.value.detail
