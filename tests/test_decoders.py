"""The mesh methods are registered decoders: the registry is the only list of methods and
options, a morph decodes with its method's decoder, and a new method is one class and one entry
(no front end or job compares method names).
"""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

import shapespace.methods
from shapespace import MeshMorph
from shapespace.decoders.base import Decoder
from shapespace.decoders.least_squares import LeastSquares
from shapespace.decoders.walks import Polygon
from shapespace.jobs import mesh_job
from shapespace.methods import METHODS, OPTIONS, Method
from shapespace.specs import MeshSpec, Timing

from .shapes import icosphere, strip

ROOT = Path(__file__).resolve().parents[1]


def zigzag(n: int) -> tuple[np.ndarray, np.ndarray]:
    """A triangle strip of n vertices (a triangulated polygon) on a zigzag, faces and (n, 3) vertices."""
    x = np.arange(n) // 2
    return strip(n), np.stack([x + 0.5 * (np.arange(n) % 2), np.arange(n) % 2, np.zeros(n)], axis=1).astype(float)


def test_every_method_reads_registered_options_and_names_itself():
    for name, entry in METHODS.items():
        assert entry.name == entry.decoder.name == name
        assert set(o.name for o in entry.options) <= set(OPTIONS), name
        assert entry.options == entry.decoder.options


@pytest.mark.parametrize("method", [m for m in METHODS if m != "auto"])
def test_a_morph_decodes_with_its_methods_decoder(method):
    verts, faces = icosphere(0)
    if method == "polygon":
        faces, verts = zigzag(8)
    pose1 = verts * [1.0, 1.2, 0.8]
    morph = MeshMorph(faces, verts, pose1, method=method)
    assert type(morph.decoder) is METHODS[method].decoder and morph.method == method


def test_auto_chooses_polygon_for_a_polygon_and_lsq_otherwise():
    faces, flat = zigzag(8)
    assert type(MeshMorph(faces, flat, flat * [1.0, 1.0, 0.5] + [0, 0, 0.1]).decoder) is Polygon
    verts, faces = icosphere(1)
    assert type(MeshMorph(faces, verts, verts * 1.1).decoder) is LeastSquares


def test_an_unknown_option_keyword_is_a_type_error_and_a_bad_value_names_the_option():
    verts, faces = icosphere(1)
    with pytest.raises(TypeError, match="unexpected keyword argument 'iteration'"):
        MeshMorph(faces, verts, verts, iteration=2)
    with pytest.raises(Exception, match="iterations must be an integer in"):
        MeshMorph(faces, verts, verts, iterations=-1)


class Midpoint(Decoder):
    """A method written for this test: every vertex at the midpoint of its two aligned positions."""

    name = "midpoint"
    summary = "the midpoint, whatever t"

    def decode(self, t):
        return 0.5 * (self.morph.start_pose + self.morph.end_pose)


def test_a_new_method_is_one_decoder_and_one_registry_entry(monkeypatch):
    """Registered, it is reachable from the core and from a job, which checks its first frame and
    streams its frames, with no other list to update."""
    monkeypatch.setitem(shapespace.methods.METHODS, "midpoint", Method("midpoint", Midpoint.summary, (), Midpoint))
    verts, faces = icosphere(1)
    pose1 = verts * [1.0, 1.5, 1.0]
    job = mesh_job(MeshSpec(faces, verts, pose1, method="midpoint", align=False), Timing(frames=3), "ndjson")
    frames = [b.positions[0] for b in job.batches()]
    assert job.header()["method"] == "midpoint"
    np.testing.assert_array_equal(frames[0], verts)
    np.testing.assert_allclose(frames[1], 0.5 * (verts + pose1), rtol=0, atol=1e-15)
    np.testing.assert_array_equal(frames[2], pose1)


def method_name_comparisons(path: Path) -> list[str]:
    """Comparisons of a method (a name or attribute called `method`, `self.method`, ...) with a
    method's name (`method == "lsq"`, `morph.method in ("linear", ...)`) in a module."""
    names = set(METHODS)

    def is_method(node) -> bool:
        return (isinstance(node, ast.Name) and "method" in node.id) or (
            isinstance(node, ast.Attribute) and "method" in node.attr)

    def is_name(node) -> bool:
        items = node.elts if isinstance(node, (ast.Tuple, ast.List, ast.Set)) else [node]
        return any(isinstance(i, ast.Constant) and i.value in names for i in items)

    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Compare):
            operands = [node.left, *node.comparators]
            if any(map(is_method, operands)) and any(map(is_name, operands)):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}")
    return found


def test_no_module_outside_the_decoders_compares_method_names():
    """`MeshSpace.decode(point, method)` is the one exception: the public walk of a shape-space
    point by a method's name, below the registry (the decoders call its walks directly)."""
    modules = [p for p in sorted((ROOT / "shapespace").rglob("*.py")) + sorted((ROOT / "app").rglob("*.py"))
               if "decoders" not in p.parts]
    found = [where for p in modules for where in method_name_comparisons(p)]
    assert all(where.startswith("shapespace/mesh_space.py:") for where in found), found
    assert len(found) == 2
