"""Hardening, second pass: a glTF document is built in place, so writing one takes memory in
proportion to its size, for every kind of document (the figures docs/operations.md gives).

The bound is the document's own size: what tracemalloc sees allocated while the frames already
decoded (`Collected`) are written, against the bytes written. Before, a mesh document's normals
and displacements of every frame were made whole in float64 and the buffer copied three times:
17 times the document at the peak.
"""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from shapespace.io.gltf_writer import mesh_animation
from shapespace.io.inputs import Upload, read_input
from shapespace.jobs import Collected, mesh_job, skeleton_job
from shapespace.specs import Limits, MeshSpec, SkeletonSpec, Timing
from tests.shapes import fold, grid_sheet

VERTS, FACES = grid_sheet(59, 59)  # 3,600 vertices
POSE1 = fold(VERTS, 0.5, 1.3)
FRAMES = 120  # about 10 MB of glb


def _write_peak(job) -> tuple[int, int]:
    """The document's size and the peak bytes allocated while writing it from its decoded frames."""
    collected = Collected(job)
    for batch in job.batches():
        collected.add(batch)
    tracemalloc.start()
    try:
        out = collected.document()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    return len(out), peak


@pytest.mark.parametrize("fmt, bound", [("glb", 3), ("gltf", 3.5)])
def test_a_mesh_document_is_written_within_a_few_times_its_size(fmt, bound):
    size, peak = _write_peak(mesh_job(MeshSpec(FACES, VERTS, POSE1), Timing(frames=FRAMES), fmt))
    assert size > 5e6 and peak < bound * size, (size, peak, peak / size)  # before: 17x (glb), 13x (gltf)


@pytest.mark.parametrize("fmt, bound", [("glb", 3), ("gltf", 3.5)])
def test_a_mesh_written_back_into_its_gltf_is_written_within_a_few_times_its_size(fmt, bound):
    model = mesh_animation(FACES, VERTS, np.stack([VERTS, POSE1]), normals=True)
    spec = read_input("mesh", {"model": Upload("model", "sheet.glb", model)}, {"target": "1"}, Limits())
    size, peak = _write_peak(mesh_job(spec, Timing(frames=FRAMES), fmt))
    assert size > 5e6 and peak < bound * size, (size, peak, peak / size)  # before: 3.1x (glb), 4.6x (gltf)


@pytest.mark.parametrize("orientations", [False, True])
def test_a_skeleton_document_is_written_within_the_documented_bound(orientations):
    rng = np.random.default_rng(0)
    n = 1000
    parents = np.array([-1] + [int(rng.integers(0, i)) for i in range(1, n)])
    pose0 = rng.random((n, 3)) * 10
    rotations = [Rotation.random(n, random_state=s).as_quat() for s in (1, 2)] if orientations else [None, None]
    spec = SkeletonSpec(parents, [f"j{i}" for i in range(n)], pose0, pose0 + rng.random((n, 3)), *rotations)
    size, peak = _write_peak(skeleton_job(spec, Timing(frames=300), "glb"))
    assert size > 5e6 and peak < 7 * size, (size, peak, peak / size)  # measured 5.1x to 6.2x
