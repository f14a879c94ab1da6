"""Hardening, second pass: the mesh options that multiply a morph's cost (first_edges, iterations,
candidates, the exponential walk's candidates) are inside the compute budget and the memory limit.

The properties are measured, not taken from the code under test: a frame's time per unit of work
with an option is within a small multiple of the plain walk's (so the budget does not undercount
an option), and first_edges walks' peak resident growth stays within what the memory rule counts.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time

import httpx
import pytest

from shapespace.errors import LimitExceededError, WorkLimitError
from shapespace.jobs import WALK_MEMORY, mesh_job
from shapespace.specs import Limits, MeshSpec, Timing
from tests.conftest import ROOT
from tests.shapes import fold, grid_sheet

VERTS, FACES = grid_sheet(99, 99)  # 10,000 vertices
POSE1 = fold(VERTS, 0.5, 1.3)
N = len(VERTS)


def _spec(method: str = "lsq", **options) -> MeshSpec:
    return MeshSpec(FACES, VERTS, POSE1, method=method, options=options)


@pytest.mark.parametrize("method, options", [("lsq", {"first_edges": 4}), ("auto", {"iterations": 1}),
                                             ("averaging", {"first_edges": 3}),
                                             ("averaging", {"candidates": 64})])
def test_options_that_multiply_a_frame_count_in_the_budget(method, options):
    frames = 20
    limits = Limits(max_work=2 * frames * N)  # twice the plain walk: these options cost more than that
    mesh_job(_spec(method), Timing(frames=frames), "f32", limits)  # the plain walk fits
    start = time.monotonic()
    with pytest.raises(WorkLimitError, match="max_work") as refused:
        mesh_job(_spec(method, **options), Timing(frames=frames), "f32", limits)
    assert next(iter(options)) in str(refused.value)
    assert time.monotonic() - start < 0.5  # before the morph is built


def _seconds_per_work(method: str, frames: int, **options) -> float:
    """Seconds of decoding per unit of the budget's work, for a morph with `options`."""
    job = mesh_job(_spec(method, **options), Timing(frames=frames + 2), "f32", Limits(max_work=10**12))
    work = frames * job.morph.decoder.frame_work()  # the end frames are the poses themselves
    start = time.perf_counter()
    for _ in job.batches():
        pass
    return (time.perf_counter() - start) / work


def test_the_budget_does_not_undercount_an_option():
    plain = min(_seconds_per_work("lsq", 24) for _ in range(2))
    for method, options in (("lsq", {"iterations": 20}), ("lsq", {"first_edges": 8}),
                            ("averaging", {"candidates": 64}), ("averaging", {"first_edges": 8})):
        costly = _seconds_per_work(method, 3, **options)
        # before: the budget counted a frame of 20 iterations as one walk, 27 times too little
        assert costly < 3 * plain, (method, options, costly / plain)


def test_the_exponential_walk_counts_its_candidates():
    verts, faces = grid_sheet(4, 5)  # 30 vertices whose exponential walk has 77,696 candidates
    spec = MeshSpec(faces, verts, fold(verts, 0.5, 1.3), method="exponential")
    frames = 500
    limits = Limits(max_work=50 * frames * len(verts))
    start = time.monotonic()
    with pytest.raises(WorkLimitError, match="max_work"):
        mesh_job(spec, Timing(frames=frames), "f32", limits)  # before: 500 frames of 9 ms were decoded
    assert time.monotonic() - start < 1
    plain = min(_seconds_per_work("lsq", 24) for _ in range(2))
    job = mesh_job(spec, Timing(frames=8), "f32")
    start = time.perf_counter()
    for _ in job.batches():
        pass
    assert (time.perf_counter() - start) / (6 * job.morph.decoder.frame_work()) < 3 * plain


def test_first_edges_walks_count_against_max_vertices():
    limits = Limits(max_vertices=4 * N)
    mesh_job(_spec(first_edges=12), Timing(frames=3), "f32", limits)  # 1 + 11/4 morphs' memory: fits
    start = time.monotonic()
    with pytest.raises(LimitExceededError, match="max_vertices") as refused:
        mesh_job(_spec(first_edges=64), Timing(frames=3), "f32", limits)
    assert refused.value.field == "first_edges" and time.monotonic() - start < 0.5


_GROWTH = """
import re, sys
from shapespace.jobs import mesh_job
from shapespace.specs import Limits, MeshSpec, Timing
from tests.shapes import fold, grid_sheet
v, f = grid_sheet(99, 99)
p1 = fold(v, 0.5, 1.3)
for _ in mesh_job(MeshSpec(f[:50], v, p1, method="lsq", weld=False), Timing(frames=3), "f32").batches():
    pass
def peak():  # this process's own peak resident size (ru_maxrss would count the parent's before exec)
    return int(re.search(r"VmHWM:\\s+(\\d+) kB", open("/proc/self/status").read()).group(1))
before = peak()
job = mesh_job(MeshSpec(f, v, p1, method="lsq", options={"first_edges": int(sys.argv[1])}), Timing(frames=3), "f32")
for _ in job.batches():
    pass
print(peak() - before)
"""


def _peak_growth(first_edges: int) -> int:
    out = subprocess.run([sys.executable, "-c", _GROWTH, str(first_edges)], cwd=ROOT, capture_output=True, text=True,
                         timeout=120, check=True)
    return int(out.stdout.split()[-1])


def test_first_edges_memory_is_within_what_the_rule_counts():
    plain, walks = _peak_growth(1), _peak_growth(9)
    # measured 20 MB and 51 MB at 10,000 vertices; the rule counts 1 + 8 / WALK_MEMORY morphs
    assert walks > 1.5 * plain, (plain, walks)  # the walks do cost memory (the rule is not idle)
    assert walks < plain * (1 + 8 / WALK_MEMORY), (plain, walks)


def test_first_edges_is_refused_by_the_service_within_the_budget(server):
    body = {"faces": FACES.tolist(), "pose0": VERTS.tolist(), "pose1": POSE1.tolist(), "frames": 400,
            "format": "ndjson", "first_edges": 64}  # 4M vertex-frames as one walk a frame, 256M as 64
    start = time.monotonic()
    r = httpx.post(server + "/v1/meshes/morph", content=json.dumps(body), timeout=60,
                   headers={"content-type": "application/json"})
    assert r.status_code == 422 and "first_edges" in r.text and "max_work" in r.text, r.text[:300]
    assert time.monotonic() - start < 5
