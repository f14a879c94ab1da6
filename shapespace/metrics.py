"""Quality measures of a decoded frame against its shape-space targets.

`energy` is the paper's figure of merit Q = sum over edges (|v_a - v_b| - l(e))^2, with l(e)
the interpolated target length. The others make Q readable across meshes: relative edge
error (RMS and max) and the angle between each output face normal and its target normal.
"""

from __future__ import annotations

import numpy as np

from . import topology
from .sphere import normalize


def edge_lengths(vertices: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Lengths (E,) of (E, 2) edges in an (n, 3) vertex array."""
    return topology.edge_lengths(edges, vertices)


def energy(vertices: np.ndarray, edges: np.ndarray, target: np.ndarray) -> float:
    """The paper's Q: sum of squared differences between edge lengths and targets (E,)."""
    return float(np.sum((edge_lengths(vertices, edges) - target) ** 2))


def relative_edge_error(vertices: np.ndarray, edges: np.ndarray, target: np.ndarray) -> tuple[float, float]:
    """(RMS, max) of |length - target| / target over edges with a positive target."""
    pos = target > 0
    rel = np.abs(edge_lengths(vertices, edges)[pos] - target[pos]) / target[pos]
    if rel.size == 0:
        return 0.0, 0.0
    return float(np.sqrt(np.mean(rel**2))), float(rel.max())


def normal_angle_error(vertices: np.ndarray, faces: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Angle (radians, (m,)) between each face's normal and its unit target (m, 3); NaN-free:
    faces with a zero target (outside the dual graph) or zero area get 0."""
    normals, area = topology.face_normals(faces, vertices)
    target, tnorm = normalize(target)
    cross = np.linalg.norm(np.cross(normals, target), axis=1)
    angle = np.arctan2(cross, np.einsum("ij,ij->i", normals, target))
    angle[(tnorm == 0) | (area == 0)] = 0.0
    return angle


def frame_report(morph, t: float, frame: np.ndarray) -> dict:
    """Q, RMS/max relative edge error and RMS/max normal angle error (degrees) of one frame
    of a `MeshMorph`, measured in the caller's vertex order against the targets at t."""
    space = morph.space
    welded = frame[morph.keep]
    rotation = morph.alignment.rotations(np.array([t]))[0]
    target_normals = rotation.apply(morph.target_normals(t))
    target_normals[~space.valid] = 0.0
    lengths = morph.target_lengths(t)
    rms, worst = relative_edge_error(welded, space.edges, lengths)
    angles = np.degrees(normal_angle_error(welded, space.faces, target_normals))[space.valid]
    return {
        "Q": energy(welded, space.edges, lengths),
        "edge_rms": rms,
        "edge_max": worst,
        "normal_rms_deg": float(np.sqrt(np.mean(angles**2))) if angles.size else 0.0,
        "normal_max_deg": float(angles.max()) if angles.size else 0.0,
    }
