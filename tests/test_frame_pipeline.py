"""The per-frame fast path: compiled kernels against their formulas written out here, the
two-stage frame pipeline against one-frame decoding, and a job's reuse of its checked end frames."""

from __future__ import annotations

import math
import threading
from concurrent.futures import ThreadPoolExecutor
from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import shapespace.mesh as mesh_module
from shapespace import mesh_space
from shapespace import NonFiniteError, kernels, lsq, topology
from shapespace.cache import PrecomputeCache
from shapespace.jobs import mesh_job
from shapespace.decoders.least_squares import LeastSquares
from shapespace.decoders.walks import Averaging
from shapespace.lsq import LeastSquaresSolver
from shapespace.mesh import MeshMorph, MeshSpace
from shapespace.specs import MeshSpec, Timing
from tests.shapes import fold, grid_sheet, icosphere


def _bumpy_sphere(seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    verts, faces = icosphere(2)
    rng = np.random.default_rng(seed)
    pose0 = verts * (1.0 + 0.1 * rng.random((verts.shape[0], 1)))
    pose1 = pose0 @ np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]) * 1.2 + 0.05 * rng.random(pose0.shape)
    return faces, pose0, pose1


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_face_shading_kernel_is_the_cross_product_rule_and_the_edges_squares(seed):
    rng = np.random.default_rng(seed)
    verts = rng.normal(size=(30, 3))
    faces = rng.integers(0, 30, size=(50, 3))
    faces[0] = [3, 3, 7]  # a repeated index: zero area, zero normal
    normals, area2, square_sum = kernels.face_shading(faces, verts)
    expected = 0.0  # each face's edges v0 -> v1 -> v2 -> v0, coordinate by coordinate, in turn
    for face in faces:
        for c in range(3):
            for d in verts[face[(c + 1) % 3]] - verts[face[c]]:
                expected += float(d) * float(d)
    assert square_sum == expected
    cross = np.array([np.cross(verts[j] - verts[i], verts[k] - verts[i]) for i, j, k in faces])
    length = np.sqrt((cross**2).sum(axis=1))
    np.testing.assert_allclose(area2, length, rtol=1e-14, atol=0)
    safe = np.where(length > 0, length, 1.0)
    np.testing.assert_allclose(normals, cross / safe[:, None], rtol=1e-13, atol=1e-15)
    assert area2[0] == 0 and not normals[0].any()


def test_hinge_angles_kernel_matches_the_signed_angle_about_the_shared_edge():
    verts, faces = grid_sheet(4, 3)
    for angle in (0.3, -1.2, 2.9):
        pose = fold(verts, 0.5, angle)
        morph = MeshMorph(faces, verts, pose, method="lsq", align=False)
        space = morph.space
        got = space.dihedrals(pose)
        n = np.array([np.cross(pose[b] - pose[a], pose[c] - pose[a]) for a, b, c in space.faces])
        n /= np.linalg.norm(n, axis=1)[:, None]
        for arc in range(got.size):
            parent = space.arc_parent[arc]
            if parent < 0:
                assert got[arc] == 0.0
                continue
            axis = pose[space.arc_w[arc]] - pose[space.arc_u[arc]]
            axis /= np.linalg.norm(axis)
            p, c = n[parent], n[space.arc_face[arc]]
            expected = np.arctan2(np.dot(np.cross(p, c), axis), np.dot(p, c))
            assert got[arc] == pytest.approx(expected, abs=1e-12)
        # the fold's own hinge turns by the fold's angle, every other arc stays flat
        assert np.sort(np.abs(got))[-1] == pytest.approx(abs(angle), abs=1e-12)


def _tree_arc_angle(pose, normals, parent, child, u, w):
    """The hinge angle of one tree arc, straight from its parent's and child's normals about
    u -> w, in the float operations the per-edge kernel does (Python floats are IEEE doubles)."""
    ex, ey, ez = (float(pose[w, k]) - float(pose[u, k]) for k in range(3))
    d = math.sqrt(ex * ex + ey * ey + ez * ez)
    ex, ey, ez = (ex / d, ey / d, ez / d) if d > 1e-300 else (0.0, 0.0, 0.0)
    px, py, pz = (float(v) for v in normals[parent])
    cx, cy, cz = (float(v) for v in normals[child])
    sine = (py * cz - pz * cy) * ex + (pz * cx - px * cz) * ey + (px * cy - py * cx) * ez
    return math.atan2(sine, px * cx + py * cy + pz * cz)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1), st.booleans())
def test_hinge_angles_by_edge_are_each_tree_arcs_own_to_the_bit(seed, flip):
    """`topology.edge_hinge_angles` once per pose, then `hinge_motion` per walk: every tree arc's
    angle equals the one computed from its own parent, child and u -> w, bit for bit, whichever
    face is numbered lower and whichever way the edge is stored (faces' windings flipped at
    random, the roots chosen at random)."""
    faces, pose0, pose1 = _bumpy_sphere(seed % 1000)
    rng = np.random.default_rng(seed)
    if flip:
        turn = rng.random(faces.shape[0]) < 0.5
        faces[turn] = faces[turn][:, ::-1]
    space = MeshSpace(faces, (pose0, pose1), np.array([rng.integers(faces.shape[0])]))
    for pose in (pose0, pose1):
        normals = topology.face_normals(faces, pose)[0]
        got = space.hinge_motion(*[topology.edge_hinge_angles(space.graph, space.edges, normals, pose)] * 2)[0]
        for arc in range(got.size):
            parent = space.arc_parent[arc]
            expected = 0.0 if parent < 0 else _tree_arc_angle(pose, normals, parent, space.arc_face[arc],
                                                             space.arc_u[arc], space.arc_w[arc])
            assert got[arc] == expected or (np.isnan(got[arc]) and np.isnan(expected)), arc


@settings(max_examples=50, deadline=None)
@given(st.lists(st.tuples(st.sampled_from([0.0, -0.0, np.pi, -np.pi, np.pi / 2, 3.0, -3.0, 1e-300]),
                          st.floats(-np.pi, np.pi)), min_size=1, max_size=40))
def test_hinge_motion_kernel_wraps_the_change_as_numpys_mod(pairs):
    """The change the kernel computes is numpy's mod(a1 - a0 + pi, 2 pi) - pi to the bit, at
    half turns, zeros of either sign and tiny differences too (arcs whose parent is the lower
    face and whose u is the edge's first vertex, so no sign is flipped)."""
    a0 = np.array([p[0] for p in pairs] + [p[1] for p in pairs])
    a1 = np.array([p[1] for p in pairs] + [p[0] for p in pairs])
    k = a0.size
    edges = np.stack([np.arange(k), np.arange(k) + 1], axis=1)
    angle0, change = np.zeros(k), np.zeros(k)
    kernels.hinge_motion(a0, a1, edges, np.arange(k) + 1, np.arange(k), np.arange(k), np.arange(k), angle0, change,
                         0, k)
    np.testing.assert_array_equal(angle0, a0)
    expected = np.mod(a1 - a0 + np.pi, 2.0 * np.pi) - np.pi
    assert np.array_equal(change, expected) and np.array_equal(np.signbit(change), np.signbit(expected))


def test_fit_solves_the_normal_equations_of_the_placed_edges():
    """The compiled right-hand side against D^T g built densely: the least-squares positions of
    per-face copies that disagree, with each piece's mean at the mean of its copies."""
    faces, pose0, _ = _bumpy_sphere(3)
    rng = np.random.default_rng(5)
    corners = pose0[faces] + 0.01 * rng.normal(size=(faces.shape[0], 3, 3))
    valid = np.ones(faces.shape[0], dtype=bool)
    valid[[4, 9]] = False
    corners[~valid] = 1e6  # ignored rows
    solver = LeastSquaresSolver(faces, valid, pose0.shape[0])
    got = solver.fit([corners])
    n = pose0.shape[0]
    rows, rhs = [], []
    for f in np.flatnonzero(valid):
        for c in range(3):
            d = (c + 1) % 3
            row = np.zeros(n)
            row[faces[f, d]] += 1.0
            row[faces[f, c]] -= 1.0
            rows.append(row)
            rhs.append(corners[f, d] - corners[f, c])
    x, *_ = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)
    copies = np.zeros((n, 3))
    count = np.zeros(n)
    for f in np.flatnonzero(valid):
        for c in range(3):
            copies[faces[f, c]] += corners[f, c]
            count[faces[f, c]] += 1
    x += (copies / count[:, None]).mean(axis=0) - x.mean(axis=0)
    np.testing.assert_allclose(got, x, atol=1e-10)
    # two placements are fitted as their mean
    other = corners + 0.02
    np.testing.assert_allclose(solver.fit([corners, other]), solver.fit([(corners + other) / 2]), atol=1e-12)


@pytest.mark.parametrize("method", ["lsq", "averaging", "linear"])
def test_frames_pipeline_equals_decoding_each_frame_alone(method):
    faces, pose0, pose1 = _bumpy_sphere(11)
    morph = MeshMorph(faces, pose0, pose1, method=method, iterations=1 if method == "lsq" else 0)
    times = np.linspace(0.0, 1.0, 9)
    streamed = list(morph.frames(times))
    assert len(streamed) == times.size
    for t, frame in zip(times, streamed):
        np.testing.assert_array_equal(frame, morph(float(t)))
    assert list(morph.frames(np.array([]))) == []


def test_frames_pipeline_can_stop_early():
    faces, pose0, pose1 = _bumpy_sphere(12)
    morph = MeshMorph(faces, pose0, pose1, method="lsq")
    frames = morph.frames(np.linspace(0.0, 1.0, 50))
    first = next(frames)
    frames.close()  # the walk running ahead finishes and its thread ends
    np.testing.assert_array_equal(first, morph(0.0))


def test_an_lsq_mesh_job_solves_the_walk_its_check_made_at_once_and_neither_walks_nor_solves_the_ends(monkeypatch):
    faces, pose0, pose1 = _bumpy_sphere(13)
    threads = []
    monkeypatch.setattr(LeastSquares, "solved", lambda self, t, walked, real=LeastSquares.solved: threads.append(
        threading.current_thread().name) or real(self, t, walked))
    job = mesh_job(MeshSpec(faces, pose0, pose1, method="lsq"), Timing(frames=6), "ndjson")
    assert sorted(job.checked) == [pytest.approx(0.2)]
    early = job.checked[0.2].result()  # solved as the job was built, on a thread of its own
    assert [name.split("_")[0] for name in threads] == ["shapespace-solve"]
    assert sorted(job.walks) == [pytest.approx(0.4)]
    job.walks[0.4].result()  # then the next frame walked there
    walks, solves = [], []
    job.morph.decoder.__dict__["walk_one"] = lambda t, place=job.morph.decoder.walk_one: walks.append(t) or place(t)
    solver = job.morph.solver
    solver.__dict__["solve_prepared"] = lambda p, solve=solver.solve_prepared: solves.append(1) or solve(p)
    batches = list(job.batches())
    del solver.__dict__["solve_prepared"]
    assert [b.start for b in batches] == list(range(6))
    # 0.2 was walked by the check and 0.4 right after its solve, on that thread; the ends are the poses
    assert walks == pytest.approx([0.6, 0.8])
    assert len(solves) == 3 and job.walks == {}  # the walk begun ahead was taken
    np.testing.assert_array_equal(batches[1].positions[0], early)
    np.testing.assert_array_equal(batches[0].positions[0], pose0)
    np.testing.assert_array_equal(batches[-1].positions[0], pose1)
    fresh = MeshMorph(faces, pose0, pose1, method="lsq")
    for b in batches:
        np.testing.assert_array_equal(b.positions[0], fresh(float(b.times[0])))


def test_an_lsq_job_with_a_factor_bound_to_its_thread_solves_its_first_frame_where_it_was_built(monkeypatch):
    """SuperLU's factor must be freed on the thread that built it: its job's first frame is solved
    while the job is built, not on a thread that could hold the morph last."""
    monkeypatch.setattr(lsq, "CHOLMOD", False)
    faces, pose0, pose1 = _bumpy_sphere(13)
    threads = []
    monkeypatch.setattr(LeastSquares, "solved", lambda self, t, walked, real=LeastSquares.solved: threads.append(
        threading.current_thread().name) or real(self, t, walked))
    job = mesh_job(MeshSpec(faces, pose0, pose1, method="lsq"), Timing(frames=6), "ndjson")
    assert job.morph.solver.thread_bound and job.checked[0.2].done()
    assert threads == [threading.current_thread().name]
    fresh = MeshMorph(faces, pose0, pose1, method="lsq")
    np.testing.assert_allclose(job.checked[0.2].result(), fresh(0.2), atol=1e-9)


@pytest.mark.parametrize("t", [0.0, 0.35, 1.0])
def test_the_anchored_frame_the_check_inspects_is_near_the_decoded_frame(t):
    faces, pose0, pose1 = _bumpy_sphere(12)
    morph = MeshMorph(faces, pose0, pose1, method="lsq")
    anchored = morph.decoder.anchored(t, morph.decoder.walk([t])[t])
    decoded = morph(t)
    scale = np.ptp(pose0, axis=0).max()
    # at the ends every placed copy is the pose's own vertex; between them, the copies differ
    # by what the solve reconciles, a small fraction of the mesh
    tolerance = 1e-9 if t in (0.0, 1.0) else 0.05
    np.testing.assert_allclose(anchored, decoded, atol=tolerance * scale)


def test_a_non_lsq_mesh_job_answers_the_frame_its_check_decoded_without_decoding_it_again():
    faces, pose0, pose1 = _bumpy_sphere(13)
    job = mesh_job(MeshSpec(faces, pose0, pose1, method="averaging"), Timing(frames=4), "ndjson")
    assert sorted(job.checked) == [pytest.approx(1 / 3)] and job.checked[1 / 3].done()
    checked = {t: future.result() for t, future in job.checked.items()}
    decodes = []
    job.morph.decoder.__dict__["decode"] = lambda t, decode=job.morph.decoder.decode: decodes.append(t) or decode(t)
    batches = list(job.batches())
    del job.morph.decoder.__dict__["decode"]
    assert decodes == [pytest.approx(2 / 3)]
    np.testing.assert_array_equal(batches[1].positions[0], checked[1 / 3])
    np.testing.assert_array_equal(batches[0].positions[0], pose0)
    np.testing.assert_array_equal(batches[-1].positions[0], pose1)


@pytest.mark.parametrize("method", ["lsq", "averaging"])
def test_a_job_answers_a_repeated_checked_time_every_time(method):
    faces, pose0, pose1 = _bumpy_sphere(15)
    times = (0.0, 0.3, 0.3, 0.6, 0.3, 1.0)
    job = mesh_job(MeshSpec(faces, pose0, pose1, method=method), Timing(times=times), "ndjson")
    frames = [b.positions[0] for b in job.batches()]
    fresh = MeshMorph(faces, pose0, pose1, method=method)
    assert len(frames) == len(times)
    for t, frame in zip(times, frames):
        np.testing.assert_array_equal(frame, fresh(t))


def test_a_job_of_the_two_ends_alone_decodes_nothing():
    faces, pose0, pose1 = _bumpy_sphere(14)
    job = mesh_job(MeshSpec(faces, pose0, pose1, method="lsq"), Timing(times=(1.0, 0.0)), "ndjson")
    assert job.checked == {}
    job.morph.decoder.__dict__["walk_one"] = lambda t: pytest.fail(f"walked {t}")
    frames = [b.positions[0] for b in job.batches()]
    np.testing.assert_array_equal(frames[0], pose1)
    np.testing.assert_array_equal(frames[1], pose0)


@pytest.mark.parametrize("method", ["lsq", "averaging"])
@pytest.mark.parametrize("broken", ["nan", "point"])
def test_a_mesh_job_whose_first_computed_frame_is_unsound_is_refused_before_any_byte(monkeypatch, method, broken):
    faces, pose0, pose1 = _bumpy_sphere(15)
    seen = []

    def unsound(self, t, *args):
        seen.append(t)
        return np.full(pose0.shape, np.nan) if broken == "nan" else np.zeros(pose0.shape)

    monkeypatch.setattr(*((LeastSquares, "anchored") if method == "lsq" else (Averaging, "decode")), unsound)
    walked_ahead = []
    monkeypatch.setattr(LeastSquares, "walk_one", lambda self, t, real=LeastSquares.walk_one: walked_ahead.append(t) or
                        real(self, t))
    real_solve_early = LeastSquares._solve_early
    solves = []
    monkeypatch.setattr(LeastSquares, "_solve_early", lambda *a: solves.append(real_solve_early(*a)) or solves[-1])
    with pytest.raises(NonFiniteError, match="non-finite" if broken == "nan" else "collapses pose0"):
        mesh_job(MeshSpec(faces, pose0, pose1, method=method), Timing(times=(0.0, 0.3, 0.6, 1.0)), "ndjson")
    assert seen == [0.3]
    for solving in solves:  # lsq's solve started beside the check: let it end, then look
        solving.exception()
    # the check walked 0.3 itself; the walk of 0.6 queued after its solve never ran
    assert len(solves) == (method == "lsq") and walked_ahead == ([0.3] if method == "lsq" else [])
    job = mesh_job(MeshSpec(faces, pose0, pose1, method=method), Timing(frames=2), "ndjson")  # the ends alone
    assert [b.positions[0].tolist() for b in job.batches()] == [pose0.tolist(), pose1.tolist()]


@pytest.mark.parametrize("lane_faces", [0, 10**9])
def test_the_two_lane_preparation_builds_the_morph_one_thread_builds(monkeypatch, lane_faces):
    """From `LANE_FACES` faces, with no factorisation running (a cached topology), the spanning
    forests are built on a helper thread while the caller's computes each pose's hinge angles
    once for every walk; below, everything on the caller's: the same morph either way."""
    faces, pose0, pose1 = _bumpy_sphere(16)
    cache = PrecomputeCache(1 << 30)
    alone = MeshMorph(faces, pose0, pose1, method="lsq", first_edges=2, cache=cache)
    threads = {"forest": [], "hinges": []}
    for name, key in (("spanning_forest", "forest"), ("edge_hinge_angles", "hinges")):
        monkeypatch.setattr(topology, name, lambda *a, real=getattr(topology, name), key=key, **k: threads[key].append(
            threading.current_thread().name) or real(*a, **k))
    monkeypatch.setattr(mesh_module, "LANE_FACES", lane_faces)
    built = MeshMorph(faces, pose0, pose1, method="lsq", first_edges=2, cache=cache)
    assert built.cache_status == "hit"
    helper = "shapespace-prepare" if lane_faces == 0 else "MainThread"
    # the first forest's; the two walks from farthest roots are built here afterwards
    assert [name.split("_")[0] for name in threads["forest"]] == [helper, "MainThread", "MainThread"]
    assert threads["hinges"] == ["MainThread"] * 2  # once per pose, for both walks
    for t in (0.3, 0.7):
        np.testing.assert_array_equal(built(t), alone(t))


@pytest.mark.parametrize("seed", [16, 17])
def test_what_two_lanes_fill_in_halves_is_what_one_fills(seed):
    """The forest's weights, the walk schedule and the hinge motion, each half on a helper thread
    and half here (`mesh_space.halves`), equal the one-thread arrays bit for bit (odd and even counts)."""
    faces, pose0, pose1 = _bumpy_sphere(seed)
    faces = faces[: faces.shape[0] - seed % 2]
    normals = [topology.face_normals(faces, p)[0] for p in (pose0, pose1)]
    one = MeshSpace(faces, (pose0, pose1))
    with ThreadPoolExecutor(1) as lane:
        halves = mesh_space.halves(lane)
        weights = topology.dihedral_change(one.graph.arcs, *normals, halves)
        two = MeshSpace(faces, (pose0, pose1), weights=weights, lane=lane)
        angles = [topology.edge_hinge_angles(one.graph, one.edges, n, p) for n, p in zip(normals, (pose0, pose1))]
        motion = two.hinge_motion(*angles, lane)
    np.testing.assert_array_equal(weights, one._weights)
    for name in ("arc_face", "arc_parent", "arc_parent_arc", "arc_cu", "arc_cw", "arc_cx", "parent_cu", "parent_cw",
                 "arc_u", "arc_w", "arc_x", "arc_euw", "arc_eux", "arc_ewx"):
        np.testing.assert_array_equal(getattr(two, name), getattr(one, name))
    for mine, theirs in zip(motion, one.hinge_motion(*angles)):
        np.testing.assert_array_equal(mine, theirs)


def test_a_morph_whose_factorisation_runs_builds_its_forest_on_the_callers_thread(monkeypatch):
    """A cold 'lsq' morph factorises on a thread of its own, which has the other core: its forest
    and connectivity are built on the caller's thread, whatever the size."""
    faces, pose0, pose1 = _bumpy_sphere(16)
    threads = []
    for name in ("spanning_forest", "connectivity"):
        monkeypatch.setattr(topology, name, lambda *a, real=getattr(topology, name), **k: threads.append(
            threading.current_thread().name) or real(*a, **k))
    monkeypatch.setattr(mesh_module, "LANE_FACES", 0)
    cold = MeshMorph(faces, pose0, pose1, method="lsq", cache=PrecomputeCache(1 << 30))
    assert cold.cache_status == "miss" and threads == ["MainThread", "MainThread"]
    threads.clear()
    MeshMorph(faces, pose0, pose1, method="averaging")  # nothing to factorise: the forest on the helper lane
    assert [name.split("_")[0] for name in threads] == ["MainThread", "shapespace-prepare"]


def test_rigid_move_kernel_is_the_affine_map():
    rng = np.random.default_rng(7)
    frames = rng.normal(size=(3, 40, 3))
    mats = rng.normal(size=(3, 3, 3))
    center, shift = rng.normal(size=3), rng.normal(size=(3, 3))
    expected = np.array([[mats[k] @ (x - center) + shift[k] for x in frames[k]] for k in range(3)])
    np.testing.assert_allclose(kernels.rigid_move(frames, mats, center, shift), expected, rtol=1e-13, atol=1e-14)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_edge_lengths_kernel_is_numpys_norm_to_the_bit(seed):
    rng = np.random.default_rng(seed)
    verts = rng.normal(size=(40, 3)) * 10.0 ** rng.integers(-150, 150)
    edges = rng.integers(0, 40, size=(90, 2))
    expected = np.sqrt(((verts[edges[:, 1]] - verts[edges[:, 0]]) ** 2).sum(axis=1))
    np.testing.assert_array_equal(kernels.edge_lengths(edges, verts), expected)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_place_pieces_kernel_translates_each_piece_to_its_anchors_mean(seed):
    rng = np.random.default_rng(seed)
    n_pieces = int(rng.integers(1, 5))
    piece = np.sort(rng.integers(0, n_pieces, size=60)).astype(np.int32)
    piece = np.searchsorted(np.unique(piece), piece).astype(np.int32)  # labels 0..P-1, each used
    size = np.bincount(piece).astype(np.float64)
    pinned = np.unique(piece, return_index=True)[1]
    free = np.setdiff1d(np.arange(piece.size), pinned)
    solved = rng.normal(size=(free.size, 3))
    anchor = rng.normal(size=(piece.size, 3))
    x = kernels.place_pieces(solved, free, piece, size, anchor)
    # the formula: the solved positions with a zero at each pinned vertex, then each piece moved
    # by the mean difference between its anchors and its positions
    raw = np.zeros((piece.size, 3))
    raw[free] = solved
    for p in range(size.size):
        members = piece == p
        np.testing.assert_allclose(x[members], raw[members] + (anchor[members] - raw[members]).mean(axis=0),
                                   rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(x[members].mean(axis=0), anchor[members].mean(axis=0), atol=1e-12)


def _weld_by_unique(poses, tolerance):
    """The weld written with numpy's row unique: the first occurrence of each snapped row."""
    key = np.round(np.concatenate([p - p.min(axis=0) for p in poses], axis=1) / tolerance).astype(np.int64)
    _, keep, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(keep)
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    return keep[order], rank[inverse.ravel()]


@pytest.mark.parametrize("probes", [topology.WELD_PROBES, 0])  # 0: grouped by sorting at the first collision
@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from([1e-9, 0.4, 1.0]), st.integers(1, 3))
def test_weld_merges_exactly_the_vertices_that_coincide_in_every_pose(probes, seed, tolerance, spread):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 300))
    pose0 = rng.integers(0, spread + 1, size=(n, 3)).astype(np.float64)  # many exact coincidences
    pose1 = rng.integers(0, spread + 1, size=(n, 3)).astype(np.float64) * 2.5 - 7.0
    if seed % 3 == 0:
        pose0[:, 0] = 4.0  # every vertex on one plane: one long run of a shared coordinate
    with mock.patch.object(topology, "WELD_PROBES", probes):
        keep, inverse = topology.weld((pose0, pose1), tolerance)
    expected_keep, expected_inverse = _weld_by_unique((pose0, pose1), tolerance)
    np.testing.assert_array_equal(keep, expected_keep)
    np.testing.assert_array_equal(inverse, expected_inverse)
    np.testing.assert_array_equal(keep[inverse[keep]], keep)


def test_the_weld_table_gives_up_past_its_probe_allowance_and_sorting_finishes_the_same():
    """`kernels.grid_cells` stops at its probe limit (an input made to collide in the table's
    low hash bits would otherwise cost n^2); `topology.weld` then groups by sorting, alike."""
    rng = np.random.default_rng(11)
    pose0 = rng.integers(0, 40, size=(2000, 3)).astype(np.float64)
    pose1 = pose0 * 2.0
    key, hashes, _, done = kernels.grid_cells(pose0, pose1, 1.0, 0)
    assert not done
    whole_key, whole_hashes, first, done = kernels.grid_cells(pose0, pose1, 1.0, 10**9)
    assert done
    np.testing.assert_array_equal(key, whole_key)  # the rows and hashes are whole when the table gave up
    np.testing.assert_array_equal(hashes, whole_hashes)
    np.testing.assert_array_equal(kernels.first_of_equal_rows(key, hashes, kernels.stable_order(hashes)), first)
    with mock.patch.object(topology, "WELD_PROBES", 0):
        sorted_weld = topology.weld((pose0, pose1), 1.0)
    for got, want in zip(sorted_weld, _weld_by_unique((pose0, pose1), 1.0)):
        np.testing.assert_array_equal(got, want)


def test_equal_rows_are_found_whatever_the_hashes_say():
    """Rows that collide in the hash (here: every hash equal, one run of 500) are still grouped
    exactly, by the stable sorts on the columns."""
    rng = np.random.default_rng(7)
    key = rng.integers(0, 4, size=(500, 6)).astype(np.int64)
    same = np.zeros(500, dtype=np.uint64)
    first = kernels.first_of_equal_rows(key, same, np.arange(500))
    for v in range(500):
        matches = np.flatnonzero((key == key[v]).all(axis=1))
        assert first[v] == matches[0]


def test_the_normals_a_morph_computes_once_are_the_ones_each_step_would_compute():
    """MeshMorph computes each pose's face normals once and hands them to the repairs, the
    forest weights, the encoding and the hinge angles: the same arrays as computed by each. The
    aligned pose1's normals are pose1's turned by the alignment: its own to rounding."""
    faces, pose0, pose1 = _bumpy_sphere(21)
    faces = np.concatenate([faces, [[0, 0, 1]]])  # a degenerate face: left out, its normal zeroed
    morph = MeshMorph(faces, pose0, pose1, method="lsq")
    space = morph.space
    fresh = space.encode(morph.start_pose)
    np.testing.assert_array_equal(morph.point0.normals, fresh.normals)
    np.testing.assert_array_equal(morph.point0.edge_lengths, fresh.edge_lengths)
    turned = morph.alignment.rotation.apply(topology.face_normals(space.faces, morph.pose1[morph.keep])[0])
    np.testing.assert_array_equal(morph.point1.normals, turned)
    fresh = space.encode(morph.end_pose)
    np.testing.assert_allclose(morph.point1.normals, fresh.normals, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(morph.point1.edge_lengths, fresh.edge_lengths)
    assert not morph.point1.normals[-1].any()
    angle0, change = morph._hinges[0]
    np.testing.assert_array_equal(angle0, space.dihedrals(morph.start_pose))
    np.testing.assert_allclose(angle0 + change, angle0 + (np.mod(space.dihedrals(morph.end_pose) - angle0 + np.pi,
                                                                    2 * np.pi) - np.pi), rtol=0, atol=1e-12)
    repair = topology.repair_faces(space.faces, (morph.start_pose, morph.pose1[morph.keep]))
    np.testing.assert_array_equal(space.repair.valid, repair.valid)
    assert not space.repair.valid[-1]
    rebuilt = MeshSpace(space.faces, (morph.start_pose, morph.pose1[morph.keep]), repair=repair)
    np.testing.assert_array_equal(rebuilt.forest.order, space.forest.order)


@pytest.mark.parametrize("first_edges", [1, 3])
def test_the_fused_walk_places_what_the_walk_places_and_sums_what_prepare_sums(first_edges):
    """`kernels.walk_tree` (the walk in walk order, added straight to the fit) against
    `place_hinged` (face order) followed by `LeastSquaresSolver.prepare`: the same normals bit for
    bit, the same right-hand side and anchors to rounding (the sums are added in another order)."""
    faces, pose0, pose1 = _bumpy_sphere(17)
    morph = MeshMorph(faces, pose0, pose1, method="lsq", first_edges=first_edges, iterations=1)
    for t in (0.0, 0.3, 1.0):
        placed = [morph.placed_at(t, i) for i in range(len(morph.spaces))]
        rhs, anchors = morph.solver.prepare([corners for _, corners in placed])
        (lengths, normals), (fused_rhs, fused_anchors) = morph.decoder.walk_one(t)
        scale = np.abs(rhs).max()
        np.testing.assert_allclose(fused_rhs, rhs, rtol=0, atol=1e-13 * scale)
        np.testing.assert_allclose(fused_anchors, anchors, rtol=0, atol=1e-13 * np.abs(anchors).max())
        np.testing.assert_array_equal(normals, placed[0][0].normals)
        np.testing.assert_array_equal(lengths, placed[0][0].edge_lengths)
        space = morph.spaces[0]
        np.testing.assert_array_equal(space.arc_face[space.arc_parent_arc[space.arc_parent >= 0]],
                                      space.arc_parent[space.arc_parent >= 0])


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(1, 3), st.integers(1, 40))
def test_spans_are_numpys_ptp_of_the_arrays_together(seed, count, rows):
    rng = np.random.default_rng(seed)
    arrays = [rng.normal(scale=10.0 ** rng.integers(-3, 4), size=(rows, 3)) + rng.normal(size=3) * 1e3
              for _ in range(count)]
    np.testing.assert_array_equal(topology.spans(*arrays), np.ptp(np.concatenate(arrays), axis=0))
    assert topology.spans(np.zeros((0, 3))).tolist() == [0.0, 0.0, 0.0]


def test_a_child_across_a_collapsed_shared_edge_keeps_its_parents_normal_and_is_placed_by_apex():
    """The walk's rare branch: a root face whose first edge has length 0 (u = w), and a child
    across that edge: no axis to turn about, so the child keeps the root's normal and its apex
    comes from `_apex`'s own fallbacks; everything finite."""
    root_normal = np.array([[0.0, 0.0, 1.0]])
    lengths = np.array([0.0, 1.0, 1.0, 2.0, 2.0])  # edges uw, ux, wx of the root, then ux, wx of the child
    slots = np.array([0, 0]), np.array([1, 1]), np.array([2, 2])
    corners, normals = kernels.walk_tree(
        np.zeros((1, 3)), np.array([[1.0, 0.0, 0.0]]), root_normal, np.array([0.0]), np.array([0, 2]),
        np.array([-1, 0]), *slots, np.array([0, 0]), np.array([1, 1]), np.array([0, 0]), np.array([1, 3]),
        np.array([2, 4]), lengths, np.array([0.0, 0.3]), np.zeros((0, 3), dtype=np.int64), np.zeros((0, 3)),
        np.zeros((0, 3)))
    assert np.isfinite(corners).all() and np.isfinite(normals).all()
    np.testing.assert_array_equal(normals[1], root_normal[0])
    apex = kernels._apex(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 2.0, 0.0, 0.0, 1.0)
    np.testing.assert_array_equal(corners[1, 2], apex)
    assert np.linalg.norm(corners[1, 2] - corners[1, 0]) == pytest.approx(2.0)
