"""Streaming over loopback: time to the first frame and frames per second of a mesh morph sent
as a JSON body to a real service, answered as NDJSON, f32 and GLB.

    python -m bench.stream                   # 10,000 vertices x 60 frames, 166,000 x 10
    python -m bench.stream --quick           # the 10,000-vertex mesh only
"""

from __future__ import annotations

import argparse
import json
import time

import httpx

from .cases import tube
from .load import Server


def body(n_around: int, n_along: int, frames: int, fmt: str) -> bytes:
    faces, p0, p1 = tube(n_around, n_along)
    return json.dumps({"faces": faces.tolist(), "pose0": p0.tolist(), "pose1": p1.tolist(), "frames": frames,
                       "format": fmt}).encode()


def measure(base: str, payload: bytes, fmt: str, frames: int) -> dict:
    """Seconds to the first frame's bytes (for streams), to the last byte, and frames/s."""
    t0 = time.perf_counter()
    first = None
    size = 0
    with httpx.Client(timeout=httpx.Timeout(600.0)) as client:
        with client.stream("POST", f"{base}/v1/meshes/morph", content=payload,
                           headers={"Content-Type": "application/json"}) as r:
            r.raise_for_status()
            seen = b""
            for chunk in r.iter_bytes():
                size += len(chunk)
                if first is None and fmt == "ndjson":
                    seen += chunk
                    if seen.count(b"\n") >= 2:
                        first = time.perf_counter() - t0
                elif first is None and fmt == "f32" and size > 4096:
                    first = time.perf_counter() - t0
    total = time.perf_counter() - t0
    return {"format": fmt, "first_frame_s": first, "total_s": total, "frames_per_s": frames / total,
            "megabytes": size / 1e6}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    cases = [("10,000 vertices", (100, 100), 60)]
    if not args.quick:
        cases.append(("166,000 vertices", (400, 415), 10))
    print("| mesh | frames | format | first frame (s) | all frames (s) | frames/s | MB |")
    print("|---|---:|---|---:|---:|---:|---:|")
    with Server(workers=1) as server:
        for name, shape, frames in cases:
            for fmt in ("ndjson", "f32", "glb"):
                payload = body(*shape, frames, fmt)
                measure(server.base, body(10, 10, 2, fmt), fmt, 2)
                r = measure(server.base, payload, fmt, frames)
                first = "whole file" if r["first_frame_s"] is None else f"{r['first_frame_s']:.2f}"
                print(f"| {name} | {frames} | {fmt} | {first} | {r['total_s']:.2f} | {r['frames_per_s']:.1f} | "
                      f"{r['megabytes']:.1f} |")


if __name__ == "__main__":
    main()
