"""`avoid_intersections`: every frame ends with no face pair through each other that neither pose
nor linear interpolation at its t has (a brute force over every face pair says so, frame by
frame), frames that had none are untouched, the ends are the poses, and the motion stays
continuous; through the service, the command line and the budget."""

from __future__ import annotations

import json

import httpx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shapespace.contact import Avoidance
from shapespace.errors import WorkLimitError
from shapespace.jobs import CONTACT_WEIGHT, mesh_job
from shapespace.specs import Limits, MeshSpec, Timing
from tests.shapes import fold, grid_sheet
from tests.test_cli import HAND0, HAND10, shapespace
from tests.test_contact import brute_force_vectorised as brute_force

VERTS, FACES = grid_sheet(6, 4)
TIMES = tuple(np.linspace(0, 1, 13).tolist())


def frames_of(pose0, pose1, **spec) -> np.ndarray:
    job = mesh_job(MeshSpec(FACES, pose0, pose1, **spec), Timing(times=TIMES), "ndjson")
    return np.concatenate([batch.positions for batch in job.batches()])


@settings(max_examples=12, deadline=None)
@given(hinge=st.sampled_from([0.4, 0.5]), start=st.floats(3.2, 3.5), end=st.floats(0.8, 1.6))
def test_no_frame_keeps_a_pair_that_neither_the_poses_nor_linear_interpolation_have(hinge, start, end):
    pose0, pose1 = fold(VERTS, hinge, start), fold(VERTS, hinge, end)
    plain, avoided = frames_of(pose0, pose1), frames_of(pose0, pose1, avoid_intersections=True)
    ends = brute_force(FACES, pose0) | brute_force(FACES, pose1)
    touched = 0
    for t, before, after in zip(TIMES, plain, avoided):
        allowed = ends | brute_force(FACES, (1 - t) * pose0 + t * pose1)
        assert brute_force(FACES, after) <= allowed, t
        if brute_force(FACES, before) <= allowed:
            np.testing.assert_array_equal(after, before)  # a frame with nothing to clear is left alone
        else:
            touched += 1
    np.testing.assert_array_equal(avoided[0], pose0)
    np.testing.assert_array_equal(avoided[-1], pose1)
    steps = np.linalg.norm(np.diff(avoided, axis=0), axis=2).max(axis=1)
    assert steps.max() <= 4 * np.median(steps), steps  # the blend does not pop


def test_the_fold_that_lsq_passes_through_itself_is_cleared():
    """Not vacuous: the default morph of this pair has 15 added pairs at t = 1/6 (brute force)."""
    pose0, pose1 = fold(VERTS, 0.4, 3.35), fold(VERTS, 0.4, 1.2)
    times = (0.0, 1 / 6, 1.0)
    plain = mesh_job(MeshSpec(FACES, pose0, pose1), Timing(times=times), "ndjson")
    avoided = mesh_job(MeshSpec(FACES, pose0, pose1, avoid_intersections=True), Timing(times=times), "ndjson")
    before, after = (np.concatenate([b.positions for b in job.batches()])[1] for job in (plain, avoided))
    assert len(brute_force(FACES, before)) == 15 and brute_force(FACES, after) == set()
    assert 0 < avoided.avoidance.cleared[1] <= 1


def test_the_budget_counts_every_check_avoidance_may_make():
    pose0, pose1 = fold(VERTS, 0.4, 3.35), fold(VERTS, 0.4, 1.2)
    checks = len(TIMES) * Avoidance.CHECKS + 2
    enough = int(np.ceil(checks * len(VERTS) * CONTACT_WEIGHT))
    mesh_job(MeshSpec(FACES, pose0, pose1, avoid_intersections=True), Timing(times=TIMES), "ndjson",
             Limits(max_work=enough))
    with pytest.raises(WorkLimitError) as refused:
        mesh_job(MeshSpec(FACES, pose0, pose1, avoid_intersections=True), Timing(times=TIMES), "ndjson",
                 Limits(max_work=enough - 1))
    assert refused.value.field == "avoid_intersections"


def test_the_service_and_the_command_line_avoid_them_on_the_hand(server):
    files = {"pose0": ("0.off", HAND0.read_bytes()), "pose1": ("10.off", HAND10.read_bytes())}
    answers = {}
    for avoid in ("false", "true"):
        answer = httpx.post(f"{server}/v1/meshes/morph", files=files, timeout=120, data={
            "times": "0,0.75,1", "intersections": "true", "avoid_intersections": avoid, "format": "ndjson"})
        assert answer.status_code == 200, answer.text
        answers[avoid] = [json.loads(line) for line in answer.content.splitlines()]
    # the hand's default morph adds 29 pairs at t = 3/4 (bench.contact), linear interpolation 13 of them
    assert answers["false"][2]["new_intersections"] == 29
    assert answers["true"][2]["new_intersections"] <= 13
    proc = shapespace("morph", HAND0, HAND10, "--times", "0,0.75,1", "--avoid-intersections", "--intersections",
                      "--server", server)
    assert proc.returncode == 0, proc.stderr
    assert [json.loads(line) for line in proc.stdout.splitlines()][2]["new_intersections"] == \
        answers["true"][2]["new_intersections"]
