"""Imports a BVH file into Blender and checks what Blender made of it.

    blender --background --factory-startup --python-exit-code 1 \
        --python blender_import_bvh.py -- FILE.bvh EXPECTED_BONES EXPECTED_FRAMES

Blender's own importer is the consumer animators use, so a file it reads with the right number of
bones (one per ROOT/JOINT; End Sites are not bones) and an action spanning the right number of frames
is a file animators can use. Any failure raises, and --python-exit-code 1 turns that into a non-zero
exit (without it Blender exits 0 even when the script fails).
"""

import builtins
import sys

import bpy


def _open_without_universal_newlines():
    """Blender 3.4's BVH importer opens files with mode 'rU', which its Python 3.11 rejects ('U' was
    removed). Drop the 'U' from any mode passed to open(); the installed Blender is left untouched."""
    original_open = builtins.open

    def patched_open(file, mode="r", *args, **kwargs):
        if isinstance(mode, str) and "U" in mode:
            mode = mode.replace("U", "") or "r"
        return original_open(file, mode, *args, **kwargs)

    builtins.open = patched_open


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if len(args) != 3:
        raise SystemExit("usage: blender ... --python blender_import_bvh.py -- "
                         "FILE.bvh EXPECTED_BONES EXPECTED_FRAMES")
    path, expected_bones, expected_frames = args[0], int(args[1]), int(args[2])

    _open_without_universal_newlines()
    result = bpy.ops.import_anim.bvh(filepath=path, rotate_mode="NATIVE", axis_forward="-Z",
                                     axis_up="Y", global_scale=1.0)
    if result != {"FINISHED"}:
        raise RuntimeError(f"{path}: the BVH importer returned {result}")

    armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
    if len(armatures) != 1:
        raise RuntimeError(f"{path}: expected 1 armature, got {len(armatures)}")
    armature = armatures[0]
    bones = len(armature.data.bones)
    # The action's range, not the scene's: the scene keeps its default 1..250.
    action = armature.animation_data.action if armature.animation_data else None
    if action is None:
        raise RuntimeError(f"{path}: the armature has no action")
    first, last = action.frame_range
    frames = int(round(last - first)) + 1
    print(f"blender_import_bvh: {path}: {bones} bones, frames {first:g}..{last:g} ({frames})")
    if bones != expected_bones:
        raise RuntimeError(f"{path}: expected {expected_bones} bones, got {bones}: "
                           + ", ".join(b.name for b in armature.data.bones))
    if frames != expected_frames:
        raise RuntimeError(f"{path}: expected {expected_frames} frames, got {frames} "
                           f"(action frame_range {first:g}..{last:g})")


main(sys.argv)
