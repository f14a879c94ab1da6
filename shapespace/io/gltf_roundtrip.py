"""Write a morph into the glTF it came from: the input document, everything in it kept, with the
morph added as one new animation.

The input's JSON is copied as it is (meshes, skins, materials, textures, samplers, UVs, other
animations, extensions, extras, names); every object keeps its index. Its buffers become the one
buffer of the output (the GLB binary chunk, or one data: URI for .gltf): each distinct buffer
content is copied once, 4-byte aligned, and the bufferViews point into it (views that share bytes
still share them; buffers that name one resource share one copy), and external images read beside
a .gltf are embedded as bufferViews, each distinct image once.
Then:

* a skeleton morph (from a skin) animates the skin's joint nodes: per frame, each joint's local
  translation and rotation are found from the morph's world pose and its parent node's world
  matrix in that frame (non-joint ancestors with their own static transforms, joint ancestors as
  animated), so the joints' world positions are the morph's exactly; each joint keeps its own
  scale. A joint node written as a `matrix` is rewritten as the same TRS (glTF animates TRS only).
* a mesh morph (from morph targets) adds one morph target per frame to every primitive of the
  mesh: POSITION deltas, NORMAL deltas where the primitive has normals (each authored normal turned
  by the rotation that takes the smooth vertex normal of pose 0 to that of the frame, so hard edges
  stay hard) and TANGENT deltas likewise; mesh and node weights and the outputs of the input's own
  weights animations are padded with zeros for the new targets, and one weights channel per node
  drawing the mesh plays them.

The clip is the job's, given as the other glTF writers take it (`shapespace.io.documents.clip`, which
calls this writer): keys at the timeline's times, a closing key at frames / fps, STEP or LINEAR, named
by the job's animation name. The geometry is the core's: node
transforms and the joints' locals from `shapespace.kinematics`, vertex normals from
`shapespace.normals`, the turn of a normal from `shapespace.sphere.turn`.
"""

from __future__ import annotations

import base64
import json
import secrets
import struct

import numpy as np

from ..kinematics import (continuous_quaternions, joint_locals, node_transform, polar_rotations, tree_order,
                          world_matrices)
from ..normals import vertex_normals
from ..sphere import turn
from .gltf_writer import clip_keys

__all__ = ["write_roundtrip"]

ARRAY_BUFFER = 34962
FLOAT = 5126


class _Blob:
    """The output's one buffer, being filled with bufferViews (appended to the document's)."""

    def __init__(self, doc: dict) -> None:
        self.doc = doc
        self.data = bytearray()

    def view(self, data: bytes, target: int | None = None, stride: int | None = None) -> int:
        self.data.extend(b"\x00" * (-len(self.data) % 4))
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        if stride is not None:
            view["byteStride"] = stride
        self.data.extend(data)
        self.doc.setdefault("bufferViews", []).append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values: np.ndarray, type_: str, target: int | None = None) -> int:
        """A float32 accessor of `values` (rows, width) with min and max from the stored values."""
        values = np.ascontiguousarray(values, dtype="<f4")
        if not np.isfinite(values).all():
            raise ValueError("the morph data exceeds the float32 range")
        rows = values.reshape(values.shape[0], -1)
        accessors = self.doc.setdefault("accessors", [])
        accessors.append({"bufferView": self.view(values.tobytes(), target), "componentType": FLOAT,
                          "count": int(rows.shape[0]), "type": type_,
                          "min": [float(v) for v in rows.min(axis=0)], "max": [float(v) for v in rows.max(axis=0)]})
        return len(accessors) - 1


def write_roundtrip(job, frames: np.ndarray, rotations: np.ndarray | None = None, *, binary: bool = True,
                    times: np.ndarray, duration: float | None, interpolation: str, animation_name: str,
                    extras: dict) -> bytes:
    """The job's input document (`job.source_document`) with the morph of `frames` (k, n, 3) and,
    for a skeleton, world joint orientations `rotations` (k, n, 4), as GLB or embedded .gltf bytes;
    the clip's key `times` (seconds), closing key at `duration`, `interpolation`, `animation_name`
    and `extras` as `shapespace.io.documents.clip` gives them."""
    source = job.source_document
    doc = json.loads(json.dumps(source.raw))
    blob = _Blob(doc)
    _copy_buffers(doc, blob, source)
    frames = np.asarray(frames, dtype=np.float64)
    k = frames.shape[0]
    keys = clip_keys(k, job.fps, times, duration)
    rows = np.minimum(np.arange(keys.shape[0]), k - 1)
    animation = {"name": animation_name, "samplers": [], "channels": [], "extras": extras}
    time_accessor = blob.accessor(keys[:, None], "SCALAR")
    if source.kind == "skin":
        _add_skeleton(doc, blob, source, frames, rotations, rows, time_accessor, animation, interpolation)
    else:
        _add_mesh(doc, blob, source, job, frames, rows, time_accessor, animation, interpolation)
    doc.setdefault("animations", []).append(animation)
    blob.data.extend(b"\x00" * (-len(blob.data) % 4))
    data = blob.data  # copied once, into the output
    doc["buffers"] = [{"byteLength": len(data)}]
    if not binary:  # the buffer's base64 spliced in where a mark no input can know stands for its uri
        mark = f"shapespace-buffer-{secrets.token_hex(16)}"
        doc["buffers"][0]["uri"] = mark
        head, _, tail = json.dumps(doc, allow_nan=False, separators=(",", ":")).encode().partition(mark.encode())
        return b"".join([head, b"data:application/octet-stream;base64,", base64.b64encode(data), tail])
    text = json.dumps(doc, allow_nan=False, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    total = 12 + 8 + len(text) + 8 + len(data)
    return b"".join([b"glTF", struct.pack("<II", 2, total), struct.pack("<I", len(text)), b"JSON", text,
                     struct.pack("<I", len(data)), b"BIN\x00", data])


def _copy_buffers(doc: dict, blob: _Blob, source) -> None:
    """Every distinct buffer content into the one output buffer, once, and each bufferView moved onto
    its copy (indices kept); external images embedded, each distinct one once."""
    longest: dict[int, memoryview] = {}  # id of a content -> the longest prefix of it a buffer uses
    for data in source.buffers.values():
        if id(data.obj) not in longest or data.nbytes > longest[id(data.obj)].nbytes:
            longest[id(data.obj)] = data
    starts: dict[int, int] = {}
    for key, data in longest.items():
        blob.data.extend(b"\x00" * (-len(blob.data) % 4))
        starts[key] = len(blob.data)
        blob.data.extend(data)
    for view in doc.get("bufferViews") or []:
        start = starts[id(source.buffers[int(view["buffer"])].obj)]
        view["buffer"], view["byteOffset"] = 0, start + int(view.get("byteOffset", 0))
    embedded: dict[int, int] = {}
    for i, (content, mime) in sorted(source.images.items()):
        if id(content) not in embedded:
            embedded[id(content)] = blob.view(content)
        image = doc["images"][i]
        image.pop("uri", None)
        image["bufferView"], image["mimeType"] = embedded[id(content)], mime


# -- skeletons ------------------------------------------------------------------------------


def _node_transform(node: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A node's rest transform: its 4x4 matrix and its translation, rotation (unit xyzw), scale
    (`shapespace.kinematics.node_transform` of its `matrix`, column-major in glTF, or its TRS)."""
    if "matrix" in node:
        return node_transform(np.asarray(node["matrix"], dtype=np.float64).reshape(4, 4).T)
    return node_transform(translation=node.get("translation"), rotation=node.get("rotation"), scale=node.get("scale"))


def _node_parents(nodes: list[dict]) -> np.ndarray:
    """(nodes,) the parent of each node from the nodes' `children`, -1 for a root."""
    parents = np.full(len(nodes), -1, dtype=np.int64)
    for n, node in enumerate(nodes):
        for c in node.get("children") or []:
            parents[c] = n
    return parents


def _add_skeleton(doc, blob, source, frames, rotations, rows, time_accessor, animation, interpolation) -> None:
    nodes = doc["nodes"]
    parents = _node_parents(nodes)
    joints = list(source.joints)
    k = frames.shape[0]
    # the rest transforms of the joints and their ancestors (of every node when the world rest is needed)
    walked = tree_order(parents, None if rotations is None else joints)
    transforms = {node: _node_transform(nodes[node]) for node in walked}
    rest = np.zeros((len(nodes), 4, 4))
    for node in walked:
        rest[node] = transforms[node][0]
    if rotations is None:  # no orientations: the joints keep their rest world rotations
        world = world_matrices(parents, rest, walked)
        rotations = np.broadcast_to(polar_rotations(world[joints][:, :3, :3]), (k, len(joints), 4))
    scales = np.stack([transforms[node][3] for node in joints])
    local_t, local_q = joint_locals(parents, rest, joints, frames, rotations, scales)
    for node in joints:
        if "matrix" in nodes[node]:  # glTF animates TRS nodes only: the same rest transform as TRS
            _, t, r, s = transforms[node]
            del nodes[node]["matrix"]
            nodes[node].update(translation=[float(v) for v in t], rotation=[float(v) for v in r],
                               scale=[float(v) for v in s])
    local_q = continuous_quaternions(local_q)
    for j, node in enumerate(joints):
        for path, values, type_ in (("translation", local_t[rows, j], "VEC3"), ("rotation", local_q[rows, j], "VEC4")):
            output = blob.accessor(values, type_)
            animation["channels"].append({"sampler": len(animation["samplers"]),
                                          "target": {"node": node, "path": path}})
            animation["samplers"].append({"input": time_accessor, "output": output, "interpolation": interpolation})


# -- meshes ---------------------------------------------------------------------------------


def _add_mesh(doc, blob, source, job, frames, rows, time_accessor, animation, interpolation) -> None:
    mesh = doc["meshes"][source.mesh]
    primitives = mesh["primitives"]
    k = frames.shape[0]
    base = np.asarray(job.morph.pose0, dtype=np.float64)
    faces = np.asarray(job.morph.faces, dtype=np.int64)
    old = len(primitives[0].get("targets") or [])
    need_normals = any(n is not None for n in source.normals)
    no_normal = np.zeros(3)  # a vertex without faces of area: no normal, so its authored one is kept
    base_normals = vertex_normals(faces, base, no_normal, face_order=True) if need_normals else None
    offset = 0
    for p, primitive in enumerate(primitives):
        count = source.vertex_counts[p]
        part = slice(offset, offset + count)
        offset += count
        normals, tangents = source.normals[p], source.tangents[p]
        targets = primitive.setdefault("targets", [])
        for f in range(k):
            target = {"POSITION": blob.accessor(frames[f, part] - base[part], "VEC3", ARRAY_BUFFER)}
            if normals is not None or tangents is not None:
                frame_normals = vertex_normals(faces, frames[f], no_normal, face_order=True)[part]
                start = base_normals[part]
                if normals is not None:
                    target["NORMAL"] = blob.accessor(turn(normals, start, frame_normals) - normals, "VEC3",
                                                     ARRAY_BUFFER)
                if tangents is not None:
                    xyz = tangents[:, :3]
                    target["TANGENT"] = blob.accessor(turn(xyz, start, frame_normals) - xyz, "VEC3", ARRAY_BUFFER)
            targets.append(target)
    total = old + k
    if "weights" in mesh:
        mesh["weights"] = list(mesh["weights"]) + [0.0] * k
    extras = mesh.get("extras")
    if isinstance(extras, dict) and isinstance(extras.get("targetNames"), list):
        extras["targetNames"] = list(extras["targetNames"]) + [f"{animation['name']}_{f}" for f in range(k)]
    drawing = [n for n, node in enumerate(doc.get("nodes") or []) if node.get("mesh") == source.mesh]
    for n in drawing:
        if "weights" in doc["nodes"][n]:
            doc["nodes"][n]["weights"] = list(doc["nodes"][n]["weights"]) + [0.0] * k
    written: dict[int, int] = {}  # one padded accessor per distinct output (samplers may share one)
    for (a, s), values in sorted(source.weight_outputs.items()):
        if id(values) not in written:
            padded = np.zeros((values.size // max(old, 1), total))
            padded[:, :old] = values.reshape(-1, old)
            written[id(values)] = blob.accessor(padded.reshape(-1, 1), "SCALAR")
        doc["animations"][a]["samplers"][s]["output"] = written[id(values)]
    if not drawing:  # a mesh no node draws: a node of its own, in the scene, to play it
        doc.setdefault("nodes", []).append({"name": mesh.get("name", "morph"), "mesh": source.mesh})
        drawing = [len(doc["nodes"]) - 1]
        scenes = doc.setdefault("scenes", [{"nodes": []}])
        scenes[doc.get("scene", 0)].setdefault("nodes", []).append(drawing[0])
    weights = np.zeros((rows.size, total))
    weights[np.arange(rows.size), old + rows] = 1.0
    output = blob.accessor(weights.reshape(-1, 1), "SCALAR")
    animation["samplers"].append({"input": time_accessor, "output": output, "interpolation": interpolation})
    for n in drawing:
        animation["channels"].append({"sampler": 0, "target": {"node": n, "path": "weights"}})
