"""shapespace.metrics.frame_report against figures computed by hand.

Every case uses a tiny mesh with pose0 = pose1 (or pose1 a known scaling of pose0) and
align=False, so the targets are known exactly: the target lengths are the (interpolated) edge
lengths and the target normals +z. The frames are then built by hand, and each expected
figure is written out below from the geometry, not from the functions under test.
"""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from shapespace import MeshMorph
from shapespace.metrics import frame_report

# A right triangle with legs 2: edges 0-1 = 2, 0-2 = 2, 1-2 = 2*sqrt(2); normal +z.
TRIANGLE = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]])
# A 2 x 2 square as two triangles sharing the diagonal 0-2; both normals +z.
SQUARE = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 2.0, 0.0], [0.0, 2.0, 0.0]])
SQUARE_FACES = np.array([[0, 1, 2], [0, 2, 3]])


def stretched_triangle(k):
    """TRIANGLE with vertex 2 turned about vertex 0 in the plane so that edge 1-2 grows by the
    factor k while 0-1 and 0-2 keep their lengths: |v1 - v2'|^2 = 8 - 8 cos(theta) = 8 k^2."""
    theta = math.acos(1.0 - k * k)
    frame = TRIANGLE.copy()
    frame[2] = [2.0 * math.cos(theta), 2.0 * math.sin(theta), 0.0]
    return frame


def folded_square(degrees):
    """SQUARE with vertex 3 turned by `degrees` about the diagonal 0-2: every edge keeps its
    length, face 0 keeps its normal, face 1's normal turns by exactly `degrees`."""
    axis = np.array([1.0, 1.0, 0.0]) / math.sqrt(2.0)
    frame = SQUARE.copy()
    frame[3] = Rotation.from_rotvec(math.radians(degrees) * axis).apply(SQUARE[3])
    return frame


def test_one_edge_stretched_by_a_known_factor():
    k = 1.2
    frame = stretched_triangle(k)
    # the construction itself: two edges kept, the third stretched by k
    assert np.linalg.norm(frame[1] - frame[0]) == pytest.approx(2.0, abs=1e-14)
    assert np.linalg.norm(frame[2] - frame[0]) == pytest.approx(2.0, abs=1e-14)
    assert np.linalg.norm(frame[2] - frame[1]) == pytest.approx(2.0 * math.sqrt(2.0) * k, abs=1e-14)
    m = MeshMorph([[0, 1, 2]], TRIANGLE, TRIANGLE, align=False)
    report = frame_report(m, 0.5, frame)
    # relative errors per edge: 0, 0, (k - 1) = 0.2
    assert report["edge_max"] == pytest.approx(0.2, rel=1e-12)
    assert report["edge_rms"] == pytest.approx(math.sqrt(0.2**2 / 3), rel=1e-12)  # 0.11547
    # Q: only edge 1-2 is off, by 2 sqrt(2) (k - 1) = 0.4 sqrt(2): Q = 0.32
    assert report["Q"] == pytest.approx(0.32, rel=1e-12)
    # an in-plane turn leaves the normal alone
    assert report["normal_rms_deg"] == pytest.approx(0.0, abs=1e-6)
    assert report["normal_max_deg"] == pytest.approx(0.0, abs=1e-6)


def test_vertex_moved_changes_two_edges():
    """Vertex 1 moved from (2, 0, 0) to (3, 0, 0): edge 0-1 is 3 against 2 (relative 0.5,
    absolute 1), edge 1-2 is sqrt(13) against sqrt(8), edge 0-2 unchanged."""
    frame = TRIANGLE.copy()
    frame[1] = [3.0, 0.0, 0.0]
    m = MeshMorph([[0, 1, 2]], TRIANGLE, TRIANGLE, align=False)
    report = frame_report(m, 0.0, frame)
    rel_12 = (math.sqrt(13.0) - math.sqrt(8.0)) / math.sqrt(8.0)  # 0.274755
    assert report["edge_max"] == pytest.approx(0.5, rel=1e-12)
    assert report["edge_rms"] == pytest.approx(math.sqrt((0.5**2 + rel_12**2 + 0.0) / 3), rel=1e-12)  # 0.329420
    q = (3.0 - 2.0) ** 2 + (math.sqrt(13.0) - math.sqrt(8.0)) ** 2 + (2.0 - 2.0) ** 2  # 1.151190
    assert report["Q"] == pytest.approx(q, rel=1e-12)


def test_targets_are_interpolated_at_t():
    """pose1 = 3 x pose0 without alignment: at t = 0.5 every target is twice the pose0 length,
    so pose0 itself has relative error 0.5 on every edge and Q = sum of l0^2 = 4 + 4 + 8."""
    m = MeshMorph([[0, 1, 2]], TRIANGLE, 3.0 * TRIANGLE, align=False)
    report = frame_report(m, 0.5, TRIANGLE)
    assert report["edge_rms"] == pytest.approx(0.5, rel=1e-12)
    assert report["edge_max"] == pytest.approx(0.5, rel=1e-12)
    assert report["Q"] == pytest.approx(16.0, rel=1e-12)
    # at t = 0.25 the targets are 1.5 l0: relative error 1/3, Q = 0.25 * 16
    report = frame_report(m, 0.25, TRIANGLE)
    assert report["edge_max"] == pytest.approx(1.0 / 3.0, rel=1e-12)
    assert report["Q"] == pytest.approx(4.0, rel=1e-12)


@pytest.mark.parametrize("degrees", [40.0, 120.0])
def test_face_tilted_by_a_known_angle(degrees):
    """One of two faces tilted by `degrees` (40 and, past a right angle, 120): the angles are
    (0, degrees), so max = degrees and RMS = degrees / sqrt(2), in degrees."""
    frame = folded_square(degrees)
    m = MeshMorph(SQUARE_FACES, SQUARE, SQUARE, align=False)
    report = frame_report(m, 0.5, frame)
    assert report["normal_max_deg"] == pytest.approx(degrees, rel=1e-9)
    assert report["normal_rms_deg"] == pytest.approx(degrees / math.sqrt(2.0), rel=1e-9)
    # a fold about an edge is an isometry: no edge error at all
    assert report["Q"] == pytest.approx(0.0, abs=1e-24)
    assert report["edge_rms"] == pytest.approx(0.0, abs=1e-12)
    assert report["edge_max"] == pytest.approx(0.0, abs=1e-12)


def test_invalid_faces_are_left_out_of_the_normal_figures():
    """A degenerate third face (vertex 4 on the diagonal) is outside the dual graph: the normal
    RMS is over the two valid faces, degrees / sqrt(2), not degrees / sqrt(3)."""
    verts = np.concatenate([SQUARE, [[1.0, 1.0, 0.0]]])
    faces = np.array([[0, 1, 2], [0, 2, 3], [0, 2, 4]])
    m = MeshMorph(faces, verts, verts, align=False)
    assert m.space.valid.tolist() == [True, True, False]
    frame = np.concatenate([folded_square(60.0), [[1.0, 1.0, 0.0]]])
    report = frame_report(m, 0.5, frame)
    assert report["normal_max_deg"] == pytest.approx(60.0, rel=1e-9)
    assert report["normal_rms_deg"] == pytest.approx(60.0 / math.sqrt(2.0), rel=1e-9)


def test_q_is_the_sum_of_squared_length_differences_over_edges():
    """Q written out edge by edge for an arbitrary frame of the square (5 edges)."""
    rng = np.random.default_rng(7)
    frame = SQUARE + rng.normal(scale=0.3, size=SQUARE.shape)
    m = MeshMorph(SQUARE_FACES, SQUARE, SQUARE, align=False)
    target = {(0, 1): 2.0, (1, 2): 2.0, (2, 3): 2.0, (0, 3): 2.0, (0, 2): math.sqrt(8.0)}
    q = sum((math.dist(frame[a], frame[b]) - length) ** 2 for (a, b), length in target.items())
    rel = [abs(math.dist(frame[a], frame[b]) - length) / length for (a, b), length in target.items()]
    report = frame_report(m, 0.3, frame)
    assert report["Q"] == pytest.approx(q, rel=1e-12)
    assert report["edge_rms"] == pytest.approx(math.sqrt(sum(r * r for r in rel) / 5), rel=1e-12)
    assert report["edge_max"] == pytest.approx(max(rel), rel=1e-12)


def test_report_reads_the_callers_vertex_order_after_welding():
    """A welded triangle soup: the frame is given in the caller's (unwelded) order."""
    soup = SQUARE[SQUARE_FACES].reshape(-1, 3)  # 6 vertices, 2 of them duplicates
    soup_faces = np.arange(6).reshape(2, 3)
    m = MeshMorph(soup_faces, soup, soup, weld=True, align=False)
    assert m.diagnostics["welded_vertices"] == 2
    frame = folded_square(40.0)[SQUARE_FACES].reshape(-1, 3)
    report = frame_report(m, 0.5, frame)
    assert report["normal_max_deg"] == pytest.approx(40.0, rel=1e-9)
    assert report["normal_rms_deg"] == pytest.approx(40.0 / math.sqrt(2.0), rel=1e-9)
    assert report["Q"] == pytest.approx(0.0, abs=1e-24)


def test_target_normals_follow_the_rigid_motion_at_t():
    """pose1 is the square turned 90 degrees about x (and moved): with alignment the target
    normals at t are turned by 90 t degrees. The square turned by 90 t about x matches them
    exactly; the unturned square is 90 t degrees off on both faces (RMS = max)."""
    turn = Rotation.from_rotvec([math.pi / 2, 0.0, 0.0])
    m = MeshMorph(SQUARE_FACES, SQUARE, turn.apply(SQUARE) + [5.0, 0.0, 0.0])
    for t in (0.25, 0.5):
        turned = Rotation.from_rotvec([math.pi / 2 * t, 0.0, 0.0]).apply(SQUARE)
        report = frame_report(m, t, turned)
        assert report["normal_max_deg"] == pytest.approx(0.0, abs=1e-9)
        assert report["Q"] == pytest.approx(0.0, abs=1e-24)
        report = frame_report(m, t, SQUARE)
        assert report["normal_max_deg"] == pytest.approx(90.0 * t, rel=1e-9)
        assert report["normal_rms_deg"] == pytest.approx(90.0 * t, rel=1e-9)
