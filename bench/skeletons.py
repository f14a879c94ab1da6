"""Skeleton benchmark: how rigid parts, bone lengths and the root's turn fare in between two poses,
for the shapespace morph against the paper's per-bone SLERP and a game engine's blend of local
joint transforms, on the rigs in ../shared/data and a generated walk. Prints one markdown table.

    python -m bench.skeletons           # every rig, a few seconds

Rows, per rig:

- ``shapespace``: `SkeletonMorph` with the rig's world joint rotations (the default for inputs that
  carry them: the alignment takes the root joint's own turn);
- ``shapespace, positions only``: `SkeletonMorph` on the joint positions alone;
- ``per-bone SLERP (paper)``: the paper's plain method, as `SkeletonMorph` was before rigid parts:
  every bone direction SLERPed on its own, lengths and root lerped, pose 1 aligned by the Kabsch
  best fit about the root and the frames mapped back along the interpolated alignment;
- ``engine blend``: what game engines do: each joint's local rotation (inv(parent world) * world)
  SLERPed and local translation lerped, then forward kinematics.

Columns (41 frames, t = 0 .. 1):

- ``rigid-angle change (deg)``: at every joint with two or more bones leaving it (through bones of
  zero length in both poses: CMU's ``LHipJoint`` passes its thigh to the hips), every pair of
  those bones whose angle changes by less than 1e-4 rad between the poses (a rigid pelvis, a
  chest): the largest amount the angle leaves the range between its two values, in degrees;
- ``spin at t=1/2 (deg)``: the root's rigid part (at the joint nearest the root with two or more
  bones leaving it, the most of them whose angles to each other change by less than 1e-4 rad): its best-fit rotation from pose 0 at t = 1/2 against the halfway SLERP of its
  rotation at t = 1, in degrees (0: the part turns uniformly; per-bone SLERP leaves the spin about
  the bones to chance);
- ``bone-length error``: the largest |length(t) - ((1 - t) l0 + t l1)| over bones and times, over
  the rig's largest bone length (0 is Theorem 2);
- ``frame (us)``: decoding 64 frames in one call, best of 3, per frame.
"""

from __future__ import annotations

import argparse
import itertools
import math

import numpy as np
from scipy.spatial.transform import Rotation

from shapespace import SkeletonMorph, warmup
from shapespace.alignment import RigidAlignment
from shapespace.io import bvh, gltf
from shapespace.kinematics import forward_kinematics, world_to_local
from shapespace.rigid_parts import anchors
from shapespace.skeleton import SkeletonTopology, decode_skeleton, encode_skeleton
from shapespace.sphere import DirectionSlerp

from . import machine
from .cases import DATA
from .core import best_of

RIGID = 1e-4  # radians: a pair of bones whose angle changes less than this between the poses is rigid
TIMES = np.linspace(0.0, 1.0, 41)
TIMED = np.linspace(0.0, 1.0, 64)
METHODS = ("shapespace", "shapespace, positions only", "per-bone SLERP (paper)", "engine blend")


# -- the rigs ---------------------------------------------------------------------------------------

def gltf_rig(name: str, animation=0, t1: float | None = None, half: bool = False):
    """(parents, positions (2, n, 3), rotations (2, n, 4)) of a glTF skin at 0 and t1 (or half the
    animation's duration)."""
    data = (DATA / "gltf" / name).read_bytes()
    if half:
        info = gltf.animation_info(data, filename=name)
        by = {a["name"]: a for a in info} if isinstance(animation, str) else {a["index"]: a for a in info}
        t1 = by[animation]["duration"] / 2.0
    skin = gltf.read_skin_poses(data, filename=name, times=(0.0, t1), animation=animation)
    return t1, (np.asarray(skin.parents), np.asarray(skin.positions), np.asarray(skin.rotations))


def bvh_rig(clip, f0: int, f1: int):
    positions, rotations = bvh.bvh_poses(clip, [f0, f1])
    return np.asarray(clip.parents), positions, rotations


# the generated humanoid: y up, facing +z; joint, parent, offset in the parent's frame
_HUMANOID = [
    ("pelvis", -1, (0.0, 0.0, 0.0)), ("spine", 0, (0.0, 0.12, 0.0)), ("chest", 1, (0.0, 0.2, 0.02)),
    ("neck", 2, (0.0, 0.2, 0.0)), ("head", 3, (0.0, 0.12, 0.03)),
    ("left hip", 0, (0.1, -0.06, 0.0)), ("left knee", 5, (0.0, -0.44, 0.0)), ("left ankle", 6, (0.0, -0.42, 0.0)),
    ("left toe", 7, (0.0, -0.06, 0.13)),
    ("right hip", 0, (-0.1, -0.06, 0.0)), ("right knee", 9, (0.0, -0.44, 0.0)), ("right ankle", 10, (0.0, -0.42, 0.0)),
    ("right toe", 11, (0.0, -0.06, 0.13)),
    ("left shoulder", 2, (0.18, 0.16, 0.0)), ("left elbow", 13, (0.0, -0.28, 0.0)), ("left wrist", 14, (0.0, -0.25, 0.0)),
    ("right shoulder", 2, (-0.18, 0.16, 0.0)), ("right elbow", 16, (0.0, -0.28, 0.0)),
    ("right wrist", 17, (0.0, -0.25, 0.0)),
]


def generated_walk():
    """A procedural walk's two poses by forward kinematics (exact world rotations): pose 0 the left leg
    forward, the right back and the arms opposite; pose 1 the legs and arms swapped, the figure turned
    30 degrees about the vertical and 0.7 forward. Local rotations as Euler angles Y, X, Z (degrees;
    about x, negative swings a hanging limb forward)."""
    names = [j[0] for j in _HUMANOID]
    parents = np.array([j[1] for j in _HUMANOID])
    offsets = np.array([j[2] for j in _HUMANOID])
    channels = [("Xposition", "Yposition", "Zposition", "Yrotation", "Xrotation", "Zrotation")] + [
        ("Yrotation", "Xrotation", "Zrotation")] * (len(names) - 1)

    def pose(root, yaw, swing, twist):
        """swing: the left leg's forward swing (degrees); the right leg, the arms follow."""
        angles = {name: (0.0, 0.0, 0.0) for name in names}
        angles["pelvis"] = (yaw + twist, 3.0, 2.0 * np.sign(swing))
        angles["spine"] = (-0.5 * twist, -2.0, 0.0)
        angles["chest"] = (-0.8 * twist, 4.0, 0.0)
        angles["neck"] = (0.3 * twist, 6.0, 0.0)
        angles["left hip"] = (4.0, -swing, -3.0)
        angles["left knee"] = (0.0, 8.0 if swing > 0 else 35.0, 0.0)
        angles["left ankle"] = (0.0, -10.0 if swing > 0 else 15.0, 0.0)
        angles["right hip"] = (-4.0, swing, 3.0)
        angles["right knee"] = (0.0, 35.0 if swing > 0 else 8.0, 0.0)
        angles["right ankle"] = (0.0, 15.0 if swing > 0 else -10.0, 0.0)
        angles["left shoulder"] = (0.0, 0.8 * swing, 8.0)
        angles["left elbow"] = (0.0, -20.0 if swing < 0 else -5.0, 0.0)
        angles["right shoulder"] = (0.0, -0.8 * swing, -8.0)
        angles["right elbow"] = (0.0, -20.0 if swing > 0 else -5.0, 0.0)
        return list(root) + [a for name in names for a in angles[name]]

    motion = np.array([pose((0.0, 0.95, 0.0), 0.0, 25.0, 6.0),
                       pose((0.7 * math.sin(math.radians(15.0)), 0.95, 0.7 * math.cos(math.radians(15.0))), 30.0,
                            -25.0, -6.0)])
    positions, rotations = forward_kinematics(parents, offsets, channels, motion)
    return parents, positions, rotations


def rigs():
    """(label, parents, positions (2, n, 3), rotations (2, n, 4)) per rig."""
    out = []
    _, rig = gltf_rig("CesiumMan.glb", t1=1.0)
    out.append(("CesiumMan 0->1 s", *rig))
    for animation in ("Walk", "Run"):
        t1, rig = gltf_rig("Fox.glb", animation, half=True)
        out.append((f"Fox {animation} 0->{t1:.3g} s", *rig))
    t1, rig = gltf_rig("RiggedFigure.glb", half=True)
    out.append((f"RiggedFigure 0->{t1:.3g} s", *rig))
    clip = bvh.read_bvh((DATA / "bvh" / "01_01.bvh").read_bytes(), filename="01_01.bvh")
    for f0, f1 in ((0, 60), (600, 660)):
        out.append((f"01_01 frames {f0}->{f1}", *bvh_rig(clip, f0, f1)))
    out.append(("generated walk", *generated_walk()))
    return out


# -- the two methods written here -------------------------------------------------------------------

class PerBoneSlerp:
    """The paper's skeleton morph as `SkeletonMorph` was before rigid parts: Kabsch alignment about
    the root, every bone direction SLERPed alone, lengths and root lerped, frames mapped back."""

    def __init__(self, parents, pose0, pose1):
        self.topology = topo = SkeletonTopology.from_parents(parents)
        root = topo.root
        self.alignment = RigidAlignment.fit(pose0, pose1, pivots=(pose0[root], pose1[root]))
        self.point0, self.point1 = encode_skeleton(topo, pose0), encode_skeleton(topo, self.alignment.apply(pose1))
        d0, d1 = self.point0.directions.copy(), self.point1.directions.copy()
        zero0, zero1 = self.point0.lengths == 0.0, self.point1.lengths == 0.0
        d0[zero0 & ~zero1] = d1[zero0 & ~zero1]  # a zero-length bone takes the other pose's direction
        d1[zero1 & ~zero0] = d0[zero1 & ~zero0]
        self.slerp = DirectionSlerp(d0, d1)

    def __call__(self, times: np.ndarray) -> np.ndarray:
        t = times[:, None]
        roots = (1.0 - t) * self.point0.root + t * self.point1.root
        lengths = (1.0 - t) * self.point0.lengths + t * self.point1.lengths
        frames = decode_skeleton(self.topology, roots, lengths, self.slerp(times))
        return self.alignment.unalign(frames, times)


def _qmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Quaternion products a * b of (..., 4) xyzw arrays."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz], axis=-1)


def _qrotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Vectors v (..., 3) rotated by unit quaternions q (..., 4) xyzw."""
    u, w = q[..., :3], q[..., 3:]
    c = 2.0 * np.cross(u, v)
    return v + w * c + np.cross(u, c)


class EngineBlend:
    """A game engine's pose blend: local rotations SLERPed (the shorter way), local translations lerped,
    then forward kinematics from the root (whose local transform is its world one)."""

    def __init__(self, parents, positions, rotations):
        self.topology = SkeletonTopology.from_parents(parents)
        translations, local = world_to_local(np.asarray(parents), positions, np.array(rotations))
        self.t0, self.t1 = translations
        q0, q1 = local
        dot = np.einsum("ij,ij->i", q0, q1)
        q1 = np.where(dot[:, None] < 0.0, -q1, q1)
        self.q0, self.q1 = q0, q1
        self.theta = np.arccos(np.clip(np.abs(dot), -1.0, 1.0))
        self.sin = np.sin(self.theta)

    def __call__(self, times: np.ndarray) -> np.ndarray:
        t = times[:, None]
        small = self.sin < 1e-9
        sin = np.where(small, 1.0, self.sin)
        w0 = np.where(small, 1.0 - t, np.sin((1.0 - t) * self.theta) / sin)
        w1 = np.where(small, t, np.sin(t * self.theta) / sin)
        local = w0[..., None] * self.q0 + w1[..., None] * self.q1
        local /= np.linalg.norm(local, axis=-1, keepdims=True)
        trans = (1.0 - t)[..., None] * self.t0 + t[..., None] * self.t1
        topo = self.topology
        world, out = np.empty_like(local), np.empty_like(trans)
        world[:, topo.root], out[:, topo.root] = local[:, topo.root], trans[:, topo.root]
        parents = topo.parents
        for _, joints in topo.levels:
            p = parents[joints]
            world[:, joints] = _qmul(world[:, p], local[:, joints])
            out[:, joints] = out[:, p] + _qrotate(world[:, p], trans[:, joints])
        return out


def morphs(parents, positions, rotations):
    """method -> a callable times (T,) -> frames (T, n, 3)."""
    p0, p1 = positions
    return {
        "shapespace": SkeletonMorph(parents, p0, p1, rotations0=rotations[0], rotations1=rotations[1]),
        "shapespace, positions only": SkeletonMorph(parents, p0, p1),
        "per-bone SLERP (paper)": PerBoneSlerp(parents, p0, p1),
        "engine blend": EngineBlend(parents, positions, rotations),
    }


# -- the figures --------------------------------------------------------------------------------------

def _bone_groups(parents: np.ndarray, positions: np.ndarray):
    """(topology, bones nonzero in both poses grouped by the joint they leave through zero-length
    bones: anchor -> child joints, anchors in depth-first order)."""
    topo = SkeletonTopology.from_parents(parents)
    bones = topo.bones
    lengths = np.linalg.norm(positions[:, bones] - positions[:, parents[bones]], axis=2)  # (2, b)
    scale = float(lengths.max())
    zero = lengths <= 1e-12 * scale
    anchor = anchors(parents, bones, zero[0] & zero[1])
    groups: dict[int, list[int]] = {}
    for i in np.flatnonzero(~zero[0] & ~zero[1]).tolist():
        groups.setdefault(int(anchor[i]), []).append(int(bones[i]))
    return topo, groups


def _angles(frames: np.ndarray, parents: np.ndarray, a: int, b: int) -> np.ndarray:
    u = frames[:, a] - frames[:, parents[a]]
    v = frames[:, b] - frames[:, parents[b]]
    return np.arctan2(np.linalg.norm(np.cross(u, v), axis=-1), np.einsum("ti,ti->t", u, v))


def rigid_angle_change(parents, positions, frames) -> float | None:
    """Degrees (module docstring); None when the rig has no rigid pair."""
    _, groups = _bone_groups(parents, positions)
    worst = None
    for children in groups.values():
        for i, a in enumerate(children):
            for b in children[i + 1:]:
                ends = _angles(positions, parents, a, b)
                if abs(ends[1] - ends[0]) >= RIGID:
                    continue
                angle = _angles(frames, parents, a, b)
                out = np.maximum(angle - ends.max(), ends.min() - angle).max()
                worst = max(worst or 0.0, float(np.degrees(max(out, 0.0))))
    return worst


def spin(parents, positions, frames) -> float | None:
    """Degrees (module docstring); None when no joint has two bones that move rigidly."""
    topo, groups = _bone_groups(parents, positions)
    for joint in [topo.root] + topo.bones.tolist():  # depth-first: the first found is nearest the root
        children = rigid_subset(parents, positions, groups.get(joint, []))
        if len(children) >= 2:
            break
    else:
        return None
    children = np.array(children)

    def directions(pose):
        d = pose[children] - pose[parents[children]]
        return d / np.linalg.norm(d, axis=1, keepdims=True)

    rest = directions(positions[0])
    half = Rotation.align_vectors(directions(frames[len(frames) // 2]), rest)[0]
    end = Rotation.align_vectors(directions(frames[-1]), rest)[0]
    halfway = Rotation.from_rotvec(0.5 * end.as_rotvec())
    return float(np.degrees((half * halfway.inv()).magnitude()))


def rigid_subset(parents, positions, children: list[int]) -> list[int]:
    """The largest set of `children` (bones leaving one joint) whose angles to each other change by
    less than `RIGID` between the poses: CMU's hips carry both thighs, not the lower back."""
    def rigid(a, b):
        ends = _angles(positions, parents, a, b)
        return abs(ends[1] - ends[0]) < RIGID
    for size in range(len(children), 1, -1):
        for subset in itertools.combinations(children, size):
            if all(rigid(a, b) for a, b in itertools.combinations(subset, 2)):
                return list(subset)
    return []


def length_error(parents, positions, frames) -> float:
    """Largest |length(t) - lerp| over bones and times, over the largest bone length."""
    topo = SkeletonTopology.from_parents(parents)
    bones = topo.bones
    ends = np.linalg.norm(positions[:, bones] - positions[:, parents[bones]], axis=2)
    got = np.linalg.norm(frames[:, bones] - frames[:, parents[bones]], axis=2)
    want = (1.0 - TIMES)[:, None] * ends[0] + TIMES[:, None] * ends[1]
    return float(np.abs(got - want).max() / ends.max())


def rows():
    out = []
    for label, parents, positions, rotations in rigs():
        for method, morph in morphs(parents, positions, rotations).items():
            frames = morph(TIMES)
            seconds, _ = best_of(lambda: morph(TIMED))
            out.append((label, parents.shape[0], method, rigid_angle_change(parents, positions, frames),
                        spin(parents, positions, frames), length_error(parents, positions, frames),
                        seconds / TIMED.size * 1e6))
    return out


def figure(x: float | None) -> str:
    """A figure as the table prints it: the same in every run (rounding-level values, below 1e-9, with
    two digits; `tests/test_bench_commands.py` counts both below 1e-12 as equal)."""
    if x is None:
        return "-"
    if abs(x) < 1e-9:
        return f"{x:.1e}"
    return f"{x:.3g}"


def main() -> None:
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    warmup.warm_up()  # load (or compile) the kernels first, so the first row does not pay for it
    print(f"Measured on: {machine.describe()}\n")
    print("| rig | joints | method | rigid-angle change (deg) | spin at t=1/2 (deg) | bone-length error | frame (us) |")
    print("|---|---:|---|---:|---:|---:|---:|")
    for label, n, method, rigid, turn, lengths, us in rows():
        print(f"| {label} | {n} | {method} | {figure(rigid)} | {figure(turn)} | {figure(lengths)} | {us:.1f} |")


if __name__ == "__main__":
    main()
