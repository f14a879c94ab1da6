"""Benchmark inputs: synthetic pose pairs at the paper's sizes and the real pairs in ../shared/data."""

from __future__ import annotations

from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


def tube(n_around: int, n_along: int, bend: float = 2.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed-around open-ended tube of radius 0.1 and length 1, straight and bent by `bend`
    radians about its middle: (faces, pose0, pose1), n_around * n_along vertices."""
    theta = np.linspace(0, 2 * np.pi, n_around, endpoint=False)
    z = np.linspace(0, 1, n_along)
    th, zz = np.meshgrid(theta, z, indexing="ij")
    x, y = 0.1 * np.cos(th), 0.1 * np.sin(th)
    pose0 = np.stack([x.ravel(), y.ravel(), zz.ravel()], axis=1)
    radius = 1.0 / bend
    phi = (zz - 0.5) * bend
    bx = (radius - x) * np.cos(phi) - radius
    bz = (radius - x) * np.sin(phi) + 0.5
    pose1 = np.stack([-bx.ravel(), y.ravel(), bz.ravel()], axis=1)
    idx = np.arange(n_around * n_along).reshape(n_around, n_along)
    nxt = np.roll(idx, -1, axis=0)
    a, b, c, d = idx[:, :-1].ravel(), nxt[:, :-1].ravel(), nxt[:, 1:].ravel(), idx[:, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return faces, pose0, pose1


def polygon_strip(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A triangle strip of n vertices (a triangulated polygon), flat and rolled into a spiral."""
    half = n // 2
    s = np.linspace(0, 4, half)
    flat = np.stack([np.repeat(s, 2), np.tile([0.0, 0.05], half), np.zeros(2 * half)], axis=1)
    angle = s * 2.0
    rolled = np.stack([np.repeat(np.sin(angle) / 2.0, 2), np.tile([0.0, 0.05], half),
                       np.repeat((1 - np.cos(angle)) / 2.0, 2)], axis=1)
    faces = np.array([[i, i + 1, i + 2] if i % 2 == 0 else [i + 1, i, i + 2] for i in range(2 * half - 2)])
    return faces, flat, rolled


def load(path: Path) -> tuple[np.ndarray, np.ndarray]:
    import trimesh

    m = trimesh.load(path, process=False, maintain_order=True, force="mesh")
    return np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64)


def real_pair(a: str, b: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    v0, f = load(DATA / a)
    v1, _ = load(DATA / b)
    return f, v0, v1


def subdivided(faces, pose0, pose1, times: int = 2):
    """Midpoint subdivision of both poses with one connectivity (linear, so the
    correspondence survives): about 4**times as many faces."""
    import trimesh.remesh

    for _ in range(times):
        p0, f0 = trimesh.remesh.subdivide(pose0, faces)
        p1, _ = trimesh.remesh.subdivide(pose1, faces)
        pose0, pose1, faces = p0, p1, f0
    return np.asarray(faces), np.asarray(pose0, float), np.asarray(pose1, float)


def mesh_cases(large: bool = True) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Name -> (faces, pose0, pose1); the paper's Table 1 sizes (~500, 10k, 166k), real pairs,
    and (large) real pairs midpoint-subdivided past 130k vertices."""
    cases = {
        "tube-500": tube(25, 20),
        "tube-10k": tube(100, 100),
        "horse-gallop 1->6": real_pair("meshes/horse-gallop/0001.obj", "meshes/horse-gallop/0006.obj"),
        "cactus 0->10": real_pair("meshes/cactus/cactus0.ply", "meshes/cactus/cactus10.ply"),
        "hand 0->20": real_pair("meshes/hand/0.off", "meshes/hand/20.off"),
    }
    if large:
        cases["tube-166k"] = tube(400, 415)
        cases["horse x16 (135k)"] = subdivided(*cases["horse-gallop 1->6"])
        cases["cactus x64 (337k)"] = subdivided(*cases["cactus 0->10"], times=3)
    return cases
