"""A short run of bench/load.py: a real ``python -m app.main`` with 2 workers on loopback,
32 concurrent clients, 96 requests of the mix (skeletons, a small and a medium mesh; json,
ndjson, f32 and glb; JSON bodies and OFF uploads), default settings.

Every request must succeed with its whole answer (every stream with its end record), none may
be refused with 503 at this concurrency (2 slots and a queue of 32 per worker), /metrics (in
prometheus-client's multiprocess mode, summed over both workers) must count every request,
and both workers stop cleanly on SIGTERM.
"""

from __future__ import annotations

import signal

from bench.load import Server, counted_by_metrics, mix, run_load

REQUESTS, CONCURRENCY = 96, 32


def test_32_concurrent_clients_96_requests_no_failures():
    with Server(workers=2) as server:
        warm = run_load(server.base, requests=len(mix()), concurrency=2)
        assert warm.ok == warm.requests, warm.samples
        before = counted_by_metrics(server.base)
        report = run_load(server.base, requests=REQUESTS, concurrency=CONCURRENCY, duration=120)
        counted = counted_by_metrics(server.base) - before
        summary = report.summary()
        print("load:", summary)
        assert report.requests == REQUESTS and report.not_sent == 0
        assert report.errors == 0, report.samples
        assert report.incomplete == 0, report.samples
        assert report.overloaded == 0, report.samples
        assert report.ok == REQUESTS
        assert set(report.by_case) == {case.name for case in mix()}
        assert counted == REQUESTS, (counted, REQUESTS)
        served_by = {r["pid"] for r in server.log_records() if r.get("logger") == "app.access"}
        assert served_by <= set(server.worker_pids())
        server.signal(signal.SIGTERM)
        assert server.proc.wait(timeout=30) == 0
