"""Document outputs: the whole morph as one glTF 2.0 animation (GLB, or .gltf with the buffer
embedded), written by `shapespace.io.gltf_writer` after the last frame is decoded; when the job's
input was a glTF (`job.source_document`), by `shapespace.io.gltf_roundtrip` into that document."""

from __future__ import annotations

import numpy as np

from .entries import Output
from .gltf_roundtrip import write_roundtrip
from .gltf_writer import mesh_animation, skeleton_animation
from .streams import HEADER_OVERHEAD, TEXT_COORDINATE

GLTF_SKELETON_JOINT = 1200 + 64 + 320  # node, accessors, channels as JSON; bind matrix; bone mesh
GLTF_MESH_FRAME = 224  # a target accessor, view and weight as JSON (with min and max)
GLTF_CLIP = 512


def glb_bytes(kind: str, n: int, k: int, faces: int, orientations: bool) -> int:
    """Upper estimate of a GLB morph: meshes as a morph target per frame, skeletons as joint
    channels (rotation channels always, so `orientations` does not change it)."""
    clip = GLTF_CLIP + k * TEXT_COORDINATE  # the closing key and the extras (fps, timeline, the times)
    if kind == "mesh":
        normals_uvs = 12 * n + 8 * n + k * (12 * n + GLTF_MESH_FRAME)  # NORMAL, TEXCOORD_0, NORMAL deltas
        return (HEADER_OVERHEAD + clip + 12 * n + 12 * faces + k * (12 * n + 8 + GLTF_MESH_FRAME) + 4 * k * (k + 1)
                + normals_uvs)
    return HEADER_OVERHEAD + clip + n * GLTF_SKELETON_JOINT + (k + 1) * (4 + 28 * n)


def gltf_bytes(kind: str, n: int, k: int, faces: int, orientations: bool) -> int:
    """Upper estimate of an embedded .gltf: the GLB's buffer in base64, plus the JSON."""
    return glb_bytes(kind, n, k, faces, orientations) * 4 // 3 + HEADER_OVERHEAD


def clip(job) -> dict:
    """The job's clip as writer keywords: key times on the timeline, the closing key at
    frames / fps, the interpolation, the animation's name and its extras (fps, timeline, frames, and
    the intersections report when the job made one: `ContactReport.per_frame`)."""
    seconds, duration = job.key_times()
    extras = {"shapespace": {"fps": float(job.fps), "timeline": job.timing.timeline, "frames": int(job.times.size),
                             "times": [float(t) for t in job.times], "interpolation": job.interpolation}}
    if job.contacts is not None:
        extras["shapespace"]["intersections"] = job.contacts.per_frame()
    return {"times": seconds, "duration": duration, "interpolation": job.interpolation,
            "animation_name": job.animation, "extras": extras}


def _writer(binary: bool):
    def write(job, frames: np.ndarray, rotations: np.ndarray | None = None) -> bytes:
        """The job's animation from its (k, n, 3) frames and, for a skeleton, (k, n, 4) world
        joint orientations (None: identity joints); into the input document when the job has one."""
        if job.source_document is not None:
            return write_roundtrip(job, frames, rotations, binary=binary, **clip(job))
        if job.kind == "mesh":
            return mesh_animation(job.morph.faces, job.morph.pose0, frames, fps=job.fps, binary=binary,
                                  name=job.name, normals=True, corner_uvs=job.corner_uvs, **clip(job))
        return skeleton_animation(job.morph.topology.parents, job.names, frames, frames_rotations=rotations,
                                  fps=job.fps, binary=binary, name=job.name, **clip(job))
    return write


_ANIMATION = ("an animation at fps: meshes as one morph target per frame stepped by a weights channel; "
              "skeletons as a joint hierarchy with a skin, translation and rotation channels and a bone mesh; "
              "a glTF/GLB input (model) comes back as itself with the morph added as one animation")

DOCUMENT_OUTPUTS: dict[str, Output] = {o.name: o for o in (
    Output("glb", "model/gltf-binary", f"binary glTF 2.0: {_ANIMATION}", glb_bytes,
           {"type": "string", "format": "binary"}, write=_writer(True), suffixes=(".glb",), reports=True),
    Output("gltf", "model/gltf+json", f"glTF 2.0 JSON with the buffer embedded: {_ANIMATION}", gltf_bytes,
           {"type": "object"}, write=_writer(False), suffixes=(".gltf",), carries=lambda size: size * 4 // 3 + 4,
           reports=True),
)}
