"""The first start after an install: `shapespace warmup` compiles the kernels once, and says so.

`shapespace warmup` fills an empty numba cache; `shapespace serve` with that cache answers its
first hand morph quickly (a small part of the compile, measured here against the warm-up's own
time), and its log says, before anything else can be slow, that it compiles (or loads) the
kernels and how long that takes the first time.
"""

from __future__ import annotations

import re
import socket
import subprocess
import sys
import time

import httpx
import pytest

from tests.shapes import DATA, load_mesh
from tests.test_cli import ROOT, cli_env


def hand_body() -> dict:
    v0, faces = load_mesh(DATA / "meshes" / "hand" / "0.off")
    v1, _ = load_mesh(DATA / "meshes" / "hand" / "10.off")
    return {"faces": faces.tolist(), "pose0": v0.tolist(), "pose1": v1.tolist(), "frames": 3}


@pytest.mark.slow
def test_warmup_then_serve_answers_the_first_morph_without_compiling(tmp_path):
    env = cli_env() | {"NUMBA_CACHE_DIR": str(tmp_path / "numba-cache")}
    warm = subprocess.run([sys.executable, "-m", "shapespace.cli", "warmup"], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=600)
    assert warm.returncode == 0, warm.stderr
    compile_seconds = float(re.fullmatch(r"shapespace warmup: kernels ready in (\d+\.\d+) s\n", warm.stderr).group(1))
    assert any((tmp_path / "numba-cache").rglob("*.nbi")), "the warm-up wrote no kernel into the cache"

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    body = hand_body()
    start = time.monotonic()
    proc = subprocess.Popen([sys.executable, "-m", "shapespace.cli", "serve", "--port", str(port)], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        while True:
            assert proc.poll() is None and time.monotonic() - start < 120, "serve did not answer within 120 s"
            try:
                r = httpx.post(f"http://127.0.0.1:{port}/v1/meshes/morph", json=body, timeout=120)
                break
            except httpx.TransportError:
                time.sleep(0.05)
        answered = time.monotonic() - start
        assert r.status_code == 200, r.text
    finally:
        proc.terminate()
        log = proc.communicate(timeout=30)[0].decode()
    print(f"warmup compiled in {compile_seconds:.1f} s; serve answered its first morph {answered:.2f} s after start")
    messages = [m for m in re.findall(r'"message":"([^"]*)"', log) if "kernels" in m]
    assert messages[0].startswith("compiling the kernels: about 20 s into an empty numba cache"), messages
    assert "`shapespace warmup` fills it ahead" in messages[0]
    # a morph that came while the kernels loaded logs why it waits, before or after "ready": find that line
    ready = [m for m in messages if re.match(r"kernels ready in \d+\.\d+ s", m)]
    assert len(ready) == 1, messages
    loaded = float(re.match(r"kernels ready in (\d+\.\d+) s", ready[0]).group(1))
    assert loaded < compile_seconds / 5, f"loading the filled cache took {loaded} s, compiling {compile_seconds} s"
    assert answered < compile_seconds / 3, f"the first morph came {answered:.1f} s after the start"
