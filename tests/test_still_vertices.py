"""Still stays still: vertices that move less than `STILL` of pose0's size between the poses stay
on their straight line from pose0 to pose1 at every t under the default method, as linear
interpolation keeps them (to the curvature of their own small rigid motion: 1.4e-9 and 3.2e-9 of
the size measured here), never farther from either pose than the other pose is, with the
alignment on or off, with refinement iterations, on generated figures whose base stays planted
and on ../shared's hand; and the rest of the morph keeps its properties (the ends, continuity,
edge lengths near their targets). A mesh that turns as a whole is morphed along its motion
exactly, still vertices near its axis included (tests/test_drift.py)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from shapespace import MeshMorph
from shapespace.decoders.least_squares import STILL
from tests import oracles
from tests.shapes import DATA, fold, grid_sheet, load_mesh

TIMES = np.linspace(0.0, 1.0, 11)


def line(pose0, pose1, t):
    return (1.0 - t)[:, None, None] * pose0[None] + t[:, None, None] * pose1[None]


def assert_still(frames, pose0, pose1, still, line_tolerance):
    """The still vertices of `frames` (T, n, 3) within `line_tolerance` of their line, and never
    farther from either pose than the other pose is (to rounding)."""
    size = np.linalg.norm(np.ptp(pose0, axis=0))
    assert np.abs(frames[:, still] - line(pose0, pose1, TIMES)[:, still]).max() <= line_tolerance * size
    apart = np.linalg.norm(pose1[still] - pose0[still], axis=1)
    for pose in (pose0, pose1):
        assert (np.linalg.norm(frames[:, still] - pose[still], axis=2) <= apart + 1e-12 * size).all()


def planted_sheet(hinge: float, angle: float, jitter: float, seed: int):
    """A 9 x 5 sheet whose part right of `hinge` folds by `angle` while the rest stays, each
    vertex of the rest nudged by up to `jitter` of the size (still, not exactly)."""
    verts, faces = grid_sheet(8, 4)
    pose1 = fold(verts, hinge, angle)
    rest = verts[:, 0] <= hinge + 1e-12
    nudge = np.random.default_rng(seed).uniform(-1, 1, size=verts.shape) * jitter * np.sqrt(2) / np.sqrt(3)
    pose1[rest] += nudge[rest]
    return faces, verts, pose1, rest


@settings(max_examples=25, deadline=None)
@given(hinge=st.sampled_from([0.25, 0.5, 0.625]), angle=st.floats(0.5, 2.8), jitter=st.floats(0, 0.5 * STILL),
       align=st.booleans(), iterations=st.sampled_from([0, 2]), seed=st.integers(0, 2**16))
def test_a_planted_part_stays_on_its_line_while_the_rest_folds(hinge, angle, jitter, align, iterations, seed):
    faces, pose0, pose1, rest = planted_sheet(hinge, angle, jitter, seed)
    morph = MeshMorph(faces, pose0, pose1, align=align, iterations=iterations)
    assert morph.method == "lsq" and morph.diagnostics["still_vertices"] == rest.sum()
    frames = morph(TIMES)
    size = np.linalg.norm(np.ptp(pose0, axis=0))
    assert_still(frames, pose0, pose1, rest, 1e-12 if jitter == 0 else 1e-7)
    np.testing.assert_array_equal(frames[0], pose0)
    np.testing.assert_array_equal(frames[-1], pose1)
    steps = np.linalg.norm(np.diff(morph(np.linspace(0, 1, 41)), axis=0), axis=2).max(axis=1)
    assert steps.max() <= 3 * np.median(steps)  # no pop where the held part meets the folding one
    edges = oracles.mesh_edges(faces)
    error = oracles.lengths_of(frames[5], edges) - oracles.lerped_lengths(pose0, pose1, edges, 0.5)
    assert np.abs(error).max() < 0.05 * size  # the fold keeps its edges near their lengths


def test_a_moving_figure_has_nothing_to_hold_and_decodes_as_before():
    """A figure that turns and travels as a whole has no still vertex: the fit is the plain one."""
    faces, pose0, _, _ = planted_sheet(0.5, 1.0, 0.0, 0)
    pose1 = Rotation.from_rotvec([0.3, 0.2, 0.1]).apply(fold(pose0, 0.5, 1.0)) + [2.0, 0, 0]
    morph = MeshMorph(faces, pose0, pose1)
    assert morph.diagnostics["still_vertices"] == 0 and morph.decoder.held is None


def test_the_hands_still_vertices_stay_on_their_line_where_the_plain_fit_let_them_slide():
    pose0, faces = load_mesh(DATA / "meshes/hand/0.off")
    pose1, _ = load_mesh(DATA / "meshes/hand/10.off")
    size = np.linalg.norm(np.ptp(pose0, axis=0))
    still = np.linalg.norm(pose1 - pose0, axis=1) <= STILL * size
    morph = MeshMorph(faces, pose0, pose1)
    assert still.sum() == morph.diagnostics["still_vertices"] == 128
    frames = morph(TIMES)
    assert_still(frames, pose0, pose1, still, 1e-7)
    morph.decoder.held = None  # the plain fit, for the record: it let them slide 8.6e-4 of the size
    plain = morph(TIMES)
    assert np.abs(plain[:, still] - line(pose0, pose1, TIMES)[:, still]).max() > 1e-4 * size


@pytest.mark.parametrize("pair, bound", [(("cactus/cactus0.ply", "cactus/cactus10.ply"), 1.2),
                                         (("hand/0.off", "hand/10.off"), 1.01)])
def test_holding_the_still_part_costs_the_fit_little(pair, bound, monkeypatch):
    """Q at t = 1/2 (the paper's sum over edges of the squared length error, computed here) with the
    still vertices held, against the plain fit that holds none: the walk is turned onto them first,
    so the hold only reconciles their own small non-rigid motion (measured 1.123 on the cactus, whose
    1,919 still vertices are a third of it, and 1.001 on the hand; held in the walk's own
    orientation the cactus was 1.67)."""
    from shapespace.decoders import least_squares

    (pose0, faces), (pose1, _) = (load_mesh(DATA / "meshes" / name) for name in pair)
    edges = oracles.mesh_edges(faces)
    target = oracles.lerped_lengths(pose0, pose1, edges, 0.5)

    def q(morph):
        return float(((oracles.lengths_of(morph(0.5), edges) - target) ** 2).sum())

    held = MeshMorph(faces, pose0, pose1)
    assert held.diagnostics["still_vertices"] > 100
    monkeypatch.setattr(least_squares, "STILL", -1.0)
    plain = MeshMorph(faces, pose0, pose1)
    assert plain.diagnostics["still_vertices"] == 0
    assert q(held) <= bound * q(plain)
