"""Clients that go away: 200 streams cut after a few frames, against a real one-worker
``python -m app.main`` on loopback.

Each stream asks for 500 frames of the 1,515-vertex hand mesh (NDJSON) and is closed by its
client after the header and 3 frames. The server's work must stop with each client: over the
200 streams /v1/stats' frames_decoded grows by far less than 200 x 500 (the bound: 5 %), every
stream is counted as disconnected and none as completed, no slot stays taken, and the
server's resident memory (psutil on the uvicorn pid) comes back to within 20 MiB of where it
was after the warm-up.
"""

from __future__ import annotations

import json
import time
from concurrent.futures import ThreadPoolExecutor

import httpx
import psutil
import pytest

from bench.load import Server, medium_mesh

STREAMS, FRAMES, READ = 200, 500, 3
RSS_BOUND = 20 * 2**20
WORK_BOUND = 0.05


@pytest.fixture(scope="module")
def server():
    with Server(workers=1) as s:
        yield s


def stats(server) -> dict:
    return httpx.get(server.base + "/v1/stats", timeout=30).json()


def cut_streams(server, body: bytes, count: int, workers: int = 4) -> None:
    def one(_):
        with httpx.Client(timeout=60) as client:
            with client.stream("POST", server.base + "/v1/meshes/morph", content=body,
                               headers={"Content-Type": "application/json"}) as r:
                assert r.status_code == 200
                lines = r.iter_lines()
                header = json.loads(next(lines))
                assert header["type"] == "header" and header["frames"] == FRAMES
                for _ in range(READ):
                    assert json.loads(next(lines))["type"] == "frame"

    with ThreadPoolExecutor(workers) as pool:
        list(pool.map(one, range(count)))


def settle(server, disconnected: int, timeout: float = 30.0) -> dict:
    """Stats once `disconnected` streams are counted as such and decoding has stopped."""
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        now = stats(server)
        if now["streams_disconnected"] >= disconnected and last is not None and \
                now["frames_decoded"] == last["frames_decoded"]:
            return now
        last = now
        time.sleep(0.3)
    raise AssertionError(f"the server did not settle: {last}")


def test_200_cut_streams_stop_the_work_and_give_the_memory_back(server):
    faces, pose0, pose1, _, _ = medium_mesh()
    body = json.dumps({"faces": faces.tolist(), "pose0": pose0.tolist(), "pose1": pose1.tolist(),
                       "frames": FRAMES, "format": "ndjson"}).encode()
    proc = psutil.Process(server.pid)
    # warm-up: the same kind of cut streams, and a few whole ones
    cut_streams(server, body, 40)
    for _ in range(3):
        r = httpx.post(server.base + "/v1/meshes/morph", content=body.replace(b'"frames": 500', b'"frames": 20'),
                       headers={"Content-Type": "application/json"}, timeout=60)
        assert r.status_code == 200 and r.text.endswith('{"type":"end","frames":20}\n')
    before = settle(server, 40)
    rss_before = proc.memory_info().rss

    start = time.monotonic()
    cut_streams(server, body, STREAMS)
    after = settle(server, before["streams_disconnected"] + STREAMS)
    elapsed = time.monotonic() - start
    rss_after = proc.memory_info().rss

    decoded = after["frames_decoded"] - before["frames_decoded"]
    print(f"disconnect: {STREAMS} cut streams in {elapsed:.1f} s, frames decoded {decoded} of "
          f"{STREAMS * FRAMES} asked ({decoded / STREAMS:.1f} per stream), RSS {rss_before / 2**20:.1f} -> "
          f"{rss_after / 2**20:.1f} MiB ({(rss_after - rss_before) / 2**20:+.1f} MiB)")
    assert decoded < WORK_BOUND * STREAMS * FRAMES, decoded
    assert decoded >= STREAMS * READ
    assert after["streams_disconnected"] - before["streams_disconnected"] == STREAMS
    assert after["streams_completed"] == before["streams_completed"]
    assert after["streams_started"] - before["streams_started"] == STREAMS
    assert rss_after - rss_before < RSS_BOUND, (rss_before, rss_after)
    text = httpx.get(server.base + "/metrics", timeout=30).text
    assert "shapespace_morphs_in_flight 0.0" in text and "shapespace_morph_queue_waiting 0.0" in text
    assert httpx.get(server.base + "/healthz", timeout=10).json() == {"status": "ok"}
