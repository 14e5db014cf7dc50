"""Import an exported glTF into Blender (headless) and compare every link's world transform with the simulation.

    python tools/check_blender.py CONTROLLER.sexp --goal 0.2 --goal 0.35 [--blender blender]

Needs Blender on the PATH with numpy importable by its Python (Debian: ``apt-get install
blender python3-numpy``).  Blender's own glTF importer converts Y-up back to Z-up, so the
objects' world matrices must equal the recorded link frames; this prints the worst error
per clip and exits 1 above 1e-5 m / 1e-5 rad.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

INSIDE_BLENDER = r'''
import bpy, json, math, sys, mathutils
glb, ref_path = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
ref = json.load(open(ref_path))
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = round(ref["fps"]), round(ref["fps"]) / ref["fps"]
out = []
for clip in ref["clips"]:
    for obj in bpy.data.objects:
        action = bpy.data.actions.get(f"{clip['name']}_{obj.name}")
        if action is not None:
            obj.animation_data.action = action
    worst_p = worst_a = 0.0
    for f, (frame_pos, frame_quat) in enumerate(zip(clip["pos"], clip["quat"])):
        scene.frame_set(f)
        for link, p, (x, y, z, w) in zip(ref["links"], frame_pos, frame_quat):
            m = bpy.data.objects[link].matrix_world
            worst_p = max(worst_p, math.dist(m.to_translation(), p))
            r = mathutils.Quaternion((w, x, y, z)).rotation_difference(m.to_quaternion())
            worst_a = max(worst_a, 2 * math.atan2(math.sqrt(r.x ** 2 + r.y ** 2 + r.z ** 2), abs(r.w)))
    out.append({"clip": clip["name"], "position": worst_p, "angle": worst_a})
print("LUXOGP-RESULT " + json.dumps(out))
'''


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("controller", type=Path)
    parser.add_argument("--goal", type=float, action="append", required=True)
    parser.add_argument("--blender", default="blender")
    args = parser.parse_args()
    blender = shutil.which(args.blender)
    if blender is None:
        print(f"no '{args.blender}' on the PATH", file=sys.stderr)
        return 2

    from luxogp.api import load_controller
    from luxogp.export import export, record_motions
    from luxogp.export.gltf import node_name

    motions = record_motions(load_controller(args.controller), args.goal)
    with tempfile.TemporaryDirectory() as tmp:
        glb = Path(tmp) / "motion.glb"
        export(motions, glb)
        ref = Path(tmp) / "reference.json"
        ref.write_text(json.dumps({
            "fps": motions[0].fps, "links": [node_name(motions[0].character.name, link) for link in motions[0].links],
            "clips": [{"name": m.name, "pos": m.world_pos.tolist(), "quat": m.world_quat.tolist()} for m in motions],
        }))
        script = Path(tmp) / "inside_blender.py"
        script.write_text(INSIDE_BLENDER)
        proc = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python", str(script),
                               "--", str(glb), str(ref)], capture_output=True, text=True, timeout=600)
    lines = [line for line in proc.stdout.splitlines() if line.startswith("LUXOGP-RESULT ")]
    if proc.returncode != 0 or not lines:
        print(proc.stdout[-2000:], proc.stderr[-2000:], sep="\n", file=sys.stderr)
        return 2
    ok = True
    for r in json.loads(lines[-1].split(" ", 1)[1]):
        good = r["position"] <= 1e-5 and r["angle"] <= 1e-5
        ok &= good
        print(f"{r['clip']}: worst position error {r['position']:.2e} m, worst rotation error {r['angle']:.2e} rad"
              f"  {'ok' if good else 'TOO LARGE'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
