"""General meshes: averaging and exponential algorithms, repairs of messy assets, alignment."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.distance import pdist
from scipy.spatial.transform import Rotation

import shapespace
from shapespace import BudgetExceededError, MeshMorph
from shapespace.mesh import MeshSpace
from shapespace.metrics import edge_lengths, frame_report

from . import oracles
from .shapes import DATA, fold, grid_sheet, icosphere, load_mesh, strip


def q_bound(morph):
    """1e-12 times the sum of squared edge lengths: the isometry threshold the tests hold a morph to."""
    return 1e-12 * float(np.sum(morph.point0.edge_lengths**2))


def max_q(morph, times):
    return max(frame_report(morph, t, f)["Q"] for t, f in zip(times, morph(times)))


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), method=st.sampled_from(["averaging", "exponential"]), align=st.booleans(),
       k=st.integers(1, 6))
def test_rigid_motion_is_found_exactly(seed, method, align, k):
    """With alignment any rigid motion is exact; without it only a translation is (SLERPing
    each normal on its own great circle is not a rotation of the whole)."""
    verts, faces = icosphere(1) if method == "averaging" else octahedron()
    rot = Rotation.random(random_state=seed % 2**32) if align else Rotation.identity()
    moved = rot.apply(verts) + np.random.default_rng(seed).normal(size=3) * 3
    m = MeshMorph(faces, verts, moved, method=method, align=align, candidates=k)
    times = np.linspace(0, 1, 5)
    assert max_q(m, times) < q_bound(m)


def octahedron():
    v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return v, f


@pytest.mark.parametrize("method", ["averaging", "exponential"])
@pytest.mark.parametrize("align", [True, False])
@pytest.mark.parametrize("angle", [0.5, 1.5, 2.8])
def test_fold_about_a_straight_hinge_is_found_exactly(method, align, angle):
    verts, faces = grid_sheet(4, 3) if method == "exponential" else grid_sheet(12, 9)
    folded = fold(verts, 0.5, angle)
    m = MeshMorph(faces, verts, folded, method=method, align=align, budget=10**7)
    times = np.linspace(0, 1, 7)
    assert max_q(m, times) < q_bound(m)
    np.testing.assert_allclose(m(1.0), folded, atol=1e-9)


def test_real_mesh_rigid_motion_and_endpoints():
    verts, faces = load_mesh(DATA / "meshes/hand/0.off")
    moved = Rotation.from_rotvec([0.3, -1.2, 2.0]).apply(verts) + [0.5, 0, -2]
    m = MeshMorph(faces, verts, moved)
    assert max_q(m, np.linspace(0, 1, 4)) < q_bound(m)
    other, _ = load_mesh(DATA / "meshes/hand/10.off")
    m = MeshMorph(faces, verts, other)
    ends = m(np.array([0.0, 1.0]))
    np.testing.assert_allclose(ends[0], verts, atol=1e-9)
    np.testing.assert_allclose(ends[1], other, atol=1e-9)


def test_exponential_budget_is_explicit():
    verts, faces = icosphere(2)
    with pytest.raises(BudgetExceededError, match=r"more than 10,000 candidate coordinates .*use method 'averaging'") as info:
        MeshMorph(faces, verts, verts, method="exponential", budget=10_000)
    assert info.value.field == "method" and info.value.index is None


def test_exponential_and_averaging_agree_with_full_candidates_on_a_tree():
    verts, faces = grid_sheet(3, 2)
    rng = np.random.default_rng(3)
    other = verts + rng.normal(scale=0.05, size=verts.shape)
    e = MeshMorph(faces, verts, other, method="exponential")
    a = MeshMorph(faces, verts, other, method="averaging", candidates=1)
    assert np.isfinite(e(0.5)).all() and np.isfinite(a(0.5)).all()
    # On a dual tree with every candidate kept the two algorithms decode the same frame.
    np.testing.assert_allclose(e(0.5), a(0.5), atol=1e-12)
    # Measured: Q 4.72e-05 for both against 2.53e-04 for the linear frame, 5.4x better;
    # asking for 2x keeps a margin of 2.7 and fails if the advantage is lost.
    q_linear = frame_report(MeshMorph(faces, verts, other, method="linear"), 0.5, other * 0.5 + verts * 0.5)["Q"]
    assert frame_report(e, 0.5, e(0.5))["Q"] < q_linear / 2
    assert frame_report(a, 0.5, a(0.5))["Q"] < q_linear / 2


def test_candidate_budget_changes_averaging_and_is_validated():
    verts, faces = icosphere(2)
    rng = np.random.default_rng(0)
    other = verts * [1.0, 1.3, 0.8] + rng.normal(scale=0.01, size=verts.shape)
    outs = [MeshMorph(faces, verts, other, method="averaging", candidates=k)(0.5) for k in (1, 4)]
    assert np.abs(outs[0] - outs[1]).max() > 1e-6
    with pytest.raises(shapespace.InputShapeError, match=r"candidates must be an integer in \[1, 64\], got 0") as info:
        MeshMorph(faces, verts, other, candidates=0)
    assert info.value.field == "candidates" and info.value.index is None


def test_disconnected_mesh_morphs_per_component():
    v1, f1 = icosphere(1)
    v2, f2 = octahedron()
    verts = np.concatenate([v1, v2 + [4, 0, 0]])
    faces = np.concatenate([f1, f2 + v1.shape[0]])
    rot = Rotation.from_rotvec([0, 0.7, 0.2])
    moved = rot.apply(verts) + [1, 2, 3]
    m = MeshMorph(faces, verts, moved)
    assert m.diagnostics["components"] == 2
    assert max_q(m, np.linspace(0, 1, 5)) < q_bound(m)


def test_linear_method_is_vertex_interpolation_without_alignment():
    verts, faces = icosphere(1)
    other = verts * 2.0
    m = MeshMorph(faces, verts, other, method="linear", align=False)
    np.testing.assert_allclose(m(0.25), verts * 1.25, atol=1e-12)


def test_morph_mesh_function_and_output_shapes():
    """`morph_mesh` morphs with the method and the alignment it is given, against values by hand:
    'linear' without alignment is the vertex lerp; with alignment, the octahedron turned about z
    (through its centre, the origin) by 1.2 turns by t 1.2; 'averaging' of a sheet folded by 1.5
    about a straight hinge is, at each t, congruent to the sheet folded by t 1.5."""
    verts, faces = octahedron()
    out = shapespace.morph_mesh(faces, verts, verts * 1.1, [0, 0.5, 1])
    assert out.shape == (3, 6, 3)
    assert MeshMorph(faces, verts, verts)(0.5).shape == (6, 3)
    t = np.array([0.0, 0.25, 0.5, 1.0])
    turned = Rotation.from_rotvec([0, 0, 1.2]).apply(verts)
    lerp = (1 - t)[:, None, None] * verts + t[:, None, None] * turned
    # measured 0 and 2.2e-16; the other alignment (or another method) is at least 0.14 away
    np.testing.assert_allclose(shapespace.morph_mesh(faces, verts, turned, t, method="linear", align=False), lerp,
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(shapespace.morph_mesh(faces, verts, turned, t, method="linear", align=True),
                               [Rotation.from_rotvec([0, 0, 1.2 * tk]).apply(verts) for tk in t], rtol=0, atol=1e-14)
    sheet, sheet_faces = grid_sheet(4, 3)
    folded = shapespace.morph_mesh(sheet_faces, sheet, fold(sheet, 0.5, 1.5), t, method="averaging", align=False)
    for tk, frame in zip(t, folded):  # measured 4.4e-16; 'linear' is 0.13 off
        np.testing.assert_allclose(pdist(frame), pdist(fold(sheet, 0.5, 1.5 * tk)), rtol=0, atol=2e-14)


def test_encode_then_decode_returns_the_pose():
    verts, faces = load_mesh(DATA / "meshes/cactus/cactus0.ply")
    space = MeshSpace(faces, (verts,))
    point = space.encode(verts)
    for method in ("averaging",):
        np.testing.assert_allclose(space.decode(point, method), verts, atol=1e-9 * np.ptp(verts))
    assert point.edge_lengths.shape == (space.edges.shape[0],)
    assert point.spherical_normals.shape == (faces.shape[0], 2)
    vo, fo = octahedron()
    so = MeshSpace(fo, (vo,))
    np.testing.assert_allclose(so.decode(so.encode(vo), "exponential"), vo, atol=1e-12)


def test_inconsistent_winding_needs_no_repair():
    verts, faces = icosphere(2)
    flipped = faces.copy()
    flipped[::2] = flipped[::2, ::-1]
    rot = Rotation.from_rotvec([1.0, 0.2, 0.0])
    m = MeshMorph(flipped, verts, rot.apply(verts))
    assert max_q(m, np.linspace(0, 1, 4)) < q_bound(m)
    sheet, sf = grid_sheet(8, 8)
    sf2 = sf.copy()
    sf2[1::3] = sf2[1::3, ::-1]
    a = MeshMorph(sf, sheet, fold(sheet, 0.5, 1.0))(0.5)
    b = MeshMorph(sf2, sheet, fold(sheet, 0.5, 1.0))(0.5)
    np.testing.assert_allclose(a, b, atol=1e-9)


class TestRepairs:
    def sphere_pair(self):
        verts, faces = icosphere(2)
        return verts, faces, Rotation.from_rotvec([0.1, 0.5, -0.3]).apply(verts) * 1.0

    def test_duplicate_faces_dropped(self):
        v, f, w = self.sphere_pair()
        f2 = np.concatenate([f, f[:5], f[5:7, ::-1]])
        m = MeshMorph(f2, v, w)
        assert m.diagnostics["duplicate_faces"] == 7
        assert max_q(m, [0.5]) < q_bound(m)

    def test_zero_area_and_repeated_index_faces_left_out(self):
        v, f, w = self.sphere_pair()
        a, b = f[0, 0], f[0, 1]
        mid = v.shape[0]
        v2 = np.concatenate([v, (v[a] + v[b])[None] / 2])
        w2 = np.concatenate([w, (w[a] + w[b])[None] / 2])
        f2 = np.concatenate([f, [[a, b, mid], [a, a, b], [3, 3, 3]]])
        m = MeshMorph(f2, v2, w2)
        d = m.diagnostics
        assert d["degenerate_faces"] == 3 and d["unplaced_vertices"] == 1
        out = m(np.linspace(0, 1, 3))
        assert np.isfinite(out).all()
        np.testing.assert_allclose(out[1, mid], (out[1, a] + out[1, b]) / 2, atol=1e-9)

    def test_nonmanifold_edge_cut(self):
        v, f, w = self.sphere_pair()
        a, b = f[0, 0], f[0, 1]
        tip = v.shape[0]
        v2 = np.concatenate([v, [[3.0, 3.0, 3.0]]])
        w2 = np.concatenate([w, Rotation.from_rotvec([0.1, 0.5, -0.3]).apply([[3.0, 3.0, 3.0]])])
        f2 = np.concatenate([f, [[a, b, tip]]])
        m = MeshMorph(f2, v2, w2)
        assert m.diagnostics["nonmanifold_edges"] == 1
        assert m.diagnostics["components"] >= 2
        assert max_q(m, [0.3, 0.6]) < q_bound(m)

    def test_weld_keeps_the_callers_vertex_order(self):
        v, f, w = self.sphere_pair()
        soup_v, soup_w = v[f].reshape(-1, 3), w[f].reshape(-1, 3)
        soup_f = np.arange(soup_v.shape[0]).reshape(-1, 3)
        split = MeshMorph(soup_f, soup_v, soup_w, weld=False)
        assert split.diagnostics["components"] == f.shape[0]
        welded = MeshMorph(soup_f, soup_v, soup_w, weld=True)
        d = welded.diagnostics
        assert d["components"] == 1 and d["welded_vertices"] == soup_v.shape[0] - v.shape[0]
        out = welded(np.array([0.0, 0.5, 1.0]))
        assert out.shape == (3, soup_v.shape[0], 3)
        np.testing.assert_allclose(out[0], soup_v, atol=1e-12)
        np.testing.assert_allclose(out[2], soup_w, atol=1e-9)
        with pytest.raises(shapespace.InputShapeError, match=r"weld tolerance must be a positive number, got -1\.0") as info:
            MeshMorph(soup_f, soup_v, soup_w, weld=-1.0)
        assert info.value.field == "weld" and info.value.index is None

    def test_many_parts(self):
        v, f = octahedron()
        parts_v = np.concatenate([v + [3 * i, 0, 0] for i in range(50)])
        parts_f = np.concatenate([f + 6 * i for i in range(50)])
        rot = Rotation.from_rotvec([0.2, 0.1, 0.4])
        m = MeshMorph(parts_f, parts_v, rot.apply(parts_v))
        assert m.diagnostics["components"] == 50
        assert max_q(m, [0.5]) < q_bound(m)

    @pytest.mark.parametrize("method", ["auto", "averaging", "exponential"])
    def test_mirrored_closed_mesh_is_continuous_with_exact_ends(self, method):
        """The octahedron mirrored in z: each normal (a, b, c) becomes (-a, -b, c) (109.5 degrees
        away, dot -1/3). No isometric path exists (a convex polyhedron is rigid), but the morph
        hits both ends exactly, is deterministic and moves continuously: measured on 401 times,
        the largest step between consecutive frames is at most 2.2x the median step (a jump would
        be hundreds of times it). Its path is longer than linear interpolation's, which flattens
        the mesh through the mirror plane: the faces turn with their normals instead, the largest
        step 3.1x the linear step (1.3x before normals turned with their faces)."""
        v, f = octahedron()
        w = v.copy()
        w[:, 2] *= -1
        m = MeshMorph(f, v, w, align=False, method=method)
        np.testing.assert_allclose(np.einsum("ij,ij->i", m.point0.normals, m.point1.normals), -1 / 3, atol=1e-12)
        t = np.linspace(0, 1, 401)
        out = m(t)
        assert np.isfinite(out).all()
        np.testing.assert_array_equal(m(t), out)
        np.testing.assert_allclose(out[0], v, atol=1e-12)
        np.testing.assert_allclose(out[-1], w, atol=1e-12)
        steps = np.abs(np.diff(out, axis=0)).max(axis=(1, 2))
        assert steps.max() < 3 * np.median(steps), (steps.max(), np.median(steps))
        assert steps.max() < 6 * np.abs(w - v).max() / (t.size - 1)

    @pytest.mark.parametrize("method", ["auto", "averaging", "lsq"])
    def test_exactly_antipodal_normals_keep_every_edge_length(self, method):
        """A flat strip mirrored in x without alignment: every face normal goes from +z to -z
        (exactly antipodal; the SLERP then turns about a fixed perpendicular). What holds: the
        target normals stay unit and move continuously, every frame keeps every edge length
        (Q ~ 1e-30), both ends are exact, and the result is deterministic.

        What does NOT hold today (not asserted): the frames do not follow the target normals
        (up to 90 degrees off at t = 0.5) and jump at t = 0.5 by 6.8, more than the strip's
        length (539x the median step of 401 times); a strip turned slightly out of the xy plane
        (rotvec (0.3, 0.5, 0.1)) morphs without a jump."""
        n = 10
        v = np.stack([np.arange(n) // 2, np.arange(n) % 2, np.zeros(n)], axis=1).astype(float)
        f = strip(n)
        w = v * [-1.0, 1.0, 1.0]
        m = MeshMorph(f, v, w, align=False, method=method)
        assert m.method == ("polygon" if method == "auto" else method)
        np.testing.assert_allclose(np.einsum("ij,ij->i", m.point0.normals, m.point1.normals), -1.0, atol=1e-12)
        t = np.linspace(0, 1, 401)
        normals = np.stack([m.target_normals(tk) for tk in t])
        np.testing.assert_allclose(np.linalg.norm(normals, axis=-1), 1.0, atol=1e-12)
        turn = np.degrees(np.arccos(np.clip(np.einsum("tij,tij->ti", normals[1:], normals[:-1]), -1, 1)))
        np.testing.assert_allclose(turn, 180.0 / (t.size - 1), atol=1e-6)  # 0.45 degrees per step
        out = m(t)
        assert np.isfinite(out).all()
        np.testing.assert_array_equal(m(t), out)
        np.testing.assert_allclose(out[0], v, atol=1e-12)
        np.testing.assert_allclose(out[-1], w, atol=1e-12)
        lengths = np.linalg.norm(v[m.space.edges[:, 1]] - v[m.space.edges[:, 0]], axis=1)
        for frame in out:
            np.testing.assert_allclose(edge_lengths(frame, m.space.edges), lengths, atol=1e-12)


def test_horse_morph_is_finite_and_reports_quality():
    """The report's Q and relative edge errors, against the frame's edges measured here from the
    faces and each edge's lengths in the two poses (read by the OBJ oracle), lerped at t = 1/4."""
    v0, f = load_mesh(DATA / "meshes/horse-gallop/0001.obj")
    v1, _ = load_mesh(DATA / "meshes/horse-gallop/0004.obj")
    m = MeshMorph(f, v0, v1)
    frame = m(0.25)
    report = frame_report(m, 0.25, frame)
    assert np.isfinite(frame).all() and np.isfinite([v for v in report.values() if v is not None]).all()
    pose0, faces = oracles.read_obj((DATA / "meshes/horse-gallop/0001.obj").read_text())
    pose1, _ = oracles.read_obj((DATA / "meshes/horse-gallop/0004.obj").read_text())
    edges = oracles.mesh_edges(faces)
    error = oracles.lengths_of(frame, edges) - oracles.lerped_lengths(pose0, pose1, edges, 0.25)
    relative = np.abs(error) / oracles.lerped_lengths(pose0, pose1, edges, 0.25)
    # measured relative differences 1.2e-16 (Q), 5.9e-15 (RMS) and 1.9e-14 (max), from summation order
    assert report["Q"] == pytest.approx(np.sum(error**2), rel=1e-14, abs=0)
    assert report["edge_rms"] == pytest.approx(np.sqrt(np.mean(relative**2)), rel=1e-13, abs=0)
    assert report["edge_max"] == pytest.approx(relative.max(), rel=1e-12, abs=0)
    assert m.diagnostics["components"] == 1


def test_weld_far_from_the_origin_and_tiny_tolerance():
    v, f = icosphere(1)
    soup_v = v[f].reshape(-1, 3) + 1e12
    soup_f = np.arange(soup_v.shape[0]).reshape(-1, 3)
    m = MeshMorph(soup_f, soup_v, soup_v, weld=True)
    assert m.diagnostics["vertices"] - m.diagnostics["welded_vertices"] == v.shape[0]
    with pytest.raises(shapespace.InputShapeError, match=r"weld tolerance 1e-300 is too small .*below 1e15") as info:
        MeshMorph(soup_f, v[f].reshape(-1, 3), v[f].reshape(-1, 3), weld=1e-300)
    assert info.value.field == "weld" and info.value.index is None
