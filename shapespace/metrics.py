"""Quality measures of a decoded frame against its shape-space targets.

`energy` is the paper's figure of merit Q = sum over edges (|v_a - v_b| - l(e))^2, with l(e)
the interpolated target length. The others make Q readable across meshes: relative edge
error (RMS and max) and the angle between each output face normal and its target normal; and
the two that Eisenberger and Cremers (2020) report for shape interpolation, the volume change
V/V0 + V0/V - 2 of the enclosed volume (holes capped) and the conformal distortion of each face's map from pose0,
tr(A^T A) / det A - 2 (0 for a similarity; a triangle's map A is 2 x 2, whose minimum is 2).
"""

from __future__ import annotations

import numpy as np

from . import topology
from .contact import new_pairs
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


def _boundary_loops(faces: np.ndarray) -> list[np.ndarray] | None:
    """The boundary of faces (m, 3) as loops of directed edges (k, 2), each in its faces' sense
    (edges held by one face); None when an edge has more than two faces or two loops meet at a
    vertex (no one way to close it)."""
    directed = faces[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2)
    _, inverse, held = np.unique(np.sort(directed, axis=1), axis=0, return_inverse=True, return_counts=True)
    if (held > 2).any():
        return None
    boundary = directed[held[inverse.ravel()] == 1]
    following = dict(zip(boundary[:, 0].tolist(), boundary[:, 1].tolist()))
    if len(following) != len(boundary):
        return None
    loops, seen = [], set()
    for start in following:
        if start in seen:
            continue
        loop, vertex = [], start
        while vertex not in seen:
            seen.add(vertex)
            loop.append((vertex, following[vertex]))
            vertex = following[vertex]
            if vertex not in following:
                return None
        loops.append(np.array(loop))
    return loops


def enclosed_volume(vertices: np.ndarray, faces: np.ndarray) -> float | None:
    """The signed volume (divergence theorem) that faces (m, 3) at vertices (n, 3) enclose, each
    hole closed by a fan from the mean of its boundary loop's vertices (scanned meshes have a few);
    None when there is no one way to close it (`_boundary_loops`) or no face."""
    loops = _boundary_loops(faces) if len(faces) else None
    if loops is None:
        return None
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    total = float(np.einsum("ij,ij->", a, np.cross(b, c)))
    for loop in loops:
        centre = vertices[loop[:, 0]].mean(axis=0)
        # each cap triangle (b, a, centre) runs the boundary edge a -> b the other way round
        total += float(np.einsum("ij,ij->", vertices[loop[:, 1]], np.cross(vertices[loop[:, 0]], centre)))
    return total / 6.0


def volume_change(volume: float, reference: float) -> float:
    """V/V0 + V0/V - 2: 0 when the volumes agree, symmetric in growth and shrinkage (inf when
    one is zero or they differ in sign, the surface turned inside out)."""
    if volume * reference <= 0:
        return float("inf")
    return volume / reference + reference / volume - 2.0


def _plane_coordinates(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(m, 2, 2): the columns are each face's edges b - a and c - a in an orthonormal frame of
    its own plane (first axis along b - a); zero for a face with no plane."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    e1, e2 = b - a, c - a
    u, lu = normalize(e1)
    w, lw = normalize(np.cross(np.cross(e1, e2), e1))
    out = np.zeros((len(faces), 2, 2))
    out[:, 0, 0] = np.einsum("ij,ij->i", e1, u)
    out[:, 0, 1] = np.einsum("ij,ij->i", e2, u)
    out[:, 1, 1] = np.einsum("ij,ij->i", e2, w)
    out[(lu == 0) | (lw == 0)] = 0.0
    return out


def conformal_distortion(rest: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """tr(A^T A) / det A - 2 (m,) of each face's linear map A from its shape at `rest` (n, 3) to
    its shape at `vertices` (n, 3), each in its own plane: 0 for a rotation and uniform scale,
    sigma1/sigma2 + sigma2/sigma1 - 2 in general; NaN for a face with no area in either."""
    before, after = _plane_coordinates(rest, faces), _plane_coordinates(vertices, faces)
    det_before = before[:, 0, 0] * before[:, 1, 1]
    det_after = after[:, 0, 0] * after[:, 1, 1]
    out = np.full(len(faces), np.nan)
    ok = (det_before > 0) & (det_after > 0)
    inverse = np.zeros_like(before)
    inverse[ok, 0, 0] = 1.0 / before[ok, 0, 0]
    inverse[ok, 1, 1] = 1.0 / before[ok, 1, 1]
    inverse[ok, 0, 1] = -before[ok, 0, 1] / (before[ok, 0, 0] * before[ok, 1, 1])
    maps = np.einsum("fij,fjk->fik", after, inverse)
    out[ok] = np.einsum("fij,fij->f", maps[ok], maps[ok]) / (det_after[ok] / det_before[ok]) - 2.0
    return out


def frame_report(morph, t: float, frame: np.ndarray, contacts=None) -> dict:
    """Q, RMS/max relative edge error and RMS/max normal angle error (degrees) of one frame
    of a `MeshMorph`, measured in the caller's vertex order against the targets at t; the volume
    change against the poses' volumes interpolated at t (None when the surface cannot be closed); the
    conformal distortion from pose0 (mean and max over faces with area); and with `contacts`
    (the morph's `shapespace.contact.ContactReport`) the face pairs through each other that
    neither pose has."""
    space = morph.space
    welded = frame[morph.keep]
    rotation = morph.alignment.rotations(np.array([t]))[0]
    target_normals = rotation.apply(morph.target_normals(t))
    target_normals[~space.valid] = 0.0
    lengths = morph.target_lengths(t)
    rms, worst = relative_edge_error(welded, space.edges, lengths)
    angles = np.degrees(normal_angle_error(welded, space.faces, target_normals))[space.valid]
    volumes = [enclosed_volume(pose[morph.keep], space.faces) for pose in (morph.pose0, morph.pose1, frame)]
    distortion = conformal_distortion(morph.pose0[morph.keep], welded, space.faces)
    distortion = distortion[np.isfinite(distortion)]
    report = {
        "Q": energy(welded, space.edges, lengths),
        "edge_rms": rms,
        "edge_max": worst,
        "normal_rms_deg": float(np.sqrt(np.mean(angles**2))) if angles.size else 0.0,
        "normal_max_deg": float(angles.max()) if angles.size else 0.0,
        "volume_change": None if volumes[0] is None else volume_change(volumes[2], (1 - t) * volumes[0] + t * volumes[1]),
        "conformal_mean": float(distortion.mean()) if distortion.size else 0.0,
        "conformal_max": float(distortion.max()) if distortion.size else 0.0,
    }
    if contacts is not None:
        report["new_intersections"] = len(new_pairs(contacts.check(frame), *contacts.ends))
    return report
