"""Core benchmark: encode and one-frame decode times and Q for every method, on the paper's
Table 1 sizes and the real pairs in ../shared/data. Prints markdown tables.

    python -m bench.core            # everything (about a minute on 2 cores)
    python -m bench.core --quick    # without the 135k/166k/337k meshes
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from shapespace import MeshMorph, SkeletonMorph, warmup
from shapespace.metrics import frame_report

from . import machine
from .cases import mesh_cases, polygon_strip


def best_of(fn, repeat: int = 3) -> tuple[float, object]:
    best, out = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def mesh_rows(cases, methods=("linear", "averaging", "lsq", "exponential")):
    rows = []
    for name, (faces, p0, p1) in cases.items():
        for method in methods:
            if method == "exponential" and faces.shape[0] > 64:
                continue
            t_enc, morph = best_of(lambda: MeshMorph(faces, p0, p1, method=method), 1)
            morph(0.5)
            t_dec, frame = best_of(lambda: morph(0.5))
            r = frame_report(morph, 0.5, frame)
            rows.append((name, p0.shape[0], morph.method, t_enc, t_dec, r["Q"], r["edge_rms"]))
    return rows


def first_frame_rows(cases, methods=("averaging", "lsq")):
    """Per mesh and method: encode (building the morph, the lsq factor included) plus the
    first frame at t = 0.5, in seconds, and each method's total over averaging's."""
    rows = []
    for name, (faces, p0, p1) in cases.items():
        totals = {}
        for method in methods:
            t0 = time.perf_counter()
            morph = MeshMorph(faces, p0, p1, method=method)
            t1 = time.perf_counter()
            morph(0.5)
            t2 = time.perf_counter()
            totals[method] = (t1 - t0, t2 - t1)
        base = sum(totals["averaging"])
        for method, (te, tf) in totals.items():
            rows.append((name, p0.shape[0], method, te, tf, (te + tf) / base))
    return rows


def k_rows(cases, ks=(1, 2, 4, 8, 16)):
    rows = []
    for name, (faces, p0, p1) in cases.items():
        qs = []
        for k in ks:
            m = MeshMorph(faces, p0, p1, method="averaging", candidates=k)
            qs.append(frame_report(m, 0.5, m(0.5))["Q"])
        rows.append((name, qs))
    return rows


def polygon_rows(sizes=(500, 10_000, 166_000)):
    rows = []
    for n in sizes:
        faces, p0, p1 = polygon_strip(n)
        t_enc, morph = best_of(lambda: MeshMorph(faces, p0, p1), 1)
        morph(0.5)
        t_dec, frame = best_of(lambda: morph(0.5))
        r = frame_report(morph, 0.5, frame)
        rows.append((f"strip-{n}", p0.shape[0], morph.method, t_enc, t_dec, r["Q"], r["edge_rms"]))
    return rows


def skeleton_rows(sizes=((100, 1000), (1000, 1000))):
    rng = np.random.default_rng(0)
    rows = []
    for joints, frames in sizes:
        parents = np.array([-1] + [int(rng.integers(0, i)) for i in range(1, joints)])
        p0, p1 = rng.normal(size=(joints, 3)), rng.normal(size=(joints, 3))
        t_enc, morph = best_of(lambda: SkeletonMorph(parents, p0, p1), 1)
        times = np.linspace(0, 1, frames)
        morph(times)
        t_dec, _ = best_of(lambda: morph(times))
        rows.append((joints, frames, t_enc, t_dec, t_dec / frames * 1e6))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="skip the 135k, 166k and 337k vertex meshes")
    args = ap.parse_args()
    warmup.warm_up()  # load (or compile) the kernels first, so the first row does not pay for it
    cases = mesh_cases(large=not args.quick)
    small = {"tube-12": _tiny()}
    print(f"Measured on: {machine.describe()}\n")
    print("### Meshes: one frame at t = 0.5\n")
    print("| mesh | vertices | method | encode (s) | frame (ms) | Q | RMS rel. edge error |")
    print("|---|---:|---|---:|---:|---:|---:|")
    for name, n, method, te, td, q, rms in polygon_rows() + mesh_rows({**small, **cases}):
        print(f"| {name} | {n:,} | {method} | {te:.3f} | {td * 1e3:.1f} | {q:.4g} | {rms:.3g} |")
    print("\n### Encode plus first frame, against averaging's (goal: lsq within 3x)\n")
    print("| mesh | vertices | method | encode (s) | first frame (s) | total / averaging's |")
    print("|---|---:|---|---:|---:|---:|")
    for name, n, method, te, tf, ratio in first_frame_rows(cases):
        print(f"| {name} | {n:,} | {method} | {te:.3f} | {tf:.3f} | {ratio:.2f} |")
    print("\n### Averaging: Q at t = 0.5 against the candidate budget K\n")
    ks = (1, 2, 4, 8, 16)
    print("| mesh | " + " | ".join(f"K={k}" for k in ks) + " |")
    print("|---|" + "---:|" * len(ks))
    for name, qs in k_rows({k: v for k, v in cases.items() if v[1].shape[0] < 20_000}, ks):
        print(f"| {name} | " + " | ".join(f"{q:.4g}" for q in qs) + " |")
    print("\n### Skeletons: many frames at once\n")
    print("| joints | frames | encode (ms) | all frames (ms) | per frame (us) |")
    print("|---:|---:|---:|---:|---:|")
    for joints, frames, te, td, per in skeleton_rows():
        print(f"| {joints:,} | {frames:,} | {te * 1e3:.2f} | {td * 1e3:.1f} | {per:.1f} |")


def _tiny():
    from .cases import tube

    return tube(4, 3, bend=1.0)


if __name__ == "__main__":
    main()
