"""Warm start: /readyz (readiness) apart from /healthz (liveness); no request pays a compile.

In process, with `shapespace.warmup.warm_up` replaced by one that waits for the test: /readyz is
a 503 problem+json (with Retry-After) while the warm-up runs, /healthz is 200 throughout, and
/readyz turns 200 when the warm-up returns, with the gauges in /metrics following. A warm-up that
fails leaves the worker live and never ready.

Against a real uvicorn with an empty NUMBA_CACHE_DIR (so the kernels really compile, as in a
container whose cache was lost): /healthz answers while /readyz is still 503; after /readyz is
200, no morph makes numba compile a kernel (numba's cache debug lines in the worker's log: the
warm-up's compiles are there, none after), and the first morph takes less than half of what it
takes in a control process without the warm-up, where its first run pays the compile.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import httpx
import pytest
from fastapi.testclient import TestClient

import shapespace.warmup
from app.main import create_app
from app.settings import Settings
from tests.shapes import load_mesh

ROOT = Path(__file__).resolve().parents[1]
HAND = ROOT.parent / "shared" / "data" / "meshes" / "hand"


def free_port() -> int:
    import socket

    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def metric(text: str, name: str) -> float:
    found = re.search(rf"^{re.escape(name)}(?:{{[^}}]*}})? (\S+)$", text, re.M)
    assert found, f"{name} is not in /metrics:\n{text[:2000]}"
    return float(found.group(1))


def wait_ready(client, timeout: float = 10.0):
    deadline = time.monotonic() + timeout
    while True:
        r = client.get("/readyz")
        if r.status_code == 200 or time.monotonic() > deadline:
            return r
        time.sleep(0.02)


def test_readyz_is_503_until_the_warm_up_has_run(monkeypatch):
    release = threading.Event()
    entered = threading.Event()
    main_thread = threading.get_ident()
    threads = []

    def slow_warm_up() -> float:
        threads.append(threading.get_ident())
        entered.set()
        assert release.wait(20), "the test never released the warm-up"
        return 1.25

    monkeypatch.setattr(shapespace.warmup, "warm_up", slow_warm_up)
    with TestClient(create_app(Settings()), raise_server_exceptions=False) as c:
        assert entered.wait(10), "the lifespan did not start the warm-up"
        for _ in range(3):
            r = c.get("/readyz")
            assert r.status_code == 503, r.text
            assert r.headers["content-type"] == "application/problem+json"
            assert r.headers["retry-after"] == "1"
            body = r.json()
            assert body["type"].endswith(":not-ready") and body["status"] == 503
            assert "compiling the kernels" in body["detail"]
            assert c.get("/healthz").json() == {"status": "ok"}  # liveness answers meanwhile
        text = c.get("/metrics").text
        assert metric(text, "shapespace_ready") == 0
        assert metric(text, "shapespace_warmup_seconds") == 0
        release.set()
        r = wait_ready(c)
        assert r.status_code == 200, r.text
        assert r.json() == {"status": "ready", "warmup_seconds": 1.25}
        text = c.get("/metrics").text
        assert metric(text, "shapespace_ready") == 1
        assert metric(text, "shapespace_warmup_seconds") == 1.25
    assert threads and threads[0] != main_thread, "the warm-up must run off the event loop's thread"


def test_a_failed_warm_up_leaves_the_worker_live_and_not_ready(monkeypatch):
    def broken() -> float:
        raise RuntimeError("no cache directory")

    monkeypatch.setattr(shapespace.warmup, "warm_up", broken)
    with TestClient(create_app(Settings()), raise_server_exceptions=False) as c:
        deadline = time.monotonic() + 10
        while "failed" not in (r := c.get("/readyz")).json()["detail"] and time.monotonic() < deadline:
            time.sleep(0.02)
        assert r.status_code == 503 and "RuntimeError: no cache directory" in r.json()["detail"], r.text
        assert c.get("/healthz").status_code == 200
        assert metric(c.get("/metrics").text, "shapespace_ready") == 0


def test_without_the_lifespan_the_app_is_not_ready():
    c = TestClient(create_app(Settings()), raise_server_exceptions=False)  # not entered: no lifespan
    r = c.get("/readyz")
    assert r.status_code == 503 and "has not started" in r.json()["detail"]


def test_readyz_is_open_without_an_api_key(monkeypatch):
    monkeypatch.setattr(shapespace.warmup, "warm_up", lambda: 0.5)
    with TestClient(create_app(Settings(api_keys=["k1"])), raise_server_exceptions=False) as c:
        assert c.get("/v1/info").status_code == 401
        assert wait_ready(c).status_code == 200


# -- a real worker compiling its kernels --------------------------------------------------------


def _hand_body(frames: int = 40) -> dict:
    v0, faces = load_mesh(HAND / "0.off")
    v1, _ = load_mesh(HAND / "10.off")
    return {"faces": faces.tolist(), "pose0": v0.tolist(), "pose1": v1.tolist(), "frames": frames,
            "format": "ndjson", "method": "lsq", "iterations": 1}


CONTROL = textwrap.dedent("""
    import json, sys, time
    import numpy as np
    from shapespace import MeshMorph
    body = json.load(sys.stdin)
    times = np.linspace(0, 1, body["frames"])
    out = []
    for _ in range(2):
        start = time.perf_counter()
        MeshMorph(body["faces"], body["pose0"], body["pose1"], method="lsq", iterations=1)(times)
        out.append(time.perf_counter() - start)
    print(json.dumps(out))
""")


@pytest.fixture
def fresh_cache_env(tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("SHAPESPACE_")}
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "numba-cache")
    return env


def test_a_fresh_worker_is_ready_only_after_compiling_and_no_request_pays_for_it(fresh_cache_env, tmp_path):
    import json

    body = _hand_body()
    # the control: the same morph in a fresh process, no warm-up, an empty cache
    control = subprocess.run([sys.executable, "-c", CONTROL], input=json.dumps(body), capture_output=True,
                             text=True, cwd=ROOT, env=fresh_cache_env, timeout=300)
    assert control.returncode == 0, control.stderr
    cold_first, cold_second = json.loads(control.stdout)
    assert cold_first > 2 * cold_second, (f"without the warm-up the first morph ({cold_first:.3f} s) should pay "
                                          f"the compile against the second ({cold_second:.3f} s)")

    fresh_cache_env["NUMBA_CACHE_DIR"] = str(tmp_path / "numba-cache-server")  # empty again
    # numba says in the log whenever it compiles a kernel into the cache (unbuffered, so at once)
    fresh_cache_env.update(NUMBA_DEBUG_CACHE="1", PYTHONUNBUFFERED="1")
    port = free_port()
    log = open(tmp_path / "server.log", "wb")
    proc = subprocess.Popen([sys.executable, "-m", "uvicorn", "app.main:app", "--host", "127.0.0.1",
                             "--port", str(port), "--log-level", "warning"], cwd=ROOT, env=fresh_cache_env,
                            stdout=log, stderr=subprocess.STDOUT)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 120
        statuses = []
        while time.monotonic() < deadline:
            assert proc.poll() is None, (tmp_path / "server.log").read_text()
            try:
                live = httpx.get(base + "/healthz", timeout=2)
                ready = httpx.get(base + "/readyz", timeout=2)
            except httpx.TransportError:
                time.sleep(0.05)
                continue
            assert live.json() == {"status": "ok"}
            statuses.append(ready.status_code)
            if ready.status_code == 200:
                break
            assert ready.status_code == 503 and ready.headers["content-type"] == "application/problem+json"
            time.sleep(0.05)
        assert statuses and statuses[-1] == 200, f"not ready within 120 s: {statuses[-5:]}"
        assert statuses[0] == 503, "a worker with an empty numba cache answered ready before compiling"
        warmup_seconds = ready.json()["warmup_seconds"]
        text = httpx.get(base + "/metrics", timeout=10).text
        assert metric(text, "shapespace_ready") == 1
        assert metric(text, "shapespace_warmup_seconds") == pytest.approx(warmup_seconds, abs=1e-3)
        assert warmup_seconds > 0.5, "an empty cache cannot compile every kernel this fast"

        def compiled() -> int:
            return (tmp_path / "server.log").read_text().count("[cache] data saved to")

        before = compiled()
        assert before > 0, "the warm-up compiled nothing into the empty cache"
        took = []
        with httpx.Client(base_url=base, timeout=120) as client:
            for _ in range(2):
                start = time.perf_counter()
                r = client.post("/v1/meshes/morph", json=body)
                assert r.status_code == 200, r.text
                assert r.text.count('"type":"frame"') == body["frames"]
                took.append(time.perf_counter() - start)
        first, second = took
        print(f"warm-up {warmup_seconds:.2f} s; served first morph {first * 1000:.0f} ms, second "
              f"{second * 1000:.0f} ms; control without warm-up {cold_first * 1000:.0f} / {cold_second * 1000:.0f} ms")
        assert compiled() == before, "a morph after /readyz compiled a kernel the warm-up left out"
        assert first < cold_first / 2, (f"the first morph of a ready worker took {first:.3f} s, as long as one "
                                        f"that compiles ({cold_first:.3f} s)")
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()


@pytest.mark.parametrize("backend, library", [("cholmod", "libopenblas.so.0"), ("cholmod", "bundled"),
                                              ("colamd", None)])
def test_the_ready_line_says_what_the_factorisations_call(monkeypatch, caplog, backend, library):
    """An operator reads in the worker's log what its cold factorisations run on, and how to get
    the faster BLAS when CHOLMOD calls its wheel's reference BLAS (about 2.7 times slower)."""
    import shapespace.blas
    import shapespace.lsq

    name = shapespace.blas.BUNDLED if library == "bundled" else library
    monkeypatch.setattr(shapespace.lsq, "default_backend", lambda: backend)
    monkeypatch.setattr(shapespace.lsq, "BLAS", name)
    caplog.set_level("INFO", logger="app")
    with TestClient(create_app(Settings()), raise_server_exceptions=False) as c:
        assert wait_ready(c).status_code == 200
    ready = [r for r in caplog.records if r.name == "app" and "kernels ready" in r.getMessage()]
    assert len(ready) == 1 and ready[0].levelname == "INFO"
    line = ready[0].getMessage()
    if backend == "colamd":
        assert "lsq factorises with colamd (scipy's SuperLU: sksparse-minimal is not installed)" in line
    else:
        assert f"lsq factorises with cholmod calling {'its ' if library == 'bundled' else ''}{name}" in line
    assert ("apt-get install libopenblas0-pthread" in line) == (library == "bundled"), line
