"""The volume change and the conformal distortion (`shapespace.metrics`) on hand values: a cube's
volume, a sphere scaled, a triangle stretched, a rotation; and `frame_report` on a morph."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from shapespace import MeshMorph
from shapespace.contact import ContactReport
from shapespace.metrics import enclosed_volume, conformal_distortion, frame_report, volume_change
from tests.shapes import grid_sheet, icosphere

CUBE = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
CUBE_FACES = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                       [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])


def test_a_unit_cube_encloses_one_with_or_without_a_face_or_two():
    assert enclosed_volume(CUBE, CUBE_FACES) == pytest.approx(1.0, abs=1e-15)
    assert enclosed_volume(CUBE * 2 + 5, CUBE_FACES) == pytest.approx(8.0, abs=1e-13)
    # a missing top (two triangles) is capped by a fan from its corners' mean: the same square
    assert enclosed_volume(CUBE + 3, CUBE_FACES[2:]) == pytest.approx(1.0, abs=1e-13)
    # two holes on opposite sides, each capped on its own
    assert enclosed_volume(CUBE - 7, np.delete(CUBE_FACES, [0, 1, 2, 3], axis=0)) == pytest.approx(1.0, abs=1e-13)
    # a flat sheet capped along its border encloses nothing
    verts, faces = grid_sheet(3, 3)
    assert enclosed_volume(verts + [0, 0, 2], faces) == pytest.approx(0.0, abs=1e-15)


def test_no_volume_where_the_surface_cannot_be_closed_one_way():
    fin = np.vstack([CUBE_FACES, [[0, 1, 7]]])  # a third face on edge 0-1
    assert enclosed_volume(CUBE, fin) is None
    bowtie = np.array([[0, 1, 2], [0, 3, 4]])  # two loops through vertex 0
    assert enclosed_volume(np.random.default_rng(0).normal(size=(5, 3)), bowtie) is None


@settings(deadline=None)  # the first icosphere builds trimesh's caches
@given(scale=st.floats(0.2, 5.0))
def test_the_volume_change_of_a_scaled_sphere_is_s3_plus_its_inverse_minus_2(scale):
    verts, faces = icosphere(2)
    change = volume_change(enclosed_volume(verts * scale, faces), enclosed_volume(verts, faces))
    assert change == pytest.approx(scale**3 + scale**-3 - 2, rel=1e-12, abs=1e-12)
    assert volume_change(-1.0, 1.0) == float("inf")


def test_a_triangle_stretched_twice_along_one_side_has_distortion_one_half():
    rest = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.]])
    faces = np.array([[0, 1, 2]])
    stretched = rest * [2, 1, 1]  # singular values 2 and 1: 4 + 1 over 2, minus 2
    assert conformal_distortion(rest, stretched, faces) == pytest.approx([0.5], abs=1e-15)
    sheared = rest + np.array([[0, 0, 0], [0, 0, 0], [1, 0, 0.]])  # shear 1: (2 + 1) / 1 - 2
    assert conformal_distortion(rest, sheared, faces) == pytest.approx([1.0], abs=1e-15)
    flat = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.]])
    assert np.isnan(conformal_distortion(rest, flat, faces)).all()


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), scale=st.floats(0.1, 10.0))
def test_a_rotated_and_scaled_mesh_is_conformal(seed, scale):
    verts, faces = icosphere(1)
    moved = Rotation.random(random_state=seed).apply(verts) * scale + 3.0
    assert np.abs(conformal_distortion(verts, moved, faces)).max() < 1e-12


def test_frame_report_of_a_morph_between_isometric_poses():
    verts, faces = icosphere(2)
    turned = Rotation.from_rotvec([0, 0, 1.0]).apply(verts)
    morph = MeshMorph(faces, verts, turned, method="lsq", align=False)
    report = frame_report(morph, 0.5, morph(0.5), ContactReport(faces, verts, turned))
    assert abs(report["volume_change"]) < 1e-12  # a rigid motion keeps the volume...
    assert report["conformal_max"] < 1e-10       # ...and every angle
    assert report["new_intersections"] == 0
    squashed = verts * [1, 1, 0.5]
    linear = MeshMorph(faces, verts, squashed, method="linear")
    mid = frame_report(linear, 0.5, linear(0.5))
    # linear interpolation halfway scales z by 3/4; the ends' volumes interpolate to 3/4 too
    assert mid["volume_change"] == pytest.approx(0.0, abs=1e-12)
    # each face's map is diag(1, 3/4) in some frame at most: distortion at most 1/0.75 + 0.75 - 2
    assert 0 < mid["conformal_max"] <= 1 / 0.75 + 0.75 - 2 + 1e-12
