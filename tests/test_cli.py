"""The ``shapespace`` command (shapespace/cli.py), run as a subprocess, locally and with --server.

Locally the CLI runs the service's own request code and the core in its process; with
``--server`` it goes through the Python client to the session's real uvicorn. Both must give
the same output (byte for byte over NDJSON transport, within float32 over f32), OBJ folders
with one file per frame, GLB the Khronos validator accepts, and for bad input exit status 2
with one line on stderr and no traceback.
"""

from __future__ import annotations

import io
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import httpx
import numpy as np
import pytest

from tests import gltf_validator
from tests.shapes import DATA

ROOT = Path(__file__).resolve().parents[1]
HAND0 = DATA / "meshes" / "hand" / "0.off"
HAND10 = DATA / "meshes" / "hand" / "10.off"
CACTUS = DATA / "meshes" / "cactus" / "cactus0.ply"
BVH = DATA / "bvh" / "01_01.bvh"
HAND_VERTICES, HAND_FACES = 1515, 3026

needs_node = pytest.mark.skipif(not gltf_validator.node_available(), reason="node is not on PATH")


def cli_env() -> dict[str, str]:
    """The environment of a CLI run: the checkout and its client importable, no SHAPESPACE_* settings."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("SHAPESPACE_")}
    paths = [str(ROOT), str(ROOT / "clients" / "python")]
    env["PYTHONPATH"] = os.pathsep.join(paths + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    return env


def shapespace(*args: object, timeout: float = 300) -> subprocess.CompletedProcess:
    """``python -m shapespace.cli ARGS`` (stdout as bytes, stderr as text)."""
    proc = subprocess.run([sys.executable, "-m", "shapespace.cli", *map(str, args)], cwd=ROOT, env=cli_env(),
                          capture_output=True, timeout=timeout, check=False)
    proc.stderr = proc.stderr.decode(errors="replace")
    return proc


def ok(*args: object) -> bytes:
    proc = shapespace(*args)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""  # no progress bar when stderr is not a terminal
    return proc.stdout


def records(data: bytes) -> tuple[dict, np.ndarray, dict]:
    header, *frames, end = [json.loads(line) for line in data.splitlines()]
    assert header["type"] == "header" and end == {"type": "end", "frames": len(frames)}
    return header, np.array([f["positions"] for f in frames]), end


def bad_input(proc: subprocess.CompletedProcess, *words: str) -> None:
    """Exit status 2, one line on stderr naming the problem, no traceback."""
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("shapespace")
    for word in words:
        assert word in lines[0], lines[0]


def assert_valid_gltf(data: bytes, name: str) -> None:
    report = gltf_validator.validate(data, name=name)
    assert report["issues"]["numErrors"] == 0, gltf_validator.summary(report)
    assert report["issues"]["numWarnings"] == 0, gltf_validator.summary(report)


def test_help_documents_the_commands_and_flags():
    out = ok("--help").decode()
    assert all(word in out for word in ("serve", "morph", "encode"))
    morph = ok("morph", "--help").decode()
    for flag in ("--frames", "--times", "--method", "--format", "--server", "--fps", "--weld", "--no-weld",
                 "--align", "--no-align", "--frame0", "--frame1", "--time0", "--time1", "--target", "-o"):
        assert flag in morph, flag
    assert "serve" in ok("serve", "--help").decode()


def same_records(a: bytes, b: bytes) -> bool:
    """The same NDJSON records byte for byte, but for the header's cache state (hit, miss or off:
    where the morph ran, not what it is)."""
    head_a, _, rest_a = a.partition(b"\n")
    head_b, _, rest_b = b.partition(b"\n")
    headers = [json.loads(h) for h in (head_a, head_b)]
    for h in headers:
        assert h.pop("cache") in ("hit", "miss", "off")
    return headers[0] == headers[1] and rest_a == rest_b


def test_mesh_ndjson_is_the_same_locally_and_on_the_server(server):
    local = ok("morph", HAND0, HAND10, "--frames", 5)
    remote = ok("morph", HAND0, HAND10, "--frames", 5, "--server", server)
    assert same_records(local, remote)  # byte for byte: the same records, the same float64 text
    header, positions, _ = records(local)
    assert header["count"] == HAND_VERTICES and positions.shape == (5, HAND_VERTICES, 3)
    f32 = ok("morph", HAND0, HAND10, "--frames", 5, "--server", server, "--transport", "f32")
    _, positions32, _ = records(f32)
    np.testing.assert_allclose(positions32, positions, rtol=1e-6, atol=1e-6)
    assert not np.array_equal(positions32, positions)  # it really went through float32


def test_skeleton_bvh_is_the_same_locally_and_on_the_server(server, tmp_path):
    args = ("morph", BVH, "--frame0", 0, "--frame1", 600, "--times", "0,0.25,1")
    local = ok(*args)
    assert ok(*args, "--server", server) == local
    header, positions, _ = records(local)
    assert header["kind"] == "skeleton" and header["times"] == [0.0, 0.25, 1.0] and positions.shape[0] == 3
    ok(*args, "-o", tmp_path / "walk.ndjson")
    assert (tmp_path / "walk.ndjson").read_bytes() == local


@pytest.mark.parametrize("where", ["local", "server"])
def test_obj_folder_has_one_file_per_frame(server, tmp_path, where):
    out = tmp_path / "frames"
    extra = ("--server", server) if where == "server" else ()
    ok("morph", HAND0, HAND10, "--frames", 7, "--format", "obj", "-o", out, *extra)
    files = sorted(out.glob("*.obj"))
    assert [f.name for f in files] == [f"frame_{i:04d}.obj" for i in range(7)]
    for f in files:
        lines = f.read_text().splitlines()
        assert sum(line.startswith("v ") for line in lines) == HAND_VERTICES
        assert sum(line.startswith("f ") for line in lines) == HAND_FACES
    first = np.array([[float(x) for x in line.split()[1:]] for line in files[0].read_text().splitlines()
                      if line.startswith("v ")])
    from shapespace.io import read_mesh

    v0, _ = read_mesh(HAND0.read_bytes(), filename=HAND0.name)
    np.testing.assert_allclose(first, v0, atol=1e-12)  # frame 0 is pose0, written exactly
    ok("morph", BVH, "--frame1", 100, "--frames", 3, "-o", tmp_path / "bones/", *extra)  # skeleton: v and l lines
    bones = (tmp_path / "bones" / "frame_0000.obj").read_text()
    assert "\nl " in bones and "\nf " not in bones


@needs_node
def test_glb_and_gltf_output_is_valid_and_the_same_on_the_server(server, tmp_path):
    ok("morph", HAND0, HAND10, "--frames", 6, "-o", tmp_path / "hand.glb")
    ok("morph", HAND0, HAND10, "--frames", 6, "-o", tmp_path / "hand-server.glb", "--server", server)
    ok("morph", BVH, "--frame0", 0, "--frame1", 600, "--frames", 12, "--format", "gltf", "-o", tmp_path / "walk.gltf")
    ok("morph", BVH, "--frame0", 0, "--frame1", 600, "--frames", 12, "--format", "gltf",
       "-o", tmp_path / "walk-server.gltf", "--server", server)
    hand = (tmp_path / "hand.glb").read_bytes()
    assert hand[:4] == b"glTF" and hand == (tmp_path / "hand-server.glb").read_bytes()
    walk = (tmp_path / "walk.gltf").read_bytes()
    assert walk == (tmp_path / "walk-server.gltf").read_bytes()
    assert_valid_gltf(hand, "hand.glb")
    assert_valid_gltf(walk, "walk.gltf")


def test_encode_is_the_same_locally_and_on_the_server(server):
    mesh = ok("encode", HAND0, HAND10)
    assert ok("encode", HAND0, HAND10, "--server", server) == mesh
    point = json.loads(mesh)
    assert point["kind"] == "mesh" and point["diagnostics"]["vertices"] == HAND_VERTICES
    assert len(point["edges"]) == len(point["point0"]["edge_lengths"]) == len(point["point1"]["edge_lengths"])
    skeleton = ok("encode", BVH, "--frame0", 10, "--frame1", 200)
    assert ok("encode", BVH, "--frame0", 10, "--frame1", 200, "--server", server) == skeleton
    one = json.loads(ok("encode", BVH, "--frame0", 10))
    assert one["kind"] == "skeleton" and one["point1"] is None and one["point0"] == json.loads(skeleton)["point0"]


@pytest.mark.parametrize("where", ["local", "server"])
def test_bad_input_exits_2_with_one_line(server, tmp_path, where):
    extra = ("--server", server) if where == "server" else ()
    bad_input(shapespace("morph", tmp_path / "missing.off", HAND10, *extra), "missing.off", "no such file")
    bad_input(shapespace("morph", HAND0, CACTUS, "--frames", 3, *extra), "1,515", "5,261")
    bad_input(shapespace("morph", HAND0, HAND10, "--times", "0,abc,1", *extra), "--times", "abc")
    bad_input(shapespace("morph", HAND0, HAND10, "--times", "0,1.5", *extra), "--times", "1.5")
    bad_input(shapespace("morph", HAND0, HAND10, "--frames", 3, "--method", "nope", *extra), "method")
    bad_input(shapespace("morph", BVH, "--frame1", 999999, "--frames", 3, *extra), "999999")
    bad_input(shapespace("morph", BVH, *extra), "--frame1")
    bad_input(shapespace("morph", HAND0, *extra), "POSE1")
    garbage = tmp_path / "garbage.off"
    garbage.write_text("OFF\nthis is not a mesh\n")
    bad_input(shapespace("morph", garbage, HAND10, "--frames", 3, *extra), "garbage.off")
    bad_input(shapespace("encode", HAND0, CACTUS, *extra), "must be the same mesh")


def test_other_failures_exit_1_and_usage_errors_exit_2():
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        closed = f"http://127.0.0.1:{s.getsockname()[1]}"  # bound, never listening, then closed
    proc = shapespace("morph", HAND0, HAND10, "--frames", 3, "--server", closed, "--timeout", 5)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "Connect" in proc.stderr
    bad_input(shapespace(), "COMMAND")
    bad_input(shapespace("morph", HAND0, HAND10, "--frames", 1), "--frames")
    bad_input(shapespace("morph", HAND0, HAND10, "--frames", 3, "--times", "0,1"), "not allowed")


def test_console_script_when_installed():
    script = shutil.which("shapespace")
    if script is None:
        pytest.skip("the shapespace console script is not installed (pip install -e .)")
    proc = subprocess.run([script, "--version"], capture_output=True, text=True, timeout=120, env=cli_env())
    assert proc.returncode == 0 and proc.stdout.startswith("shapespace ")
    proc = subprocess.run([script, "morph", str(HAND0), str(HAND10), "--frames", "2"], capture_output=True,
                          timeout=300, env=cli_env())
    assert proc.returncode == 0, proc.stderr
    assert records(proc.stdout)[1].shape == (2, HAND_VERTICES, 3)


def test_serve_runs_the_service():
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen([sys.executable, "-m", "shapespace.cli", "serve", "--host", "127.0.0.1", "--port", str(port),
                             "--log-level", "warning"], cwd=ROOT, env=cli_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 60
        while True:
            assert proc.poll() is None, proc.stdout.read().decode()
            try:
                if httpx.get(f"http://127.0.0.1:{port}/healthz", timeout=1).json() == {"status": "ok"}:
                    break
            except httpx.HTTPError:
                pass
            assert time.monotonic() < deadline, "shapespace serve did not answer within 60 s"
            time.sleep(0.1)
        settings = httpx.get(f"http://127.0.0.1:{port}/v1/info", timeout=5).json()["settings"]
        assert settings["port"] == port and settings["log_level"] == "warning"
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def test_progress_bar_draws_on_a_terminal_only():
    from shapespace.cli import Progress

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    tty, pipe = Terminal(), io.StringIO()
    for stream in (tty, pipe):
        bar = Progress(4, "morph", stream=stream, delay=0.0)
        for _ in range(4):
            bar.update()
        bar.close()
    assert "4/4" in tty.getvalue() and tty.getvalue().endswith("\r\033[K")
    assert pipe.getvalue() == ""


def test_timeline_interpolation_and_name_go_to_the_server_too(server, tmp_path):
    clip = ("--times", "0,0.1,1", "--timeline", "times", "--interpolation", "LINEAR", "--name", "hand-wave",
            "--fps", 10)
    local = ok("morph", HAND0, HAND10, *clip)
    remote = ok("morph", HAND0, HAND10, *clip, "--server", server)
    assert same_records(local, remote)
    header, _, _ = records(remote)
    assert (header["name"], header["timeline"], header["interpolation"]) == ("hand-wave", "times", "LINEAR")
    np.testing.assert_allclose(header["key_times"], [0.0, 0.1 * 2 / 10, 1.0 * 2 / 10])
    plain, _, _ = records(ok("morph", HAND0, HAND10, "--times", "0,0.1,1", "--fps", 10, "--server", server))
    assert (plain["name"], plain["timeline"], plain["interpolation"]) == ("shapespace-morph", "uniform", "STEP")
    ok("morph", HAND0, HAND10, *clip, "-o", tmp_path / "wave.glb", "--server", server)
    data = (tmp_path / "wave.glb").read_bytes()
    (length,) = np.frombuffer(data[12:16], dtype="<u4")
    (animation,) = json.loads(data[20:20 + int(length)])["animations"]
    assert animation["name"] == "hand-wave" and {s["interpolation"] for s in animation["samplers"]} == {"LINEAR"}
