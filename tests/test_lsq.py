"""The least-squares reconstruction: exact where the paper's is, better where it is not."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from shapespace import MeshMorph, ShapeSpaceError, kernels
from shapespace.lsq import HeldSolver, LeastSquaresSolver, rest_triangles
from shapespace.metrics import frame_report

from . import oracles
from .shapes import DATA, fold, grid_sheet, icosphere, load_mesh


def length_error(frame, t, faces, pose0, pose1):
    """Largest |edge length of `frame` - Theorem 2's target| over the edges of `faces`, relative to
    the longest target: the target is the lerp at t of the edge's lengths in the two poses, computed
    here from the poses; zero to rounding in the cases the method is exact for."""
    e = np.unique(np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1), axis=0)

    def lengths(v):
        return np.linalg.norm(v[e[:, 1]] - v[e[:, 0]], axis=1)

    target = (1.0 - t) * lengths(pose0) + t * lengths(pose1)
    return float(np.abs(lengths(frame) - target).max() / target.max())


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**31), iterations=st.integers(0, 3))
def test_rigid_motion_exact(seed, iterations):
    verts, faces = icosphere(2)
    moved = Rotation.random(random_state=seed % 2**32).apply(verts) + np.random.default_rng(seed).normal(size=3)
    m = MeshMorph(faces, verts, moved, method="lsq", iterations=iterations)
    for t, frame in zip((0.0, 0.3, 0.8, 1.0), m(np.array([0.0, 0.3, 0.8, 1.0]))):
        assert length_error(frame, t, faces, verts, moved) < 1e-12  # 3.2e-14 measured (60 seeds, 0 to 3)


@pytest.mark.parametrize("iterations", [0, 2])
def test_hinge_fold_exact(iterations):
    verts, faces = grid_sheet(10, 6)
    folded = fold(verts, 0.5, 2.0)
    m = MeshMorph(faces, verts, folded, method="lsq", iterations=iterations)
    for t, frame in zip(np.linspace(0, 1, 5), m(np.linspace(0, 1, 5))):
        assert length_error(frame, t, faces, verts, folded) < 1e-12  # 1.8e-14 measured


def test_auto_is_lsq_for_general_meshes_and_polygon_for_polygons():
    verts, faces = icosphere(1)
    assert MeshMorph(faces, verts, verts).method == "lsq"
    from .shapes import strip

    rng = np.random.default_rng(0)
    assert MeshMorph(strip(10), rng.normal(size=(10, 3)), rng.normal(size=(10, 3))).method == "polygon"


@pytest.mark.parametrize("pair", [("horse-gallop/0001.obj", "horse-gallop/0006.obj"),
                                  ("cactus/cactus0.ply", "cactus/cactus10.ply"),
                                  ("hand/0.off", "hand/20.off")])
def test_lsq_beats_averaging_and_linear_on_real_pairs(pair):
    v0, faces = load_mesh(DATA / "meshes" / pair[0])
    v1, _ = load_mesh(DATA / "meshes" / pair[1])
    q = {}
    for method in ("lsq", "averaging", "linear"):
        m = MeshMorph(faces, v0, v1, method=method)
        q[method] = frame_report(m, 0.5, m(0.5))["Q"]
    assert q["lsq"] < q["averaging"] and q["lsq"] < q["linear"]
    ends = MeshMorph(faces, v0, v1)(np.array([0.0, 1.0]))
    np.testing.assert_allclose(ends[0], v0, atol=1e-9)
    np.testing.assert_allclose(ends[1], v1, atol=1e-9)


def test_refinement_lowers_q():
    v0, faces = load_mesh(DATA / "meshes/horse-gallop/0001.obj")
    v1, _ = load_mesh(DATA / "meshes/horse-gallop/0006.obj")
    qs = []
    for it in (0, 1, 3):
        m = MeshMorph(faces, v0, v1, method="lsq", iterations=it)
        qs.append(frame_report(m, 0.5, m(0.5))["Q"])
    assert qs[0] > qs[1] > qs[2]


@pytest.mark.parametrize("iterations", [0, 1, 3])
@pytest.mark.parametrize("still", [True, False])
def test_iterations_are_that_many_local_global_steps(iterations, still, monkeypatch):
    """`iterations=k` is the plain fit followed by exactly k local/global steps, rebuilt here from the
    solver's own primitives (the local fit of each face's rest triangle, then one global solve) and
    equal bit for bit; the global solves are counted too. The hand 0 -> 5 has still vertices, which
    every solve holds on their line (`HeldSolver`); moved away as a whole it has none."""
    v0, faces = load_mesh(DATA / "meshes/hand/0.off")
    v1, _ = load_mesh(DATA / "meshes/hand/5.off")
    if not still:
        v1 = v1 + 0.05 * np.linalg.norm(np.ptp(v0, axis=0))
    m = MeshMorph(faces, v0, v1, method="lsq", iterations=iterations)
    assert (m.diagnostics["still_vertices"] > 0) == still
    solver, space, t = m.solver, m.space, 0.5
    (lengths, normals), prepared = m.decoder.walk_one(t)
    held = m.decoder.held
    if held is None:
        x = solver.solve_prepared(prepared)
        step = solver.solve
    else:  # the walk moved onto the still vertices (tests below check the motion)
        line = m.decoder.held_at(t)
        turn, shift = m.decoder._turn(prepared[1], line)
        x = held.solve_prepared(prepared, (line - shift) @ turn)
        kernels.move_rows(x, turn, shift)
        normals = None if normals is None else normals @ turn.T
        step = lambda edges, anchor: held.solve(edges, anchor, line[None])  # noqa: E731
    valid = np.flatnonzero(space.valid)
    rest = rest_triangles(space.face_edges[valid], lengths[None])[0]
    corners = solver.local_vertices(space.faces, valid)
    for _ in range(iterations):
        x = step(kernels.fit_rest_edges(x[corners], rest, normals[valid])[None], x[None])[0]
    solves = []
    solver_class = LeastSquaresSolver if held is None else HeldSolver
    solve = solver_class.solve

    def counted(self, *args):
        solves.append(args)
        return solve(self, *args)

    monkeypatch.setattr(solver_class, "solve", counted)
    decoded = m.decoder.decode(t)
    assert len(solves) == iterations
    np.testing.assert_array_equal(decoded[solver.used], x)


def test_batches_equal_single_frames():
    v0, faces = load_mesh(DATA / "meshes/hand/0.off")
    v1, _ = load_mesh(DATA / "meshes/hand/5.off")
    m = MeshMorph(faces, v0, v1, method="lsq", iterations=2)
    t = np.linspace(0, 1, 6)
    np.testing.assert_allclose(m(t), np.stack([m(float(x)) for x in t]), atol=1e-10)


def test_disconnected_and_unplaced_vertices():
    v, f = icosphere(1)
    verts = np.concatenate([v, v + [3, 0, 0], [[9.0, 9.0, 9.0]]])
    faces = np.concatenate([f, f + v.shape[0]])
    rot = Rotation.from_rotvec([0.3, 0.2, 0.1])
    moved = rot.apply(verts)
    m = MeshMorph(faces, verts, moved, method="lsq")
    out = m(np.linspace(0, 1, 3))
    assert length_error(out[1], 0.5, faces, verts, moved) < 2e-13  # 4.3e-15 measured
    np.testing.assert_allclose(out[:, -1], m.alignment.unalign(
        ((1 - np.linspace(0, 1, 3))[:, None] * verts[-1] + np.linspace(0, 1, 3)[:, None]
         * m.alignment.apply(moved)[-1])[:, None], np.linspace(0, 1, 3))[:, 0], atol=1e-12)


def test_a_vertex_in_no_face_moves_on_the_straight_line_between_its_poses():
    """Without alignment a vertex no face uses is the lerp of its two positions: from (9, 9, 9) to
    (9, 5, 1) it is at (9, 8, 7) at t = 1/4 and (9, 6, 3) at t = 3/4."""
    v, f = icosphere(1)
    pose0 = np.concatenate([v, [[9.0, 9.0, 9.0]]])
    pose1 = np.concatenate([Rotation.from_rotvec([0.3, 0.2, 0.1]).apply(v), [[9.0, 5.0, 1.0]]])
    out = MeshMorph(f, pose0, pose1, method="lsq", align=False)(np.array([0.25, 0.75]))
    np.testing.assert_array_equal(out[:, -1], [[9.0, 8.0, 7.0], [9.0, 6.0, 3.0]])


def test_iterations_validated():
    v, f = icosphere(0)
    with pytest.raises(ShapeSpaceError, match=r"iterations must be an integer in \[0, 50\], got -1") as info:
        MeshMorph(f, v, v, iterations=-1)
    assert info.value.field == "iterations" and info.value.index is None


def test_farthest_point_first_edges_reduce_order_dependence():
    from bench.order import relabelled, rms

    """On a pair with no still vertices (pose1 moved away as a whole): a morph with still vertices
    is turned onto them, which fixes the orientation the first edge would otherwise choose."""
    v0, faces = load_mesh(DATA / "meshes/hand/0.off")
    v1, _ = load_mesh(DATA / "meshes/hand/20.off")
    v1 = v1 + 0.05 * np.linalg.norm(np.ptp(v0, axis=0))
    assert MeshMorph(faces, v0, v1).diagnostics["still_vertices"] == 0
    diffs = {1: [], 4: []}
    for seed in range(4):
        f2, q0, q1, perm = relabelled(faces, v0, v1, np.random.default_rng(seed))
        for k in diffs:
            a = MeshMorph(faces, v0, v1, first_edges=k)(0.5)
            b = MeshMorph(f2, q0, q1, first_edges=k)(0.5)
            back = np.empty_like(b)
            back[perm] = b
            diffs[k].append(rms(a, back))
    assert np.mean(diffs[4]) < 0.5 * np.mean(diffs[1])
    with pytest.raises(ShapeSpaceError, match=r"first_edges must be an integer in \[1, 64\], got 0") as info:
        MeshMorph(faces, v0, v1, first_edges=0)
    assert info.value.field == "first_edges" and info.value.index is None


@pytest.mark.parametrize("method", ["averaging", "lsq", "exponential"])
def test_several_first_edges_keep_exact_cases_exact(method):
    verts, faces = grid_sheet(3, 2) if method == "exponential" else grid_sheet(8, 5)
    folded = fold(verts, 0.5, 1.2)
    m = MeshMorph(faces, verts, folded, method=method, first_edges=3)
    assert len(m.spaces) == 3
    bound = {"averaging": 1e-13, "lsq": 2e-13, "exponential": 2e-14}[method]  # measured 1.3e-15, 4.5e-15, 3.7e-16
    for t, frame in zip((0.0, 0.5, 1.0), m(np.array([0.0, 0.5, 1.0]))):
        assert length_error(frame, t, faces, verts, folded) < bound


@pytest.mark.parametrize("first_edges", [1, 3])
def test_with_still_vertices_each_walk_is_turned_onto_where_they_are_held(first_edges):
    """The hand 0 -> 10's frame at t = 1/2 with its 128 still vertices held is the held fit of the
    walk without them (`held` off) turned and moved rigidly, each root face's walk by the rotation
    that best takes its still vertices onto where they are held (Kabsch, by an SVD written here),
    and the walks averaged after that."""
    v0, faces = load_mesh(DATA / "meshes/hand/0.off")
    v1, _ = load_mesh(DATA / "meshes/hand/10.off")
    m = MeshMorph(faces, v0, v1, first_edges=first_edges)
    decoder, t = m.decoder, 0.5
    assert m.diagnostics["still_vertices"] == 128
    decoded = decoder.decode(t)[m.solver.used]
    line, held = decoder.held_at(t), decoder.held
    expected_rhs, expected_anchors = 0.0, 0.0
    roots = [None] if first_edges == 1 else oracles.farthest_faces(faces, v0, first_edges)
    for root in roots:
        one = MeshMorph(faces, v0, v1, roots=None if root is None else [root])
        one.decoder.held = None
        _, (raw_rhs, raw_anchors) = one.decoder.walk_one(t)
        plain = raw_anchors[held.held]
        u, _, vt = np.linalg.svd((plain - plain.mean(axis=0)).T @ (line - line.mean(axis=0)))
        turn = vt.T @ np.diag([1.0, 1.0, np.sign(np.linalg.det(vt.T @ u.T))]) @ u.T
        expected_rhs = expected_rhs + raw_rhs @ turn.T / len(roots)
        expected_anchors = expected_anchors + (raw_anchors @ turn.T + line.mean(axis=0) - turn @ plain.mean(axis=0)) / len(roots)
    expected = held.solve_prepared((expected_rhs, expected_anchors), line)
    size = np.linalg.norm(np.ptp(v0, axis=0))
    np.testing.assert_allclose(decoded, expected, rtol=0, atol=1e-12 * size)
    one.decoder.held = held  # and unturned the frame is another (a turn of 3e-4 of the size here)
    assert np.abs(held.solve_prepared(one.decoder.walk_one(t)[1], line) - expected).max() > 1e-5 * size
