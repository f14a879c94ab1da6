"""Write morph results as animated glTF 2.0 (GLB or embedded .gltf) in memory.

A mesh morph becomes one morph target per frame stepped through by a weights
animation; a skeleton morph becomes a joint hierarchy with per-joint TRS
animation and a skin. This is the only module that uses gltflib. gltflib
serialises with json.dumps, so every number handed to it is a plain Python
float or int computed from the float32 data actually written, and non-finite
input is refused up front rather than written as invalid JSON.
"""

from __future__ import annotations

import base64
import secrets
import struct
from collections.abc import Sequence

import numpy as np
from gltflib import (
    Accessor,
    AccessorType,
    Animation,
    AnimationSampler,
    AnimationTargetPath,
    Asset,
    Attributes,
    Buffer,
    BufferTarget,
    BufferView,
    Channel,
    ComponentType,
    GLTFModel,
    Interpolation,
    Mesh,
    Node,
    Primitive,
    Scene,
    Skin,
    Target,
)

from ..kinematics import bone_octahedra, continuous_quaternions, inverse_bind_matrices, world_to_local
from ..normals import vertex_normals
from .texcoords import split_seams

__all__ = ["clip_keys", "mesh_animation", "skeleton_animation"]

GENERATOR = "shapespace gltf_writer"

_COMPONENT_TYPES = {
    np.dtype("<f4"): ComponentType.FLOAT,
    np.dtype("u1"): ComponentType.UNSIGNED_BYTE,
    np.dtype("<u2"): ComponentType.UNSIGNED_SHORT,
    np.dtype("<u4"): ComponentType.UNSIGNED_INT,
}
_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
_URI_PREFIX = b"data:application/octet-stream;base64,"


def mesh_animation(faces, base, frames, *, fps=30.0, times=None, binary=True, name="shapespace", duration=None,
                   interpolation="STEP", animation_name=None, extras=None, normals=False, uvs=None,
                   corner_uvs=None) -> bytes:
    """Encode a vertex animation of a triangle mesh as morph targets.

    faces (m,3) int, base (n,3) = pose0 vertex positions, frames (k,n,3) = positions per frame.
    The mesh has POSITION = base, an indices accessor, and one morph target per frame whose
    POSITION is the float32 displacement frames[i] - base; mesh.weights are all zero and a
    STEP 'weights' animation with keys at i/fps (or `times`, in seconds) turns target i fully
    on at key i. Returns GLB bytes if binary else glTF JSON bytes (UTF-8) with the buffer
    embedded as a data URI.

    `duration` (seconds, after the last key) adds a closing key that holds the last frame until
    then, so a looping player shows the last frame for as long as the others (`clip_keys`);
    `interpolation` is STEP or LINEAR (LINEAR blends consecutive frames); `animation_name`
    names the animation (default `name`) and `extras` becomes its extras.

    `normals` True adds smooth area-weighted vertex normals (`shapespace.normals`): NORMAL on the
    base and, in every target, the NORMAL delta to frame i's normals (the service's and the CLI's glb/gltf
    of a mesh file do, `shapespace.io.documents`). `uvs` (n, 2) adds TEXCOORD_0; `corner_uvs` (m, 3, 2),
    one UV per face corner, does too, with the vertices of UV seams split (`shapespace.io.texcoords`): the
    written mesh has one vertex per distinct (vertex, UV) pair, the first n the given vertices, each copy
    drawn with the positions and the normals of its vertex (no shading crease along the seam).
    """
    name = str(name)
    base = _float_array("base", base, (None, 3))
    n = base.shape[0]
    if n == 0:
        raise ValueError("base must have at least one vertex")
    frames = _float_array("frames", frames, (None, n, 3))
    k = frames.shape[0]
    if k == 0:
        raise ValueError("frames must have at least one frame")
    indices = _indices("faces", faces, n)
    key_times = clip_keys(k, fps, times, duration)
    if uvs is not None and corner_uvs is not None:
        raise ValueError("give uvs (per vertex) or corner_uvs (per face corner), not both")
    source = None
    if corner_uvs is not None:
        split = split_seams(indices.reshape(-1, 3), _float_array("corner_uvs", corner_uvs, (len(indices) // 3, 3, 2)),
                            n)
        if split.added:
            source = split.source
            indices = _indices("faces", split.faces, len(source))
        uvs = split.uvs
    written = slice(None) if source is None else source

    doc = _Document()
    position = doc.add_accessor(_float32("base", base[written]), "VEC3", BufferTarget.ARRAY_BUFFER)
    index_accessor = doc.add_accessor(indices, "SCALAR", BufferTarget.ELEMENT_ARRAY_BUFFER)
    base_normal = normal_accessor = None
    if normals:
        base_normal = vertex_normals(np.asarray(faces), base)
        normal_accessor = doc.add_accessor(_float32("base normals", base_normal[written]), "VEC3",
                                           BufferTarget.ARRAY_BUFFER)
    uv_accessor = None
    if uvs is not None:
        count = n if source is None else len(source)
        uv_accessor = doc.add_accessor(_float32("uvs", _float_array("uvs", uvs, (count, 2))), "VEC2",
                                       BufferTarget.ARRAY_BUFFER)
    targets = []
    for i in range(k):  # frame by frame into the buffer: no temporaries of every frame
        displacement = _float32("frames - base", frames[i, written] - base[written])
        target = Attributes(POSITION=doc.add_accessor(displacement, "VEC3", BufferTarget.ARRAY_BUFFER))
        if normals:
            frame_normals = vertex_normals(np.asarray(faces), frames[i], fallback=base_normal)[written]
            target.NORMAL = doc.add_accessor(_float32("normal deltas", frame_normals)
                                             - _float32("base normals", base_normal[written]), "VEC3",
                                             BufferTarget.ARRAY_BUFFER)
        targets.append(target)
    time_accessor = doc.add_accessor(key_times, "SCALAR")
    weights = np.eye(k, dtype="<f4")[_key_rows(k, key_times)]
    weights_accessor = doc.add_accessor(weights.reshape(-1), "SCALAR")

    mesh = Mesh(
        name=name,
        primitives=[Primitive(attributes=Attributes(POSITION=position, NORMAL=normal_accessor, TEXCOORD_0=uv_accessor),
                              indices=index_accessor, targets=targets)],
        weights=[0.0] * k,
    )
    animation = Animation(
        name=name if animation_name is None else str(animation_name),
        samplers=[
            AnimationSampler(input=time_accessor, output=weights_accessor,
                             interpolation=_interpolation(interpolation))
        ],
        channels=[Channel(sampler=0, target=Target(node=0, path=AnimationTargetPath.WEIGHTS.value))],
        extras=extras,
    )
    return doc.finish(
        nodes=[Node(name=name, mesh=0)],
        scene_nodes=[0],
        meshes=[mesh],
        animations=[animation],
        binary=binary,
        name=name,
    )


def skeleton_animation(
    parents,
    names,
    frames_positions,
    frames_rotations=None,
    *,
    fps=30.0,
    binary=True,
    bone_mesh=True,
    name="shapespace",
    times=None,
    duration=None,
    interpolation="LINEAR",
    animation_name=None,
    extras=None,
) -> bytes:
    """Encode a skeleton animation as a glTF joint hierarchy with TRS animation and a skin.

    parents (n,) int with -1 for the single root; names: n joint names, or None for
    'joint_<i>'; frames_positions (k,n,3) world joint positions per frame;
    frames_rotations optional (k,n,4) world joint orientations as quaternions xyzw
    (scipy convention), identity when None. Node i is joint i; its local translation and
    rotation per frame are inv(parent world rotation) applied to (p - p_parent) and
    inv(parent world rotation) * world rotation, animated LINEAR at keys i/fps. The skin
    joins all joint nodes with inverse bind matrices from frame 0 and the root as skeleton.
    With bone_mesh, a scene-root mesh node shows each bone as a thin octahedron skinned
    rigidly to the joints at its two ends. Returns GLB bytes or embedded glTF JSON bytes.
    `times`, `duration`, `interpolation`, `animation_name` and `extras` as for `mesh_animation`.
    """
    name = str(name)
    parents, root, children = _hierarchy(parents)
    n = parents.shape[0]
    names = _joint_names(names, n)
    positions = _float_array("frames_positions", frames_positions, (None, n, 3))
    k = positions.shape[0]
    if k == 0:
        raise ValueError("frames_positions must have at least one frame")
    world_rot = _world_rotations(frames_rotations, k, n)
    key_times = clip_keys(k, fps, times, duration)
    rows = _key_rows(k, key_times)

    local_t, local_q = world_to_local(parents, positions, world_rot)
    translations = _float32("local joint translations", local_t)
    rotations = _float32("local joint rotations", continuous_quaternions(local_q))

    nodes = [
        Node(
            name=names[j],
            children=children[j] or None,
            translation=_floats(translations[0, j]),
            rotation=_floats(rotations[0, j]),
        )
        for j in range(n)
    ]

    doc = _Document()
    inverse_bind = inverse_bind_matrices(world_rot[0], positions[0])
    column_major = _float32("inverse bind matrices", inverse_bind.transpose(0, 2, 1).reshape(-1, 16))
    ibm_accessor = doc.add_accessor(column_major, "MAT4")
    skin = Skin(name=name, joints=list(range(n)), skeleton=root, inverseBindMatrices=ibm_accessor)

    time_accessor = doc.add_accessor(key_times, "SCALAR")
    translation_accessors = doc.add_accessor_block(
        np.ascontiguousarray(translations[rows].transpose(1, 0, 2)), "VEC3")
    rotation_accessors = doc.add_accessor_block(np.ascontiguousarray(rotations[rows].transpose(1, 0, 2)), "VEC4")
    samplers = []
    channels = []
    linear = _interpolation(interpolation)
    for j in range(n):
        for path, output in (
            (AnimationTargetPath.TRANSLATION, translation_accessors[j]),
            (AnimationTargetPath.ROTATION, rotation_accessors[j]),
        ):
            channels.append(Channel(sampler=len(samplers), target=Target(node=j, path=path.value)))
            samplers.append(AnimationSampler(input=time_accessor, output=output, interpolation=linear))
    animation = Animation(name=name if animation_name is None else str(animation_name), samplers=samplers,
                          channels=channels, extras=extras)

    meshes = None
    scene_nodes = [root]
    if bone_mesh:
        vertices, joints, triangles = bone_octahedra(parents, positions[0])
        mesh_attributes = Attributes(
            POSITION=doc.add_accessor(_float32("bone mesh positions", vertices), "VEC3", BufferTarget.ARRAY_BUFFER),
            JOINTS_0=doc.add_accessor(_joint_indices(joints, n), "VEC4", BufferTarget.ARRAY_BUFFER),
            WEIGHTS_0=doc.add_accessor(_rigid_weights(len(joints)), "VEC4", BufferTarget.ARRAY_BUFFER),
        )
        bone_indices = doc.add_accessor(
            _indices("bone mesh faces", triangles, len(vertices)), "SCALAR", BufferTarget.ELEMENT_ARRAY_BUFFER
        )
        meshes = [Mesh(name=f"{name}_bones", primitives=[Primitive(attributes=mesh_attributes, indices=bone_indices)])]
        nodes.append(Node(name=f"{name}_bones", mesh=0, skin=0))
        scene_nodes.append(n)

    return doc.finish(
        nodes=nodes,
        scene_nodes=scene_nodes,
        meshes=meshes,
        animations=[animation],
        skins=[skin],
        binary=binary,
        name=name,
    )


class _Document:
    """One binary buffer being filled with buffer views and their accessors."""

    def __init__(self) -> None:
        self.blob = bytearray()
        self.buffer_views: list[BufferView] = []
        self.accessors: list[Accessor] = []

    def _add_view(self, data: np.ndarray, target: BufferTarget | None) -> int:
        self.blob.extend(b"\x00" * (-len(self.blob) % 4))
        offset = len(self.blob)
        self.blob.extend(data.tobytes())
        self.buffer_views.append(
            BufferView(
                buffer=0,
                byteOffset=offset,
                byteLength=int(data.nbytes),
                target=None if target is None else int(target),
            )
        )
        return len(self.buffer_views) - 1

    def _accessor(self, view: int, byte_offset: int, data: np.ndarray, type_: str) -> int:
        width = _COMPONENTS[type_]
        rows = data.reshape(-1, width)
        to_number = float if data.dtype.kind == "f" else int
        self.accessors.append(
            Accessor(
                bufferView=view,
                byteOffset=byte_offset or None,
                componentType=int(_COMPONENT_TYPES[data.dtype]),
                count=int(rows.shape[0]),
                type=AccessorType[type_].value,
                min=[to_number(v) for v in rows.min(axis=0)],
                max=[to_number(v) for v in rows.max(axis=0)],
            )
        )
        return len(self.accessors) - 1

    def add_accessor(self, data: np.ndarray, type_: str, target: BufferTarget | None = None) -> int:
        """Store data in a view of its own; min/max come from the stored values."""
        return self._accessor(self._add_view(data, target), 0, data, type_)

    def add_accessor_block(self, data: np.ndarray, type_: str) -> list[int]:
        """Store data (j, ...) in one view without target, with one accessor per data[j]."""
        view = self._add_view(data, None)
        step = data[0].nbytes
        return [self._accessor(view, j * step, data[j], type_) for j in range(data.shape[0])]

    def finish(self, *, nodes, scene_nodes, meshes, animations, binary, name, skins=None) -> bytes:
        """The document: the JSON (gltflib's model of it) and the buffer, copied once into the output
        (GLB chunks, or the base64 of the buffer spliced into the .gltf's data: URI). The scene is named
        `name`_scene, not `name` as the mesh node is: Godot makes the scene's and the nodes' names unique
        together, so it would rename a node named like the scene."""
        self.blob.extend(b"\x00" * (-len(self.blob) % 4))
        mark = f"shapespace-buffer-{secrets.token_hex(16)}"  # no name can know it
        buffer = Buffer(byteLength=len(self.blob), uri=None if binary else mark)
        model = GLTFModel(
            asset=Asset(version="2.0", generator=GENERATOR),
            scene=0,
            scenes=[Scene(name=f"{name}_scene", nodes=list(scene_nodes))],
            nodes=nodes,
            meshes=meshes,
            skins=skins,
            animations=animations,
            accessors=self.accessors,
            bufferViews=self.buffer_views,
            buffers=[buffer],
        )
        # gltflib's own dumps allows NaN and would emit invalid JSON; fail here instead.
        if not binary:  # the buffer's base64 spliced in where the mark stands for its uri
            head, _, tail = model.to_json(allow_nan=False).encode().partition(mark.encode())
            return b"".join([head, _URI_PREFIX, base64.b64encode(self.blob), tail])
        text = model.to_json(allow_nan=False, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)
        return b"".join([b"glTF", struct.pack("<III", 2, 28 + len(text) + len(self.blob), len(text)), b"JSON", text,
                         struct.pack("<I", len(self.blob)), b"BIN\x00", self.blob])


def _float_array(label: str, value, shape: tuple[int | None, ...]) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{label} must be a numeric array: {exc}") from None
    if array.ndim != len(shape) or any(want is not None and got != want for got, want in zip(array.shape, shape)):
        expected = "(" + ", ".join("*" if s is None else str(s) for s in shape) + ")"
        raise ValueError(f"{label} must have shape {expected}, got {array.shape}")
    if not np.isfinite(array).all():
        raise ValueError(f"{label} contains non-finite values (NaN or infinity)")
    return array


def _float32(label: str, array: np.ndarray) -> np.ndarray:
    with np.errstate(over="ignore"):
        result = np.ascontiguousarray(array, dtype="<f4")
    if not np.isfinite(result).all():
        raise ValueError(f"{label} exceeds the float32 range")
    return result


def _floats(values: np.ndarray) -> list[float]:
    return [float(v) for v in values]


def _indices(label: str, value, vertex_count: int) -> np.ndarray:
    """Triangle indices as the smallest unsigned type that avoids the primitive restart value."""
    array = np.asarray(value)
    if array.size and array.dtype.kind not in "iu":
        raise ValueError(f"{label} must be an integer array, got dtype {array.dtype}")
    if array.ndim != 2 or array.shape[1] != 3 or array.shape[0] == 0:
        raise ValueError(f"{label} must have shape (m, 3) with m >= 1, got {array.shape}")
    if array.min() < 0 or array.max() >= vertex_count:
        raise ValueError(f"{label} refers to vertices outside 0..{vertex_count - 1}")
    for dtype in ("u1", "<u2", "<u4"):
        if vertex_count - 1 < np.iinfo(dtype).max:
            return np.ascontiguousarray(array.reshape(-1), dtype=dtype)
    raise ValueError(f"{label}: too many vertices ({vertex_count}) for 32-bit indices")


def clip_keys(k: int, fps, times=None, duration=None) -> np.ndarray:
    """float32 key times of k frames: i / fps, or `times` (seconds); with `duration`, one more
    key at `duration` that holds the last frame, every key the largest float32 not above its
    time, so a player sampling at exactly i / fps gets frame i under STEP interpolation too.

    >>> keys = clip_keys(3, 30.0, duration=0.1)
    >>> len(keys), bool((keys.astype(float) <= [0, 1 / 30, 2 / 30, 0.1]).all()), float(keys[-1]) < 0.1
    (4, True, True)
    """
    if duration is None:
        return _key_times(k, fps, times)
    seconds = _float_array("times", np.arange(k) / _fps(fps) if times is None else times, (k,))
    end = float(duration)
    if not np.isfinite(end) or (k and end <= seconds[-1]):
        raise ValueError(f"duration must be finite and after the last key, got {duration}")
    result = _float32_floor(np.append(seconds, end))
    if result[0] < 0.0 or not (np.diff(result) > 0.0).all():
        raise ValueError("key times must be non-negative and strictly increasing in float32")
    return result


def _float32_floor(seconds: np.ndarray) -> np.ndarray:
    """The largest float32 not above each value."""
    result = _float32("key times", seconds)
    above = result.astype(np.float64) > seconds
    result[above] = np.nextafter(result[above], np.float32(-np.inf))
    return result


def _key_rows(k: int, key_times: np.ndarray) -> np.ndarray:
    """Frame index of every key: 0..k-1, and k-1 again for a closing key."""
    return np.minimum(np.arange(key_times.shape[0]), k - 1)


def _interpolation(value) -> str:
    value = str(value)
    if value not in (Interpolation.STEP.value, Interpolation.LINEAR.value):
        raise ValueError(f"interpolation must be STEP or LINEAR, got {value!r}")
    return value


def _fps(fps) -> float:
    fps = float(fps)
    if not np.isfinite(fps) or fps <= 0.0:
        raise ValueError(f"fps must be a positive finite number, got {fps}")
    return fps


def _key_times(k: int, fps, times) -> np.ndarray:
    if times is None:
        fps = float(fps)
        if not np.isfinite(fps) or fps <= 0.0:
            raise ValueError(f"fps must be a positive finite number, got {fps}")
        seconds = np.arange(k, dtype=np.float64) / fps
        label = "key times i/fps"
    else:
        seconds = _float_array("times", times, (k,))
        label = "times"
    result = _float32(label, seconds)
    if result[0] < 0.0 or (k > 1 and not (np.diff(result) > 0.0).all()):
        raise ValueError(f"{label} must be non-negative and strictly increasing in float32")
    return result


def _hierarchy(value) -> tuple[np.ndarray, int, list[list[int]]]:
    """Check parents describes one tree; return it, its root and each joint's children."""
    parents = np.asarray(value)
    if parents.ndim != 1 or parents.shape[0] == 0:
        raise ValueError(f"parents must be a non-empty 1-D array, got shape {parents.shape}")
    if parents.dtype.kind not in "iu":
        raise ValueError(f"parents must be an integer array, got dtype {parents.dtype}")
    parents = parents.astype(np.int64)
    n = parents.shape[0]
    roots = np.flatnonzero(parents == -1)
    if roots.size != 1:
        raise ValueError(f"parents must have exactly one root (-1), found {roots.size}")
    if ((parents < -1) | (parents >= n) | (parents == np.arange(n))).any():
        raise ValueError("parents must hold joint indices in 0..n-1 (not the joint itself) or -1")
    children: list[list[int]] = [[] for _ in range(n)]
    for j, p in enumerate(parents):
        if p >= 0:
            children[p].append(j)
    root = int(roots[0])
    order = [root]
    for j in order:
        order.extend(children[j])
    if len(order) != n:
        raise ValueError("parents contains a cycle")
    return parents, root, children


def _joint_names(names, n: int) -> list[str]:
    if names is None:
        return [f"joint_{i}" for i in range(n)]
    if isinstance(names, (str, bytes)) or not isinstance(names, Sequence | np.ndarray) or len(names) != n:
        raise ValueError(f"names must be a list of {n} joint names or None")
    return [f"joint_{i}" if names[i] is None else str(names[i]) for i in range(n)]


def _world_rotations(value, k: int, n: int) -> np.ndarray:
    if value is None:
        identity = np.zeros((k, n, 4))
        identity[..., 3] = 1.0
        return identity
    quats = _float_array("frames_rotations", value, (k, n, 4))
    if (np.linalg.norm(quats, axis=-1) == 0.0).any():
        raise ValueError("frames_rotations contains zero-length quaternions")
    return quats


def _joint_indices(joints: np.ndarray, n: int) -> np.ndarray:
    dtype = "u1" if n <= 256 else "<u2"
    if n > 65536:
        raise ValueError(f"a skin supports at most 65536 joints here, got {n}")
    result = np.zeros((joints.shape[0], 4), dtype=dtype)
    result[:, 0] = joints
    return result


def _rigid_weights(count: int) -> np.ndarray:
    weights = np.zeros((count, 4), dtype="<f4")
    weights[:, 0] = 1.0
    return weights
