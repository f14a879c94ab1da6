"""SOAK TEST (the longest of the operations tests, about 30 to 60 s on 2 cores; deselect with
``-k "not soak"``): memory stays flat over 1,000 mixed requests.

A real one-worker ``python -m app.main`` on loopback gets 1,100 requests from 8 concurrent
clients, in a fixed rotation: skeleton and small-mesh morphs in every format, a medium (1,515
vertex) mesh morph, both encode endpoints, streams cut after a few records, and refusals (400
malformed JSON, 422 invalid requests, 404). Every answer must be the expected one. The
resident memory of the server (psutil on the uvicorn pid) after request 1,100 must be within
25 MiB of its memory after request 100.

Time is not what this test checks, but each run needs a wall-clock budget (to stop sending, and
the server's queue timeout). It is derived from a baseline measured first in the same run: one
sequential in-process pass over the cases that are read whole (test_ops_load's helper). On an
idle 2-core machine the 1,000 requests took 0.75-1.9x the time of that many sequential
requests (18-23 s against a 0.18-0.49 s pass of 14 of the 16 cases), so BUDGET_FACTOR = 10
leaves a margin of 5 or more for a loaded machine; the budget is never below the defaults
(120 s to send, 300 s for the warm-up, the 30 s queue timeout).
"""

from __future__ import annotations

import json

import psutil

from bench.load import Case, Server, medium_mesh, mix, run_load, skeleton_tree
from tests.test_ops_load import BUDGET_FACTOR, sequential_pass_seconds

WARMUP, SOAK, CONCURRENCY = 100, 1000, 8
RSS_BOUND = 25 * 2**20


def soak_cases() -> list[Case]:
    light = [c for c in mix() if not c.name.startswith("medium")]
    parents, s0, s1 = skeleton_tree(24)
    faces, v0, v1, _, _ = medium_mesh()
    medium = {"faces": faces.tolist(), "pose0": v0.tolist(), "pose1": v1.tolist()}
    skeleton = {"parents": parents, "pose0": s0.tolist(), "pose1": s1.tolist()}
    square = {"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
              "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]]}
    extra = [
        Case("medium-mesh-f32", "/v1/meshes/morph", "f32", 6, json={**medium, "frames": 6, "format": "f32"}),
        Case("skeleton-encode", "/v1/skeletons/encode", "encoding", 0, json=skeleton),
        Case("mesh-encode", "/v1/meshes/encode", "encoding", 0, json=square),
        Case("cut-mesh-stream", "/v1/meshes/morph", "ndjson", 0, cut=3,
             json={**medium, "frames": 400, "format": "ndjson"}),
        Case("cut-skeleton-stream", "/v1/skeletons/morph", "ndjson", 0, cut=2,
             json={**skeleton, "frames": 2000, "format": "ndjson"}),
        Case("malformed-json", "/v1/meshes/morph", "json", 0, content=b'{"faces": [[0, 1, 2]', expect=400),
        Case("invalid-mesh", "/v1/meshes/morph", "json", 0, expect=422,
             json={**square, "faces": [[0, 1, 9]], "frames": 3}),
        Case("cyclic-skeleton", "/v1/skeletons/morph", "json", 0, expect=422,
             json={"parents": [1, 0], "pose0": [[0, 0, 0], [1, 0, 0]], "pose1": [[0, 0, 0], [0, 1, 0]],
                   "frames": 3}),
        Case("not-found", "/v1/nothing/here", "json", 0, json={}, expect=404),
    ]
    return light + extra


def test_soak_memory_is_flat_over_1000_mixed_requests():
    cases = soak_cases()
    one_pass = sequential_pass_seconds(cases)
    budget = BUDGET_FACTOR * one_pass * SOAK / len(cases)
    queue_timeout = max(30.0, budget)
    print(f"soak: baseline pass {one_pass:.2f} s; budget {budget:.1f} s, queue timeout {queue_timeout:.1f} s")
    with Server(workers=1, env={"SHAPESPACE_QUEUE_TIMEOUT_SECONDS": f"{queue_timeout:g}"}) as server:
        proc = psutil.Process(server.pid)
        warm = run_load(server.base, requests=WARMUP, concurrency=CONCURRENCY, cases=cases,
                        duration=max(300.0, budget))
        assert warm.ok == WARMUP, warm.samples
        rss_100 = proc.memory_info().rss
        report = run_load(server.base, requests=SOAK, concurrency=CONCURRENCY, duration=max(120.0, budget),
                          cases=cases)
        rss_1100 = proc.memory_info().rss
        summary = report.summary()
        print(f"soak: {report.seconds / (one_pass * SOAK / len(cases)):.2f}x the sequential passes")
        print(f"soak: {SOAK} requests after {WARMUP}, {summary['seconds']} s, p50 {summary['p50_ms']} ms, "
              f"p99 {summary['p99_ms']} ms; RSS after {WARMUP}: {rss_100 / 2**20:.1f} MiB, after "
              f"{WARMUP + SOAK}: {rss_1100 / 2**20:.1f} MiB ({(rss_1100 - rss_100) / 2**20:+.1f} MiB)")
        print("soak:", json.dumps(summary))
        assert report.ok == SOAK and report.not_sent == 0, (report.samples, report.seconds, budget)
        assert rss_1100 - rss_100 < RSS_BOUND, (rss_100, rss_1100)
        errors = [r for r in server.log_records() if r.get("level") == "error" or r.get("status", 0) >= 500]
        assert errors == [], errors[:3]
