"""Method comparison on the same frames: Q, RMS relative edge error, normal angle error, the
volume change and conformal distortion of Eisenberger and Cremers (2020), the face pairs through
each other that neither pose has, and time per frame at t = 0.5, and continuity (the largest step between consecutive frames of 41
over the median step: 1 is an even pace, a pop shows as a large ratio; meshes up to
PEER_LIMIT vertices), for linear interpolation, the paper's averaging, lsq at 0-3
refinement iterations and, when installed, morphomatics' FundamentalCoords and
DifferentialCoords; per mesh, the default method's Q over the best morphomatics space's;
plus, on the horse gallop, the distance of each method's frames to the captured in-between
frames.

    python -m bench.compare            # all meshes (a few minutes with morphomatics)
    python -m bench.compare --quick    # without the 135k/166k meshes
"""

from __future__ import annotations

import argparse

import numpy as np

from shapespace import MeshMorph
from shapespace.alignment import RigidAlignment
from shapespace.contact import ContactReport
from shapespace.errors import LimitExceededError
from shapespace.metrics import frame_report

from . import machine, peers
from .cases import DATA, load, mesh_cases
from .core import best_of as timed

METHODS = {
    "linear": dict(method="linear"),
    "averaging (K=4)": dict(method="averaging"),
    "lsq, 0 iterations (default)": dict(method="lsq", iterations=0),
    "lsq, 1 iteration": dict(method="lsq", iterations=1),
    "lsq, 2 iterations": dict(method="lsq", iterations=2),
    "lsq, 3 iterations": dict(method="lsq", iterations=3),
}
DEFAULT = "lsq, 0 iterations (default)"
PEER_LIMIT = 20_000
CONTINUITY_FRAMES = 41


def continuity(morph, n_vertices: int) -> float:
    """Largest over median of the largest vertex step between consecutive frames of `morph`
    (a callable t -> (n, 3)) at CONTINUITY_FRAMES even times; NaN above PEER_LIMIT vertices."""
    if n_vertices > PEER_LIMIT:
        return float("nan")
    frames = np.stack([morph(float(t)) for t in np.linspace(0.0, 1.0, CONTINUITY_FRAMES)])
    steps = np.linalg.norm(np.diff(frames, axis=0), axis=-1).max(axis=1)
    return float(steps.max() / np.median(steps))


def report(reference, frame, contacts) -> dict:
    """`frame_report` at t = 0.5 with the new intersections; "tangled" where the frame is too
    tangled to check (`shapespace.contact.CANDIDATE_LIMIT`: a drifting method's frame)."""
    try:
        return frame_report(reference, 0.5, frame, contacts)
    except LimitExceededError:
        return {**frame_report(reference, 0.5, frame), "new_intersections": "tangled"}


def rows_for(name, faces, p0, p1, with_peers):
    """(mesh, method, encode s, frame s, frame_report at t = 0.5, continuity) per method."""
    out = []
    reference = MeshMorph(faces, p0, p1, method="lsq")
    contacts = ContactReport(faces, p0, p1)
    n = p0.shape[0]
    for label, kw in METHODS.items():
        t_enc, m = timed(lambda: MeshMorph(faces, p0, p1, **kw), 1)
        m(0.5)
        t_frame, frame = timed(lambda: m(0.5))
        out.append((name, label, t_enc, t_frame, report(reference, frame, contacts), continuity(m, n)))
    if with_peers and peers.available() and n <= PEER_LIMIT:
        for space in ("fundamental", "differential"):
            t_enc, mm = timed(lambda: peers.MorphomaticsMorph(faces, p0, p1, space), 1)
            t_frame, frame = timed(lambda: mm(0.5), 2)
            out.append((name, f"morphomatics {space}", t_enc, t_frame, report(reference, frame, contacts),
                        continuity(mm, n)))
    return out


def against_best_peer(rows):
    """(mesh, default Q, best peer label, its Q, default over best, default frame s over the
    DifferentialCoords frame s) for one mesh's rows, or None without peer rows."""
    by = {label: (tf, r["Q"]) for _, label, _, tf, r, _ in rows}
    peer = {label: q for label, (_, q) in by.items() if label.startswith("morphomatics")}
    if not peer:
        return None
    best = min(peer, key=peer.get)
    frame_ratio = by[DEFAULT][0] / by["morphomatics differential"][0]
    return rows[0][0], by[DEFAULT][1], best, peer[best], by[DEFAULT][1] / peer[best], frame_ratio


def gallop_truth(with_peers):
    """Morph captured frame 1 to frame 6 and compare t = i/5 with captured frames 2..5."""
    poses = [load(DATA / f"meshes/horse-gallop/{i:04d}.obj")[0] for i in range(1, 7)]
    faces = load(DATA / "meshes/horse-gallop/0001.obj")[1]
    times = np.linspace(0, 1, 6)[1:-1]
    mean_edge = float(MeshMorph(faces, poses[0], poses[-1], method="linear").point0.edge_lengths.mean())
    makers = {label: (lambda kw=kw: MeshMorph(faces, poses[0], poses[-1], **kw)) for label, kw in METHODS.items()}
    if with_peers and peers.available():
        for space in ("fundamental", "differential"):
            makers[f"morphomatics {space}"] = lambda s=space: peers.MorphomaticsMorph(faces, poses[0], poses[-1], s)
    rows = []
    for label, make in makers.items():
        m = make()
        dists = []
        for t, truth in zip(times, poses[1:-1]):
            frame = m(float(t))
            fit = RigidAlignment.fit(truth, frame).apply(frame)
            dists.append(np.sqrt(np.mean(np.sum((fit - truth) ** 2, axis=1))) / mean_edge)
        rows.append((label, dists))
    return times, rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="skip the 135k and 166k vertex meshes")
    ap.add_argument("--no-peers", action="store_true", help="skip morphomatics even when installed")
    args = ap.parse_args()
    with_peers = not args.no_peers
    print(f"Measured on: {machine.describe()}\n")
    print("### Methods x meshes, one frame at t = 0.5\n")
    if with_peers and not peers.available():
        print("(morphomatics is not installed: `pip install morphomatics` to add its rows)\n")
    print("| mesh | method | encode (s) | frame (ms) | Q | RMS rel. edge error | RMS normal error (deg) "
          "| volume change | conformal mean / max | new pairs | largest / median step |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    summary = []
    for name, (faces, p0, p1) in mesh_cases(large=not args.quick).items():
        rows = rows_for(f"{name} ({p0.shape[0]:,} v)", faces, p0, p1, with_peers)
        for mesh, label, te, tf, r, c in rows:
            volume = "-" if r["volume_change"] is None else f"{r['volume_change']:.2g}"
            print(f"| {mesh} | {label} | {te:.3f} | {tf * 1e3:.1f} | {r['Q']:.4g} | {r['edge_rms']:.3g} | "
                  f"{r['normal_rms_deg']:.3g} | {volume} | {r['conformal_mean']:.2g} / {r['conformal_max']:.2g} | "
                  f"{r['new_intersections']} | {'-' if np.isnan(c) else f'{c:.2f}'} |")
        summary.append(against_best_peer(rows))
    summary = [s for s in summary if s is not None]
    if summary:
        print(f"\n### The default method ({DEFAULT}) against the best morphomatics space\n")
        print("| mesh | default Q | best peer | peer Q | default / peer Q | default frame / DifferentialCoords frame |")
        print("|---|---:|---|---:|---:|---:|")
        for mesh, q, best, q_peer, ratio, frame_ratio in summary:
            print(f"| {mesh} | {q:.4g} | {best} | {q_peer:.4g} | {ratio:.3g} | {frame_ratio:.2f} |")
    times, rows = gallop_truth(with_peers)
    print("\n### Horse gallop: frame 1 -> 6, distance to the captured frames 2-5\n")
    print("RMS vertex distance after rigid alignment, in mean edge lengths.\n")
    print("| method | " + " | ".join(f"t = {t:.1f} (frame {i + 2})" for i, t in enumerate(times)) + " |")
    print("|---|" + "---:|" * len(times))
    for label, dists in rows:
        print(f"| {label} | " + " | ".join(f"{d:.3f}" for d in dists) + " |")


if __name__ == "__main__":
    main()
