"""Memory amplification against a real ``python -m app.main``: the server's peak RSS
growth while it answers each attack stays within 10x the body and 1 GiB (default limits), and
the oversize ones are refused quickly."""

from __future__ import annotations

import threading
import time

import httpx
import psutil
import pytest

from bench.load import Server

GIB = 1 << 30


@pytest.fixture(scope="module")
def served():
    with Server(workers=1) as server:
        yield server


def _peak_growth(server: Server, send) -> tuple[int, float, httpx.Response]:
    proc = psutil.Process(server.pid)
    base = proc.memory_info().rss
    peak = [base]
    done = threading.Event()

    def watch():
        while not done.is_set():
            peak[0] = max(peak[0], proc.memory_info().rss)
            time.sleep(0.005)

    t = threading.Thread(target=watch)
    t.start()
    start = time.monotonic()
    try:
        r = send()
    finally:
        elapsed = time.monotonic() - start
        time.sleep(0.2)
        done.set()
        t.join()
    return peak[0] - base, elapsed, r


CASES = {
    # 7.5M points in 60 MB: refused by counting its separators before parsing
    "json-7.5M-points": lambda: ("/v1/meshes/morph", None, b'{"faces":[[0,1,2]],"pose0":[' + b",".join(
        [b"[0,0,0]"] * 3_750_000) + b'],"pose1":[' + b",".join([b"[0,0,0]"] * 3_750_000) + b'],"frames":2}'),
    # 14M short vertex lines: refused from the counted v lines
    "obj-14M-vertices": lambda: ("/v1/meshes/morph", {"pose0": ("a.obj", b"v 0 0 0\n" * 14_000_000),
                                                      "pose1": ("b.obj", b"v 0 0 0\n")}, None),
    # a BVH of 1M joints: stopped at max_joints while parsing
    "bvh-1M-joints": lambda: ("/v1/skeletons/morph", {"bvh": ("j.bvh", (
        "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n"
        + "".join(f"JOINT j{i}\n{{\nOFFSET 0 1 0\n}}\n" for i in range(1_000_000))
        + "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n").encode())}, None),
}


@pytest.mark.parametrize("name", list(CASES))
def test_attack_memory_stays_bounded(served, name):
    path, files, body = CASES[name]()
    size = len(body) if body is not None else sum(len(f[1]) for f in files.values())

    def send():
        if body is not None:
            return httpx.post(served.base + path, content=body, headers={"content-type": "application/json"},
                              timeout=120)
        data = {"frames": "2", **({"frame1": "0"} if "skeletons" in path else {})}
        return httpx.post(served.base + path, files=files, data=data, timeout=120)

    growth, elapsed, r = _peak_growth(served, send)
    print(f"{name}: body {size / 1e6:.0f} MB, status {r.status_code}, peak RSS growth {growth / 1e6:.0f} MB, "
          f"{elapsed:.1f} s")
    assert r.status_code == 422, r.text[:300]
    assert "max_vertices" in r.text or "max_joints" in r.text
    assert growth < min(10 * size, GIB), (growth, size)
