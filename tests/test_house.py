"""The layout's rules: the core never imports the web, lists of names come from the registries,
and every method option reaches the core from HTTP (JSON and multipart) and the command line.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import shapespace
from shapespace.io.registry import INPUTS, OUTPUTS, parameters
from shapespace.methods import METHODS, OPTIONS
from tests import oracles
from tests.shapes import DATA, strip

ROOT = Path(__file__).resolve().parents[1]
WEB = ("fastapi", "starlette", "pydantic", "pydantic_settings", "uvicorn", "multipart")
HAND0, HAND10 = DATA / "meshes" / "hand" / "0.off", DATA / "meshes" / "hand" / "10.off"
BVH = DATA / "bvh" / "01_01.bvh"



def off(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and triangles of a triangle-only OFF file, read here rather than by shapespace.io."""
    words = path.read_text().split()
    assert words[0] == "OFF"
    n, m = int(words[1]), int(words[2])
    numbers = words[4:4 + 3 * n]
    faces = np.array(words[4 + 3 * n:4 + 3 * n + 4 * m], dtype=np.int64).reshape(m, 4)
    assert (faces[:, 0] == 3).all()
    return np.array(numbers, dtype=np.float64).reshape(n, 3), faces[:, 1:]


# The hand in two poses: a general mesh, so 'auto' is lsq and every option changes the frames.
HAND_POSE0, HAND_FACES = off(HAND0)
HAND_POSE1, _ = off(HAND10)


def imported_modules(path: Path) -> set[str]:
    """Top-level names of every module a Python file imports (absolute imports)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def test_nothing_under_shapespace_imports_the_web_layer():
    files = sorted((ROOT / "shapespace").rglob("*.py"))
    assert len(files) > 20
    offenders = {str(f.relative_to(ROOT)): sorted(imported_modules(f) & {*WEB, "app"}) for f in files}
    # `shapespace serve` starts the service: the one import of the web layer, inside cmd_serve.
    assert {f: m for f, m in offenders.items() if m} == {"shapespace/cli.py": ["app"]}
    cli = ast.parse((ROOT / "shapespace" / "cli.py").read_text())
    web_imports = [(fn.name, node.module) for fn in ast.walk(cli) if isinstance(fn, ast.FunctionDef)
                   for node in ast.walk(fn) if isinstance(node, ast.ImportFrom) and (node.module or "")[:3] == "app"]
    assert web_imports == [("cmd_serve", "app.main")]
    assert not {*WEB, "app"} & {n.names[0].name.split(".")[0] if isinstance(n, ast.Import) else
                                (n.module or "").split(".")[0] for n in cli.body
                                if isinstance(n, (ast.Import, ast.ImportFrom))}


def test_the_core_io_and_cli_work_with_the_web_packages_unimportable(tmp_path):
    """The base install's promise, in a process where fastapi, starlette and pydantic cannot be
    imported: `import shapespace.io`, mesh files to GLB and a BVH to GLB through the CLI."""
    script = textwrap.dedent(f"""
        import sys
        for name in {WEB!r}:
            sys.modules[name] = None   # any import of these raises ImportError
        import shapespace.io, shapespace.jobs
        from shapespace.cli import main
        assert main(["morph", {str(HAND0)!r}, {str(HAND10)!r}, "--frames", "3", "-o", {str(tmp_path / "hand.glb")!r}]) == 0
        assert main(["morph", {str(BVH)!r}, "--frame1", "100", "--frames", "3", "-o", {str(tmp_path / "walk.glb")!r}]) == 0
        assert main(["encode", {str(HAND0)!r}, "-o", {str(tmp_path / "hand.json")!r}]) == 0
        assert not [m for m in sys.modules if m.split(".")[0] in {WEB!r} and sys.modules[m] is not None]
    """)
    proc = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    for name in ("hand.glb", "walk.glb"):
        assert (tmp_path / name).read_bytes()[:4] == b"glTF"
    assert json.loads((tmp_path / "hand.json").read_text())["kind"] == "mesh"


def test_the_service_lists_come_from_the_registries(client):
    spec = client.get("/openapi.json").json()
    schemas = spec["components"]["schemas"]
    for name in ("MeshMorphRequest", "SkeletonMorphRequest"):
        fmt = schemas[name]["properties"]["format"]
        enum = next(s for s in fmt["anyOf"] if "enum" in s)["enum"] if "anyOf" in fmt else fmt["enum"]
        assert enum == list(OUTPUTS)
    assert schemas["MeshMorphRequest"]["properties"]["method"]["enum"] == list(METHODS)
    assert set(OPTIONS) <= set(schemas["MeshMorphRequest"]["properties"])
    assert set(OPTIONS) <= set(schemas["MeshMorphUpload"]["properties"])
    assert set(parameters("mesh")) <= set(schemas["MeshMorphUpload"]["properties"])
    assert set(parameters("skeleton")) <= set(schemas["SkeletonMorphUpload"]["properties"])
    for path in ("/v1/meshes/morph", "/v1/skeletons/morph"):
        content = spec["paths"][path]["post"]["responses"]["200"]["content"]
        assert list(content) == [o.media_type for o in OUTPUTS.values()]
    info = client.get("/v1/info").json()
    assert info["formats"] == {o.name: o.media_type for o in OUTPUTS.values()}
    assert info["methods"] == list(METHODS)
    uploads = {f"{'meshes' if i.kind == 'mesh' else 'skeletons'}.{f}" for i in INPUTS.values() for f in i.files}
    assert set(info["upload_formats"]) == uploads


def test_the_command_line_lists_come_from_the_registries():
    from shapespace.cli import build_parser

    morph = build_parser()._subparsers._group_actions[0].choices["morph"]
    actions = {a.dest: a for a in morph._actions}
    assert list(actions["format"].choices) == list(OUTPUTS)
    assert list(actions["method"].choices) == list(METHODS)
    for name, option in OPTIONS.items():
        assert f"--{name.replace('_', '-')}" in actions[name].option_strings
        assert str(option.default) in actions[name].help


def hand_body(**extra) -> dict:
    return {"faces": HAND_FACES.tolist(), "pose0": HAND_POSE0.tolist(), "pose1": HAND_POSE1.tolist(), "frames": 3,
            "format": "json", **extra}


@pytest.mark.parametrize("method, option, value", [
    ("lsq", "iterations", 3), ("lsq", "first_edges", 4), ("averaging", "candidates", 1),
    ("averaging", "first_edges", 3),
])
def test_every_option_reaches_the_core_over_json(client, method, option, value):
    """Each option, sent, gives the core's frames with it, and they differ from the default's. The
    hand's pose1 is moved away as a whole for lsq's first_edges: where `lsq` holds still vertices,
    each walk is turned onto them, which removes what the root face changes (docs/api.md)."""
    pose1 = HAND_POSE1 + (0.05 if (method, option) == ("lsq", "first_edges") else 0.0)

    def frames(**options):
        r = client.post("/v1/meshes/morph", json={**hand_body(method=method, **options), "pose1": pose1.tolist()})
        assert r.status_code == 200, r.text
        return np.array([f["positions"] for f in r.json()["frames"]])

    expected = shapespace.MeshMorph(HAND_FACES, HAND_POSE0, pose1, method=method, **{option: value})(
        np.linspace(0, 1, 3))
    default = shapespace.MeshMorph(HAND_FACES, HAND_POSE0, pose1, method=method)(np.linspace(0, 1, 3))
    assert np.abs(expected - default).max() > 1e-6  # the option matters on this mesh
    np.testing.assert_allclose(frames(**{option: value}), expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(frames(), default, rtol=0, atol=1e-12)


def test_the_exponential_budget_reaches_the_core(client):
    faces = strip(8)
    flat = np.array([[i // 2, i % 2, 0.0] for i in range(8)])
    body = {"faces": faces.tolist(), "pose0": flat.tolist(), "pose1": (flat * [1, 1, 0] + [0, 0, 1] * flat[:, :1]
                                                                        ** 2 / 9).tolist(),
            "frames": 3, "method": "exponential"}
    r = client.post("/v1/meshes/morph", json={**body, "budget": 1})
    assert r.status_code == 422 and r.json()["type"].endswith(":budget-exceeded"), r.text
    assert "budget" in r.json()["detail"] and r.json()["errors"][0]["field"] == "method"
    assert client.post("/v1/meshes/morph", json=body).status_code == 200
    r = client.post("/v1/meshes/morph", json=hand_body(iterations=51))
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "iterations"


def write_obj(path: Path, vertices: np.ndarray, faces: np.ndarray) -> Path:
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in vertices.tolist()] + [f"f {a + 1} {b + 1} {c + 1}"
                                                                         for a, b, c in faces.tolist()]
    path.write_text("\n".join(lines) + "\n")
    return path


def hand_frames_by_definition(times: np.ndarray, first_edges: int, iterations: int,
                              pose1: np.ndarray = HAND_POSE1) -> np.ndarray:
    """The hand's lsq frames (len(times), n, 3) with `first_edges` root faces and `iterations`
    refinements, built from what the two options mean rather than from their code: the plain fit
    from several root faces is the mean of the plain fits from each one (the fit is linear in the
    placed faces), the roots picked by farthest-point sampling (`oracles.farthest_faces`); then
    `iterations` local/global steps (`oracles.local_global_step`) toward each edge's lengths in the
    two poses, lerped, the still vertices (moving less than 1/1000 of pose0's diagonal between the
    poses) held where the plain fit put them, on their line. The ends are the poses themselves."""
    roots = oracles.farthest_faces(HAND_FACES, HAND_POSE0, first_edges)
    frames = np.mean([shapespace.MeshMorph(HAND_FACES, HAND_POSE0, pose1, roots=[root])(times)
                      for root in roots], axis=0)
    lengths0, lengths1 = (oracles.face_edge_lengths(HAND_FACES, pose) for pose in (HAND_POSE0, pose1))
    diagonal = np.linalg.norm(HAND_POSE0.max(axis=0) - HAND_POSE0.min(axis=0))
    still = np.flatnonzero(np.linalg.norm(pose1 - HAND_POSE0, axis=1) <= 1e-3 * diagonal)
    for frame, t in zip(frames, times):
        if 0.0 < t < 1.0:
            for _ in range(iterations):
                frame[:] = oracles.local_global_step(HAND_FACES, frame, (1.0 - t) * lengths0 + t * lengths1, still)
    return frames


def test_options_reach_the_core_from_uploads_and_the_command_line(client, tmp_path):
    """iterations and first_edges from mesh-file uploads and the command line, on the hand with pose1
    moved away as a whole: with its still vertices held, the root faces would change nothing
    (docs/api.md, Still vertices stay still)."""
    moved = HAND_POSE1 + 0.05
    obj0 = write_obj(tmp_path / "hand0.obj", HAND_POSE0, HAND_FACES)
    obj1 = write_obj(tmp_path / "hand1.obj", moved, HAND_FACES)
    times = np.linspace(0, 1, 3)
    expected = shapespace.MeshMorph(HAND_FACES, HAND_POSE0, moved, iterations=3, first_edges=2, weld=True)(times)
    # the core's frames are the options' definitions (1.6e-13 apart measured), while one step less or
    # one root face less is 1.1e-3 and 9.5e-4 away (the hand welds no vertex: weld=True leaves it as it is)
    np.testing.assert_allclose(expected, hand_frames_by_definition(times, first_edges=2, iterations=3, pose1=moved),
                               rtol=0, atol=1e-11)
    for other in ({"iterations": 2, "first_edges": 2}, {"iterations": 3, "first_edges": 1}):
        assert np.abs(shapespace.MeshMorph(HAND_FACES, HAND_POSE0, moved, **other)(times) - expected).max() > 1e-4
    r = client.post("/v1/meshes/morph", files={"pose0": (obj0.name, obj0.read_bytes()),
                                               "pose1": (obj1.name, obj1.read_bytes())},
                    data={"frames": "3", "iterations": "3", "first_edges": "2", "format": "json"})
    assert r.status_code == 200, r.text
    np.testing.assert_allclose([f["positions"] for f in r.json()["frames"]], expected, rtol=0, atol=1e-12)
    proc = subprocess.run([sys.executable, "-m", "shapespace.cli", "morph", obj0, obj1, "--frames", "3",
                           "--iterations", "3", "--first-edges", "2", "--format", "ndjson"],
                          cwd=ROOT, capture_output=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    records = [json.loads(line) for line in proc.stdout.splitlines()]
    np.testing.assert_allclose([r["positions"] for r in records if r["type"] == "frame"], expected, rtol=0,
                               atol=1e-12)


@pytest.mark.slow
def test_the_base_install_alone_morphs_and_encodes(tmp_path):
    """`pip install -e .` (no extras) in a fresh virtual environment: the console script morphs
    mesh files and a BVH to GLB and encodes, and the web packages are not there at all."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", venv], check=True, timeout=120)
    python = venv / "bin" / "python"
    install = subprocess.run([python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-e", ROOT],
                             capture_output=True, text=True, timeout=900)
    assert install.returncode == 0, install.stderr[-2000:]
    absent = subprocess.run([python, "-c", "import importlib.util as u; print([m for m in " + repr(WEB[:3])
                             + " if u.find_spec(m)])"], capture_output=True, text=True, timeout=60)
    assert absent.stdout.strip() == "[]"
    command = venv / "bin" / "shapespace"
    for args in (["morph", HAND0, HAND10, "--frames", "3", "-o", tmp_path / "hand.glb"],
                 ["morph", BVH, "--frame1", "100", "--frames", "3", "-o", tmp_path / "walk.glb"],
                 ["encode", HAND0, "-o", tmp_path / "hand.json"]):
        run = subprocess.run([command, *args], cwd=tmp_path, capture_output=True, text=True, timeout=300)
        assert run.returncode == 0, run.stderr
    assert (tmp_path / "hand.glb").read_bytes()[:4] == b"glTF" and (tmp_path / "walk.glb").read_bytes()[:4] == b"glTF"
    assert json.loads((tmp_path / "hand.json").read_text())["point1"] is None


def test_align_reaches_the_core_from_uploads(client, tmp_path):
    """The form's align flag reaches the core for BVH and mesh-file uploads (poses by the oracles).
    The hand's pose1 is moved away as a whole: with its still vertices held, the frames are placed
    by them whatever the alignment (docs/api.md)."""
    clip = oracles.read_bvh(BVH)
    (p0, _), (p1, _) = clip.pose(0), clip.pose(600)
    skeleton = {}
    for align in (True, False):
        r = client.post("/v1/skeletons/morph", files={"bvh": (BVH.name, BVH.read_bytes())},
                        data={"frame0": "0", "frame1": "600", "frames": "3", "align": str(align).lower(),
                              "format": "json"})
        assert r.status_code == 200, r.text
        skeleton[align] = np.array([f["positions"] for f in r.json()["frames"]])
        expected = shapespace.SkeletonMorph(np.array(clip.parents), p0, p1, align=align)(np.linspace(0, 1, 3))
        np.testing.assert_allclose(skeleton[align], expected, rtol=0, atol=1e-9)
    assert np.abs(skeleton[True][1] - skeleton[False][1]).max() > 1e-2
    mesh = {}
    moved = HAND_POSE1 + 0.05
    obj1 = write_obj(tmp_path / "hand1.obj", moved, HAND_FACES)
    for align in (True, False):
        r = client.post("/v1/meshes/morph", files={"pose0": (HAND0.name, HAND0.read_bytes()),
                                                   "pose1": (obj1.name, obj1.read_bytes())},
                        data={"frames": "3", "align": str(align).lower(), "format": "json"})
        assert r.status_code == 200, r.text
        mesh[align] = np.array([f["positions"] for f in r.json()["frames"]])
        expected = shapespace.MeshMorph(HAND_FACES, HAND_POSE0, moved, align=align)(np.linspace(0, 1, 3))
        np.testing.assert_allclose(mesh[align], expected, rtol=0, atol=1e-9)
    assert np.abs(mesh[True][1] - mesh[False][1]).max() > 1e-5  # 2.5e-4 here: far above the 1e-9 match
