"""Imports a .glb into Blender with its own glTF importer and checks the actors it made.

    blender --background --factory-startup --python-exit-code 1 \
        --python blender_import_glb.py -- FILE.glb ACTOR:BONES:X,Y,Z [ACTOR:BONES:X,Y,Z ...]

For each ACTOR: an armature object of that name with BONES bones and an animation action; a mesh
object ACTOR_body deformed by it (an Armature modifier); and, at the action's last frame, the root
bone's head at X,Y,Z (metres, glTF axes: Y up), within 1 mm. Any failure raises, and
--python-exit-code 1 turns that into a non-zero exit.
"""

import sys
import warnings

import numpy

# Blender 3.4's glTF importer still uses numpy.bool, which NumPy 1.24 (Debian bookworm's) removed.
# It was an alias of the builtin: restore the alias in this process; Blender is left untouched.
# (Asking NumPy 1.24 for the name warns that it may come back as a NumPy type: silence that.)
with warnings.catch_warnings():
    warnings.simplefilter("ignore", FutureWarning)
    if not hasattr(numpy, "bool"):
        numpy.bool = bool

import bpy  # noqa: E402  (after the NumPy alias, which the importer needs at import time)

kTolerance = 1e-3  # [m]


def check_actor(spec):
    name, bones, position = spec.split(":")
    expected = [float(v) for v in position.split(",")]
    armature = bpy.data.objects.get(name)
    if armature is None or armature.type != "ARMATURE":
        raise RuntimeError(f"no armature object '{name}'; objects: "
                           + ", ".join(sorted(o.name for o in bpy.data.objects)))
    if len(armature.data.bones) != int(bones):
        raise RuntimeError(f"{name}: expected {bones} bones, got {len(armature.data.bones)}")
    action = armature.animation_data.action if armature.animation_data else None
    if action is None:
        raise RuntimeError(f"{name}: the armature has no action")
    body = bpy.data.objects.get(name + "_body")
    if body is None or not any(m.type == "ARMATURE" and m.object == armature
                               for m in body.modifiers):
        raise RuntimeError(f"{name}: no mesh '{name}_body' deformed by the armature")

    last = action.frame_range[1]
    bpy.context.scene.frame_set(int(last), subframe=last - int(last))
    root = next(b for b in armature.pose.bones if b.parent is None)
    head = armature.matrix_world @ root.head
    # Blender is Z up: glTF (x, y, z) is Blender (x, -z, y).
    got = [head.x, head.z, -head.y]
    print(f"blender_import_glb: {name}: {len(armature.data.bones)} bones, action "
          f"'{action.name}' {action.frame_range[0]:g}..{last:g}, root at "
          + ", ".join(f"{v:.4f}" for v in got))
    if max(abs(g - e) for g, e in zip(got, expected)) > kTolerance:
        raise RuntimeError(f"{name}: root at the last frame is {got}, expected {expected}")


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if len(args) < 1:
        raise SystemExit("usage: blender ... --python blender_import_glb.py -- FILE.glb "
                         "[ACTOR:BONES:X,Y,Z ...]")
    result = bpy.ops.import_scene.gltf(filepath=args[0])
    if result != {"FINISHED"}:
        raise RuntimeError(f"{args[0]}: the glTF importer returned {result}")
    for spec in args[1:]:
        check_actor(spec)


main(sys.argv)
