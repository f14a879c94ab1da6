"""Every option of `shapespace morph` reaches the service: for each flag the command line has
(read from its parser, not typed here), a morph with a non-default value answers the same
records locally and with ``--server`` (the session's real uvicorn, through the Python client),
and differs from the same morph without the flag, so a flag dropped on the way to the service
shows. The flags that only say where the morph runs or where its bytes go are named in
`WHERE`, with why. The command runs in this process (`shapespace.cli.main`, its stdout and
stderr captured, no SHAPESPACE_* settings): 72 runs in a fresh interpreter each spent about 100 s
importing; tests/test_cli.py runs the command as a program."""

from __future__ import annotations

import contextlib
import io
import json
import os

import pytest

from shapespace import cli
from shapespace.cli import build_parser
from tests.glb import multi_mesh_glb
from tests.shapes import DATA
from tests.test_cli import BVH, HAND0, HAND10

pytestmark = pytest.mark.slow

CESIUM = DATA / "gltf" / "CesiumMan.glb"
FOX = DATA / "gltf" / "Fox.glb"
SPHERE = DATA / "gltf" / "AnimatedMorphSphere" / "glTF" / "AnimatedMorphSphere.gltf"
HAND = (HAND0, HAND10, "--frames", 3)

WHERE = {
    "-h": "help", "--server": "the service itself", "--api-key": "the service's key",
    "--timeout": "how long the client waits", "-o": "where the bytes go (the --format case writes a file)",
    "--transport": "how frames travel (tests/test_cli.py compares f32 with ndjson)",
    "-q": "the progress bar on stderr",
}

# flag -> (the morph without it, the flag's arguments)
CASES = {
    "--frame0": ((BVH, "--frame1", 600, "--frames", 3), ("--frame0", 100)),
    "--frame1": ((BVH, "--frames", 3), ("--frame1", 300)),
    "--time0": ((CESIUM, "--time1", 1, "--frames", 3), ("--time0", 0.5)),
    "--time1": ((CESIUM, "--frames", 3), ("--time1", 0.7)),
    "--animation": ((FOX, "--time1", 0.5, "--frames", 3), ("--animation", "Run")),
    "--target": (("MULTI", "--mesh", "third", "--frames", 3), ("--target", 1)),
    "--mesh": (("MULTI", "--frames", 3), ("--mesh", "third")),
    "--file-type": (("HAND_DAT", "--frames", 3), ("--file-type", "off")),
    "--weld": ((SPHERE, "--target", 1, "--frames", 3, "--no-weld"), ("--weld",)),
    "--align": ((*HAND, "--no-align"), ("--align",)),
    "--frames": ((HAND0, HAND10), ("--frames", 4)),
    "--times": ((HAND0, HAND10), ("--times", "0,0.3,1")),
    "--method": (HAND, ("--method", "averaging")),
    "--candidates": ((*HAND, "--method", "averaging"), ("--candidates", 2)),
    "--budget": (("MULTI", "--mesh", "third", "--frames", 3, "--method", "exponential"), ("--budget", 1)),
    "--iterations": (HAND, ("--iterations", 2)),
    "--first-edges": (HAND, ("--first-edges", 2)),
    "--intersections": ((HAND0, HAND10, "--times", "0,0.75,1"), ("--intersections",)),
    "--avoid-intersections": ((HAND0, HAND10, "--times", "0,0.75,1"), ("--avoid-intersections",)),
    "--fps": (HAND, ("--fps", 12)),
    "--timeline": ((HAND0, HAND10, "--times", "0,0.3,1"), ("--timeline", "times")),
    "--interpolation": (HAND, ("--interpolation", "LINEAR")),
    "--name": (HAND, ("--name", "walk")),
    "--format": (HAND, ("--format", "json")),
}


def morph_flags() -> set[str]:
    morph = build_parser()._subparsers._group_actions[0].choices["morph"]
    return {action.option_strings[0] for action in morph._actions if action.option_strings}


def test_every_flag_of_morph_has_a_case():
    assert morph_flags() == set(CASES) | set(WHERE)


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("inputs")
    (folder / "multi.glb").write_bytes(multi_mesh_glb())
    (folder / "a.dat").write_bytes(HAND0.read_bytes())
    (folder / "b.dat").write_bytes(HAND10.read_bytes())
    return {"MULTI": (folder / "multi.glb",), "HAND_DAT": (folder / "a.dat", folder / "b.dat")}


@pytest.fixture
def unset(monkeypatch):
    """No SHAPESPACE_* settings, as a user's shell has none (the local command has no limits then)."""
    for name in [k for k in os.environ if k.startswith("SHAPESPACE_")]:
        monkeypatch.delenv(name)


def run(args, inputs, server=None) -> bytes:
    """`shapespace morph ARGS` (with `--server`), its stdout, or "exit N: stderr" when it fails."""
    expanded = [part for arg in args for part in (inputs[arg] if arg in inputs else (arg,))]
    where = ("--server", server) if server else ()
    if "--format" not in expanded:
        expanded += ["--format", "ndjson"]
    out, err = io.BytesIO(), io.StringIO()
    stdout = io.TextIOWrapper(out, encoding="utf-8", write_through=True)
    with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(err):
        code = cli.main([str(arg) for arg in ("morph", *expanded, *where)])
        stdout.flush()
    return out.getvalue() if code == 0 else f"exit {code}: {err.getvalue()}".encode()


def same(a: bytes, b: bytes) -> bool:
    if a.startswith(b"exit ") or b.startswith(b"exit "):
        return a.split(b":")[0] == b.split(b":")[0]
    documents = [x.startswith(b'{"header"') for x in (a, b)]  # a JSON document, not NDJSON records
    if documents[0] != documents[1]:
        return False
    if documents[0]:
        docs = [json.loads(x) for x in (a, b)]
        for doc in docs:
            doc["header"].pop("cache", None)
        return docs[0] == docs[1]
    heads, rests = zip(*(x.partition(b"\n")[::2] for x in (a, b)))
    headers = [json.loads(h) for h in heads]
    for h in headers:
        h.pop("cache", None)  # where the morph ran (hit, miss, off), not what it is
    return headers[0] == headers[1] and rests[0] == rests[1]


@pytest.mark.parametrize("flag", sorted(CASES))
def test_the_flag_gives_the_same_morph_locally_and_on_the_server(flag, inputs, server, unset):
    base, extra = CASES[flag]
    with_flag = (*base, *extra)
    local = run(with_flag, inputs)
    assert not local.startswith(b"exit ") or flag == "--budget", local[:500]
    assert same(local, run(with_flag, inputs, server)), f"{flag}: the service answered another morph"
    without = run(base, inputs)
    assert not same(local, without), f"{flag}: the case does not change the morph, so it proves nothing"
