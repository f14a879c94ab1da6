"""Generators of test shapes: random trees, triangulated polygons (strips, fans, glued ears),
folded sheets, closed meshes, and readers of the real meshes in ../shared/data."""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


@functools.lru_cache(maxsize=None)
def load(path: Path) -> bytes:
    """A data file's bytes, read once per test session."""
    return path.read_bytes()


def random_tree(n: int, rng: np.random.Generator) -> np.ndarray:
    """Parent array of a random tree on n joints, root at a random index."""
    perm = rng.permutation(n)
    parents = np.full(n, -1, dtype=np.int64)
    for i in range(1, n):
        parents[perm[i]] = perm[rng.integers(0, i)]
    return parents


def strip(n: int) -> np.ndarray:
    """Faces of a triangle strip on n >= 3 vertices."""
    return np.array([[i, i + 1, i + 2] if i % 2 == 0 else [i + 1, i, i + 2] for i in range(n - 2)])


def fan(n: int) -> np.ndarray:
    """Faces of a triangle fan around vertex 0 on n >= 3 vertices."""
    return np.array([[0, i, i + 1] for i in range(1, n - 1)])


def glued_polygon(n: int, rng: np.random.Generator) -> np.ndarray:
    """Faces of a random triangulated polygon: glue each new vertex's triangle onto a random
    boundary edge, which keeps every vertex on the one boundary."""
    faces = [[0, 1, 2]]
    boundary = [(0, 1), (1, 2), (2, 0)]
    for v in range(3, n):
        a, b = boundary.pop(int(rng.integers(len(boundary))))
        faces.append([b, a, v])
        boundary += [(a, v), (v, b)]
    perm = rng.permutation(n)
    return perm[np.array(faces)]


def well_shaped(faces: np.ndarray, pose: np.ndarray, min_quality: float = 0.05) -> bool:
    """True when every triangle's 2*area / (longest edge)^2 is at least min_quality."""
    a, b, c = (pose[faces[:, k]] for k in range(3))
    area2 = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    longest = np.max(np.stack([np.linalg.norm(b - a, axis=1), np.linalg.norm(c - b, axis=1),
                               np.linalg.norm(a - c, axis=1)]), axis=0)
    return bool((area2 / longest**2 >= min_quality).all())


def grid_sheet(nx: int, ny: int) -> tuple[np.ndarray, np.ndarray]:
    """A flat (nx+1) x (ny+1) grid in the xy-plane over [0, 1] x [0, 1] and its faces."""
    xs, ys = np.meshgrid(np.linspace(0, 1, nx + 1), np.linspace(0, 1, ny + 1), indexing="ij")
    verts = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)
    idx = np.arange(verts.shape[0]).reshape(nx + 1, ny + 1)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return verts, faces


def fold(verts: np.ndarray, hinge_x: float, angle: float) -> np.ndarray:
    """Rotate the part of a flat sheet with x > hinge_x by `angle` about the line x = hinge_x, z = 0."""
    out = verts.copy()
    right = verts[:, 0] > hinge_x + 1e-12
    dx = verts[right, 0] - hinge_x
    out[right, 0] = hinge_x + dx * np.cos(angle)
    out[right, 2] = dx * np.sin(angle)
    return out


def icosphere(subdivisions: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """A closed unit icosphere (vertices, faces)."""
    import trimesh

    m = trimesh.creation.icosphere(subdivisions=subdivisions)
    return np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64)


def load_mesh(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(vertices, faces) of a mesh file in its own vertex order."""
    import trimesh

    m = trimesh.load(path, process=False, maintain_order=True, force="mesh")
    return np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64)
