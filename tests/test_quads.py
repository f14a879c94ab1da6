"""Polygons in mesh files are split into triangles, and every report says so in the file's terms.

OBJ and OFF faces of four or more corners are fanned into triangles: the header's diagnostics
carry ``triangulated`` (the file's faces, how many were polygons, the triangles they made; counted
here by hand from the files written below), a mismatch between two files counts faces as the
files have them, and a JSON face of four indices is refused with how to split it.
"""

from __future__ import annotations

import json

import pytest

from tests.test_cli import shapespace

QUADS0 = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n"
QUADS1 = QUADS0.replace("v 2 0 0\nv 2 1 0", "v 2 0 1\nv 2 1 1")
#: a triangle, a quad and a pentagon: 3 faces, 2 polygons, 1 + 2 + 3 = 6 triangles
MIXED_OFF = ("OFF\n7 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n1.5 2 0\n"
             "4 0 1 2 3\n3 1 4 2\n5 2 4 5 6 3\n")


def morph_files(client, a: tuple[str, str], b: tuple[str, str]):
    return client.post("/v1/meshes/morph", files={"pose0": (a[0], a[1].encode()), "pose1": (b[0], b[1].encode())},
                       data={"frames": "2", "format": "ndjson"})


def header(r) -> dict:
    assert r.status_code == 200, r.text
    return json.loads(r.text.splitlines()[0])


def test_quads_are_reported_in_the_diagnostics(client):
    diagnostics = header(morph_files(client, ("a.obj", QUADS0), ("b.obj", QUADS1)))["diagnostics"]
    assert diagnostics["triangulated"] == {"file_faces": 2, "polygons": 2, "triangles": 4}
    assert diagnostics["faces"] == 4
    moved = MIXED_OFF.replace("2 0 0\n2 1 0", "2 0 1\n2 1 1")
    mixed = header(morph_files(client, ("a.off", MIXED_OFF), ("b.off", moved)))["diagnostics"]["triangulated"]
    assert mixed == {"file_faces": 3, "polygons": 2, "triangles": 6}


def test_a_file_of_triangles_reports_nothing(client):
    tris = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"
    assert "triangulated" not in header(morph_files(client, ("a.obj", tris), ("b.obj", tris)))["diagnostics"]


def test_a_mismatch_counts_the_faces_the_files_have(client):
    one_quad = QUADS1[:QUADS1.index("f 2 5 6 3")]
    r = morph_files(client, ("a.obj", QUADS0), ("b.obj", one_quad))
    assert r.status_code == 422
    assert r.json()["detail"] == ("pose0 (a.obj) has 2 faces (2 polygons of them, split into 4 triangles) but pose1 "
                                  "(b.obj) has 1 face (1 polygon of them, split into 2 triangles); the two files "
                                  "must have the same faces")
    other = QUADS1.replace("f 2 5 6 3", "f 2 5 3 6")
    r = morph_files(client, ("a.obj", QUADS0), ("b.obj", other))
    assert r.status_code == 422
    assert "1 of 2 differ, the first is face 1 (split into triangles" in r.json()["detail"]


def test_a_bad_index_names_the_files_face():
    from shapespace.io import FileFormatError
    from shapespace.io.meshes import read_mesh_file

    with pytest.raises(FileFormatError, match=r"face 1 \(triangle 2 once its polygons are split\) refers to"):
        read_mesh_file(b"OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n4 0 1 2 9\n", filename="bad.off")


def test_the_file_faces_of_each_triangle():
    from shapespace.io.meshes import read_mesh_file

    mesh = read_mesh_file(MIXED_OFF.encode(), filename="m.off")
    # OFF: the file's triangles first (file face 1), then the quad's two and the pentagon's three
    assert mesh.face_origin.tolist() == [1, 0, 0, 2, 2, 2]
    assert mesh.faces[0].tolist() == [1, 4, 2]
    assert read_mesh_file(QUADS0.encode(), filename="q.obj").face_origin.tolist() == [0, 0, 1, 1]


def test_a_json_quad_says_faces_are_triangles_and_how_to_split(client):
    body = {"faces": [[0, 1, 2, 3]], "pose0": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
            "pose1": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]], "frames": 2}
    r = client.post("/v1/meshes/morph", json=body)
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "faces" and r.json()["errors"][0]["index"] == 0
    assert r.json()["detail"] == ("faces[0]: has 4 vertex indices, but faces are triangles (3 each); split a polygon "
                                  "[a, b, c, d, ...] into the fan [a, b, c], [a, c, d], ... as the mesh file readers do")


def test_the_command_line_reports_it_too(tmp_path):
    (tmp_path / "a.obj").write_text(QUADS0)
    (tmp_path / "b.obj").write_text(QUADS1)
    proc = shapespace("morph", tmp_path / "a.obj", tmp_path / "b.obj", "--frames", 2)
    assert proc.returncode == 0, proc.stderr
    head = json.loads(proc.stdout.splitlines()[0])
    assert head["diagnostics"]["triangulated"] == {"file_faces": 2, "polygons": 2, "triangles": 4}
