"""Structured access logs and Prometheus metrics.

In process: every request writes one JSON line (request id, method, route template, status,
duration, bytes, disconnect flag) and the request id comes back in X-Request-ID; /metrics has
the counters and histograms. Against a real ``python -m app.main`` (loopback, one worker):
every line the server writes is JSON, uvicorn's own access log is off, a complete stream logs
exactly the bytes the client got, and a stream the client cuts logs client_disconnected with
fewer bytes than the whole, and is counted by the metrics.
"""

from __future__ import annotations

import json
import re
import time

import httpx
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings
from bench.load import Server
from tests.shapes import fold, grid_sheet

SKELETON = {"parents": [-1, 0, 1], "pose0": [[0, 0, 0], [0, 1, 0], [0, 2, 0]],
            "pose1": [[0, 0, 0], [0, 1, 0], [1, 1, 0]], "frames": 5}
ACCESS_KEYS = {"ts", "level", "logger", "message", "request_id", "method", "route", "path", "status", "duration_ms",
               "ttfb_ms", "request_bytes", "response_bytes", "client_disconnected", "client", "pid"}


def access_lines(text: str) -> list[dict]:
    out = []
    for line in text.splitlines():
        if line.startswith("{") and '"logger":"app.access"' in line:
            out.append(json.loads(line))
    return out


def metric(text: str, name: str, **labels) -> float:
    """The value of one sample of the exposition text (0 when absent)."""
    pattern = re.compile(rf"^{re.escape(name)}(\{{(.*)\}})? (\S+)$")
    total = 0.0
    for line in text.splitlines():
        m = pattern.match(line)
        if m and all(f'{k}="{v}"' in (m.group(2) or "") for k, v in labels.items()):
            total += float(m.group(3))
    return total


def test_one_json_line_per_request_with_the_request_id(client, capsys):
    capsys.readouterr()
    r = client.post("/v1/skeletons/morph", json=SKELETON, headers={"X-Request-ID": "trace-42.a:b"})
    assert r.status_code == 200 and r.headers["x-request-id"] == "trace-42.a:b"
    (line,) = access_lines(capsys.readouterr().err)
    assert set(line) == ACCESS_KEYS
    assert line["request_id"] == "trace-42.a:b" and line["level"] == "info"
    assert (line["method"], line["route"], line["path"], line["status"]) == ("POST", "/v1/skeletons/morph",
                                                                             "/v1/skeletons/morph", 200)
    assert line["request_bytes"] == len(r.request.content)
    assert line["response_bytes"] == len(r.content)
    assert line["client_disconnected"] is False
    assert 0 <= line["ttfb_ms"] <= line["duration_ms"]


@pytest.mark.parametrize("given", [None, "", "has space", "x" * 129, "caf\u00e9", "new\nline"])
def test_a_missing_or_unsafe_request_id_is_replaced(client, capsys, given):
    headers = {} if given is None else {"X-Request-ID": given.encode("utf-8")}
    capsys.readouterr()
    r = client.get("/healthz", headers=headers)
    rid = r.headers["x-request-id"]
    assert re.fullmatch(r"[0-9a-f]{32}", rid)
    (line,) = access_lines(capsys.readouterr().err)
    assert line["request_id"] == rid


def test_generated_request_ids_differ(client):
    ids = {client.get("/healthz").headers["x-request-id"] for _ in range(20)}
    assert len(ids) == 20


def test_routes_are_named_by_template_and_refusals_are_logged(make_client, capsys):
    c = make_client(max_body_bytes=100)
    capsys.readouterr()
    assert c.get("/v1/no/such/thing").status_code == 404
    r = c.post("/v1/meshes/morph", content=b"x" * 200, headers={"Content-Type": "application/json"})
    assert r.status_code == 413
    lines = access_lines(capsys.readouterr().err)
    assert [(x["route"], x["status"]) for x in lines] == [("unmatched", 404), ("/v1/meshes/morph", 413)]
    assert lines[0]["path"] == "/v1/no/such/thing"


def test_access_log_can_be_turned_off(make_client, capsys):
    c = make_client(access_log=False)
    capsys.readouterr()
    assert c.get("/healthz").status_code == 200
    assert access_lines(capsys.readouterr().err) == []
    c2 = make_client()  # the setting is per app
    assert c2.get("/healthz").status_code == 200
    assert c.get("/healthz").status_code == 200
    assert len(access_lines(capsys.readouterr().err)) == 1


def test_an_unexpected_failure_is_a_500_problem_with_the_request_id(capsys):
    app = create_app(Settings())

    async def boom():
        raise RuntimeError("internal detail that must not leak")

    app.add_api_route("/v1/boom", boom)
    with TestClient(app, raise_server_exceptions=False) as c:
        capsys.readouterr()
        r = c.get("/v1/boom", headers={"X-Request-ID": "req-500"})
        assert r.status_code == 500 and r.headers["content-type"] == "application/problem+json"
        assert r.headers["x-request-id"] == "req-500" and "internal detail" not in r.text
        (line,) = access_lines(capsys.readouterr().err)
        assert line["status"] == 500 and line["error"] == "RuntimeError" and line["request_id"] == "req-500"
        text = c.get("/metrics").text
    assert metric(text, "shapespace_errors_total", kind="server") == 1


def test_metrics_count_requests_frames_streams_bytes_and_latency(client):
    for fmt in ("json", "ndjson", "f32", "glb"):
        assert client.post("/v1/skeletons/morph", json={**SKELETON, "format": fmt}).status_code == 200
    assert client.post("/v1/skeletons/morph", json={**SKELETON, "frames": 1}).status_code == 422
    r = client.get("/metrics")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/plain")
    text = r.text
    route = "/v1/skeletons/morph"
    assert metric(text, "shapespace_requests_total", method="POST", route=route, status="200") == 4
    assert metric(text, "shapespace_requests_total", method="POST", route=route, status="422") == 1
    assert metric(text, "shapespace_frames_decoded_total") == 20
    assert metric(text, "shapespace_streams_total", outcome="started") == 3
    assert metric(text, "shapespace_streams_total", outcome="completed") == 3
    assert metric(text, "shapespace_documents_total") == 1
    assert metric(text, "shapespace_request_duration_seconds_count", method="POST", route=route) == 5
    assert metric(text, "shapespace_time_to_first_byte_seconds_count", method="POST", route=route) == 5
    assert metric(text, "shapespace_response_bytes_total", route=route) > 0
    assert metric(text, "shapespace_request_bytes_total", route=route) > 0
    assert metric(text, "shapespace_morphs_in_flight") == 0
    assert metric(text, "shapespace_morph_queue_waiting") == 0
    assert metric(text, "shapespace_morph_slots") == 2
    assert metric(text, "shapespace_requests_in_flight") == 1  # this scrape
    assert metric(text, "shapespace_errors_total") == 0


def test_metrics_can_be_turned_off(make_client):
    c = make_client(metrics_enabled=False)
    assert c.get("/metrics").status_code == 404
    assert c.post("/v1/skeletons/morph", json=SKELETON).status_code == 200


# -- against a real server --------------------------------------------------------------------


@pytest.fixture(scope="module")
def live():
    with Server(workers=1) as server:
        yield server


def grid_request(frames: int) -> dict:
    verts, faces = grid_sheet(60, 60)
    return {"faces": faces.tolist(), "pose0": verts.tolist(), "pose1": fold(verts, 0.5, 1.3).tolist(),
            "frames": frames, "format": "ndjson"}


def wait_for_access(server: Server, request_id: str, timeout: float = 20.0) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = [x for x in access_lines(server.log_text()) if x["request_id"] == request_id]
        if found:
            return found[0]
        time.sleep(0.1)
    raise AssertionError(f"no access line for {request_id}:\n{server.log_text()[-3000:]}")


def test_live_complete_stream_logs_the_bytes_sent(live):
    with httpx.stream("POST", live.base + "/v1/meshes/morph", json=grid_request(20), timeout=60,
                      headers={"X-Request-ID": "live-complete"}) as r:
        body = r.read()
    assert r.status_code == 200 and body.endswith(b'{"type":"end","frames":20}\n')
    line = wait_for_access(live, "live-complete")
    assert line["status"] == 200 and line["client_disconnected"] is False
    assert line["response_bytes"] == len(body)
    assert line["ttfb_ms"] < line["duration_ms"]


def test_live_cut_stream_logs_a_disconnect_when_it_ends(live):
    before = httpx.get(live.base + "/metrics", timeout=30).text
    with httpx.stream("POST", live.base + "/v1/meshes/morph", json=grid_request(1000), timeout=60,
                      headers={"X-Request-ID": "live-cut"}) as r:
        lines = r.iter_lines()
        for _ in range(3):
            next(lines)
    line = wait_for_access(live, "live-cut")
    assert line["status"] == 200 and line["client_disconnected"] is True
    full = 1000 * 3721 * 20  # far less than the whole stream was sent
    assert 0 < line["response_bytes"] < full / 10
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        after = httpx.get(live.base + "/metrics", timeout=30).text
        if metric(after, "shapespace_streams_total", outcome="disconnected") > \
                metric(before, "shapespace_streams_total", outcome="disconnected"):
            break
        time.sleep(0.1)
    assert metric(after, "shapespace_client_disconnects_total", route="/v1/meshes/morph") == \
        metric(before, "shapespace_client_disconnects_total", route="/v1/meshes/morph") + 1
    assert metric(after, "shapespace_morphs_in_flight") == 0


def test_live_logs_are_all_json_and_uvicorns_access_log_is_off(live):
    assert httpx.get(live.base + "/healthz", headers={"X-Request-ID": "live-health"}, timeout=10).status_code == 200
    wait_for_access(live, "live-health")
    records = live.log_records()
    assert records and all("unparsed" not in r for r in records), [r for r in records if "unparsed" in r][:3]
    loggers = {r["logger"] for r in records}
    assert "uvicorn.error" in loggers and "app.access" in loggers
    assert "uvicorn.access" not in loggers
    assert any("Started server process" in r["message"] for r in records)
