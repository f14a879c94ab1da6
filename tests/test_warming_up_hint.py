"""A morph sent while the worker compiles its kernels is slow for a reason the log now gives.

In process, with `shapespace.warmup.warm_up` replaced by one that waits for the test (as in
tests/test_readiness.py): a morph during the warm-up logs one warning saying it waits for the
kernels and what fills the cache ahead; once ready, a morph logs none.
"""

from __future__ import annotations

import logging
import threading

from fastapi.testclient import TestClient

import shapespace.warmup
from app.main import create_app
from app.settings import Settings
from tests.test_readiness import wait_ready

SQUARE = {"faces": [[0, 1, 2], [0, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
          "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]], "frames": 2}


def warnings(caplog) -> list[str]:
    return [r.getMessage() for r in caplog.records if r.name == "app" and r.levelno == logging.WARNING]


def test_a_morph_during_the_warm_up_says_why_it_waits(monkeypatch, caplog):
    release, entered = threading.Event(), threading.Event()

    def slow_warm_up() -> float:
        entered.set()
        assert release.wait(20), "the test never released the warm-up"
        return 0.5

    monkeypatch.setattr(shapespace.warmup, "warm_up", slow_warm_up)
    caplog.set_level(logging.WARNING, logger="app")
    with TestClient(create_app(Settings(access_log=False)), raise_server_exceptions=False) as c:
        assert entered.wait(10)
        assert c.post("/v1/meshes/morph", json=SQUARE).status_code == 200
        said = warnings(caplog)
        assert len(said) == 1 and said[0].startswith("a mesh morph arrived while this worker compiles its kernels")
        assert "`shapespace warmup` fills numba's cache ahead" in said[0]
        release.set()
        assert wait_ready(c).status_code == 200
        caplog.clear()
        assert c.post("/v1/meshes/morph", json=SQUARE).status_code == 200
        assert warnings(caplog) == []
