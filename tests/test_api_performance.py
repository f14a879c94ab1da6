"""Request parsing cost at the paper's largest size: a 166,464-vertex mesh body.

Validating the body (strict numbers, 3-tuples, no NaN) and turning it into numpy arrays must
cost about what `json.loads` alone costs on the same bytes, so that the service's overhead
on a big request is the JSON itself and not per-number Python work.
"""

from __future__ import annotations

import json
import time

import numpy as np
import orjson

from app import schemas, translate
from tests.shapes import fold, grid_sheet


def best_of(fn, repeat: int = 2) -> float:
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def test_parsing_a_166k_vertex_body_costs_about_one_json_parse():
    verts, faces = grid_sheet(407, 407)
    assert len(verts) == 166_464
    body = orjson.dumps({"faces": faces, "pose0": verts, "pose1": fold(verts, 0.5, 1.0), "frames": 10},
                        option=orjson.OPT_SERIALIZE_NUMPY)

    def parse() -> tuple:
        req = translate.parse_json(schemas.MeshMorphRequest, body)
        return (np.asarray(req.faces, dtype=np.int64), np.asarray(req.pose0, dtype=np.float64),
                np.asarray(req.pose1, dtype=np.float64))

    f, p0, _ = parse()
    np.testing.assert_array_equal(f, faces)
    np.testing.assert_array_equal(p0, verts)
    ours, stdlib = best_of(parse), best_of(lambda: json.loads(body))
    print(f"\n166,464 vertices, {len(body) / 1e6:.1f} MB: validate + numpy {ours * 1e3:.0f} ms, "
          f"json.loads alone {stdlib * 1e3:.0f} ms")
    assert ours < 1.5 * stdlib, (ours, stdlib)
