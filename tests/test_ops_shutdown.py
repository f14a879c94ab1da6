"""Graceful shutdown of a real ``python -m app.main`` (loopback, one worker).

SIGTERM during a slow stream: the server stops accepting connections, the stream goes on to
its end record, and the process finishes within SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS. With a
timeout shorter than the stream, the stream is cut (no end record) when the timeout runs out
and the process still exits promptly. (With one worker, uvicorn re-raises the signal once it
has shut down cleanly, so the exit status is "terminated by SIGTERM"; with several workers
the supervisor exits 0.)
"""

from __future__ import annotations

import json
import signal
import time

import httpx
import pytest

from bench.load import Server
from tests.shapes import fold, grid_sheet

CLEAN = (0, -signal.SIGTERM)


def slow_request(frames: int) -> dict:
    verts, faces = grid_sheet(99, 99)  # 10,000 vertices: tens of ms per frame
    return {"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
            "frames": frames, "format": "ndjson"}


def test_sigterm_lets_a_running_stream_finish():
    frames = 120
    with Server(workers=1, env={"SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS": "30"}) as server:
        with httpx.stream("POST", server.base + "/v1/meshes/morph", json=slow_request(frames), timeout=60) as r:
            lines = r.iter_lines()
            header = json.loads(next(lines))
            first = json.loads(next(lines))
            server.signal(signal.SIGTERM)
            sent = time.monotonic()
            # the listening socket closes at once: new connections are refused (or, for one the
            # kernel queued just before the close, reset unanswered)
            deadline = time.monotonic() + 5
            while True:
                try:
                    httpx.get(server.base + "/healthz", timeout=1)
                except (httpx.ConnectError, httpx.ReadError, httpx.RemoteProtocolError):
                    break
                assert time.monotonic() < deadline, "still accepting connections after SIGTERM"
                time.sleep(0.05)
            rest = [json.loads(line) for line in lines]
        assert header["type"] == "header" and first["index"] == 0
        assert rest[-1] == {"type": "end", "frames": frames}
        assert [f["index"] for f in rest[:-1]] == list(range(1, frames))
        code = server.proc.wait(timeout=30)
        elapsed = time.monotonic() - sent
        assert code in CLEAN, server.log_text()[-2000:]
        assert elapsed < 30
        messages = [rec.get("message", "") for rec in server.log_records()]
        assert any(m.startswith("Finished server process") for m in messages)
        assert any("Waiting for connections to close" in m for m in messages)
        assert not any("timeout graceful shutdown exceeded" in m for m in messages)
        cut = [rec for rec in server.log_records() if rec.get("route") == "/v1/meshes/morph"]
        assert cut and cut[0]["status"] == 200 and cut[0]["client_disconnected"] is False


def test_the_shutdown_timeout_cuts_a_stream_that_runs_too_long():
    with Server(workers=1, env={"SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS": "1"}) as server:
        records = []
        with httpx.stream("POST", server.base + "/v1/meshes/morph", json=slow_request(2000), timeout=60) as r:
            lines = r.iter_lines()
            records.append(json.loads(next(lines)))
            server.signal(signal.SIGTERM)
            sent = time.monotonic()
            with pytest.raises(httpx.HTTPError):
                for line in lines:
                    records.append(json.loads(line))
            cut_after = time.monotonic() - sent
        assert records[-1]["type"] != "end" and len(records) < 2000
        assert 0.5 < cut_after < 10, cut_after
        assert server.proc.wait(timeout=15) in CLEAN
        assert any("timeout graceful shutdown exceeded" in rec.get("message", "") for rec in server.log_records())
