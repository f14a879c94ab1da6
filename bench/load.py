"""Load benchmark of the HTTP service: a real ``python -m app.main`` on loopback, many clients.

    python -m bench.load                                # 640 requests, 32 clients, 2 workers
    python -m bench.load --requests 96 --concurrency 32 --workers 2 --duration 120

It starts the service itself on a free port of 127.0.0.1 (never another address), with the
default settings (SHAPESPACE_* variables of the caller's environment are not passed on, except
those given with ``--env NAME=VALUE``), waits until every worker is up, and then runs
`concurrency` clients (one ``httpx.AsyncClient``, one connection per client) that send, in
turn, a fixed mix of morph requests until `requests` have been sent or `duration` seconds
have passed:

- skeletons (a 24-joint tree, JSON bodies): json, ndjson, f32 and glb;
- a small mesh (a 13 x 13 grid, 169 vertices, JSON bodies): json, f32 and glb;
- a medium mesh (the hand of ../shared/data/meshes/hand, 1,515 vertices; a generated sphere of
  the same size when the data is missing): ndjson and glb as OFF uploads, f32 as a JSON body.

Every response is read to its end and checked: status 200, every frame there, a stream's end
record, a glTF's length. It prints requests, concurrency, p50/p90/p99 and max latency, the
throughput, errors, 503s and incomplete streams, the requests /metrics counted (summed over the
workers) and the workers' memory, then a JSON line with the same figures; it exits 1 on any
failure (a 503 included, unless ``--allow-503``). `Server` and `run_load` are also used by the
tests (tests/test_ops_*.py).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
HOST = "127.0.0.1"


def free_port() -> int:
    with socket.socket() as s:
        s.bind((HOST, 0))
        return s.getsockname()[1]


class Server:
    """``python -m app.main`` on a free loopback port, stopped (SIGTERM, then SIGKILL) on exit.

    The logs (JSON lines) go to a file, never to a pipe nobody reads. `env` adds SHAPESPACE_*
    settings to the defaults; the host is always 127.0.0.1.
    """

    def __init__(self, workers: int = 1, env: dict[str, str] | None = None, startup_timeout: float = 60.0):
        self.workers = workers
        self.port = free_port()
        self.base = f"http://{HOST}:{self.port}"
        self.env = {k: v for k, v in os.environ.items() if not k.startswith("SHAPESPACE_")}
        self.env.pop("PROMETHEUS_MULTIPROC_DIR", None)
        self.env.update(env or {})
        self.env.update(SHAPESPACE_HOST=HOST, SHAPESPACE_PORT=str(self.port), SHAPESPACE_WORKERS=str(workers))
        self.startup_timeout = startup_timeout
        self.log_path = Path(tempfile.mkstemp(prefix="shapespace-server-", suffix=".log")[1])
        self.proc: subprocess.Popen | None = None

    def __enter__(self) -> Server:
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop()
        self.log_path.unlink(missing_ok=True)

    @property
    def pid(self) -> int:
        assert self.proc is not None
        return self.proc.pid

    def log_text(self) -> str:
        return self.log_path.read_text(errors="replace")

    def log_records(self) -> list[dict]:
        records = []
        for line in self.log_text().splitlines():
            try:
                records.append(json.loads(line))
            except ValueError:
                records.append({"unparsed": line})
        return records

    def start(self) -> None:
        with open(self.log_path, "wb") as log:
            self.proc = subprocess.Popen([sys.executable, "-m", "app.main"], cwd=ROOT, env=self.env,
                                         stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        deadline = time.monotonic() + self.startup_timeout
        while True:
            if self.proc.poll() is not None:
                raise RuntimeError(f"the server exited with {self.proc.returncode}:\n{self.log_text()}")
            if self.log_text().count("Application startup complete") >= self.workers:
                try:
                    if httpx.get(self.base + "/healthz", timeout=2).status_code == 200:
                        return
                except httpx.HTTPError:
                    pass
            if time.monotonic() > deadline:
                self.stop()
                raise RuntimeError(f"the server did not start within {self.startup_timeout} s:\n{self.log_text()}")
            time.sleep(0.1)

    def signal(self, sig: int = signal.SIGTERM) -> None:
        assert self.proc is not None
        self.proc.send_signal(sig)

    def stop(self, timeout: float = 30.0) -> int | None:
        """SIGTERM, wait up to `timeout` s, then SIGKILL; the exit code."""
        if self.proc is None:
            return None
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return self.proc.returncode

    def worker_pids(self) -> list[int]:
        """The serving processes: the server itself with one worker, else its children."""
        import psutil

        if self.workers == 1:
            return [self.pid]
        children = psutil.Process(self.pid).children()
        return [c.pid for c in children if "spawn_main" in " ".join(c.cmdline())]

    def rss(self) -> list[int]:
        """Resident memory of each serving process, in bytes."""
        import psutil

        out = []
        for pid in self.worker_pids():
            try:
                out.append(psutil.Process(pid).memory_info().rss)
            except psutil.Error:
                pass
        return out


# -- the request mix --------------------------------------------------------------------------


def skeleton_tree(n: int, seed: int = 7) -> tuple[list[int], np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    parents = [-1] + [int(rng.integers(0, i)) for i in range(1, n)]
    pose0 = np.zeros((n, 3))
    pose1 = np.zeros((n, 3))
    for i in range(1, n):
        d0, d1 = rng.normal(size=3), rng.normal(size=3)
        length = rng.uniform(0.5, 1.5)
        pose0[i] = pose0[parents[i]] + length * d0 / np.linalg.norm(d0)
        pose1[i] = pose1[parents[i]] + length * d1 / np.linalg.norm(d1)
    return parents, pose0, pose1


def _grid(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    xs, ys = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    verts = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    bent = verts.copy()
    angle = 1.2 * np.clip(verts[:, 0] - 0.5, 0, None)
    bent[:, 0] = np.where(verts[:, 0] > 0.5, 0.5 + (verts[:, 0] - 0.5) * np.cos(angle), verts[:, 0])
    bent[:, 2] = np.where(verts[:, 0] > 0.5, (verts[:, 0] - 0.5) * np.sin(angle), 0.0)
    return faces, verts, bent


def _off(faces: np.ndarray, verts: np.ndarray) -> bytes:
    lines = ["OFF", f"{len(verts)} {len(faces)} 0"]
    lines += [" ".join(repr(float(c)) for c in v) for v in verts]
    lines += ["3 " + " ".join(str(int(i)) for i in f) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def medium_mesh() -> tuple[np.ndarray, np.ndarray, np.ndarray, bytes, bytes]:
    """faces, pose0, pose1 and the two OFF files of the medium mesh."""
    hand = DATA / "meshes" / "hand"
    if (hand / "0.off").exists() and (hand / "10.off").exists():
        import trimesh

        m0 = trimesh.load(hand / "0.off", process=False)
        m1 = trimesh.load(hand / "10.off", process=False)
        return (np.asarray(m0.faces), np.asarray(m0.vertices), np.asarray(m1.vertices),
                (hand / "0.off").read_bytes(), (hand / "10.off").read_bytes())
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=4)  # 2,562 vertices
    v0 = np.asarray(sphere.vertices)
    v1 = v0 * np.array([1.3, 0.8, 1.0])
    faces = np.asarray(sphere.faces)
    return faces, v0, v1, _off(faces, v0), _off(faces, v1)


@dataclass
class Outcome:
    name: str
    status: int | None
    latency: float
    ok: bool
    incomplete: bool = False
    error: str | None = None


@dataclass
class Case:
    """One kind of request: how to send it and how to check the answer."""

    name: str
    path: str
    fmt: str
    frames: int
    json: dict | None = None
    files: dict | None = None
    data: dict | None = None
    content: bytes | None = None
    expect: int = 200
    cut: int | None = None  # read this many NDJSON lines, then go away

    def request(self) -> dict:
        if self.content is not None:
            return {"content": self.content, "headers": {"Content-Type": "application/json"}}
        if self.json is not None:
            return {"json": self.json}
        return {"files": self.files, "data": self.data}


def mix() -> list[Case]:
    parents, s0, s1 = skeleton_tree(24)
    skeleton = {"parents": parents, "pose0": s0.tolist(), "pose1": s1.tolist()}
    f_small, v_small, b_small = _grid(13)
    small = {"faces": f_small.tolist(), "pose0": v_small.tolist(), "pose1": b_small.tolist()}
    f_med, v_med0, v_med1, off0, off1 = medium_mesh()
    medium = {"faces": f_med.tolist(), "pose0": v_med0.tolist(), "pose1": v_med1.tolist()}
    upload = {"pose0": ("0.off", off0, "application/octet-stream"), "pose1": ("10.off", off1, "application/octet-stream")}
    cases = [
        Case("skeleton-json", "/v1/skeletons/morph", "json", 24, json={**skeleton, "frames": 24, "format": "json"}),
        Case("skeleton-ndjson", "/v1/skeletons/morph", "ndjson", 48, json={**skeleton, "frames": 48, "format": "ndjson"}),
        Case("skeleton-f32", "/v1/skeletons/morph", "f32", 48, json={**skeleton, "frames": 48, "format": "f32"}),
        Case("skeleton-glb", "/v1/skeletons/morph", "glb", 24, json={**skeleton, "frames": 24, "format": "glb"}),
        Case("small-mesh-json", "/v1/meshes/morph", "json", 16, json={**small, "frames": 16, "format": "json"}),
        Case("small-mesh-f32", "/v1/meshes/morph", "f32", 16, json={**small, "frames": 16, "format": "f32"}),
        Case("small-mesh-glb", "/v1/meshes/morph", "glb", 16, json={**small, "frames": 16, "format": "glb"}),
        Case("medium-mesh-ndjson-upload", "/v1/meshes/morph", "ndjson", 10, files=upload,
             data={"frames": "10", "format": "ndjson"}),
        Case("medium-mesh-f32", "/v1/meshes/morph", "f32", 10, json={**medium, "frames": 10, "format": "f32"}),
        Case("medium-mesh-glb-upload", "/v1/meshes/morph", "glb", 8, files=upload,
             data={"frames": "8", "format": "glb"}),
    ]
    return cases


# -- checking answers -------------------------------------------------------------------------


class Incomplete(Exception):
    """The response ended before its end record (or is shorter than it says)."""


def check_body(fmt: str, body: bytes, frames: int) -> None:
    """Raise Incomplete or ValueError unless `body` is a whole answer with `frames` frames."""
    if fmt == "json":
        try:
            doc = json.loads(body)
        except ValueError as exc:
            raise Incomplete(f"json document does not parse: {exc}") from None
        if "error" in doc or len(doc["frames"]) != frames:
            raise ValueError(f"json document: {len(doc['frames'])} frames, error {doc.get('error')}")
    elif fmt == "ndjson":
        lines = body.split(b"\n")
        if lines[-1] != b"":
            raise Incomplete("ndjson stream does not end with a newline")
        records = [json.loads(line) for line in lines[:-1]]
        last = records[-1]
        if last.get("type") != "end":
            raise Incomplete(f"ndjson stream ends with {last.get('type')!r}, not end")
        if last["frames"] != frames or sum(r["type"] == "frame" for r in records) != frames:
            raise ValueError("ndjson stream: wrong frame count")
    elif fmt == "f32":
        if body[:4] != b"SSF1":
            raise ValueError("f32 stream without magic")
        (header_len,) = struct.unpack_from("<I", body, 4)
        offset, seen, ended = 8 + header_len, 0, False
        while offset + 8 <= len(body):
            kind, length = struct.unpack_from("<II", body, offset)
            if offset + 8 + length > len(body):
                raise Incomplete("f32 record cut short")
            if kind == 1:
                seen += 1
            elif kind == 2:
                ended = struct.unpack_from("<I", body, offset + 8)[0] == frames
            elif kind == 3:
                raise ValueError(f"f32 error record: {body[offset + 8:offset + 8 + length]!r}")
            offset += 8 + length
        if not ended or offset != len(body):
            raise Incomplete("f32 stream without its end record")
        if seen != frames:
            raise ValueError(f"f32 stream: {seen} frames, expected {frames}")
    elif fmt == "encoding":
        if json.loads(body).get("kind") not in ("mesh", "skeleton"):
            raise ValueError("not an encoding")
    elif fmt == "glb":
        if body[:4] != b"glTF" or len(body) < 12 or struct.unpack_from("<I", body, 8)[0] != len(body):
            raise Incomplete("glb shorter than its header says")
    else:
        raise ValueError(f"unknown format {fmt}")


async def send(client: httpx.AsyncClient, base: str, case: Case) -> Outcome:
    start = time.perf_counter()
    try:
        async with client.stream("POST", base + case.path, **case.request()) as response:
            if case.cut is not None and response.status_code == 200:
                lines = response.aiter_lines()
                for _ in range(case.cut):
                    await anext(lines)
                await lines.aclose()
                return Outcome(case.name, 200, time.perf_counter() - start, True)
            body = await response.aread()
        latency = time.perf_counter() - start
        if case.expect != 200 and response.status_code == case.expect:
            problem = response.headers.get("content-type") == "application/problem+json"
            return Outcome(case.name, case.expect, latency, problem, error=None if problem else "not problem+json")
        if response.status_code != 200:
            return Outcome(case.name, response.status_code, latency, False, error=body[:300].decode(errors="replace"))
        try:
            check_body(case.fmt, body, case.frames)
        except Incomplete as exc:
            return Outcome(case.name, 200, latency, False, incomplete=True, error=str(exc))
        except (ValueError, KeyError, struct.error) as exc:
            return Outcome(case.name, 200, latency, False, error=f"bad body: {exc}")
        return Outcome(case.name, 200, latency, True)
    except httpx.HTTPError as exc:
        # A stream the server cut (connection closed mid-body) is an incomplete stream.
        incomplete = isinstance(exc, (httpx.RemoteProtocolError, httpx.ReadError))
        return Outcome(case.name, None, time.perf_counter() - start, False, incomplete=incomplete,
                       error=f"{type(exc).__name__}: {exc}")


@dataclass
class Report:
    requests: int = 0
    concurrency: int = 0
    seconds: float = 0.0
    ok: int = 0
    errors: int = 0
    overloaded: int = 0
    incomplete: int = 0
    not_sent: int = 0
    latencies: list[float] = field(default_factory=list, repr=False)
    by_case: dict[str, int] = field(default_factory=dict)
    statuses: dict[str, int] = field(default_factory=dict)
    samples: list[str] = field(default_factory=list)

    def percentile(self, q: float) -> float:
        return float(np.percentile(self.latencies, q)) if self.latencies else float("nan")

    def summary(self) -> dict:
        return {
            "requests": self.requests, "concurrency": self.concurrency, "seconds": round(self.seconds, 2),
            "throughput_rps": round(self.requests / self.seconds, 1) if self.seconds else None,
            "ok": self.ok, "errors": self.errors, "status_503": self.overloaded, "incomplete_streams": self.incomplete,
            "not_sent": self.not_sent,
            "p50_ms": round(self.percentile(50) * 1000, 1), "p90_ms": round(self.percentile(90) * 1000, 1),
            "p99_ms": round(self.percentile(99) * 1000, 1),
            "max_ms": round(max(self.latencies) * 1000, 1) if self.latencies else None,
            "statuses": self.statuses, "by_case": self.by_case,
        }

    def failed(self, allow_503: bool = False) -> bool:
        return bool(self.errors or self.incomplete or self.not_sent or (self.overloaded and not allow_503))


async def _run(base: str, requests: int, concurrency: int, duration: float, cases: list[Case],
               on_outcome: Callable[[Outcome], None] | None) -> Report:
    report = Report(concurrency=concurrency)
    next_index = 0
    deadline = time.monotonic() + duration
    statuses: Counter = Counter()
    by_case: Counter = Counter()
    limits = httpx.Limits(max_connections=concurrency, max_keepalive_connections=concurrency)
    timeout = httpx.Timeout(max(duration, 60.0))

    async with httpx.AsyncClient(limits=limits, timeout=timeout) as client:

        async def worker() -> None:
            nonlocal next_index
            while next_index < requests and time.monotonic() < deadline:
                case = cases[next_index % len(cases)]
                next_index += 1
                outcome = await send(client, base, case)
                report.requests += 1
                report.latencies.append(outcome.latency)
                statuses[str(outcome.status)] += 1
                by_case[case.name] += 1
                if outcome.ok:
                    report.ok += 1
                elif outcome.status == 503:
                    report.overloaded += 1
                elif outcome.incomplete:
                    report.incomplete += 1
                else:
                    report.errors += 1
                if not outcome.ok and len(report.samples) < 5:
                    report.samples.append(f"{outcome.name}: {outcome.status} {outcome.error}")
                if on_outcome is not None:
                    on_outcome(outcome)

        start = time.perf_counter()
        await asyncio.gather(*(worker() for _ in range(concurrency)))
        report.seconds = time.perf_counter() - start
    report.not_sent = requests - report.requests
    report.statuses = dict(sorted(statuses.items()))
    report.by_case = dict(sorted(by_case.items()))
    return report


def run_load(base: str, requests: int = 640, concurrency: int = 32, duration: float = 300.0,
             cases: list[Case] | None = None, on_outcome: Callable[[Outcome], None] | None = None) -> Report:
    """Send `requests` requests of the mix with `concurrency` clients, for at most `duration` s."""
    if not base.startswith(f"http://{HOST}:"):
        raise ValueError(f"load is only sent to {HOST}, not {base}")
    return asyncio.run(_run(base, requests, concurrency, duration, cases if cases is not None else mix(), on_outcome))


def counted_by_metrics(base: str, routes: tuple[str, ...] = ("/v1/meshes/morph", "/v1/skeletons/morph")) -> int:
    """Requests to `routes` in shapespace_requests_total (all workers, in multiprocess mode)."""
    text = httpx.get(base + "/metrics", timeout=30).text
    total = 0.0
    for line in text.splitlines():
        if line.startswith("shapespace_requests_total{") and any(f'route="{r}"' in line for r in routes):
            total += float(line.rsplit(" ", 1)[1])
    return int(total)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--requests", type=int, default=640, help="requests to send (default 640)")
    parser.add_argument("--concurrency", type=int, default=32, help="concurrent clients (default 32)")
    parser.add_argument("--workers", type=int, default=2, help="uvicorn workers (default 2)")
    parser.add_argument("--duration", type=float, default=300.0, help="stop sending after this many seconds")
    parser.add_argument("--env", action="append", default=[], metavar="NAME=VALUE",
                        help="a SHAPESPACE_* setting for the server (repeatable)")
    parser.add_argument("--allow-503", action="store_true", help="do not count 503s as failures")
    args = parser.parse_args(argv)
    env = dict(item.split("=", 1) for item in args.env)
    if any(not k.startswith("SHAPESPACE_") or k in ("SHAPESPACE_HOST",) for k in env):
        parser.error("--env takes SHAPESPACE_* settings (not the host: the server is always on 127.0.0.1)")

    with Server(workers=args.workers, env=env) as server:
        # One request of each kind first (the numba kernels load their caches, imports settle).
        warm = run_load(server.base, requests=len(mix()), concurrency=1)
        before = counted_by_metrics(server.base)
        report = run_load(server.base, requests=args.requests, concurrency=args.concurrency, duration=args.duration)
        counted = counted_by_metrics(server.base) - before
        rss = server.rss()
    summary = report.summary()
    summary.update(workers=args.workers, metrics_counted=counted, worker_rss_mib=[round(r / 2**20, 1) for r in rss],
                   warmup_failures=warm.requests - warm.ok)
    print(f"requests {report.requests} (not sent {report.not_sent}), concurrency {args.concurrency}, "
          f"workers {args.workers}, {summary['seconds']} s, {summary['throughput_rps']} req/s")
    print(f"latency p50 {summary['p50_ms']} ms, p90 {summary['p90_ms']} ms, p99 {summary['p99_ms']} ms, "
          f"max {summary['max_ms']} ms")
    print(f"ok {report.ok}, errors {report.errors}, 503 {report.overloaded}, incomplete streams {report.incomplete}")
    print(f"/metrics counted {counted} morph requests; worker RSS {summary['worker_rss_mib']} MiB")
    for sample in report.samples:
        print("  failure:", sample)
    print(json.dumps(summary))
    failed = report.failed(args.allow_503) or counted != report.requests or summary["warmup_failures"]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
