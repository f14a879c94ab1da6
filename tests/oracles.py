"""Independent second readers for the test oracles, written from the format specifications.

Nothing here imports shapespace or app: a bug in the product's readers or frame selection shows
up as a disagreement with these.  They are deliberately small and read only what the real test
files use; anything they do not understand is an AssertionError, never a silent guess.

* BVH (Biovision): hierarchy + motion table, forward kinematics written out with rotation
  matrices: each joint's rotation channels in the listed order as intrinsic rotations in degrees
  (``Zrotation Yrotation Xrotation`` is ``Rz @ Ry @ Rx``), position channels replace the OFFSET
  component of their axis, ``End Site`` becomes a joint ``<parent>_end``, frames are 0-based.
* OBJ (``v`` and ``f`` lines, 1-based or negative indices), OFF, ASCII PLY and binary STL:
  vertices in file order, polygons as fans ``(0, i, i + 1)``.
* glTF 2.0 (GLB or JSON with external or data: buffers): accessors by hand (float and unsigned
  integer components, byte strides), node matrices (``matrix`` or TRS), morph targets
  (base + POSITION displacement), scene meshes with node transforms, and skin joint poses at an
  animation time (LINEAR with quaternion slerp, or STEP, clamped to the key range).
* Mesh geometry, written from the paper and the methods' descriptions: a triangle mesh's
  undirected edges, the shape space's target edge lengths (each edge's lengths in the two poses,
  lerped), farthest-point sampling of faces, and one local/global (as-rigid-as-possible) step:
  each face's target triangle turned in the current face's plane to fit it best, then the
  positions whose edge vectors agree best with those triangles' edges, keeping the mean.
"""

from __future__ import annotations

import base64
import json
import math
import struct
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import spsolve

# -- rotations -------------------------------------------------------------------------------


def axis_rotation(axis: str, degrees: float) -> np.ndarray:
    """The 3x3 matrix rotating by `degrees` about the X, Y or Z axis (right-handed)."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    if axis == "X":
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    if axis == "Y":
        return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    if axis == "Z":
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    raise AssertionError(f"no axis {axis!r}")


def quaternion_matrix(q) -> np.ndarray:
    """The rotation matrix of a unit quaternion (x, y, z, w) (normalised first)."""
    x, y, z, w = np.asarray(q, dtype=np.float64) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


# -- BVH -------------------------------------------------------------------------------------


class BVH:
    """A BVH file: `names`, `parents` (-1 for roots), `offsets` (n, 3), `channels` (per joint,
    in the listed order, empty for end sites), `columns` (first motion column of each joint),
    `motion` (frames, channels), `frame_time`."""

    def __init__(self, text: str):
        head, sep, tail = text.partition("MOTION")
        assert sep, "no MOTION section"
        tokens = head.split()
        assert tokens[0] == "HIERARCHY", tokens[:1]
        self.names: list[str] = []
        self.parents: list[int] = []
        self.offsets: list[list[float]] = []
        self.channels: list[list[str]] = []
        self.columns: list[int] = []
        stack: list[int] = []
        width = 0
        i = 1
        while i < len(tokens):
            token = tokens[i]
            if token in ("ROOT", "JOINT"):
                self._joint(tokens[i + 1], stack[-1] if stack else -1)
                stack.append(len(self.names) - 1)
                assert tokens[i + 2] == "{"
                i += 3
            elif token == "End":
                assert tokens[i + 1 : i + 4] == ["Site", "{", "OFFSET"], tokens[i : i + 4]
                self._joint(self.names[stack[-1]] + "_end", stack[-1])
                self.offsets[-1] = [float(v) for v in tokens[i + 4 : i + 7]]
                assert tokens[i + 7] == "}"
                i += 8
            elif token == "OFFSET":
                self.offsets[stack[-1]] = [float(v) for v in tokens[i + 1 : i + 4]]
                i += 4
            elif token == "CHANNELS":
                count = int(tokens[i + 1])
                listed = tokens[i + 2 : i + 2 + count]
                assert all(c in ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")
                           for c in listed), listed
                self.channels[stack[-1]] = listed
                self.columns[stack[-1]] = width
                width += count
                i += 2 + count
            elif token == "}":
                stack.pop()
                i += 1
            else:
                raise AssertionError(f"unexpected token {token!r}")
        assert not stack
        lines = [line for line in tail.splitlines() if line.strip()]
        assert lines[0].split()[0] == "Frames:" and lines[1].split()[:2] == ["Frame", "Time:"]
        frames = int(lines[0].split()[1])
        self.frame_time = float(lines[1].split()[2])
        self.motion = np.array([[float(v) for v in line.split()] for line in lines[2:]], dtype=np.float64)
        assert self.motion.shape == (frames, width), (self.motion.shape, frames, width)

    def _joint(self, name: str, parent: int) -> None:
        self.names.append(name)
        self.parents.append(parent)
        self.offsets.append([0.0, 0.0, 0.0])
        self.channels.append([])
        self.columns.append(-1)

    @property
    def frame_count(self) -> int:
        return self.motion.shape[0]

    def pose(self, frame: int) -> tuple[np.ndarray, np.ndarray]:
        """World joint positions (n, 3) and world rotation matrices (n, 3, 3) at 0-based `frame`."""
        assert 0 <= frame < self.frame_count
        row = self.motion[frame]
        n = len(self.names)
        positions = np.zeros((n, 3))
        rotations = np.zeros((n, 3, 3))
        for j in range(n):
            translation = np.array(self.offsets[j], dtype=np.float64)
            local = np.eye(3)
            for c, channel in enumerate(self.channels[j]):
                value = row[self.columns[j] + c]
                axis = channel[0]
                if channel.endswith("position"):
                    translation["XYZ".index(axis)] = value
                else:
                    local = local @ axis_rotation(axis, value)
            p = self.parents[j]
            if p < 0:
                positions[j] = translation
                rotations[j] = local
            else:
                positions[j] = positions[p] + rotations[p] @ translation
                rotations[j] = rotations[p] @ local
        return positions, rotations

    def bone_lengths(self, frame: int) -> dict[str, float]:
        """Length of the bone ending at each non-root joint, by joint name."""
        positions, _ = self.pose(frame)
        return {self.names[j]: float(np.linalg.norm(positions[j] - positions[p]))
                for j, p in enumerate(self.parents) if p >= 0}


def read_bvh(path: str | Path) -> BVH:
    return BVH(Path(path).read_text())


# -- OBJ, OFF, PLY, STL ----------------------------------------------------------------------


def _fan(corners: list[int]) -> list[tuple[int, int, int]]:
    return [(corners[0], corners[k], corners[k + 1]) for k in range(1, len(corners) - 1)]


def read_obj(text: str) -> tuple[np.ndarray, np.ndarray]:
    vertices, faces = [], []
    for line in text.splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            vertices.append([float(v) for v in parts[1:4]])
        elif parts[0] == "f":
            corners = []
            for token in parts[1:]:
                k = int(token.split("/")[0])
                corners.append(k - 1 if k > 0 else len(vertices) + k)
            faces += _fan(corners)
    return np.array(vertices, dtype=np.float64), np.array(faces, dtype=np.int64)


def _strip_comments(text: str) -> list[list[str]]:
    rows = []
    for line in text.splitlines():
        parts = line.split("#", 1)[0].split()
        if parts:
            rows.append(parts)
    return rows


def read_off(text: str) -> tuple[np.ndarray, np.ndarray]:
    rows = _strip_comments(text)
    assert rows[0] == ["OFF"], rows[0]
    nv, nf = int(rows[1][0]), int(rows[1][1])
    vertices = np.array([[float(v) for v in row[:3]] for row in rows[2 : 2 + nv]], dtype=np.float64)
    faces = []
    for row in rows[2 + nv : 2 + nv + nf]:
        k = int(row[0])
        faces += _fan([int(v) for v in row[1 : 1 + k]])
    return vertices, np.array(faces, dtype=np.int64)


def read_ascii_ply(text: str) -> tuple[np.ndarray, np.ndarray]:
    """ASCII PLY whose vertex element starts with x y z and whose face element is one list."""
    head, sep, body = text.partition("end_header")
    assert sep
    lines = head.splitlines()
    assert lines[0].strip() == "ply" and "format ascii 1.0" in head
    elements = []  # (name, count, properties)
    for line in lines[1:]:
        parts = line.split()
        if parts and parts[0] == "element":
            elements.append((parts[1], int(parts[2]), []))
        elif parts and parts[0] == "property":
            elements[-1][2].append((parts[-1], parts[1]))
    rows = [line.split() for line in body.splitlines() if line.strip()]
    vertices, faces = None, []
    at = 0
    for name, count, properties in elements:
        chunk = rows[at : at + count]
        at += count
        if name == "vertex":
            assert [name for name, _ in properties[:3]] == ["x", "y", "z"], properties
            kinds = {kind for _, kind in properties[:3]}
            assert kinds <= {"float", "float32", "double", "float64"}, kinds
            # a PLY 'float' is 32-bit: the value stored is the text rounded to float32
            single = kinds <= {"float", "float32"}
            vertices = np.array([[float(v) for v in row[:3]] for row in chunk],
                                dtype=np.float32 if single else np.float64).astype(np.float64)
        elif name == "face":
            assert len(properties) == 1, properties
            for row in chunk:
                faces += _fan([int(v) for v in row[1 : 1 + int(row[0])]])
    return vertices, np.array(faces, dtype=np.int64)


def binary_stl(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    """A binary STL of the triangles (zero normals), written by hand."""
    out = [b"oracle stl".ljust(80, b" "), struct.pack("<I", len(faces))]
    for face in faces:
        corners = vertices[face].astype("<f4")
        out.append(struct.pack("<3f", 0.0, 0.0, 0.0) + corners.tobytes() + b"\x00\x00")
    return b"".join(out)


def read_binary_stl(data: bytes) -> tuple[np.ndarray, np.ndarray]:
    """Every triangle keeps its own three vertices, in file order."""
    (count,) = struct.unpack_from("<I", data, 80)
    assert len(data) == 84 + 50 * count
    vertices = np.empty((3 * count, 3))
    for i in range(count):
        vertices[3 * i : 3 * i + 3] = np.frombuffer(data, dtype="<f4", count=9, offset=84 + 50 * i + 12).reshape(3, 3)
    return vertices, np.arange(3 * count, dtype=np.int64).reshape(count, 3)


def read_mesh_file(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".obj":
        return read_obj(path.read_text())
    if suffix == ".off":
        return read_off(path.read_text())
    if suffix == ".ply":
        return read_ascii_ply(path.read_text())
    if suffix == ".stl":
        return read_binary_stl(path.read_bytes())
    raise AssertionError(f"no oracle reader for {suffix}")


# -- glTF ------------------------------------------------------------------------------------

_COMPONENTS = {5121: "<u1", 5123: "<u2", 5125: "<u4", 5126: "<f4"}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


class GLTF:
    """A glTF 2.0 asset from GLB bytes, or JSON bytes (external buffers next to `base`)."""

    def __init__(self, data: bytes, base: str | Path | None = None):
        if data[:4] == b"glTF":
            length = struct.unpack_from("<I", data, 12)[0]
            assert struct.unpack_from("<I", data, 16)[0] == 0x4E4F534A
            self.doc = json.loads(data[20 : 20 + length])
            at = 20 + length
            binary = None
            if at < len(data):
                size, kind = struct.unpack_from("<II", data, at)
                assert kind == 0x004E4942
                binary = data[at + 8 : at + 8 + size]
        else:
            self.doc = json.loads(data)
            binary = None
        self.buffers = []
        for buffer in self.doc["buffers"]:
            uri = buffer.get("uri")
            if uri is None:
                self.buffers.append(binary)
            elif uri.startswith("data:"):
                self.buffers.append(base64.b64decode(uri.split(",", 1)[1]))
            else:
                self.buffers.append((Path(base) / uri).read_bytes())

    def accessor(self, index: int) -> np.ndarray:
        """(count, width) float64 (or int64 for integer components); no sparse, no normalized."""
        acc = self.doc["accessors"][index]
        assert "sparse" not in acc and not acc.get("normalized"), acc
        view = self.doc["bufferViews"][acc["bufferView"]]
        dtype = np.dtype(_COMPONENTS[acc["componentType"]])
        width = _WIDTH[acc["type"]]
        stride = view.get("byteStride") or dtype.itemsize * width
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        buffer = self.buffers[view["buffer"]]
        if stride == dtype.itemsize * width:
            out = np.frombuffer(buffer, dtype=dtype, count=acc["count"] * width, offset=start)
        else:
            out = np.array([np.frombuffer(buffer, dtype=dtype, count=width, offset=start + i * stride)
                            for i in range(acc["count"])])
        out = out.reshape(acc["count"], width)
        return out.astype(np.float64) if dtype.kind == "f" else out.astype(np.int64)

    def triangles(self, primitive: dict, count: int) -> np.ndarray:
        assert primitive.get("mode", 4) == 4
        if "indices" in primitive:
            return self.accessor(primitive["indices"]).reshape(-1, 3)
        return np.arange(count, dtype=np.int64).reshape(-1, 3)

    def morph_target(self, target: int, mesh: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(faces, base positions, base + target displacement) over the mesh's primitives."""
        faces, base, moved = [], [], []
        offset = 0
        for primitive in self.doc["meshes"][mesh]["primitives"]:
            v = self.accessor(primitive["attributes"]["POSITION"])
            d = self.accessor(primitive["targets"][target]["POSITION"])
            faces.append(self.triangles(primitive, len(v)) + offset)
            base.append(v)
            moved.append(v + d)
            offset += len(v)
        return np.concatenate(faces), np.concatenate(base), np.concatenate(moved)

    # nodes and animation

    def node_parents(self) -> list[int]:
        parents = [-1] * len(self.doc["nodes"])
        for i, node in enumerate(self.doc["nodes"]):
            for child in node.get("children", []):
                parents[child] = i
        return parents

    def animated(self, animation: int, time: float) -> dict[tuple[int, str], np.ndarray]:
        """(node, path) -> value of every channel of `animation` at `time` seconds."""
        anim = self.doc["animations"][animation]
        out = {}
        for channel in anim["channels"]:
            sampler = anim["samplers"][channel["sampler"]]
            keys = self.accessor(sampler["input"])[:, 0]
            values = self.accessor(sampler["output"])
            mode = sampler.get("interpolation", "LINEAR")
            assert mode in ("LINEAR", "STEP"), mode
            path = channel["target"]["path"]
            if time <= keys[0]:
                value = values[0]
            elif time >= keys[-1]:
                value = values[-1]
            else:
                k = int(np.searchsorted(keys, time, side="right")) - 1
                u = (time - keys[k]) / (keys[k + 1] - keys[k])
                a, b = values[k], values[k + 1]
                if mode == "STEP":
                    value = a
                elif path == "rotation":
                    value = slerp(a, b, u)
                else:
                    value = (1 - u) * a + u * b
            out[(channel["target"]["node"], path)] = value
        return out

    def world_matrices(self, animated: dict | None = None) -> np.ndarray:
        animated = animated or {}
        nodes = self.doc["nodes"]
        parents = self.node_parents()
        world = [None] * len(nodes)

        def local(i: int) -> np.ndarray:
            node = nodes[i]
            if "matrix" in node and not any((i, p) in animated for p in ("translation", "rotation", "scale")):
                return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T  # column-major
            t = animated.get((i, "translation"), node.get("translation", [0, 0, 0]))
            r = animated.get((i, "rotation"), node.get("rotation", [0, 0, 0, 1]))
            s = animated.get((i, "scale"), node.get("scale", [1, 1, 1]))
            m = np.eye(4)
            m[:3, :3] = quaternion_matrix(r) @ np.diag(np.asarray(s, dtype=np.float64))
            m[:3, 3] = t
            return m

        def resolve(i: int) -> np.ndarray:
            if world[i] is None:
                world[i] = local(i) if parents[i] < 0 else resolve(parents[i]) @ local(i)
            return world[i]

        return np.array([resolve(i) for i in range(len(nodes))])

    def animation_index(self, animation: int | str) -> int:
        if isinstance(animation, int):
            return animation
        return [a.get("name") for a in self.doc["animations"]].index(animation)

    def skin_pose(self, time: float, animation: int | str = 0, skin: int = 0) -> tuple[list[str], list[int], np.ndarray]:
        """(joint names, joint parents within the skin, world joint positions (n, 3)) at `time`."""
        joints = self.doc["skins"][skin]["joints"]
        world = self.world_matrices(self.animated(self.animation_index(animation), time))
        node_parents = self.node_parents()
        parents = []
        for node in joints:
            up = node_parents[node]
            while up >= 0 and up not in joints:
                up = node_parents[up]
            parents.append(joints.index(up) if up >= 0 else -1)
        names = [self.doc["nodes"][n].get("name", f"node{n}") for n in joints]
        return names, parents, world[joints, :3, 3]

    def scene_mesh(self) -> tuple[np.ndarray, np.ndarray]:
        """Base positions of every mesh the default scene draws, node transforms applied."""
        world = self.world_matrices()
        scene = self.doc["scenes"][self.doc.get("scene", 0)]
        order, stack = [], list(reversed(scene["nodes"]))
        while stack:
            n = stack.pop()
            order.append(n)
            stack.extend(reversed(self.doc["nodes"][n].get("children", [])))
        vertices, faces, offset = [], [], 0
        for n in order:
            if "mesh" not in self.doc["nodes"][n]:
                continue
            for primitive in self.doc["meshes"][self.doc["nodes"][n]["mesh"]]["primitives"]:
                v = self.accessor(primitive["attributes"]["POSITION"])
                faces.append(self.triangles(primitive, len(v)) + offset)
                vertices.append(v @ world[n, :3, :3].T + world[n, :3, 3])
                offset += len(v)
        return np.concatenate(vertices), np.concatenate(faces)


def slerp(a, b, u: float) -> np.ndarray:
    """Spherical interpolation of unit quaternions along the shorter arc."""
    a = np.asarray(a, dtype=np.float64) / np.linalg.norm(a)
    b = np.asarray(b, dtype=np.float64) / np.linalg.norm(b)
    dot = float(a @ b)
    if dot < 0:
        b, dot = -b, -dot
    if dot > 1.0 - 1e-12:
        q = a + u * (b - a)
        return q / np.linalg.norm(q)
    theta = math.acos(dot)
    return (math.sin((1 - u) * theta) * a + math.sin(u * theta) * b) / math.sin(theta)


def read_gltf(path: str | Path) -> GLTF:
    path = Path(path)
    return GLTF(path.read_bytes(), path.parent)


# -- mesh geometry ---------------------------------------------------------------------------


def mesh_edges(faces) -> np.ndarray:
    """Each undirected edge of triangles (m, 3) once: (E, 2) int64 vertex pairs, smaller first, sorted."""
    faces = np.asarray(faces, dtype=np.int64)
    pairs = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    return np.unique(np.sort(pairs, axis=1), axis=0)


def lengths_of(vertices, edges) -> np.ndarray:
    """Lengths (E,) of (E, 2) edges in (n, 3) vertices (or (..., n, 3): (..., E))."""
    vertices = np.asarray(vertices, dtype=np.float64)
    return np.linalg.norm(vertices[..., edges[:, 1], :] - vertices[..., edges[:, 0], :], axis=-1)


def lerped_lengths(pose0, pose1, edges, t: float) -> np.ndarray:
    """The shape space's target length (E,) of each edge at t: its lengths in the two poses, lerped
    (a rigid alignment of pose1 leaves them as they are)."""
    return (1.0 - t) * lengths_of(pose0, edges) + t * lengths_of(pose1, edges)


def farthest_faces(faces, vertices, k: int) -> list[int]:
    """k faces of a connected mesh by farthest-point sampling of their centroids: first the one
    farthest from the centroids' mean, then each time the one farthest from those picked."""
    centroids = np.asarray(vertices, dtype=np.float64)[np.asarray(faces, dtype=np.int64)].mean(axis=1)
    distance = np.linalg.norm(centroids - centroids.mean(axis=0), axis=1)
    picks = []
    for _ in range(k):
        picks.append(int(np.argmax(distance)))
        distance = np.minimum(distance, np.linalg.norm(centroids - centroids[picks[-1]], axis=1))
    return picks


def face_edge_lengths(faces, vertices) -> np.ndarray:
    """(m, 3): column k is the length of each face's edge from corner k to corner k + 1 (mod 3)."""
    faces = np.asarray(faces, dtype=np.int64)
    vertices = np.asarray(vertices, dtype=np.float64)
    return np.linalg.norm(vertices[faces[:, [1, 2, 0]]] - vertices[faces], axis=2)


def local_global_step(faces, positions, lengths, held=None) -> np.ndarray:
    """One as-rigid-as-possible step of a connected triangle mesh (m, 3), every vertex on a face,
    from positions (n, 3) toward target edge lengths (m, 3) (`face_edge_lengths`' columns): the new
    positions (n, 3).

    Local: each face's target triangle, drawn in the current face's plane (corners counter-clockwise
    about the current normal), is turned about its centroid by the angle that best fits the current
    corners (2-D Procrustes: atan2 of the summed cross and dot products of the centred corners).
    Global: the positions minimising sum over faces and corners k of
    |(x_{k+1} - x_k) - (target edge k)|^2, solved with one vertex held and then translated so
    their mean is the current positions' mean; with `held` (indices), those vertices stay where
    they are and the rest are solved around them, untranslated. No current face may be degenerate."""
    faces = np.asarray(faces, dtype=np.int64)
    x = np.asarray(positions, dtype=np.float64)
    nxt = [1, 2, 0]
    corners = x[faces]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    area = np.linalg.norm(normal, axis=1)
    assert (area > 0).all(), "a degenerate current face"
    normal /= area[:, None]
    across = corners[:, 1] - corners[:, 0]
    across /= np.linalg.norm(across, axis=1)[:, None]
    up = np.cross(normal, across)
    centred = corners - corners.mean(axis=1, keepdims=True)
    current = np.stack([np.einsum("fkc,fc->fk", centred, across), np.einsum("fkc,fc->fk", centred, up)], axis=2)
    l01, l12, l20 = (np.asarray(lengths, dtype=np.float64)[:, k] for k in range(3))
    along = (l01**2 + l20**2 - l12**2) / (2.0 * l01)  # corner 2's foot on the edge 0 -> 1
    target = np.zeros((faces.shape[0], 3, 2))
    target[:, 1, 0] = l01
    target[:, 2, 0] = along
    target[:, 2, 1] = np.sqrt(np.maximum(l20**2 - along**2, 0.0))
    target -= target.mean(axis=1, keepdims=True)
    angle = np.arctan2(np.sum(target[..., 0] * current[..., 1] - target[..., 1] * current[..., 0], axis=1),
                       np.sum(target * current, axis=(1, 2)))[:, None]
    turned_x = np.cos(angle) * target[..., 0] - np.sin(angle) * target[..., 1]
    turned_y = np.sin(angle) * target[..., 0] + np.cos(angle) * target[..., 1]
    placed = turned_x[..., None] * across[:, None] + turned_y[..., None] * up[:, None]
    goal = (placed[:, nxt] - placed).reshape(-1, 3)
    rows = np.arange(goal.shape[0])
    incidence = sp.csr_matrix((np.r_[-np.ones(rows.size), np.ones(rows.size)],
                               (np.r_[rows, rows], np.r_[faces.ravel(), faces[:, nxt].ravel()])),
                              shape=(rows.size, x.shape[0]))
    normal_matrix = (incidence.T @ incidence).tocsc()
    if held is not None and len(held):
        free = np.setdiff1d(np.arange(x.shape[0]), held)
        out = x.copy()
        rhs = (incidence.T @ goal)[free] - normal_matrix[free][:, held] @ x[held]
        out[free] = spsolve(normal_matrix[free][:, free], rhs)
        return out
    out = np.zeros_like(x)
    out[1:] = spsolve(normal_matrix[1:, 1:], (incidence.T @ goal)[1:])
    return out + (x.mean(axis=0) - out.mean(axis=0))
