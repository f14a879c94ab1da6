"""Order invariance: relabel vertices and faces (same mesh), morph, undo the relabelling, and
report the RMS difference between the two runs, with and without the paper's remedy
(several first edges by farthest-point sampling, results averaged).

    python -m bench.order
"""

from __future__ import annotations

import numpy as np

from shapespace import MeshMorph

from .cases import mesh_cases


def relabelled(faces, pose0, pose1, rng):
    """The same mesh with vertices and faces permuted and each face's corners rotated."""
    n, m = pose0.shape[0], faces.shape[0]
    perm = rng.permutation(n)
    inv = np.argsort(perm)
    roll = rng.integers(0, 3, size=m)
    f = inv[faces]
    f = np.stack([f[np.arange(m), (roll + k) % 3] for k in range(3)], axis=1)[rng.permutation(m)]
    return f, pose0[perm], pose1[perm], perm


def rms(a, b):
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=-1))))


def main() -> None:
    rng = np.random.default_rng(0)
    cases = {k: v for k, v in mesh_cases(large=False).items() if not k.startswith("tube-500")}
    print("| mesh | method | first edges | RMS difference / mean edge length | Q at t=0.5 |")
    print("|---|---|---:|---:|---:|")
    for name, (faces, p0, p1) in cases.items():
        f2, q0, q1, perm = relabelled(faces, p0, p1, rng)
        for method in ("averaging", "lsq"):
            for k in (1, 4):
                a = MeshMorph(faces, p0, p1, method=method, first_edges=k)
                b = MeshMorph(f2, q0, q1, method=method, first_edges=k)
                fa, fb = a(0.5), b(0.5)
                back = np.empty_like(fb)
                back[perm] = fb
                from shapespace.metrics import frame_report

                mean_edge = float(a.point0.edge_lengths.mean())
                print(f"| {name} | {method} | {k} | {rms(fa, back) / mean_edge:.3g} | "
                      f"{frame_report(a, 0.5, fa)['Q']:.4g} |")


if __name__ == "__main__":
    main()
