"""Back-pressure and the compute budget.

`Admission` alone: slots, a FIFO queue that hands freed slots over, 503 only when the queue is
full or the wait runs out, cancellation. The service: a real ``python -m app.main`` with one
slot, a queue of one and a 1 s wait: a morph that holds the slot for its whole stream, a second
that waits and times out (503, Retry-After), a third refused at once (queue full), the slot
back when the client goes away. In process: frames x points over max_work is 422 before any
frame, the exponential method's own candidate budget is 422, and a refused request gives its
slot back.

The real server's queue wait is a window the test must act within: a third request has to
arrive while the second still waits (else it is queued, not refused), and the test has to read
a 24 MB stream to its end before the waiter times out. A fixed 1 s window fails on a loaded
machine, so the wait is derived from a baseline measured first in the same run: one in-process
request of that 24 MB stream (measured 0.2-0.35 s on an idle 2-core machine; the longest step
inside a window, reading that stream over HTTP, took 0.2 s, the third request 0.1 s). The wait
is WINDOW_FACTOR = 10 times the baseline, at least 1 s (2-3.5 s idle, so a margin of 10 or more);
the other waits of these tests (polling, client timeouts) scale with it.
"""

from __future__ import annotations

import json
import threading
import time

import anyio
import httpx
import pytest
import trimesh

from fastapi.testclient import TestClient

from app.admission import Admission, Overloaded
from app.main import create_app
from app.settings import Settings
from bench.load import Server, skeleton_tree
from tests.shapes import fold, grid_sheet

WINDOW_FACTOR = 10

SKELETON = {"parents": [-1, 0, 1], "pose0": [[0, 0, 0], [0, 1, 0], [0, 2, 0]],
            "pose1": [[0, 0, 0], [0, 1, 0], [1, 1, 0]], "frames": 5, "format": "ndjson"}


class Recorder:
    def __init__(self):
        self.changes, self.waits, self.rejections = [], [], []

    def admission_changed(self, running, waiting):
        self.changes.append((running, waiting))

    def admission_waited(self, seconds):
        self.waits.append(seconds)

    def admission_rejected(self, reason):
        self.rejections.append(reason)


def test_slots_queue_and_handover():
    async def main():
        rec = Recorder()
        gate = Admission(2, 2, 5.0, rec)
        a, b = await gate.acquire(), await gate.acquire()
        assert {a.slot, b.slot} == {0, 1} and gate.running == 2
        order = []

        async def wait(name):
            ticket = await gate.acquire()
            order.append((name, ticket.slot))
            return ticket

        async with anyio.create_task_group() as tg:
            tg.start_soon(wait, "c")
            await anyio.sleep(0.01)
            tg.start_soon(wait, "d")
            await anyio.sleep(0.01)
            assert gate.waiting == 2
            with pytest.raises(Overloaded) as refused:
                await gate.acquire()
            assert refused.value.reason == "queue_full" and refused.value.status == 503
            assert int(refused.value.headers["Retry-After"]) >= 1
            b.release()
            b.release()  # idempotent
            await anyio.sleep(0.01)
            assert order == [("c", b.slot)] and gate.running == 2 and gate.waiting == 1
            a.release()
        assert order == [("c", b.slot), ("d", a.slot)]
        assert rec.rejections == ["queue_full"] and len(rec.waits) == 2
        assert rec.changes[-1] == (2, 0)

    anyio.run(main)


def test_the_wait_runs_out():
    async def main():
        rec = Recorder()
        gate = Admission(1, 4, 0.2, rec)
        held = await gate.acquire()
        start = time.monotonic()
        with pytest.raises(Overloaded) as refused:
            await gate.acquire()
        assert 0.15 < time.monotonic() - start < 2
        assert refused.value.reason == "timeout" and "queue_timeout_seconds" in refused.value.detail
        assert gate.waiting == 0 and gate.running == 1
        held.release()
        assert gate.running == 0
        again = await gate.acquire()
        assert again.slot == held.slot
        assert rec.rejections == ["timeout"]

    anyio.run(main)


def test_no_queue_means_503_at_once_and_cancelled_waiters_leave():
    async def main():
        gate = Admission(1, 0, 5.0)
        held = await gate.acquire()
        with pytest.raises(Overloaded):
            await gate.acquire()
        gate.queue_size = 1
        with anyio.move_on_after(0.05):
            await gate.acquire()
        assert gate.waiting == 0
        held.release()
        assert gate.running == 0

    anyio.run(main)


def test_retry_after_follows_the_hold_time_and_the_queue():
    gate = Admission(2, 10, 1.0)
    gate._hold = 4.0
    assert gate.retry_after() == 2
    gate._waiters.extend([object()] * 3)
    assert gate.retry_after() == 8
    gate._hold = 1e6
    assert gate.retry_after() == 120


# -- in process -------------------------------------------------------------------------------


def mesh_body(frames: int, n: int = 10, **extra) -> dict:
    verts, faces = grid_sheet(n, n)
    return {"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.0).tolist(),
            "frames": frames, **extra}


def test_work_over_the_budget_is_422_before_any_frame(make_client):
    c = make_client(max_work=121 * 10, max_concurrent_morphs=1, morph_queue_size=0)
    assert c.post("/v1/meshes/morph", json=mesh_body(10)).status_code == 200
    before = c.get("/v1/stats").json()
    r = c.post("/v1/meshes/morph", json=mesh_body(11, format="ndjson"))
    assert r.status_code == 422 and r.headers["content-type"] == "application/problem+json"
    problem = r.json()
    assert problem["type"] == "urn:shapespace:problem:work-budget-exceeded"
    assert "11 frames of 121 vertices" in problem["detail"] and "max_work" in problem["detail"]
    assert problem["errors"][0]["field"] == "frames"
    after = c.get("/v1/stats").json()
    assert after["streams_started"] == before["streams_started"]
    assert after["frames_decoded"] == before["frames_decoded"]
    skeleton = c.post("/v1/skeletons/morph", json={**SKELETON, "frames": 1000})
    assert skeleton.status_code == 422 and "joint-frames" in skeleton.json()["detail"]
    # the refused requests gave their slot back (one slot, no queue)
    assert c.app.state.admission.running == 0
    assert c.post("/v1/meshes/morph", json=mesh_body(10)).status_code == 200


def test_the_exponential_candidate_budget_is_422(client):
    sphere = trimesh.creation.icosphere(subdivisions=1)
    body = {"faces": sphere.faces.tolist(), "pose0": sphere.vertices.tolist(),
            "pose1": (sphere.vertices * 1.2).tolist(), "frames": 3, "method": "exponential"}
    r = client.post("/v1/meshes/morph", json=body)
    assert r.status_code == 422
    assert r.json()["type"] == "urn:shapespace:problem:budget-exceeded"
    assert client.app.state.admission.running == 0


def test_bad_requests_give_their_slot_back(make_client):
    c = make_client(max_concurrent_morphs=1, morph_queue_size=0)
    bad = [b"{", b'{"frames": 3}', json.dumps(mesh_body(3, method="polygon")).encode(),
           json.dumps({**SKELETON, "parents": [1, 2, 0]}).encode()]
    for body in bad * 3:
        r = c.post("/v1/meshes/morph", content=body, headers={"Content-Type": "application/json"})
        assert 400 <= r.status_code < 500, r.text
    assert c.post("/v1/meshes/morph", content=b"x", headers={"Content-Type": "text/plain"}).status_code == 415
    assert c.app.state.admission.running == 0
    assert c.post("/v1/skeletons/morph", json=SKELETON).status_code == 200


# -- a real server with one slot --------------------------------------------------------------


def big_skeleton_request() -> dict:
    """10,000 joints, 40 frames: about 600 kB of NDJSON a frame, 24 MB in all."""
    parents, pose0, pose1 = skeleton_tree(10_000)
    return {"parents": parents, "pose0": pose0.tolist(), "pose1": pose1.tolist(), "frames": 40, "format": "ndjson"}


def baseline_seconds() -> float:
    """The faster of two in-process requests of the big skeleton stream, after an untimed one."""
    import logging

    body = big_skeleton_request()
    logging.disable(logging.INFO)
    try:
        with TestClient(create_app(Settings()), raise_server_exceptions=False) as c:
            timed = []
            for i in range(3):
                start = time.perf_counter()
                r = c.post("/v1/skeletons/morph", json=body)
                assert r.status_code == 200 and r.text.endswith('{"type":"end","frames":40}\n')
                timed.append(time.perf_counter() - start)
    finally:
        logging.disable(logging.NOTSET)
    return min(timed[1:])


@pytest.fixture(scope="module")
def window():
    """The server's queue wait (s), from the baseline."""
    base = baseline_seconds()
    wait = max(1.0, WINDOW_FACTOR * base)
    print(f"admission: baseline {base:.3f} s, queue wait {wait:.2f} s")
    return wait


@pytest.fixture(scope="module")
def one_slot(window):
    env = {"SHAPESPACE_MAX_CONCURRENT_MORPHS": "1", "SHAPESPACE_MORPH_QUEUE_SIZE": "1",
           "SHAPESPACE_QUEUE_TIMEOUT_SECONDS": f"{window:g}"}
    with Server(workers=1, env=env) as server:
        yield server


def gauge(server: Server, name: str) -> float:
    for line in httpx.get(server.base + "/metrics", timeout=30).text.splitlines():
        if line.startswith(name + " ") or line.startswith(name + "{"):
            return float(line.rsplit(" ", 1)[1])
    return 0.0


def wait_until(predicate, timeout: float = 20.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def test_a_stream_holds_its_slot_waiters_time_out_and_a_full_queue_is_503(one_slot, window):
    verts, faces = grid_sheet(99, 99)
    slow = {"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
            "frames": 2000, "format": "ndjson"}
    url = one_slot.base + "/v1/skeletons/morph"
    guard = 30 + 10 * window  # client timeouts and polling: against hangs only
    results = {}
    with httpx.stream("POST", one_slot.base + "/v1/meshes/morph", json=slow, timeout=guard) as holder:
        assert holder.status_code == 200
        lines = holder.iter_lines()  # (kept: a discarded iterator closes the connection)
        next(lines)  # the header: the stream runs and holds the only slot
        assert gauge(one_slot, "shapespace_morphs_in_flight") == 1

        def queued():
            start = time.monotonic()
            r = httpx.post(url, json=SKELETON, timeout=guard)
            results["queued"] = (r, time.monotonic() - start)

        waiter = threading.Thread(target=queued)
        waiter.start()
        wait_until(lambda: gauge(one_slot, "shapespace_morph_queue_waiting") == 1, guard)
        full_at = time.monotonic()
        full = httpx.post(url, json=SKELETON, timeout=guard)
        print(f"admission: the third request was answered {time.monotonic() - full_at:.3f} s after the "
              f"waiter was seen (window {window:.2f} s)")
        waiter.join(guard)
    assert full.status_code == 503 and full.headers["content-type"] == "application/problem+json"
    assert int(full.headers["retry-after"]) >= 1
    assert full.json()["type"] == "urn:shapespace:problem:overloaded" and "morph_queue_size" in full.json()["detail"]
    timed_out, waited = results["queued"]
    assert timed_out.status_code == 503 and "queue_timeout_seconds" in timed_out.json()["detail"]
    assert int(timed_out.headers["retry-after"]) >= 1
    assert 0.9 * window < waited < window + guard, (waited, window)
    # the client of the stream went away: the slot comes back
    wait_until(lambda: gauge(one_slot, "shapespace_morphs_in_flight") == 0, guard)
    r = httpx.post(url, json=SKELETON, timeout=guard)
    assert r.status_code == 200 and r.text.endswith('{"type":"end","frames":5}\n')
    text = httpx.get(one_slot.base + "/metrics", timeout=30).text
    assert 'shapespace_morphs_rejected_total{reason="queue_full"} 1.0' in text
    assert 'shapespace_morphs_rejected_total{reason="timeout"} 1.0' in text
    assert 'shapespace_errors_total{kind="overloaded",route="/v1/skeletons/morph"} 2.0' in text


def test_a_waiter_gets_the_slot_when_the_stream_ends(one_slot, window):
    # 10,000 joints: each frame is about 600 kB of NDJSON, so 40 frames fill the socket buffers
    # and the server waits for this client to read (holding the slot); decoding them is quick.
    big = big_skeleton_request()
    guard = 30 + 10 * window
    results = {}
    with httpx.stream("POST", one_slot.base + "/v1/skeletons/morph", json=big, timeout=guard) as holder:
        lines = holder.iter_lines()
        next(lines)

        def queued():
            results["r"] = httpx.post(one_slot.base + "/v1/skeletons/morph", json=SKELETON, timeout=guard)

        waiter = threading.Thread(target=queued)
        waiter.start()
        wait_until(lambda: gauge(one_slot, "shapespace_morph_queue_waiting") == 1, guard)
        read_from = time.monotonic()
        rest = list(lines)  # read the stream to its end: the slot goes to the waiter
        print(f"admission: the rest of the stream read in {time.monotonic() - read_from:.3f} s "
              f"(window {window:.2f} s)")
    waiter.join(guard)
    assert json.loads(rest[-1]) == {"type": "end", "frames": 40}
    assert results["r"].status_code == 200
    assert gauge(one_slot, "shapespace_morph_queue_wait_seconds_count") >= 1
