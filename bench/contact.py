"""Self-intersections in between: how many face pairs of each frame pass through each other, and
how many of them neither end pose has (new), for the default method against linear
interpolation, on the pose pairs of ../shared/data that touch themselves, and the default with
`avoid_intersections` (`shapespace.contact.Avoidance`). Prints one table.

    python -m bench.contact

A cell is "pairs / new" at that t (`shapespace.contact`: faces sharing no vertex, an edge of one
crossing the other, by ipctk); "check (ms)" is the mean time of one frame's check and "frame
(ms)" of one frame's decode by the method at the same times (with avoidance: the decode and the
avoidance's own checks and blend), measured in the same run; "step" is the largest step between
consecutive frames of 17 over the median one (a pop shows as a large ratio).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from shapespace import MeshMorph, warmup
from shapespace.contact import Avoidance, SelfIntersections, new_pairs

from . import machine
from .cases import real_pair

PAIRS = {"hand 0->10": ("meshes/hand/0.off", "meshes/hand/10.off"),
         "horse-gallop 0001->0012": ("meshes/horse-gallop/0001.obj", "meshes/horse-gallop/0012.obj")}
TIMES = (0.0, 0.25, 0.5, 0.75, 1.0)
METHODS = {"linear": {"method": "linear"}, "lsq (default)": {}, "lsq, avoid_intersections": {}}
STEPS = np.linspace(0.0, 1.0, 17)


def rows():
    out = []
    for label, (a, b) in PAIRS.items():
        faces, pose0, pose1 = real_pair(a, b)
        check = SelfIntersections(faces)
        ends = [check(pose) for pose in (pose0, pose1)]
        inside = np.array(TIMES[1:-1])
        for name, options in METHODS.items():
            morph = MeshMorph(faces, pose0, pose1, **options)
            avoid = Avoidance(faces, pose0, pose1) if "avoid" in name else None

            def decoded(times, morph=morph, avoid=avoid):
                frames = morph(times)
                if avoid is not None:
                    frames = np.stack([x if morph.is_end(t) else avoid(k, t, x)
                                       for k, (t, x) in enumerate(zip(times.tolist(), frames))])
                return frames
            frames = decoded(np.array(TIMES))
            start = time.perf_counter()
            decoded(inside)
            decode = (time.perf_counter() - start) / inside.size
            path = decoded(STEPS)
            steps = np.linalg.norm(np.diff(path, axis=0), axis=2).max(axis=1)
            cells, seconds = [], 0.0
            for frame in frames:
                start = time.perf_counter()
                pairs = check(frame)
                seconds += time.perf_counter() - start
                cells.append(f"{len(pairs)} / {len(new_pairs(pairs, *ends))}")
            out.append((label, pose0.shape[0], name, cells, seconds / len(TIMES) * 1e3, decode * 1e3,
                        steps.max() / np.median(steps)))
    return out


def main() -> None:
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    warmup.warm_up()
    print(f"Measured on: {machine.describe()}\n")
    print("| mesh | vertices | method | t = 0 | t = 1/4 | t = 1/2 | t = 3/4 | t = 1 | check (ms) | frame (ms) | step |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for label, n, name, cells, ms, frame, step in rows():
        print(f"| {label} | {n:,} | {name} | {' | '.join(cells)} | {ms:.0f} | {frame:.1f} | {step:.2f} |")


if __name__ == "__main__":
    main()
