"""Hardening, second pass: a client that never reads its answer frees its morph slot, and a 503's
Retry-After counts how long the slots have been held.

The live test runs its own ``python -m app.main`` (`bench.load.Server`) with one slot and a short
write timeout; the client's receive buffer is made small so that the server's writes stop being
taken after a few hundred kilobytes.
"""

from __future__ import annotations

import json
import socket
import time

import anyio
import httpx
import pytest

from app.admission import Admission, Overloaded
from bench.load import Server
from tests.shapes import fold, grid_sheet
from tests.test_hardening import SKELETON, _addr
from tests.test_ops_admission import gauge, wait_until

WRITE_TIMEOUT = 2.0


@pytest.fixture(scope="module")
def stalling():
    env = {"SHAPESPACE_MAX_CONCURRENT_MORPHS": "1", "SHAPESPACE_QUEUE_TIMEOUT_SECONDS": "20",
           "SHAPESPACE_STREAM_WRITE_TIMEOUT_SECONDS": str(WRITE_TIMEOUT)}
    with Server(workers=1, env=env) as server:
        yield server


def _unread(base: str, body: bytes, path: str) -> socket.socket:
    """A connection that sends a morph request and then reads nothing (a 4 KiB receive buffer)."""
    s = socket.socket()
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    s.connect(_addr(base))
    s.sendall(f"POST {path} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
              f"Content-Length: {len(body)}\r\n\r\n".encode() + body)
    return s


def _rest(s: socket.socket, timeout: float) -> bytes:
    """Everything the server still sends until it closes the connection (or `timeout` passes)."""
    s.settimeout(timeout)
    out = b""
    try:
        while chunk := s.recv(1 << 20):
            out += chunk
    except OSError:
        pass
    return out


def test_a_stream_nobody_reads_ends_and_frees_its_slot(stalling):
    verts, faces = grid_sheet(99, 99)  # 10,000 vertices x 2,000 frames: about 600 MB of ndjson
    body = json.dumps({"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
                       "frames": 2000, "format": "ndjson"}).encode()
    stalled = _unread(stalling.base, body, "/v1/meshes/morph")
    try:
        wait_until(lambda: gauge(stalling, "shapespace_morphs_in_flight") == 1)
        start = time.monotonic()
        r = httpx.post(stalling.base + "/v1/skeletons/morph", json=SKELETON, timeout=60)
        waited = time.monotonic() - start
        # the write that stalls waits WRITE_TIMEOUT; the buffers fill within a few frames before it
        assert r.status_code == 200 and waited < WRITE_TIMEOUT + 8, (r.status_code, waited, r.text[:300])
        rest = _rest(stalled, 20)  # what was buffered, then the server closes the connection
    finally:
        stalled.close()
    assert rest.startswith(b"HTTP/1.1 200") and b'"type":"end"' not in rest, rest[:200]
    assert len(rest) < 100 * 2**20, len(rest)  # ended long before its 600 MB
    assert any("stream_write_timeout_seconds" in str(r.get("message", "")) for r in stalling.log_records())


@pytest.mark.slow
def test_a_slow_steady_reader_of_large_frames_is_not_cut():
    """Frames of 7 MB read at 0.6 MB/s: each write is a 1 MiB slice, taken within the timeout. Before,
    a frame was one write, and the wait for its 3 MB beyond the kernel's buffers (5 s) passed the 3 s
    timeout: the stream was cut while the client was reading."""
    verts, faces = grid_sheet(399, 399)  # 160,000 vertices: about 7.1 MB of ndjson a frame
    body = json.dumps({"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
                       "frames": 50, "format": "ndjson", "method": "linear"}).encode()
    with Server(workers=1, env={"SHAPESPACE_STREAM_WRITE_TIMEOUT_SECONDS": "3"}) as server:
        s = _unread(server.base, body, "/v1/meshes/morph")
        try:
            s.settimeout(30)
            first = s.recv(1 << 16)
            assert first.startswith(b"HTTP/1.1 200"), first[:200]
            got, start = len(first), time.monotonic()
            while time.monotonic() - start < 16:
                chunk = s.recv(1 << 16)
                assert chunk, f"cut after {got:,} bytes and {time.monotonic() - start:.1f} s"
                got += len(chunk)
                time.sleep(max(0.0, got / 0.6e6 - (time.monotonic() - start)))  # 0.6 MB/s
        finally:
            s.close()
        assert got > 5e6


def test_retry_after_counts_the_time_the_slots_have_been_held():
    held = 1.5

    async def main() -> int:
        admission = Admission(slots=1, queue_size=1, timeout=0.5)
        ticket = await admission.acquire()
        await anyio.sleep(held - 0.5)
        try:
            await admission.acquire()
        except Overloaded as exc:
            return int(exc.headers["Retry-After"])
        finally:
            ticket.release()
        raise AssertionError("the second request got a slot that was held")

    # the slot has been held `held` s and nothing was released yet: 1 s (the initial average) is
    # too short; a request held that long is expected to take at least as long again
    assert anyio.run(main) >= held


# -- bodies nobody reads ------------------------------------------------------------------------------

UNREAD = [b"GET /healthz", b"GET /v1/info", b"GET /nowhere", b"DELETE /v1/meshes/morph", b"POST /healthz"]


def _answered_and_closed(base: str, start: bytes) -> bytes:
    """Send `start` with a large Content-Length and a first few body bytes, keep trickling, and return
    what the server sent until it closed the connection (AssertionError if it kept it open)."""
    s = socket.create_connection(_addr(base), timeout=10)
    try:
        s.sendall(start + b" HTTP/1.1\r\nHost: x\r\nContent-Length: 1000000\r\n\r\n" + b"x" * 10)
        s.settimeout(0.2)
        out, deadline = b"", time.monotonic() + 5
        while time.monotonic() < deadline:
            try:
                s.sendall(b"x")  # a byte now and then: each used to keep the connection open
            except OSError:
                return out
            try:
                chunk = s.recv(65536)
            except TimeoutError:
                continue
            except OSError:
                return out
            if not chunk:
                return out
            out += chunk
        raise AssertionError(f"{start!r}: the connection is still open after its answer {out[:100]!r}")
    finally:
        s.close()


@pytest.mark.parametrize("start", UNREAD, ids=lambda s: s.decode())
def test_an_answer_before_the_body_is_read_closes_the_connection(server, start):
    answer = _answered_and_closed(server, start)
    assert answer.startswith(b"HTTP/1.1 ") and b"connection: close" in answer.lower(), answer[:300]


def test_a_keyless_request_on_a_keyed_server_closes_the_connection():
    with Server(workers=1, env={"SHAPESPACE_API_KEYS": "k1"}) as keyed:
        answer = _answered_and_closed(keyed.base, b"POST /v1/meshes/morph")
        assert answer.startswith(b"HTTP/1.1 401") and b"connection: close" in answer.lower(), answer[:300]
        # a request that reads its body keeps its connection
        with httpx.Client(base_url=keyed.base, headers={"x-api-key": "k1"}) as client:
            first = client.post("/v1/skeletons/morph", json=SKELETON, timeout=30)
            assert first.status_code == 200 and first.headers.get("connection") != "close"


# -- a worker killed ------------------------------------------------------------------------------------


def test_a_killed_workers_gauges_leave_metrics():
    import signal

    import psutil

    verts, faces = grid_sheet(99, 99)
    body = json.dumps({"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
                       "frames": 2000, "format": "ndjson"}).encode()
    with Server(workers=2, env={"SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS": "1"}) as server:
        held = _unread(server.base, body, "/v1/meshes/morph")  # one morph in flight in one of the workers
        try:
            wait_until(lambda: gauge(server, "shapespace_morphs_in_flight") == 1)
            port = held.getsockname()[1]
            serving = [w for w in psutil.Process(server.pid).children()
                       if any(c.raddr and c.raddr.port == port for c in w.net_connections())]
            assert len(serving) == 1
            serving[0].send_signal(signal.SIGKILL)  # as the OOM killer does
            wait_until(lambda: sum(w.pid != serving[0].pid and w.status() != psutil.STATUS_ZOMBIE
                                   for w in psutil.Process(server.pid).children()) == 2, timeout=60)
        finally:
            held.close()
        # before: shapespace_morphs_in_flight stayed 1 with nothing running, for the life of the server
        wait_until(lambda: gauge(server, "shapespace_morphs_in_flight") == 0, timeout=20)
