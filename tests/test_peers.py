"""bench.peers: morphomatics' FundamentalCoords / DifferentialCoords as peer methods.

morphomatics is an optional benchmark dependency, the `bench` extra, which .ci/run installs:
under CI (CI set) its absence is an error; elsewhere the module is skipped without it.
"""

import os

import numpy as np
import pytest

if os.environ.get("CI"):
    import morphomatics  # noqa: F401  (.ci/run installs the bench extra: a missing peer fails CI)
else:
    pytest.importorskip("morphomatics")

from scipy.spatial.transform import Rotation  # noqa: E402

from bench.peers import MorphomaticsMorph, available, kabsch  # noqa: E402
from shapespace.metrics import energy  # noqa: E402
from shapespace.topology import unique_edges  # noqa: E402

from .shapes import DATA, icosphere, load_mesh  # noqa: E402

SPACES = ("fundamental", "differential")


def deformed_sphere():
    """Icosphere (162 vertices) and a stretched, twisted, rigidly moved copy."""
    verts, faces = icosphere(2)
    v = verts * np.array([1.3, 1.0, 0.8])
    angle = 0.6 * v[:, 2]
    c, s = np.cos(angle), np.sin(angle)
    v = np.stack([c * v[:, 0] - s * v[:, 1], s * v[:, 0] + c * v[:, 1], v[:, 2]], axis=1)
    v = Rotation.from_rotvec([0.3, -0.5, 0.9]).apply(v) + np.array([0.4, -1.0, 2.0])
    return faces, verts, v


@pytest.fixture(scope="module")
def sphere_morphs():
    faces, p0, p1 = deformed_sphere()
    return faces, p0, p1, {s: MorphomaticsMorph(faces, p0, p1, s) for s in SPACES}


def test_available():
    assert available()


def test_bad_space():
    faces, p0, p1 = deformed_sphere()
    with pytest.raises(ValueError):
        MorphomaticsMorph(faces, p0, p1, "kendall")


@pytest.mark.parametrize("space", SPACES)
def test_endpoints_reproduced(sphere_morphs, space):
    faces, p0, p1, morphs = sphere_morphs
    m = morphs[space]
    f0, f1 = m(0.0), m(1.0)
    assert f0.shape == p0.shape and f0.dtype == np.float64
    assert np.abs(f0 - p0).max() < 1e-9
    assert np.abs(f1 - p1).max() < 1e-6


@pytest.mark.parametrize("space", SPACES)
def test_frames_finite_and_between(sphere_morphs, space):
    faces, p0, p1, morphs = sphere_morphs
    m = morphs[space]
    edges = unique_edges(faces)[0]
    l0 = np.linalg.norm(p0[edges[:, 1]] - p0[edges[:, 0]], axis=1)
    l1 = np.linalg.norm(p1[edges[:, 1]] - p1[edges[:, 0]], axis=1)
    for t in (0.25, 0.5, 0.75):
        frame = m(t)
        assert frame.shape == p0.shape and np.isfinite(frame).all()
        # a sane intermediate shape: Q well below that of either endpoint against l(e) at t
        target = (1 - t) * l0 + t * l1
        assert energy(frame, edges, target) < 0.5 * min(energy(p0, edges, target), energy(p1, edges, target))
    # the jitted exponential equals morphomatics' own geodesic map
    ref = np.asarray(m.space.connec.geopoint(m._c0, m._c1, 0.3))
    assert np.allclose(np.asarray(m.coords(0.3)), ref, atol=1e-12)


def numpy_geodesic(m, t):
    """The geodesic of m's shape space at t evaluated without jax (scipy): per element,
    R_t = exp(t log(R1 R0^T)) R0 on SO(3) and S_t = exp((1 - t) log S0 + t log S1) on SPD
    (morphomatics' log-Euclidean structure)."""

    def sym_fn(fn, s):  # fn applied to the eigenvalues of symmetric matrices (k, d, d)
        w, v = np.linalg.eigh(s)
        return np.einsum("kij,kj,klj->kil", v, fn(w), v)

    (r0, s0), (r1, s1) = (m.space.M.disentangle(np.asarray(c)) for c in (m._c0, m._c1))
    rel = Rotation.from_matrix(np.einsum("kij,klj->kil", r1, r0))
    rot = np.einsum("kij,kjl->kil", Rotation.from_rotvec(t * rel.as_rotvec()).as_matrix(), r0)
    sym = sym_fn(np.exp, (1 - t) * sym_fn(np.log, s0) + t * sym_fn(np.log, s1))
    return np.concatenate([rot.ravel(), sym.ravel()])


@pytest.mark.parametrize("space", SPACES)
def test_geodesic_matches_numpy(sphere_morphs, space):
    """Guards against jax/XLA numerics (jit, float64) silently changing the geodesic."""
    m = sphere_morphs[3][space]
    for t in (0.3, 0.5):
        assert np.abs(np.asarray(m.coords(t)) - numpy_geodesic(m, t)).max() < 1e-9


@pytest.mark.parametrize("space", SPACES)
def test_alignment_is_rigid_only(sphere_morphs, space):
    faces, p0, p1, morphs = sphere_morphs
    raw = MorphomaticsMorph(faces, p0, p1, space, align=False)
    edges = unique_edges(faces)[0]
    target = np.ones(len(edges))
    a, b = morphs[space](0.5), raw(0.5)
    assert np.isclose(energy(a, edges, target), energy(b, edges, target), rtol=1e-10)
    # morphomatics' own normalisation: pose0's frame, not pose1's
    r1 = raw(1.0)
    assert np.abs(r1 - p1).max() > 0.1
    assert np.abs(kabsch(r1, p1) - p1).max() < 1e-6
    if space == "differential":  # centred on the reference's centroid
        assert np.allclose(r1.mean(axis=0), p0.mean(axis=0), atol=1e-12)
    else:  # vertex FCM_INIT_VERT = 0 pinned where it is in the reference
        assert np.allclose(r1[0], p0[0], atol=1e-12)


@pytest.mark.parametrize("space", SPACES)
def test_hand_endpoints(space):
    a, b = DATA / "meshes/hand/0.off", DATA / "meshes/hand/10.off"
    if not (a.exists() and b.exists()):
        pytest.skip("hand meshes not available")
    p0, faces = load_mesh(a)
    p1, _ = load_mesh(b)
    m = MorphomaticsMorph(faces, p0, p1, space)
    assert np.abs(m(0.0) - p0).max() < 1e-9
    assert np.abs(m(1.0) - p1).max() < 1e-6
    assert np.isfinite(m(0.5)).all()
