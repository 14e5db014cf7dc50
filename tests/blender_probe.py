"""Run by a Python that has Blender's ``bpy`` (tests/test_blender.py): import one exported file into an empty
scene and print what Blender made of it, as one ``PROBE {json}`` line.

    python-with-bpy tests/blender_probe.py FILE [+FILE ...] [NAME ...]

FILE is a ``.glb``, ``.usda``/``.usdc``/``.usdz`` or ``.bvh``; each ``+FILE`` is imported after it into the
same scene (two characters side by side); each NAME an object or a bone (``armature:bone``) whose world
position is reported at every frame of the scene's range (or, for a file that leaves the scene's range
alone, of its first action's).
"""

import json
import sys

import bpy


def import_file(path: str) -> None:
    if path.endswith(".glb") or path.endswith(".gltf"):
        bpy.ops.import_scene.gltf(filepath=path)
    elif path.endswith(".bvh"):
        bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
    else:
        bpy.ops.wm.usd_import(filepath=path, set_frame_range=True)


def colour(material) -> list[float] | None:
    if material.use_nodes:
        for node in material.node_tree.nodes:
            if node.type == "BSDF_PRINCIPLED":
                return [round(v, 6) for v in node.inputs["Base Color"].default_value]
    return None


def world_position(name: str):
    if ":" in name:
        armature, bone = name.split(":", 1)
        obj = bpy.data.objects[armature]
        return list(obj.matrix_world @ obj.pose.bones[bone].head)
    return list(bpy.data.objects[name].matrix_world.to_translation())


def main() -> None:
    path, rest = sys.argv[1], sys.argv[2:]
    also, names = [a[1:] for a in rest if a.startswith("+")], [a for a in rest if not a.startswith("+")]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    for each in (path, *also):
        import_file(each)
    scene = bpy.context.scene
    actions = [{"name": a.name, "range": [int(round(v)) for v in a.frame_range]} for a in bpy.data.actions]
    frames = (range(scene.frame_start, scene.frame_end + 1) if not actions or path.endswith((".usda", ".usdc", ".usdz",
                                                                                              ".bvh"))
              else range(actions[0]["range"][0], actions[0]["range"][1] + 1))
    paths = {name: [] for name in names}
    for f in frames:
        scene.frame_set(f)
        for name in names:
            paths[name].append(world_position(name))
    out = {
        "scene_frames": [scene.frame_start, scene.frame_end],
        "fps": scene.render.fps / scene.render.fps_base,
        "objects": {o.name: {"type": o.type, "parent": o.parent.name if o.parent else None,
                             "materials": [s.material.name for s in o.material_slots if s.material]}
                    for o in bpy.data.objects},
        "armatures": {a.name: [b.name for b in a.bones] for a in bpy.data.armatures},
        "actions": actions,
        "materials": {m.name: colour(m) for m in bpy.data.materials},
        "frames": list(frames),
        "paths": paths,
    }
    print("PROBE " + json.dumps(out))


main()
