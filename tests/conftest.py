"""Fixtures of the API tests: in-process clients, a real uvicorn server, stream decoders.

`server` starts ``python -m uvicorn app.main:app`` on a free loopback port once per session
(with no SHAPESPACE_* variables inherited, so the defaults apply), waits for /healthz and
stops it at the end. `decode_stream` parses every output format the service writes, by the
layout docs/api.md describes rather than with the service's own code. `image_kernel_cache` is
the numba cache an image build compiles.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import socket
import struct
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import numpy as np
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings

ROOT = Path(__file__).resolve().parents[1]


def _reject_constant(token: str):
    raise AssertionError(f"non-standard JSON constant {token} in a response")


def strict_json(data: bytes | str):
    """json.loads that fails on NaN/Infinity, which the service must never write."""
    return json.loads(data, parse_constant=_reject_constant)


@pytest.fixture
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings()), raise_server_exceptions=False) as c:
        yield c


@pytest.fixture
def make_client() -> Callable[..., TestClient]:
    """A client of an app built with some settings changed: make_client(max_frames=10)."""
    made: list[TestClient] = []

    def make(**changes) -> TestClient:
        c = TestClient(create_app(Settings(**changes)), raise_server_exceptions=False)
        made.append(c)
        return c

    yield make
    for c in made:
        c.close()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def serve(settings: dict[str, str] | None = None) -> Iterator[str]:
    """Run a real uvicorn of app.main:app on a free loopback port, with no SHAPESPACE_* variables
    inherited but `settings` (``{"SHAPESPACE_MAX_FRAMES": "10"}``); its base URL, once /healthz answers."""
    port = _free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith("SHAPESPACE_")} | dict(settings or {})
    proc = subprocess.Popen(
        [sys.executable, "-m", "uvicorn", "app.main:app", "--host", "127.0.0.1", "--port", str(port),
         "--log-level", "warning"],
        cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
    )
    base = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    try:
        while True:
            if proc.poll() is not None:
                raise RuntimeError(f"uvicorn exited with {proc.returncode}: {proc.stdout.read().decode()}")
            try:
                if httpx.get(base + "/healthz", timeout=1).json() == {"status": "ok"}:
                    break
            except httpx.HTTPError:
                pass
            if time.monotonic() > deadline:
                raise RuntimeError("uvicorn did not answer /healthz within 60 s")
            time.sleep(0.1)
        yield base
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@dataclass(frozen=True)
class KernelCache:
    """A numba cache directory and the seconds the warm-up took to compile into it from empty."""

    path: Path
    compile_seconds: float


@pytest.fixture(scope="session")
def image_kernel_cache(tmp_path_factory) -> KernelCache:
    """The numba cache an image's build step fills: `python -m shapespace.warmup` into an empty
    NUMBA_CACHE_DIR, with no SHAPESPACE_* variables. Compiled once per session (about 14 s on 2
    cores) for the tests that run the image's and the Deployment's commands; each copies it, as a
    pod's init container does, and never writes here."""
    cache = tmp_path_factory.mktemp("image-numba-cache")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SHAPESPACE_")}
    warm = subprocess.run([sys.executable, "-m", "shapespace.warmup"], cwd=ROOT, capture_output=True, text=True,
                          env={**env, "NUMBA_CACHE_DIR": str(cache)}, timeout=300)
    assert warm.returncode == 0, warm.stderr
    assert any(cache.rglob("*.nbi")), "the warm-up wrote no kernel into the cache"
    return KernelCache(cache, float(re.search(r"ready in (\d+\.\d+) s", warm.stderr).group(1)))


@pytest.fixture(scope="session")
def server() -> Iterator[str]:
    """Base URL of a real uvicorn serving app.main:app on loopback (default settings)."""
    with serve() as base:
        yield base


def parse_ndjson(data: bytes) -> list[dict]:
    assert data.endswith(b"\n")
    return [strict_json(line) for line in data.split(b"\n")[:-1]]


def parse_sse(data: bytes) -> list[dict]:
    records = []
    for block in data.decode().split("\n\n")[:-1]:
        fields = dict(line.split(": ", 1) for line in block.split("\n"))
        record = strict_json(fields["data"])
        assert fields["event"] == record["type"]
        if record["type"] == "frame":
            assert fields["id"] == str(record["index"])
        records.append(record)
    return records


def parse_f32(data: bytes) -> list[dict]:
    """The SSF1 stream as the same records as NDJSON (positions as float32 arrays)."""
    assert data[:4] == b"SSF1"
    (header_len,) = struct.unpack_from("<I", data, 4)
    assert header_len % 4 == 0
    header = strict_json(data[8:8 + header_len])
    count = header["count"]
    records = [header]
    offset = 8 + header_len
    while offset < len(data):
        assert offset % 4 == 0
        kind, length = struct.unpack_from("<II", data, offset)
        payload = data[offset + 8:offset + 8 + length]
        assert len(payload) == length and length % 4 == 0
        if kind == 1:
            index, zero, t = struct.unpack_from("<IId", payload)
            assert zero == 0 and length == 16 + 12 * count
            positions = np.frombuffer(payload, dtype="<f4", offset=16).reshape(count, 3)
            records.append({"type": "frame", "index": index, "t": t, "positions": positions})
        elif kind == 2:
            assert length == 4
            records.append({"type": "end", "frames": struct.unpack_from("<I", payload)[0]})
        elif kind == 3:
            records.append(strict_json(payload))
        else:
            raise AssertionError(f"unknown record kind {kind} at offset {offset}")
        offset += 8 + length
    assert offset == len(data)
    return records


def parse_json_document(data: bytes) -> list[dict]:
    doc = strict_json(data)
    records = [doc["header"]] + [{"type": "frame", **frame} for frame in doc["frames"]]
    if "error" in doc:
        records.append(doc["error"])
    else:
        records.append({"type": "end", "frames": len(doc["frames"])})
    return records


PARSERS = {"json": parse_json_document, "ndjson": parse_ndjson, "sse": parse_sse, "f32": parse_f32}


@pytest.fixture(scope="session")
def decode_stream() -> Callable[[bytes, str], tuple[dict, np.ndarray, dict]]:
    """decode(body, format) -> (header, frames (k, n, 3) float64, last record: end or error)."""

    def decode(data: bytes, fmt: str) -> tuple[dict, np.ndarray, dict]:
        records = PARSERS[fmt](data)
        header, *frames, last = records
        assert header["type"] == "header"
        assert [f["type"] for f in frames] == ["frame"] * len(frames)
        assert [f["index"] for f in frames] == list(range(len(frames)))
        assert last["type"] in ("end", "error")
        for f in frames:
            assert f["t"] == header["times"][f["index"]]
        positions = np.array([np.asarray(f["positions"], dtype=np.float64) for f in frames]).reshape(
            len(frames), header["count"], 3)
        return header, positions, last

    return decode
