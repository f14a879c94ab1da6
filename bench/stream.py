"""Streaming over loopback: time to the first frame and frames per second of a mesh morph sent
to a real service (one worker), answered as NDJSON, f32 and GLB.

    python -m bench.stream                   # 10,000 vertices x 60 frames, 166,000 x 10
    python -m bench.stream --quick           # the 10,000-vertex mesh only

For each mesh, format and upload two requests: `cold` (connectivity new to the worker: the
topology is built, the lsq factorisation included) and `cached` (the same faces with other
poses: the worker's topology cache holds its pose-independent part). Uploads: `json` (one JSON
body) and `npy` (multipart with .npy parts: faces int32, poses float32), the binary input for
large meshes. Columns:

- first frame: seconds from sending the request to the first frame's bytes (t = 0);
- first in-between: to the first frame with 0 < t < 1;
- after upload: the first in-between frame from the request's last byte being sent (httpx's
  `send_request_body.complete` trace event): the goal's clock, the upload's transfer left out;
- parse: the JSON body's parse on the service (`app.translate.parse_json`, measured here on the
  same bytes, the best of three; for npy the parts' read, `shapespace.io.arrays.read_array`),
  part of both the above; minus it, what follows the upload being read;
- frames/s: frames after the first frame over the seconds after it (the stream's rate).
"""

from __future__ import annotations

import argparse
import io
import json
import struct
import time

import httpx
import numpy as np

from . import machine
from .cases import tube
from .load import Server


def _npy(array: np.ndarray) -> bytes:
    out = io.BytesIO()
    np.save(out, array)
    return out.getvalue()


def request(n_around: int, n_along: int, frames: int, fmt: str, upload: str, scale: float = 1.0) -> dict:
    """The keyword arguments of the morph request: a JSON body, or multipart .npy parts."""
    faces, p0, p1 = tube(n_around, n_along)
    p0, p1 = p0 * scale, p1 * scale
    if upload == "json":
        return {"content": json.dumps({"faces": faces.tolist(), "pose0": p0.tolist(), "pose1": p1.tolist(),
                                       "frames": frames, "format": fmt}).encode(),
                "headers": {"Content-Type": "application/json"}}
    return {"files": {"faces": ("faces.npy", _npy(faces.astype(np.int32))),
                      "pose0": ("pose0.npy", _npy(p0.astype(np.float32))),
                      "pose1": ("pose1.npy", _npy(p1.astype(np.float32)))},
            "data": {"frames": str(frames), "format": fmt}}


def parse_seconds(kwargs: dict, repeats: int = 3) -> float:
    """The service's parse of the request's pose data, timed here on the same bytes: the best of
    `repeats`, since the first parses of a fresh process run several times slower (about 0.1 s
    against 0.014 s for a 10,000-vertex JSON body) than a worker's, which has parsed before."""
    from app import schemas
    from app.translate import parse_json
    from shapespace.io.arrays import read_array

    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        if "content" in kwargs:
            parse_json(schemas.MeshMorphRequest, kwargs["content"])
        else:
            for name, (filename, data) in kwargs["files"].items():
                read_array(data, filename=filename, what="faces" if name == "faces" else "points",
                           max_rows=1 << 30)
        best = min(best, time.perf_counter() - t0)
    return best


class FrameClock:
    """Arrival time of each frame of an NDJSON or f32 stream, from its bytes as they come.

    Linear in the stream's bytes (a growing bytearray, each byte scanned once), so the clock does
    not slow the stream it measures: a 166,000-vertex NDJSON frame is an 11 MB line."""

    def __init__(self, fmt: str, t0: float):
        self.fmt, self.t0 = fmt, t0
        self.buffer = bytearray()
        self.scanned = 0  # NDJSON: bytes of the buffer already searched for a newline
        self.times: list[tuple[float, float]] = []  # (t of the frame, seconds since t0)
        self.header = False  # seen (not parsed: a 166,000-vertex header lists 332,000 faces, 7 MB of JSON)

    def feed(self, chunk: bytes) -> None:
        now = time.perf_counter() - self.t0
        self.buffer += chunk
        start = 0
        if self.fmt == "ndjson":
            while (end := self.buffer.find(b"\n", self.scanned)) >= 0:
                if not self.header:
                    self.header = True
                else:
                    head = bytes(self.buffer[start:min(end, start + 200)])
                    if head.startswith(b'{"type":"frame"'):
                        self.times.append((float(head[head.index(b'"t":') + 4:head.index(b',"positions"')]), now))
                start = self.scanned = end + 1
            del self.buffer[:start]
            self.scanned = len(self.buffer)
            return
        # f32: "SSF1", header length, header, then (kind, length, payload) records
        if not self.header:
            if len(self.buffer) < 8:
                return
            (n,) = struct.unpack_from("<I", self.buffer, 4)
            if len(self.buffer) < 8 + n:
                return
            self.header = True
            start = 8 + n
        while len(self.buffer) >= start + 8:
            kind, length = struct.unpack_from("<II", self.buffer, start)
            if len(self.buffer) < start + 8 + length:
                break
            if kind == 1:
                (t,) = struct.unpack_from("<d", self.buffer, start + 16)
                self.times.append((t, now))
            start += 8 + length
        del self.buffer[:start]


def measure(base: str, kwargs: dict, fmt: str, frames: int) -> dict:
    """Seconds to the first frame and the first in-between frame (streams), the latter also from
    the request body's last byte being sent, to the last byte, the stream's frames/s after its
    first frame, and the header's cache status.

    The clock starts as the request is sent, on a new connection: after the httpx client is
    made, since making one (its TLS context, loaded though the request is plain http) takes 25
    to 45 ms, which a tool pays once, not per request."""
    size = 0
    sent: list[float] = []

    def trace(event: str, info: dict) -> None:
        if event == "http11.send_request_body.complete":
            sent.append(time.perf_counter() - t0)

    with httpx.Client(timeout=httpx.Timeout(600.0)) as client:
        t0 = time.perf_counter()
        clock = FrameClock(fmt, t0)
        with client.stream("POST", f"{base}/v1/meshes/morph", extensions={"trace": trace}, **kwargs) as r:
            r.raise_for_status()
            cache = r.headers.get("x-shapespace-cache")
            for chunk in r.iter_bytes():
                size += len(chunk)
                if fmt != "glb":
                    clock.feed(chunk)
    total = time.perf_counter() - t0
    out = {"format": fmt, "cache": cache, "first_frame_s": None, "first_between_s": None, "after_upload_s": None,
           "total_s": total, "frames_per_s": frames / total, "megabytes": size / 1e6}
    if clock.times:
        assert len(clock.times) == frames, (len(clock.times), frames)
        out["first_frame_s"] = clock.times[0][1]
        out["first_between_s"] = next((s for t, s in clock.times if 0.0 < t < 1.0), None)
        if out["first_between_s"] is not None:
            out["after_upload_s"] = out["first_between_s"] - sent[0]
        after = clock.times[-1][1] - clock.times[0][1]
        out["frames_per_s"] = (frames - 1) / after if after > 0 else float("inf")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--formats", default="ndjson:json,f32:json,f32:npy,glb:json",
                    help="format:upload pairs, comma-separated")
    args = ap.parse_args()
    cases = [("10,000 vertices", (100, 100), 60)]
    if not args.quick:
        cases.append(("166,000 vertices", (400, 415), 10))
    print(f"Measured on: {machine.describe()}\n")
    print("| mesh | frames | format | upload | topology | first frame (s) | first in-between (s) | after upload (s) | "
          "parse (s) | all frames (s) | frames/s after the first | MB |")
    print("|---|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|")
    with Server(workers=1) as server:
        measure(server.base, request(10, 10, 2, "ndjson", "json"), "ndjson", 2)  # the kernels' compilation
        for name, shape, frames in cases:
            for k, pair in enumerate(args.formats.split(",")):
                fmt, upload = pair.split(":")
                # a connectivity new to the worker for each row pair: the around count differs by k
                around = (shape[0] + k, shape[1])
                for topology, scale in (("cold", 1.0), ("cached", 1.5)):
                    kwargs = request(*around, frames, fmt, upload, scale)
                    parse = parse_seconds(kwargs)
                    r = measure(server.base, kwargs, fmt, frames)
                    assert r["cache"] == ("miss" if topology == "cold" else "hit"), r
                    first = "whole file" if r["first_frame_s"] is None else f"{r['first_frame_s']:.2f}"
                    between = "whole file" if r["first_between_s"] is None else f"{r['first_between_s']:.2f}"
                    after = "whole file" if r["after_upload_s"] is None else f"{r['after_upload_s']:.2f}"
                    print(f"| {name} | {frames} | {fmt} | {upload} | {topology} | {first} | {between} | {after} | "
                          f"{parse:.3f} | "
                          f"{r['total_s']:.2f} | {r['frames_per_s']:.1f} | {r['megabytes']:.1f} |", flush=True)


if __name__ == "__main__":
    main()
