"""The topology cache (shapespace/cache.py): content-addressed reuse of the pose-independent part
of a mesh morph, exact frames, LRU by bytes, the thread rule of thread-bound factors, and the
service's header, response header and metrics."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from shapespace import lsq
from shapespace.cache import PrecomputeCache, TopologyKey, process_cache, topology_key
from shapespace.mesh import MeshMorph
from tests.conftest import parse_f32, parse_ndjson
from tests.shapes import icosphere

TIMES = np.linspace(0.0, 1.0, 7)


def _poses(seed: int):
    verts, faces = icosphere(2)
    rng = np.random.default_rng(seed)
    twist = verts.copy()
    angle = 1.2 * verts[:, 2]
    twist[:, 0] = verts[:, 0] * np.cos(angle) - verts[:, 1] * np.sin(angle)
    twist[:, 1] = verts[:, 0] * np.sin(angle) + verts[:, 1] * np.cos(angle)
    return faces, verts, twist + 0.01 * rng.standard_normal(verts.shape)


def test_second_morph_of_the_same_connectivity_is_a_hit_with_exact_frames():
    cache = PrecomputeCache(64 * 1024 * 1024)
    faces, p0, p1 = _poses(0)
    first = MeshMorph(faces, p0, p1, cache=cache)
    assert first.cache_status == "miss" and len(cache) == 1 and cache.bytes > 0
    _, q0, q1 = _poses(1)  # new poses, same faces
    second = MeshMorph(faces, q0 * 1.5, q1, cache=cache)
    assert second.cache_status == "hit"
    assert cache.counts == {"hit": 1, "miss": 1, "evict": 0}
    # the factor and the dual graph are the cached ones, not rebuilt
    assert second.solver is first.solver and second.space.graph is first.space.graph
    cold = MeshMorph(faces, q0 * 1.5, q1)
    assert cold.cache_status is None and cold.solver is not first.solver
    np.testing.assert_array_equal(second(TIMES), cold(TIMES))
    assert second.diagnostics == cold.diagnostics


@pytest.mark.parametrize("method", ["auto", "averaging", "lsq"])
def test_hit_equals_cold_for_methods_and_options(method):
    cache = PrecomputeCache(64 * 1024 * 1024)
    faces, p0, p1 = _poses(2)
    MeshMorph(faces, p0, p1, method=method, first_edges=2, iterations=1, cache=cache)
    _, q0, q1 = _poses(3)
    hit = MeshMorph(faces, q0, q1, method=method, first_edges=2, iterations=1, cache=cache)
    assert hit.cache_status == "hit"
    np.testing.assert_array_equal(hit(TIMES), MeshMorph(faces, q0, q1, method=method, first_edges=2,
                                                        iterations=1)(TIMES))


def test_a_changed_face_a_changed_option_or_method_or_repair_is_a_miss():
    cache = PrecomputeCache(64 * 1024 * 1024)
    faces, p0, p1 = _poses(4)
    MeshMorph(faces, p0, p1, cache=cache)
    flipped = faces.copy()
    flipped[5] = flipped[5, [0, 2, 1]]
    assert MeshMorph(flipped, p0, p1, cache=cache).cache_status == "miss"
    assert MeshMorph(faces, p0, p1, iterations=2, cache=cache).cache_status == "miss"
    assert MeshMorph(faces, p0, p1, method="averaging", cache=cache).cache_status == "miss"
    # a face collapsed in one pose changes the valid mask: another key, and right frames
    q1 = p1.copy()
    q1[faces[7, 1]] = q1[faces[7, 2]] = q1[faces[7, 0]]
    m = MeshMorph(faces, p0, q1, weld=False, cache=cache)
    assert m.cache_status == "miss" and m.diagnostics["degenerate_faces"] > 0
    np.testing.assert_array_equal(m(TIMES), MeshMorph(faces, p0, q1, weld=False)(TIMES))
    assert MeshMorph(faces, p0, p1, cache=cache).cache_status == "hit"
    assert cache.counts["miss"] == 5 and cache.counts["hit"] == 1


def test_key_reads_faces_mask_count_method_and_options():
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    valid = np.array([True, True])
    base = topology_key(faces, valid, 4, "lsq", {"iterations": 0})
    assert base == topology_key(faces.astype(np.int32), valid, 4, "lsq", {"iterations": 0})
    others = {topology_key(faces[::-1], valid, 4, "lsq", {"iterations": 0}),
              topology_key(faces, ~valid | np.array([False, True]), 4, "lsq", {"iterations": 0}),
              topology_key(faces, valid, 5, "lsq", {"iterations": 0}),
              topology_key(faces, valid, 4, "auto", {"iterations": 0}),
              topology_key(faces, valid, 4, "lsq", {"iterations": 1})}
    assert base not in others and len(others) == 5


def test_a_key_hashed_in_two_steps_is_the_key():
    """`TopologyKey` hashes the faces before the repairs know the valid mask: its key for each mask
    is `topology_key`'s, and asking for one mask leaves it able to give another."""
    faces = np.array([[0, 1, 2], [0, 2, 3], [1, 3, 2]])
    keyed = TopologyKey(faces, 4, "lsq", {"iterations": 0})
    for valid in (np.array([True, True, True]), np.array([True, False, True]), np.array([True, True, True])):
        assert keyed.with_valid(valid) == topology_key(faces, valid, 4, "lsq", {"iterations": 0})


def test_lru_by_bytes_and_zero_disables():
    faces, p0, p1 = _poses(5)
    one = MeshMorph(faces, p0, p1, cache=PrecomputeCache(1 << 30))
    size = PrecomputeCache(1 << 30)
    MeshMorph(faces, p0, p1, cache=size)
    entry = size.bytes
    cache = PrecomputeCache(int(2.5 * entry))
    shapes = []
    for k in range(3):  # three connectivities: the same faces relabelled
        perm = np.random.default_rng(k).permutation(p0.shape[0])
        inv = np.argsort(perm)
        shapes.append((inv[faces], p0[perm], p1[perm]))
    MeshMorph(*shapes[0], cache=cache)
    MeshMorph(*shapes[1], cache=cache)
    assert MeshMorph(*shapes[0], cache=cache).cache_status == "hit"  # 0 is now the most recent
    MeshMorph(*shapes[2], cache=cache)  # evicts 1, the least recently used
    assert cache.counts["evict"] == 1 and len(cache) == 2 and cache.bytes <= cache.max_bytes
    assert MeshMorph(*shapes[0], cache=cache).cache_status == "hit"
    assert MeshMorph(*shapes[1], cache=cache).cache_status == "miss"
    off = PrecomputeCache(0)
    m = MeshMorph(faces, p0, p1, cache=off)
    assert m.cache_status is None and len(off) == 0 and off.counts["miss"] == 0
    np.testing.assert_array_equal(m(TIMES), one(TIMES))
    tiny = PrecomputeCache(100)  # an entry over the whole bound is not kept
    assert MeshMorph(faces, p0, p1, cache=tiny).cache_status == "miss" and len(tiny) == 0


def test_thread_bound_factors_are_built_and_freed_on_the_owning_thread(monkeypatch):
    """SuperLU (colamd) must be freed on its build thread: the cache builds it on its own
    thread and frees evicted ones there, once no morph holds them."""
    monkeypatch.setattr(lsq, "default_backend", lambda: "colamd")
    built, freed = [], []
    real = lsq.LeastSquaresSolver.__init__

    class Probe:
        def __del__(self):
            freed.append(threading.current_thread().name)

    def init(self, *args, **kwargs):
        real(self, *args, **kwargs)
        built.append(threading.current_thread().name)
        self._factor.probe = Probe()

    monkeypatch.setattr(lsq.LeastSquaresSolver, "__init__", init)
    faces, p0, p1 = _poses(6)
    cache = PrecomputeCache(1 << 30)
    held = MeshMorph(faces, p0, p1, cache=cache)
    assert held.solver._factor.backend == "colamd"
    assert built == ["shapespace-topology-cache_0"]
    cache.resize(1)  # evicted while `held` still uses it: not freed yet
    cache.owner().submit(lambda: None).result()
    assert freed == [] and cache.sweep() == 1
    del held
    assert cache.owner().submit(cache.sweep).result() == 0
    assert freed == ["shapespace-topology-cache_0"]


def test_cholmod_factor_is_not_thread_bound():
    assert lsq.Factor.backend_thread_bound("cholmod") is False
    assert lsq.Factor.backend_thread_bound("colamd") is True


def test_service_header_response_header_and_metrics(make_client):
    faces, p0, p1 = _poses(7)
    process_cache().clear()
    client = make_client(topology_cache_bytes=64 * 1024 * 1024)
    body = {"faces": faces.tolist(), "pose0": p0.tolist(), "pose1": p1.tolist(), "frames": 3, "format": "ndjson"}
    first = client.post("/v1/meshes/morph", json=body)
    assert first.status_code == 200 and first.headers["x-shapespace-cache"] == "miss"
    assert parse_ndjson(first.content)[0]["cache"] == "miss"
    _, q0, q1 = _poses(8)
    again = client.post("/v1/meshes/morph", json={**body, "pose0": q0.tolist(), "pose1": q1.tolist(),
                                                  "format": "f32"})
    records = parse_f32(again.content)
    assert records[0]["cache"] == "hit" and again.headers["x-shapespace-cache"] == "hit"
    glb = client.post("/v1/meshes/morph", json={**body, "format": "glb"})
    assert glb.status_code == 200 and glb.headers["x-shapespace-cache"] == "hit"
    metrics = client.get("/metrics").text
    hits = [line for line in metrics.splitlines() if line.startswith('shapespace_topology_cache_total{result="hit"}')]
    misses = [line for line in metrics.splitlines()
              if line.startswith('shapespace_topology_cache_total{result="miss"}')]
    assert float(hits[0].split()[-1]) == 2.0 and float(misses[0].split()[-1]) == 1.0
    cold = make_client(topology_cache_bytes=0)
    off = cold.post("/v1/meshes/morph", json={**body, "pose0": q0.tolist(), "pose1": q1.tolist(), "format": "f32"})
    assert off.headers["x-shapespace-cache"] == "off" and parse_f32(off.content)[0]["cache"] == "off"
    np.testing.assert_array_equal(np.stack([r["positions"] for r in parse_f32(off.content)[1:-1]]),
                                  np.stack([r["positions"] for r in records[1:-1]]))
    process_cache(256 * 1024 * 1024)
