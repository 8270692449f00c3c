"""Makes the FBX and Collada fixtures in data/fbx/ from BVH clips, with Debian's Blender 3.4.

    blender --background --factory-startup --python data/fbx/make_fixtures.py

Each clip is imported by Blender's BVH importer (io_anim_bvh) into an armature and written by
its FBX exporter (io_scene_fbx, binary FBX 7.4: Blender 3.4 writes no ASCII FBX) and, for some
clips, its Collada exporter. The options are spelled out below, so that the files can be made
again exactly; docs/file_formats.md and data/README.md say what each file holds. The shared clips
(../shared/data/bvh) are used when that folder is present; their fixtures are committed.
"""
import builtins
import os
import sys

import bpy
import io_anim_bvh.import_bvh

# Debian's Blender 3.4 runs on Python 3.11, which no longer has the 'U' mode io_anim_bvh opens
# BVH files with (`open(path, 'rU')` fails): the importer's module is given an `open` without it.
io_anim_bvh.import_bvh.open = lambda path, mode="r", *a, **k: builtins.open(path, mode.replace("U", ""), *a, **k)

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.dirname(HERE)
SHARED = os.path.join(os.path.dirname(os.path.dirname(DATA)), "shared", "data", "bvh")

# (BVH path, fixture stem, write Collada too, bake the animation)
CLIPS = [
    (os.path.join(DATA, "bvh", "walk01.bvh"), "walk01", True, True),
    (os.path.join(DATA, "bvh", "cmu_walk.bvh"), "cmu_walk", False, True),
    (os.path.join(SHARED, "pybvh__bvh_test2.bvh"), "pybvh_test2", True, True),
    # A rig with no animation at all (no take): what the converters refuse.
    (os.path.join(DATA, "bvh", "mixamo_tpose.bvh"), "mixamo_tpose_static", False, False),
]

BVH_IMPORT = dict(
    target="ARMATURE",
    global_scale=1.0,  # one BVH unit is one Blender unit (a metre)
    frame_start=1,
    use_fps_scale=False,  # one BVH frame is one Blender frame
    update_scene_fps=True,  # the scene's rate is the file's (Blender rounds it: see fps_base)
    update_scene_duration=True,
    use_cyclic=False,
    rotate_mode="NATIVE",  # each bone keeps its BVH rotation order
    axis_forward="-Z",
    axis_up="Y",  # BVH is Y-up; Blender is Z-up
)

FBX_EXPORT = dict(
    use_selection=False,
    object_types={"ARMATURE"},
    global_scale=1.0,
    apply_unit_scale=True,  # Blender metres become FBX centimetres (numbers × 100, UnitScaleFactor 1)
    apply_scale_options="FBX_SCALE_NONE",
    axis_forward="-Z",
    axis_up="Y",
    bake_space_transform=False,
    add_leaf_bones=False,  # no extra "_end" bones
    primary_bone_axis="Y",
    secondary_bone_axis="X",
    use_armature_deform_only=False,
    armature_nodetype="NULL",
    bake_anim=True,
    bake_anim_use_all_bones=True,
    bake_anim_use_nla_strips=False,
    bake_anim_use_all_actions=False,
    bake_anim_force_startend_keying=True,
    bake_anim_step=1.0,
    bake_anim_simplify_factor=0.0,  # a key at every frame (no curve simplification)
)

DAE_EXPORT = dict(
    selected=False,
    include_children=False,
    include_armatures=True,
    include_animations=True,
    include_all_actions=False,
    export_animation_type_selection="sample",
    sampling_rate=1,
    keep_smooth_curves=False,
    keep_keyframes=False,
    keep_flat_curves=True,
    export_animation_transformation_type_selection="matrix",
    deform_bones_only=False,
    open_sim=False,
    limit_precision=False,
    apply_global_orientation=False,  # the file says Z_UP, as Blender's scene is
)


def make(bvh, stem, collada, animated):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_anim.bvh(filepath=bvh, **BVH_IMPORT)
    scene = bpy.context.scene
    # The importer only ever extends the scene's range (from Blender's default 1..250): the
    # range is set to the action's, one frame per BVH frame.
    armature = bpy.context.object
    action = armature.animation_data.action
    scene.frame_start, scene.frame_end = (int(round(f)) for f in action.frame_range)
    # Both exporters write each node's static transform as the pose at the current frame, not
    # the armature's rest. The rest pose is keyed at the frame before the first (outside the
    # range they bake) and made current, so that the nodes hold the rest pose: the BVH's zero pose.
    rest_frame = scene.frame_start - 1
    for bone in armature.pose.bones:
        bone.location = (0, 0, 0)
        bone.rotation_euler = (0, 0, 0)
        bone.rotation_quaternion = (1, 0, 0, 0)
        bone.keyframe_insert("location", frame=rest_frame)
        bone.keyframe_insert("rotation_quaternion" if bone.rotation_mode == "QUATERNION" else "rotation_euler",
                             frame=rest_frame)
    scene.frame_set(rest_frame)
    print(f"{stem}: frames {scene.frame_start}..{scene.frame_end}, fps {scene.render.fps}/{scene.render.fps_base}")
    bpy.ops.export_scene.fbx(filepath=os.path.join(HERE, stem + ".fbx"), **dict(FBX_EXPORT, bake_anim=animated))
    if collada:
        bpy.ops.wm.collada_export(filepath=os.path.join(HERE, stem + ".dae"), **DAE_EXPORT)


def main():
    print("Blender", bpy.app.version_string)
    for bvh, stem, collada, animated in CLIPS:
        if not os.path.exists(bvh):
            print(f"{stem}: {bvh} is absent; its fixtures are left as they are", file=sys.stderr)
            continue
        make(bvh, stem, collada, animated)


main()
