"""A short run of bench/load.py: a real ``python -m app.main`` with 2 workers on loopback,
32 concurrent clients, 96 requests of the mix (skeletons, a small and a medium mesh; json,
ndjson, f32 and glb; JSON bodies and OFF uploads).

Every request must succeed with its whole answer (every stream with its end record), none may
be refused with 503 at this concurrency (2 slots and a queue of 32 per worker), /metrics (in
prometheus-client's multiprocess mode, summed over both workers) must count every request,
and both workers stop cleanly on SIGTERM.

Time is not what this test checks, but the run needs a wall-clock budget (to stop sending, and
the server's queue timeout, which would otherwise turn a slow machine's waits into 503s). It is
derived from a baseline measured first in the same run: one sequential pass over the mix,
in process. The load is REQUESTS / len(mix()) passes of the same work; measured on an idle
2-core machine it took 1.2-1.7x that many sequential passes (96 requests in 3.9-5.2 s against
a 0.24-0.45 s pass), so BUDGET_FACTOR = 10 leaves a margin of 6 or more for a loaded machine.
The budget is never below the defaults (120 s to send, the 30 s queue timeout).
"""

from __future__ import annotations

import logging
import signal
import time

from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings
from bench.load import Case, Server, counted_by_metrics, mix, run_load

REQUESTS, CONCURRENCY = 96, 32
BUDGET_FACTOR = 10


def sequential_pass_seconds(cases: list[Case]) -> float:
    """Seconds of one sequential pass over `cases` (those read whole) in an in-process app with
    the default settings: the faster of two timed passes, after one untimed pass (imports and
    numba caches settle)."""
    logging.disable(logging.INFO)  # the app's JSON access log would flood the captured output
    try:
        with TestClient(create_app(Settings()), raise_server_exceptions=False) as c:
            whole = [case for case in cases if case.cut is None]
            for case in whole:
                c.post(case.path, **case.request())
            timed = []
            for _ in range(2):
                start = time.perf_counter()
                for case in whole:
                    r = c.post(case.path, **case.request())
                    assert r.status_code == case.expect, (case.name, r.status_code, r.text[:300])
                timed.append(time.perf_counter() - start)
            return min(timed)
    finally:
        logging.disable(logging.NOTSET)


def test_32_concurrent_clients_96_requests_no_failures():
    one_pass = sequential_pass_seconds(mix())
    budget = BUDGET_FACTOR * one_pass * REQUESTS / len(mix())
    queue_timeout = max(30.0, budget)
    print(f"load: baseline pass {one_pass:.2f} s; budget {budget:.1f} s, queue timeout {queue_timeout:.1f} s")
    with Server(workers=2, env={"SHAPESPACE_QUEUE_TIMEOUT_SECONDS": f"{queue_timeout:g}"}) as server:
        warm = run_load(server.base, requests=len(mix()), concurrency=2, duration=max(120.0, budget))
        assert warm.ok == warm.requests, warm.samples
        before = counted_by_metrics(server.base)
        report = run_load(server.base, requests=REQUESTS, concurrency=CONCURRENCY, duration=max(120.0, budget))
        counted = counted_by_metrics(server.base) - before
        summary = report.summary()
        print("load:", summary, f"({report.seconds / (one_pass * REQUESTS / len(mix())):.2f}x the sequential passes)")
        assert report.requests == REQUESTS and report.not_sent == 0, (report.seconds, budget)
        assert report.errors == 0, report.samples
        assert report.incomplete == 0, report.samples
        assert report.overloaded == 0, report.samples
        assert report.ok == REQUESTS
        assert set(report.by_case) == {case.name for case in mix()}
        assert counted == REQUESTS, (counted, REQUESTS)
        served_by = {r["pid"] for r in server.log_records() if r.get("logger") == "app.access"}
        assert served_by <= set(server.worker_pids())
        server.signal(signal.SIGTERM)
        assert server.proc.wait(timeout=max(30.0, budget)) == 0
