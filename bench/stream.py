"""Streaming over loopback: time to the first frame and frames per second of a mesh morph sent
as a JSON body to a real service (one worker), answered as NDJSON, f32 and GLB.

    python -m bench.stream                   # 10,000 vertices x 60 frames, 166,000 x 10
    python -m bench.stream --quick           # the 10,000-vertex mesh only

For each mesh and format two requests: `cold` (connectivity new to the worker: the topology is
built, the lsq factorisation included) and `cached` (the same faces with other poses: the
worker's topology cache holds its pose-independent part). Columns:

- first frame: seconds from sending the request to the first frame's bytes;
- first in-between: to the first frame with 0 < t < 1 (the first frame is t = 0, which is pose0
  and costs no solve);
- parse: the JSON body's parse on the service (`app.translate.parse_json`, measured here in the
  same process on the same bytes), part of both the above; minus it, what follows the upload
  being read;
- frames/s: frames after the first frame over the seconds after it (the stream's rate).
"""

from __future__ import annotations

import argparse
import json
import struct
import time

import httpx

from .cases import tube
from .load import Server


def body(n_around: int, n_along: int, frames: int, fmt: str, scale: float = 1.0) -> bytes:
    faces, p0, p1 = tube(n_around, n_along)
    return json.dumps({"faces": faces.tolist(), "pose0": (p0 * scale).tolist(), "pose1": (p1 * scale).tolist(),
                       "frames": frames, "format": fmt}).encode()


def parse_seconds(payload: bytes) -> float:
    from app import schemas
    from app.translate import parse_json

    t0 = time.perf_counter()
    parse_json(schemas.MeshMorphRequest, payload)
    return time.perf_counter() - t0


class FrameClock:
    """Arrival time of each frame of an NDJSON or f32 stream, from its bytes as they come."""

    def __init__(self, fmt: str, t0: float):
        self.fmt, self.t0 = fmt, t0
        self.buffer = b""
        self.offset = 0
        self.times: list[tuple[float, float]] = []  # (t of the frame, seconds since t0)
        self.header: dict | None = None

    def feed(self, chunk: bytes) -> None:
        now = time.perf_counter() - self.t0
        self.buffer += chunk
        if self.fmt == "ndjson":
            while (end := self.buffer.find(b"\n", self.offset)) >= 0:
                line = self.buffer[self.offset:end]
                self.offset = end + 1
                if self.header is None:
                    self.header = json.loads(line)
                elif line.startswith(b'{"type":"frame"'):
                    t = float(line[line.index(b'"t":') + 4:line.index(b',"positions"')])
                    self.times.append((t, now))
            self.buffer, self.offset = self.buffer[self.offset:], 0  # keep the buffer small
            return
        # f32: "SSF1", header length, header, then (kind, length, payload) records
        if self.header is None:
            if len(self.buffer) < 8:
                return
            (n,) = struct.unpack_from("<I", self.buffer, 4)
            if len(self.buffer) < 8 + n:
                return
            self.header = json.loads(self.buffer[8:8 + n])
            self.offset = 8 + n
        while len(self.buffer) >= self.offset + 8:
            kind, length = struct.unpack_from("<II", self.buffer, self.offset)
            if len(self.buffer) < self.offset + 8 + length:
                break
            if kind == 1:
                (t,) = struct.unpack_from("<d", self.buffer, self.offset + 16)
                self.times.append((t, now))
            self.offset += 8 + length
        self.buffer, self.offset = self.buffer[self.offset:], 0  # keep the buffer small


def measure(base: str, payload: bytes, fmt: str, frames: int) -> dict:
    """Seconds to the first frame and the first in-between frame (streams), to the last byte,
    the stream's frames/s after its first frame, and the header's cache status."""
    t0 = time.perf_counter()
    size = 0
    clock = FrameClock(fmt, t0)
    with httpx.Client(timeout=httpx.Timeout(600.0)) as client:
        with client.stream("POST", f"{base}/v1/meshes/morph", content=payload,
                           headers={"Content-Type": "application/json"}) as r:
            r.raise_for_status()
            cache = r.headers.get("x-shapespace-cache")
            for chunk in r.iter_bytes():
                size += len(chunk)
                if fmt != "glb":
                    clock.feed(chunk)
    total = time.perf_counter() - t0
    out = {"format": fmt, "cache": cache, "first_frame_s": None, "first_between_s": None, "total_s": total,
           "frames_per_s": frames / total, "megabytes": size / 1e6}
    if clock.times:
        assert len(clock.times) == frames, (len(clock.times), frames)
        out["first_frame_s"] = clock.times[0][1]
        out["first_between_s"] = next((s for t, s in clock.times if 0.0 < t < 1.0), None)
        after = clock.times[-1][1] - clock.times[0][1]
        out["frames_per_s"] = (frames - 1) / after if after > 0 else float("inf")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--formats", default="ndjson,f32,glb")
    args = ap.parse_args()
    cases = [("10,000 vertices", (100, 100), 60)]
    if not args.quick:
        cases.append(("166,000 vertices", (400, 415), 10))
    print("| mesh | frames | format | topology | first frame (s) | first in-between (s) | JSON parse (s) | "
          "all frames (s) | frames/s after the first | MB |")
    print("|---|---:|---|---|---:|---:|---:|---:|---:|---:|")
    with Server(workers=1) as server:
        measure(server.base, body(10, 10, 2, "ndjson"), "ndjson", 2)  # the kernels' compilation
        for name, shape, frames in cases:
            for k, fmt in enumerate(args.formats.split(",")):
                # a connectivity new to the worker for each format: the around count differs by k
                around = (shape[0] + k, shape[1])
                for topology, scale in (("cold", 1.0), ("cached", 1.5)):
                    payload = body(*around, frames, fmt, scale)
                    parse = parse_seconds(payload)
                    r = measure(server.base, payload, fmt, frames)
                    assert r["cache"] == ("miss" if topology == "cold" else "hit"), r
                    first = "whole file" if r["first_frame_s"] is None else f"{r['first_frame_s']:.2f}"
                    between = "whole file" if r["first_between_s"] is None else f"{r['first_between_s']:.2f}"
                    print(f"| {name} | {frames} | {fmt} | {topology} | {first} | {between} | {parse:.2f} | "
                          f"{r['total_s']:.2f} | {r['frames_per_s']:.1f} | {r['megabytes']:.1f} |", flush=True)


if __name__ == "__main__":
    main()
