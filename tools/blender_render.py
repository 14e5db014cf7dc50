"""Render an exported file as Blender imports it: Blender's own importer, a camera, a sun and Cycles on the CPU.

Run it with a Python that has Blender's ``bpy`` module (the package registry's; see the README's test
section for its venv):

    .venv-blender/bin/python tools/blender_render.py lamp.glb --frame 40 -o docs/images/blender_import.png

It imports FILE (``.glb``, ``.usda``, ``.bvh``) into an empty scene, goes to the frame, points a camera at
the character from the side and a little above, and writes the picture: what a studio sees after File >
Import, without Blender's interface.
"""

from __future__ import annotations

import argparse
import math
import sys


def main(argv=None) -> int:
    import bpy
    from mathutils import Vector

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("file")
    ap.add_argument("--frame", type=int, default=0)
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--size", type=int, nargs=2, default=(960, 540))
    ap.add_argument("--samples", type=int, default=32)
    args = ap.parse_args(argv)

    bpy.ops.wm.read_factory_settings(use_empty=True)
    if args.file.endswith((".glb", ".gltf")):
        bpy.ops.import_scene.gltf(filepath=args.file)
    elif args.file.endswith(".bvh"):
        bpy.ops.import_anim.bvh(filepath=args.file)
    else:
        bpy.ops.wm.usd_import(filepath=args.file)
    scene = bpy.context.scene
    scene.frame_set(args.frame)
    bpy.context.view_layer.update()

    # the glTF importer's bone shapes are meshes too: not drawn in a render
    shapes = {b.custom_shape.name for o in scene.objects if o.pose for b in o.pose.bones if b.custom_shape}
    for name in shapes:
        scene.objects[name].hide_render = True
    # the character's box: every mesh but the ground, the goal marker and the bone shapes
    character = [o for o in scene.objects if o.type == "MESH" and o.name not in shapes
                 and not o.name.startswith(("Ground", "GoalMarker"))]
    points = [o.matrix_world @ Vector(c) for o in character for c in o.bound_box]
    if not points:
        print("blender_render: nothing to look at (no mesh but the ground)", file=sys.stderr)
        return 2
    low = Vector(tuple(min(p[i] for p in points) for i in range(3)))
    high = Vector(tuple(max(p[i] for p in points) for i in range(3)))
    centre, size = (low + high) / 2, max((high - low).length, 0.2)

    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    camera.location = centre + Vector((0.6 * size, -2.2 * size, 0.7 * size))
    camera.rotation_euler = (centre - camera.location).to_track_quat("-Z", "Y").to_euler()
    scene.camera = camera
    sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", type="SUN"))
    sun.data.energy = 3.0
    sun.rotation_euler = (math.radians(50), math.radians(10), math.radians(30))
    scene.collection.objects.link(sun)
    world = bpy.data.worlds.new("World")
    world.color = (0.35, 0.37, 0.4)
    scene.world = world

    scene.view_settings.view_transform = "Standard"  # the URDF's colours as they are, not tone-mapped
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = args.samples
    scene.render.resolution_x, scene.render.resolution_y = args.size
    scene.render.resolution_percentage = 100
    scene.render.filepath = args.out
    scene.render.image_settings.file_format = "PNG"
    bpy.ops.render.render(write_still=True)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
