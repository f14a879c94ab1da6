"""The `intersections` option end to end: every frame record's counts and new pairs equal a
brute force over that frame's positions (tests/test_contact.py's Möller-Trumbore over every face
pair), the end's summary follows from the frames, and the same report reaches the user through
the service (JSON body and upload), the Python client, glb extras and the command line; formats
that cannot carry it, and skeletons, are refused by name."""

from __future__ import annotations

import json

import httpx
import numpy as np
import pytest

from shapespace.io.gltf.container import Container
from shapespace.io.streams import NDJSONEncoder
from shapespace.jobs import mesh_job, stream_bytes, stream_end
from shapespace.specs import MeshSpec, Timing
from tests.shapes import fold, grid_sheet
from tests.test_cli import HAND0, HAND10, shapespace
from tests.test_contact import brute_force_vectorised as brute_force

VERTS, FACES = grid_sheet(6, 4)
_BUMPED = VERTS.copy()
_BUMPED[:, 2] -= 0.15 * np.sin(np.pi * VERTS[:, 1]) * (VERTS[:, 0] < 0.5)
CASES = {
    # lsq passes the folded part through the sheet at t = 1/6 although neither pose intersects
    "adds": (fold(VERTS, 0.4, 3.35), fold(VERTS, 0.4, 1.2)),
    # pose0's folded part passes through the bumped sheet: 18 pairs, known at t = 0
    "ends": (fold(_BUMPED, 0.5, 3.3), fold(VERTS, 0.5, 1.2)),
}
TIMES = tuple(np.linspace(0, 1, 7).tolist())


def ndjson_records(pose0, pose1, **spec) -> list[dict]:
    job = mesh_job(MeshSpec(FACES, pose0, pose1, intersections=True, **spec), Timing(times=TIMES), "ndjson")
    encoder = NDJSONEncoder()
    data = encoder.header(job.header()) + b"".join(stream_bytes(encoder, b) for b in job.batches())
    data += stream_end(encoder, job, len(TIMES))
    return [json.loads(line) for line in data.splitlines()]


@pytest.mark.parametrize("case", sorted(CASES))
def test_every_frame_reports_the_pairs_a_brute_force_finds(case):
    pose0, pose1 = CASES[case]
    records = ndjson_records(pose0, pose1)
    ends = brute_force(FACES, pose0) | brute_force(FACES, pose1)
    frames = [r for r in records if r["type"] == "frame"]
    for record in frames:
        found = brute_force(FACES, np.array(record["positions"]))
        assert record["intersections"] == len(found), record["index"]
        assert {tuple(p) for p in record["new_pairs"]} == found - ends, record["index"]
        assert record["new_intersections"] == len(found - ends)
    new = [r["new_intersections"] for r in frames]
    end = records[-1]
    assert end["intersections"] == {
        "ends": [len(brute_force(FACES, pose0)), len(brute_force(FACES, pose1))],
        "frames_with_new": sum(1 for k in new if k), "most_new": max(new),
        "frame_most_new": new.index(max(new)) if max(new) else None}
    # neither case is vacuous: one adds pairs in between, the other has them at an end
    assert max(new) > 0 if case == "adds" else end["intersections"]["ends"][0] > 0


def test_without_the_option_the_records_are_as_before():
    job = mesh_job(MeshSpec(FACES, *CASES["adds"]), Timing(times=TIMES), "ndjson")
    encoder = NDJSONEncoder()
    frame = json.loads(next(stream_bytes(encoder, b) for b in job.batches()))
    assert set(frame) == {"type", "index", "t", "positions"}
    assert json.loads(stream_end(encoder, job, len(TIMES))) == {"type": "end", "frames": len(TIMES)}


def body(case: str = "adds", **extra) -> dict:
    pose0, pose1 = CASES[case]
    return {"faces": FACES.tolist(), "pose0": pose0.tolist(), "pose1": pose1.tolist(), "times": list(TIMES),
            "intersections": True, **extra}


def test_the_service_streams_the_report_and_puts_it_in_glb_extras(server):
    local = ndjson_records(*CASES["adds"])
    answer = httpx.post(f"{server}/v1/meshes/morph", json=body(format="ndjson"), timeout=60)
    assert answer.status_code == 200, answer.text
    remote = [json.loads(line) for line in answer.content.splitlines()]
    keys = ("intersections", "new_intersections", "new_pairs")
    assert [{k: r.get(k) for k in keys} for r in remote[1:]] == [{k: r.get(k) for k in keys} for r in local[1:]]
    assert remote[-1]["intersections"] == local[-1]["intersections"]
    document = httpx.post(f"{server}/v1/meshes/morph", json=body(format="json"), timeout=60).json()
    assert document["intersections"] == local[-1]["intersections"]
    assert [f["new_intersections"] for f in document["frames"]] == [r["new_intersections"] for r in local[1:-1]]
    glb = httpx.post(f"{server}/v1/meshes/morph", json=body(format="glb"), timeout=60)
    assert glb.status_code == 200, glb.text
    extras = Container(glb.content, "morph.glb", None).raw["animations"][-1]["extras"]["shapespace"]
    assert extras["intersections"] == {**local[-1]["intersections"],
                                       "intersections": [r["intersections"] for r in local[1:-1]],
                                       "new_intersections": [r["new_intersections"] for r in local[1:-1]]}


def test_the_upload_form_takes_the_option(server):
    files = {"pose0": ("0.off", HAND0.read_bytes()), "pose1": ("10.off", HAND10.read_bytes())}
    answer = httpx.post(f"{server}/v1/meshes/morph", files=files, timeout=60,
                        data={"times": "0,0.75,1", "intersections": "true", "format": "ndjson"})
    assert answer.status_code == 200, answer.text
    records = [json.loads(line) for line in answer.content.splitlines()]
    assert [r["new_intersections"] for r in records[1:-1]][0::2] == [0, 0]  # the poses themselves add none
    assert records[-1]["intersections"]["ends"][1] > 0


@pytest.mark.parametrize("fmt", ["f32", "obj"])
def test_formats_that_cannot_carry_it_are_refused_by_name(server, fmt):
    answer = httpx.post(f"{server}/v1/meshes/morph", json=body(format=fmt), timeout=60)
    assert answer.status_code == 422, answer.text
    problem = answer.json()
    assert [e["field"] for e in problem["errors"]] == ["intersections"] and "ndjson" in problem["detail"], problem


def test_a_skeleton_has_no_such_option(server):
    answer = httpx.post(f"{server}/v1/skeletons/morph", timeout=60, json={
        "parents": [-1, 0], "pose0": [[0, 0, 0], [0, 1, 0]], "pose1": [[0, 0, 0], [1, 0, 0]], "frames": 3,
        "intersections": True})
    assert answer.status_code == 422 and "intersections" in answer.text


def test_the_python_client_gives_each_frame_its_report_and_the_summary(server):
    from shapespace_client import Client

    local = ndjson_records(*CASES["adds"])
    with Client(server) as client:
        stream = client.morph_mesh(FACES, *CASES["adds"], times=TIMES, intersections=True)
        with stream:
            reports = [frame.report for frame in stream]
        assert stream.format == "ndjson"
        assert reports == [{k: r[k] for k in ("intersections", "new_intersections", "new_pairs")}
                           for r in local[1:-1]]
        assert stream.intersections == local[-1]["intersections"]
        plain = client.morph_mesh(FACES, *CASES["adds"], times=TIMES)
        with plain:
            assert [frame.report for frame in plain] == [None] * len(TIMES)
        assert plain.intersections is None


def test_the_command_line_says_the_summary_locally_and_through_the_service(server, tmp_path):
    out = tmp_path / "h.glb"
    lines = []
    for where in ((), ("--server", server)):
        proc = shapespace("morph", HAND0, HAND10, "--times", "0,0.75,1", "--intersections", "-o", out, *where)
        assert proc.returncode == 0, proc.stderr
        lines.append(proc.stderr)
        extras = Container(out.read_bytes(), "h.glb", None).raw["animations"][-1]["extras"]["shapespace"]
        summary = extras["intersections"]
        assert summary["intersections"][0] == summary["ends"][0]
    assert lines[0] == lines[1]
    new = summary["new_intersections"][1]
    assert lines[0].strip() == (
        f"shapespace morph: intersections: 1 of 3 frames have face pairs through each other that neither pose has "
        f"(most {new}, first at frame 1); pose0 has {summary['ends'][0]}, pose1 {summary['ends'][1]}"
        if new else f"shapespace morph: intersections: no frame of 3 has face pairs through each other that neither "
        f"pose has; pose0 has {summary['ends'][0]}, pose1 {summary['ends'][1]}")
    refused = shapespace("morph", HAND0, HAND10, "--frames", 3, "--intersections", "--format", "f32")
    assert refused.returncode != 0 and "intersections" in refused.stderr


def test_the_check_counts_in_the_compute_budget():
    from shapespace.errors import WorkLimitError
    from shapespace.jobs import CONTACT_WEIGHT
    from shapespace.specs import Limits

    n = len(VERTS)
    plain = (len(TIMES) + 2) * n * CONTACT_WEIGHT  # what the report's checks (every frame and both poses) cost
    limits = Limits(max_work=int(plain) - 1)
    mesh_job(MeshSpec(FACES, *CASES["adds"]), Timing(times=TIMES), "ndjson", limits)  # fits without the report
    with pytest.raises(WorkLimitError) as refused:
        mesh_job(MeshSpec(FACES, *CASES["adds"], intersections=True), Timing(times=TIMES), "ndjson", limits)
    assert refused.value.field == "intersections"
    mesh_job(MeshSpec(FACES, *CASES["adds"], intersections=True), Timing(times=TIMES), "ndjson",
             Limits(max_work=int(plain)))
