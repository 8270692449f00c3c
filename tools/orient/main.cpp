// orient: the command-line tool. Subcommands live in their own files.
#include "bvh.hpp"
#include "gltf.hpp"
#include "ik.hpp"
#include "convert.hpp"
#include "demo.hpp"
#include "fbx.hpp"
#include "interpolate.hpp"

#include <orient/version.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
    CLI::App app{"orient — 3D orientations: every representation, exact conversions, interpolation"};
    app.set_version_flag("--version", std::string("orient ") + ORIENT_VERSION_STRING);
    app.require_subcommand(1);

    orient::cli::DemoOptions demo_opt;
    auto* demo =
        app.add_subcommand("demo",
                           "A tour: a motion-capture clip end to end (outputs in a folder), then every representation, "
                           "gimbal lock and interpolation");
    demo->add_option("--clip", demo_opt.clip,
                     "The BVH clip to tour (default: the bundled CMU walk, share/orient/cmu_walk.bvh beside the "
                     "executable's folder)");
    demo->add_option("--out", demo_opt.out, "The folder for the outputs (default: orient-demo)");

    orient::cli::ConvertOptions conv;
    auto* convert = app.add_subcommand(
        "convert",
        "Convert rotations (or rigid transforms) between representations: the VALUES given, or one per line of "
        "standard input");
    convert
        ->add_option("--from", conv.from,
                     "Input representation: wxyz (quat), xyzw, matrix, axis-angle, rotvec, mrp, euler:SEQ, another "
                     "tool's (ros:rpy, unity, ...); rigid transforms: matrix4, dualquat[:xyzw], exp-coords, "
                     "pose[:xyzw]")
        ->required();
    convert->add_option("--to", conv.to, "Output representation(s), comma-separated, printed in that order")
        ->required();
    convert->add_flag(
        "--degrees", conv.degrees,
        "Euler angles, the axis-angle angle and the rotation-vector length in degrees (input and output)");
    convert->add_option("--precision", conv.precision,
                        "Print N significant digits (default: the shortest text that reads back exactly)");
    convert->add_flag("--json", conv.json, "One JSON object per rotation, keyed by representation");
    convert->add_flag("--canonical", conv.canonical, "Print quaternions with w >= 0");
    convert->add_flag("--orthonormalize", conv.orthonormalize,
                      "Replace an input matrix by its nearest rotation (reflections are still errors)");
    convert->add_option("--tolerance", conv.tolerance,
                        "Largest accepted entry of |M^T M - I| for input matrices (default 1e-6)");
    convert->add_flag("--quiet-lock", conv.quiet_lock,
                      "No note on standard error when a text Euler output is at (or near) gimbal lock (JSON "
                      "carries \"gimbal_lock\" always)");
    convert->add_option("--lock-degrees", conv.lock_degrees,
                        "Flag Euler outputs whose middle angle is within D degrees of its singularity: a note on "
                        "standard error (text), \"near_gimbal_lock\", \"near_gimbal_lock_in\" and "
                        "\"lock_distance_degrees\" (JSON)");
    convert
        ->add_option("--on-error", conv.on_error,
                     "A row that cannot be read: skip (the default: reported on standard error, no output row, "
                     "exit 2 at the end), nan (reported, and a row of nan so that the rows stay aligned), or fail "
                     "(reported, and nothing read after it)")
        ->check(CLI::IsMember({"skip", "nan", "fail"}));
    convert->add_flag("--line-numbers", conv.line_numbers,
                      "Start each output row with its input line number (JSON: \"line\")");
    convert->add_option("--keep", conv.keep,
                        "Copy the first N fields of each row to the output, as text, before the converted values "
                        "(timestamps, ids; JSON: \"keep\"); the rotation is the fields after them");
    convert->add_option("--columns", conv.columns,
                        "The rotation's fields in a wider row, 1-based: 5-8 or 5,6,7,8 (default: those after --keep)");
    convert->add_flag("--header", conv.header,
                      "The input's first row is a header: skip it, and print one naming every output column "
                      "(the kept fields by the input header's names; not with --json)");
    convert->add_flag("--csv", conv.csv,
                      "Comma-separated values in and out (RFC 4180: fields in double quotes may hold commas)");
    convert->add_option("values", conv.values, "The numbers of one rotation (otherwise read from standard input)");

    orient::cli::InterpolateOptions interp;
    auto* interpolate = app.add_subcommand(
        "interpolate", "Sample a curve through (or near) key rotations: rotation, angular velocity and acceleration");
    interpolate
        ->add_option(
            "--method", interp.method,
            "slerp, nlerp, squad, bezier (a spline through the keys), bezier-curve (one Bézier curve, the keys "
            "its control points, over the first key's time to the last's), bspline (approximating: it covers "
            "the second key's time to the last but one's), spline or hermite; several, comma-separated "
            "(slerp,squad,spline), are printed one after another and drawn together")
        ->required();
    interpolate
        ->add_option("--keys", interp.keys,
                     "Key file, one key per line: [time] rotation [angular velocity for hermite]; - for "
                     "standard input. Without a time column the keys are at 0, 1, 2, ...; hermite without "
                     "velocities estimates them by central differences of the keys")
        ->required();
    interpolate->add_option("--from", interp.from, "Representation of the keys (as for convert; default wxyz)");
    interpolate->add_option("--times", interp.times, "Key times T0,T1,... (otherwise a leading time column)");
    auto* at = interpolate->add_option("--at", interp.at, "Sample times T,T,...");
    interpolate->add_option("--samples", interp.samples, "Number of evenly spaced samples (default 11)")->excludes(at);
    interpolate->add_flag("--degrees", interp.degrees, "Angles and angular rates in degrees");
    interpolate->add_flag("--json", interp.json, "One JSON object per sample");
    interpolate->add_flag("--header", interp.header,
                          "Start the text output with a line naming its columns (t, w x y z, the angular velocity "
                          "omega_*, the angular acceleration alpha_*)");
    interpolate->add_option("--svg", interp.svg,
                            "Draw the path of the body x axis and the angular speed, the key times marked, to this "
                            "file");
    interpolate->add_option("--svg-euler", interp.svg_euler,
                            "Also plot the Euler angles in this convention (euler:ZYX, ros:rpy, threejs:XYZ, …), "
                            "with the stretches near gimbal lock shaded and the ±180° wraps marked");
    interpolate->add_option("--lock-degrees", interp.lock_degrees,
                            "Near gimbal lock, for --svg-euler: within this many degrees (default 1)");
    interpolate->add_option("--start-velocity", interp.start_velocity,
                            "spline: angular velocity WX,WY,WZ (world frame) at the first key, or natural (zero "
                            "angular acceleration there; the default)");
    interpolate->add_option("--end-velocity", interp.end_velocity,
                            "spline: angular velocity WX,WY,WZ at the last key, or natural (the default)");
    interpolate->add_option("--show-construction", interp.construction,
                            "bezier, bezier-curve: de Casteljau's construction at time T (the controls and the "
                            "slerps between them), printed after the samples (--json: one more object) and drawn "
                            "in the --svg");

    using namespace orient::cli;
    auto* bvh_cmd =
        app.add_subcommand("bvh", "Motion-capture (BVH) files: report, convert, blend, pose, retarget, IK, export");
    bvh_cmd->require_subcommand(1);
    const auto input = [](CLI::App* c, BvhInput& in, const char* name, const char* what) {
        c->add_option(name, in.path, what)->required();
        c->add_flag("--lenient", in.lenient, "Accept a Frames: count that disagrees with the data (with a warning)");
    };
    const auto output = [](CLI::App* c, OutputFile& out, const char* name, const char* what) {
        c->add_option(name, out.path, what)->required();
        c->add_flag("--force", out.force, "Allow the output to be one of the inputs (replaced once complete)");
    };
    const auto resampling = [](CLI::App* c, Resampling& r, const char* what) {
        c->add_option("--fps", r.fps, what);
        c->add_option("--method", r.method,
                      "Interpolation between the input's frames when resampling: step, slerp, nlerp, squad, bezier or "
                      "spline (default slerp)");
    };

    BvhInfoOptions info;
    auto* bvh_info = bvh_cmd->add_subcommand(
        "info",
        "Joints, hierarchy, channel orders, frames, frame time, and per joint: frames near gimbal lock and "
        "Euler discontinuities");
    input(bvh_info, info.input, "FILE", "The BVH file");
    bvh_info->add_flag("--json", info.json, "One JSON document");
    bvh_info->add_option("--lock-degrees", info.lock_degrees,
                         "Count a frame as near gimbal lock within this many degrees of the singularity (default 1)");

    BvhConvertOptions conv_bvh;
    auto* bvh_convert = bvh_cmd->add_subcommand(
        "convert", "Rewrite a BVH: another rotation order, another frame rate, continuous Euler angles");
    input(bvh_convert, conv_bvh.input, "IN", "The BVH file to read");
    output(bvh_convert, conv_bvh.output, "OUT", "The BVH file to write (replaced only once complete)");
    bvh_convert->add_option("--order", conv_bvh.order,
                            "Rotation order for every joint (ZXY), and/or for single joints (Hips=ZYX,LeftArm=XZY); "
                            "default: keep each joint's");
    resampling(bvh_convert, conv_bvh.resampling,
               "Frame rate of the output (default: the input's frames, one to one; the whole duration is kept), "
               "or 'nominal': the whole or NTSC rate the input's rounded Frame Time stands for (0.033333: 30), "
               "its frames kept");
    bvh_convert->add_option("--frames", conv_bvh.frames,
                            "Keep frames A:B only, that is A to B − 1 (either may be left out: 10:, :20)");
    bvh_convert->add_flag("--filter-euler", conv_bvh.filter_euler,
                          "Make every joint's Euler angles continuous over time");
    bvh_convert->add_option("--precision", conv_bvh.precision, "Significant digits (default: shortest exact)");

    BvhBlendOptions blend;
    auto* bvh_blend = bvh_cmd->add_subcommand("blend", "Blend two clips of the same skeleton, frame by frame");
    input(bvh_blend, blend.a, "A", "The base clip (its frames and duration are the output's)");
    bvh_blend->add_option("B", blend.b.path, "The clip blended in")->required();
    output(bvh_blend, blend.output, "OUT", "The BVH file to write");
    bvh_blend->add_option("--weight", blend.weight, "B's weight, 0 to 1")->required();
    bvh_blend->add_option("--mask", blend.mask, "Blend only these joints (comma-separated) and the joints below them");
    bvh_blend->add_option("--method", blend.method, "Interpolation of each clip between its frames (default slerp)");
    bvh_blend->add_flag("--filter-euler", blend.filter_euler, "Make every joint's Euler angles continuous over time");
    bvh_blend->add_option("--precision", blend.precision, "Significant digits (default: shortest exact)");

    BvhPositionsOptions positions;
    auto* bvh_positions = bvh_cmd->add_subcommand("positions", "World-space joint positions by forward kinematics");
    input(bvh_positions, positions.input, "FILE", "The BVH file");
    auto* frame_opt = bvh_positions->add_option("--frame", positions.frame, "The frame (default 0)");
    auto* all_opt = bvh_positions->add_flag("--all", positions.all, "Every frame")->excludes(frame_opt);
    bvh_positions
        ->add_option("--frames", positions.frames, "Frames A:B, that is A to B − 1 (either may be left out: 10:, :20)")
        ->excludes(frame_opt)
        ->excludes(all_opt);
    bvh_positions->add_option("--joint", positions.joints, "Only these joints, comma-separated (file order otherwise)");
    bvh_positions
        ->add_option("--rotations", positions.rotations,
                     "Also each joint's world rotation, in REP (as for convert: wxyz, the default, euler:ZYX, "
                     "ros:rpy, ...)")
        ->expected(0, 1);
    bvh_positions->add_flag("--degrees", positions.degrees, "Rotation angles in degrees");
    bvh_positions->add_flag("--csv", positions.csv, "Comma-separated rows (frame, joint, x, y, z, ...) after a header");
    bvh_positions->add_flag("--json", positions.json, "One JSON document");
    bvh_positions->add_option("--precision", positions.precision, "Significant digits (default: shortest exact)");

    BvhToGltfOptions gltf;
    auto* bvh_gltf =
        bvh_cmd->add_subcommand("to-gltf", "Export the skeleton and motion to glTF 2.0 (.gltf + .bin, or .glb)");
    input(bvh_gltf, gltf.input, "IN", "The BVH file to read");
    output(bvh_gltf, gltf.output, "OUT", "OUT.gltf (with OUT.bin beside it) or OUT.glb");
    resampling(bvh_gltf, gltf.resampling,
               "Frame rate of the exported keys (default: the input's frames, one to one), or 'nominal' "
               "(as for bvh convert)");
    bvh_gltf->add_option("--scale", gltf.scale, "Multiply lengths by this (glTF is in metres: 0.01 for centimetres)");

    BvhRetargetOptions retarget;
    auto* bvh_retarget = bvh_cmd->add_subcommand(
        "retarget",
        "Put a clip on another skeleton: joints mapped by name (or a map file), the rest poses aligned, the root "
        "path scaled by hip height, foot contacts held by two-bone IK");
    input(bvh_retarget, retarget.input, "SRC", "The BVH clip to retarget");
    bvh_retarget->add_option("--onto", retarget.onto, "The BVH file whose skeleton receives the motion")->required();
    output(bvh_retarget, retarget.output, "OUT", "OUT.bvh (in the target's channels), OUT.glb or OUT.gltf");
    bvh_retarget->add_option("--map", retarget.map,
                             "A map file: one 'source target' pair of joint names per line (docs/animation.md); "
                             "default: by the names of common rigs");
    bvh_retarget->add_option("--rest", retarget.rest,
                             "The source's rest pose: tpose (its skeleton's zero pose, the default), frame:N, or a "
                             "BVH of the same skeleton whose first frame is the pose");
    bvh_retarget->add_option("--target-rest", retarget.target_rest,
                             "The target's rest pose: tpose (the default) or a BVH of its skeleton");
    bvh_retarget->add_option("--feet", retarget.feet, "auto (hold foot contacts, the default) or off");
    bvh_retarget->add_option("--contact-height", retarget.contact_height,
                             "A foot is low within this fraction of the hip height above its ground (default 0.06)");
    bvh_retarget->add_option("--contact-speed", retarget.contact_speed,
                             "… and slow below this many hip heights per second (default 0.25)");
    bvh_retarget->add_option("--order", retarget.order, "BVH output: rotation orders as for convert");
    bvh_retarget->add_option("--scale", retarget.scale, "glTF output: multiply lengths by this");
    bvh_retarget->add_option("--precision", retarget.precision, "BVH output: significant digits");
    bvh_retarget->add_flag("--json", retarget.json,
                           "The report as one JSON document (the map, the unmapped joints, the scale, the up axes, "
                           "and per foot its contacts as frame ranges and the skate)");

    BvhIkOptions ik;
    auto* bvh_ik = bvh_cmd->add_subcommand(
        "ik", "Pose a joint chain by inverse kinematics over a range of frames: two-bone, CCD, FABRIK or aim");
    input(bvh_ik, ik.input, "IN", "The BVH clip");
    output(bvh_ik, ik.output, "OUT", "The BVH file to write");
    bvh_ik->add_option("--solver", ik.solver, "two-bone (the default), ccd, fabrik or aim");
    bvh_ik->add_option("--end", ik.end, "The joint that reaches the target (aim: the joint turned)")->required();
    bvh_ik->add_option(
        "--root", ik.root,
        "ccd, fabrik: the chain's first joint; two-bone: the upper joint (default: --end's grandparent)");
    bvh_ik->add_option("--target", ik.target, "The goal X,Y,Z in world space, for every frame of the range");
    bvh_ik->add_option("--path", ik.path, "A CSV of goals, one row x,y,z (or frame,x,y,z) per frame of the range");
    bvh_ik->add_option("--pole", ik.pole, "two-bone: the point X,Y,Z the mid joint bends towards");
    bvh_ik->add_option("--frames", ik.frames, "Frames A:B, that is A to B − 1 (default all)");
    bvh_ik->add_option("--weight", ik.weight, "How much of the solve is applied, 0 to 1 (default 1)");
    bvh_ik->add_option("--soften", ik.soften,
                       "two-bone: start softening the reach at this fraction of it (default 1: off)");
    bvh_ik->add_option("--axis", ik.axis, "aim: the joint's local axis to point at the target (default 0,0,1)");
    bvh_ik->add_option("--up", ik.up, "aim: the joint's local up axis (default 0,1,0)");
    bvh_ik->add_option("--up-world", ik.up_world, "aim: the world direction up leans to (default 0,1,0)");
    bvh_ik->add_option("--iterations", ik.iterations, "ccd, fabrik: at most this many sweeps (default 64)");
    bvh_ik->add_option("--tolerance", ik.tolerance,
                       "ccd, fabrik: stop within this fraction of the reach (default 1e-10)");
    bvh_ik->add_option("--precision", ik.precision, "Significant digits (default: shortest exact)");

    auto* ik_cmd =
        app.add_subcommand("ik", "One inverse-kinematics problem: two-bone, or a chain by CCD or FABRIK with limits");
    ik_cmd->require_subcommand(1);
    IkTwoBoneOptions two;
    auto* ik_two = ik_cmd->add_subcommand(
        "two-bone", "The analytic two-bone solve of three joints' world positions (law of cosines, pole, soft reach)");
    ik_two->add_option("--root", two.root, "The root joint X,Y,Z (shoulder, hip)")->required();
    ik_two->add_option("--mid", two.mid, "The mid joint X,Y,Z (elbow, knee)")->required();
    ik_two->add_option("--end", two.end, "The end joint X,Y,Z (wrist, ankle)")->required();
    ik_two->add_option("--target", two.target, "Where the end should go, X,Y,Z")->required();
    ik_two->add_option("--pole", two.pole, "The point X,Y,Z the mid joint bends towards (default: keep the plane)");
    ik_two->add_option("--hinge", two.hinge, "The axis X,Y,Z a straight chain bends about");
    ik_two->add_option("--soften", two.soften, "Start softening the reach at this fraction of it (default 1: off)");
    ik_two->add_option("--weight", two.weight, "How much of the solve is applied, 0 to 1 (default 1)");
    ik_two->add_flag("--json", two.json, "One JSON object (with the reach and the soft zone)");
    IkChainOptions chain_opt;
    auto* ik_chain = ik_cmd->add_subcommand("chain", "A chain of joints by CCD or FABRIK, with swing–twist limits");
    ik_chain->add_option("--solver", chain_opt.solver, "ccd or fabrik (default)");
    ik_chain
        ->add_option("--offsets", chain_opt.offsets,
                     "x,y,z;x,y,z;…: the first joint's position, each next joint's offset from the one "
                     "before, the effector's last (the rest pose: no rotation)")
        ->required();
    ik_chain->add_option("--target", chain_opt.target, "The effector's goal X,Y,Z")->required();
    ik_chain->add_option("--limit", chain_opt.limits,
                         "JOINT:SWING1,SWING2,TWISTMIN,TWISTMAX, a swing–twist cone about the joint's bone "
                         "(repeatable)");
    ik_chain->add_flag("--degrees", chain_opt.degrees, "Limit angles in degrees");
    ik_chain->add_option("--iterations", chain_opt.iterations, "At most this many sweeps (default 64)");
    ik_chain->add_option("--tolerance", chain_opt.tolerance, "Stop within this fraction of the reach (default 1e-10)");
    ik_chain->add_option("--cones", chain_opt.cones, "With --json: this many rays along each limit cone's edge");
    ik_chain->add_flag("--json", chain_opt.json, "One JSON object");

    auto* gltf_cmd = app.add_subcommand("gltf", "glTF 2.0 files: report, convert an animation to BVH, validate");
    gltf_cmd->require_subcommand(1);
    GltfInfoOptions gltf_info;
    auto* gltf_info_cmd = gltf_cmd->add_subcommand(
        "info", "Asset, node hierarchy, and per animation: channels, their paths, interpolation, keys and times");
    gltf_info_cmd->add_option("FILE", gltf_info.path, "The .gltf or .glb file")->required();
    gltf_info_cmd->add_flag("--json", gltf_info.json, "One JSON document");
    GltfToBvhOptions to_bvh;
    auto* gltf_bvh = gltf_cmd->add_subcommand(
        "to-bvh",
        "Convert one animation to BVH: the default scene's nodes as joints, its rotation and translation channels "
        "(STEP, LINEAR and CUBICSPLINE as glTF defines them) sampled at a fixed rate");
    gltf_bvh->add_option("IN", to_bvh.input, "The .gltf or .glb file")->required();
    output(gltf_bvh, to_bvh.output, "OUT", "The BVH file to write (replaced only once complete)");
    gltf_bvh->add_option("--animation", to_bvh.animation, "The animation, by index or name (default 0)");
    gltf_bvh->add_option("--fps", to_bvh.fps,
                         "Frame rate of the BVH (default: the keys' own rate when they are evenly spaced, else 30)");
    gltf_bvh->add_option("--order", to_bvh.order,
                         "Rotation order for every joint (ZXY, the default), and/or for single joints (Hips=ZYX)");
    gltf_bvh->add_option("--scale", to_bvh.scale, "Multiply lengths by this (100 for metres to centimetres)");
    gltf_bvh->add_flag("--filter-euler", to_bvh.filter_euler, "Make every joint's Euler angles continuous over time");
    gltf_bvh->add_option("--precision", to_bvh.precision, "Significant digits (default: shortest exact)");
    GltfValidateOptions validate;
    auto* gltf_validate = gltf_cmd->add_subcommand(
        "validate",
        "Check files with the Khronos glTF-Validator (it runs in node; the message says how to install it)");
    gltf_validate->add_option("FILE", validate.files, "The .gltf or .glb files")->required();
    gltf_validate->add_option("--validator", validate.validator,
                              "The directory where 'npm install gltf-validator' was run (default: "
                              "$ORIENT_GLTF_VALIDATOR, then beside the tool)");

    auto* fbx_cmd = app.add_subcommand(
        "fbx", "FBX and Collada (.dae) files, through assimp: report, convert a take to BVH or glTF");
    fbx_cmd->require_subcommand(1);
    const auto read_options = [](CLI::App* c, orient::cli::FbxRead& r, const char* units, const char* rest) {
        c->add_option("--take", r.take, "The take (animation stack), by index or name (default: the first)");
        c->add_option("--units", r.units,
                      std::string("Lengths in: file (as stored), m, cm, mm, in, ft, or metres per unit (default ") +
                          units + ")");
        c->add_option("--up", r.up, "Axes: y (Y up, the default), z (Z up) or file (as stored)");
        c->add_option("--rest", r.rest,
                      std::string("zero (every joint's rest rotation made the identity, as BVH has it) or keep "
                                  "(default ") +
                          rest + ")");
    };
    orient::cli::FbxInfoOptions fbx_info;
    auto* fbx_info_cmd = fbx_cmd->add_subcommand(
        "info", "Format, units, axes, the node tree (joints, pivot helpers, bones) and every take with its keys");
    fbx_info_cmd->add_option("FILE", fbx_info.path, "The .fbx or .dae file")->required();
    fbx_info_cmd->add_flag("--json", fbx_info.json, "One JSON document");
    orient::cli::FbxToBvhOptions fbx_bvh;
    auto* fbx_bvh_cmd = fbx_cmd->add_subcommand(
        "to-bvh", "Convert one take to BVH: bones and animated nodes as joints, sampled at a fixed rate");
    fbx_bvh_cmd->add_option("IN", fbx_bvh.input, "The .fbx or .dae file")->required();
    output(fbx_bvh_cmd, fbx_bvh.output, "OUT", "The BVH file to write (replaced only once complete)");
    read_options(fbx_bvh_cmd, fbx_bvh.read, "file", "zero");
    fbx_bvh_cmd->add_option("--fps", fbx_bvh.fps,
                            "Frame rate of the BVH (default: the keys' own rate when they are evenly spaced, else 30)");
    fbx_bvh_cmd->add_option("--order", fbx_bvh.order,
                            "Rotation order for every joint (ZXY, the default), and/or for single joints (Hips=ZYX)");
    fbx_bvh_cmd->add_flag("--filter-euler", fbx_bvh.filter_euler,
                          "Make every joint's Euler angles continuous over time");
    fbx_bvh_cmd->add_option("--precision", fbx_bvh.precision, "Significant digits (default: shortest exact)");
    orient::cli::FbxToGltfOptions fbx_gltf;
    auto* fbx_gltf_cmd = fbx_cmd->add_subcommand(
        "to-gltf", "Convert one take to glTF 2.0 (.gltf + .bin, or .glb), sampled at a fixed rate");
    fbx_gltf_cmd->add_option("IN", fbx_gltf.input, "The .fbx or .dae file")->required();
    output(fbx_gltf_cmd, fbx_gltf.output, "OUT", "The .gltf or .glb file to write (replaced only once complete)");
    read_options(fbx_gltf_cmd, fbx_gltf.read, "m", "keep");
    fbx_gltf_cmd->add_option("--fps", fbx_gltf.fps,
                             "Frame rate of the keys (default: the file's own when they are evenly spaced, else 30)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (demo->parsed()) return orient::cli::run_demo(demo_opt, stdout, stderr);
    if (convert->parsed()) return orient::cli::run_convert(conv, stdin, stdout, stderr);
    if (interpolate->parsed()) return orient::cli::run_interpolate(interp, stdin, stdout, stderr);
    if (bvh_info->parsed()) return run_bvh_info(info, stdout, stderr);
    if (bvh_convert->parsed()) return run_bvh_convert(conv_bvh, stdout, stderr);
    if (bvh_blend->parsed()) return run_bvh_blend(blend, stdout, stderr);
    if (bvh_positions->parsed()) return run_bvh_positions(positions, stdout, stderr);
    if (bvh_gltf->parsed()) return run_bvh_to_gltf(gltf, stdout, stderr);
    if (bvh_retarget->parsed()) return run_bvh_retarget(retarget, stdout, stderr);
    if (bvh_ik->parsed()) return run_bvh_ik(ik, stdout, stderr);
    if (ik_two->parsed()) return run_ik_two_bone(two, stdout, stderr);
    if (ik_chain->parsed()) return run_ik_chain(chain_opt, stdout, stderr);
    if (fbx_info_cmd->parsed()) return run_fbx_info(fbx_info, stdout, stderr);
    if (fbx_bvh_cmd->parsed()) return run_fbx_to_bvh(fbx_bvh, stdout, stderr);
    if (fbx_gltf_cmd->parsed()) return run_fbx_to_gltf(fbx_gltf, stdout, stderr);
    if (gltf_info_cmd->parsed()) return run_gltf_info(gltf_info, stdout, stderr);
    if (gltf_bvh->parsed()) return run_gltf_to_bvh(to_bvh, stdout, stderr);
    if (gltf_validate->parsed()) return run_gltf_validate(validate, stdout, stderr);
    return 2;
}
