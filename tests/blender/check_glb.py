"""Blender's side of tests/test_blender_roundtrip.py: import GLBs with Blender's own glTF importer
(``io_scene_gltf2``, through PyPI ``bpy``), play one animation of each and write what Blender
evaluates as JSON (a file: the importer logs on stdout).

Run with the Blender virtual environment's interpreter (tests/blender/requirements.txt), never the
project's: ``python check_glb.py REQUESTS.json ANSWERS.json``. The request is a list of
``{"path", "kind": "mesh"|"skeleton", "animation", "fps", "times": [seconds...]}``; each GLB is
imported into an empty scene whose frame rate is ``fps``, so glTF time t is Blender frame t * fps.
Only the action named ``animation`` plays (every NLA track the importer made is muted), and the
scene is set to each time in turn (whole frame plus subframe).

mesh:     the first mesh object with shape keys: its evaluated vertex coordinates (mesh space,
          shape keys applied, Blender's Z-up axes) at each time, the names of its shape keys, and
          each face corner's vertex and normal at the first time.
skeleton: the armature: the world position of each pose bone's head at each time, by bone name.

Each answer also carries what arrived with the file: material names, images (name, pixel size,
packed or not, whether some material's node tree samples it), the action names, the frames of the
played action's keyframes (first curve) and its fcurve interpolations. Exit status 2 when the
importer fails or the animation is missing.
"""

from __future__ import annotations

import json
import math
import sys

import bpy


def reset(fps: float) -> bpy.types.Scene:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = max(1, round(fps))
    scene.render.fps_base = scene.render.fps / fps
    return scene


def play_only(owner, action: bpy.types.Action) -> None:
    """Make `action` the owner's active action (its first slot) with every NLA track muted."""
    data = owner.animation_data or owner.animation_data_create()
    for track in data.nla_tracks:
        track.mute = True
    data.action = action
    if data.action_slot is None and len(action.slots):
        data.action_slot = action.slots[0]


def curve_report(action: bpy.types.Action) -> dict:
    curves = [c for layer in action.layers for strip in layer.strips for bag in strip.channelbags
              for c in bag.fcurves]
    return {"keys": [p.co[0] for p in curves[0].keyframe_points] if curves else [],
            "interpolations": sorted({p.interpolation for c in curves for p in c.keyframe_points})}


def mesh_positions(scene, obj, times: list[float], fps: float) -> list:
    out = []
    for t in times:
        set_time(scene, t, fps)
        evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
        mesh = evaluated.to_mesh()
        out.append([list(v.co) for v in mesh.vertices])
        evaluated.to_mesh_clear()
    return out


def corner_normals(scene, obj, seconds: float, fps: float) -> tuple[list, list]:
    """Each face corner's vertex index and its normal (what shading uses) at `seconds`."""
    set_time(scene, seconds, fps)
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    vertices = [corner.vertex_index for corner in mesh.loops]
    normals = [list(n.vector) for n in mesh.corner_normals]
    evaluated.to_mesh_clear()
    return vertices, normals


def bone_heads(scene, armature, times: list[float], fps: float) -> dict:
    out: dict[str, list] = {bone.name: [] for bone in armature.pose.bones}
    for t in times:
        set_time(scene, t, fps)
        bpy.context.view_layer.update()
        world = armature.matrix_world
        for bone in armature.pose.bones:
            out[bone.name].append(list(world @ bone.head))
    return out


def set_time(scene, seconds: float, fps: float) -> None:
    frame = seconds * fps
    whole = math.floor(frame)
    scene.frame_set(whole, subframe=frame - whole)


def images_report() -> list[dict]:
    used = {node.image.name for m in bpy.data.materials if m.node_tree
            for node in m.node_tree.nodes if node.type == "TEX_IMAGE" and node.image is not None}
    return [{"name": i.name, "size": list(i.size), "packed": i.packed_file is not None, "sampled": i.name in used}
            for i in bpy.data.images]


def check(request: dict) -> dict:
    scene = reset(request["fps"])
    if bpy.ops.import_scene.gltf(filepath=request["path"]) != {"FINISHED"}:
        raise SystemExit(f"the importer did not finish {request['path']}")
    name = request["animation"]
    action = bpy.data.actions.get(name)
    if action is None:
        print(f"no action named {name}; the actions are {[a.name for a in bpy.data.actions]}", file=sys.stderr)
        raise SystemExit(2)
    answer = {"path": request["path"], "actions": sorted(a.name for a in bpy.data.actions),
              "materials": sorted(m.name for m in bpy.data.materials), "images": images_report(),
              **curve_report(action)}
    if request["kind"] == "mesh":
        obj = next(o for o in scene.objects if o.type == "MESH" and o.data.shape_keys is not None)
        play_only(obj.data.shape_keys, action)
        answer["shape_keys"] = [k.name for k in obj.data.shape_keys.key_blocks]
        answer["frames"] = mesh_positions(scene, obj, request["times"], request["fps"])
        answer["corner_vertices"], answer["corner_normals"] = corner_normals(scene, obj, request["times"][0],
                                                                             request["fps"])
    else:
        armature = next(o for o in scene.objects if o.type == "ARMATURE")
        play_only(armature, action)
        answer["bones"] = bone_heads(scene, armature, request["times"], request["fps"])
    return answer


def main() -> int:
    if len(sys.argv) != 3:
        print("usage: python check_glb.py REQUESTS.json ANSWERS.json", file=sys.stderr)
        return 2
    with open(sys.argv[1], encoding="utf-8") as f:
        requests = json.load(f)
    answers = [check(r) for r in requests]
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        json.dump(answers, f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
