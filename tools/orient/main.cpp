// orient: the command-line tool. Subcommands live in their own files.
#include "bvh.hpp"
#include "convert.hpp"
#include "demo.hpp"
#include "interpolate.hpp"

#include <orient/version.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
    CLI::App app{"orient — 3D orientations: every representation, exact conversions, interpolation"};
    app.set_version_flag("--version", std::string("orient ") + ORIENT_VERSION_STRING);
    app.require_subcommand(1);

    orient::cli::DemoOptions demo_opt;
    demo_opt.clip = ORIENT_DEMO_CLIP;
    auto* demo = app.add_subcommand(
        "demo", "A tour: a motion-capture clip end to end (outputs in a folder), then every representation, "
                "gimbal lock and interpolation");
    demo->add_option("--clip", demo_opt.clip, "The BVH clip to tour (default: the bundled CMU walk)");
    demo->add_option("--out", demo_opt.out, "The folder for the outputs (default: orient-demo)");

    orient::cli::ConvertOptions conv;
    auto* convert = app.add_subcommand(
        "convert",
        "Convert rotations between representations: the VALUES given, or one rotation per line of standard input");
    convert->add_option("--from", conv.from, "Input representation: wxyz (quat), xyzw, matrix, axis-angle, rotvec, euler:SEQ")
        ->required();
    convert->add_option("--to", conv.to, "Output representation(s), comma-separated, printed in that order")->required();
    convert->add_flag("--degrees", conv.degrees,
                      "Euler angles, the axis-angle angle and the rotation-vector length in degrees (input and output)");
    convert->add_option("--precision", conv.precision,
                        "Print N significant digits (default: the shortest text that reads back exactly)");
    convert->add_flag("--json", conv.json, "One JSON object per rotation, keyed by representation");
    convert->add_flag("--canonical", conv.canonical, "Print quaternions with w >= 0");
    convert->add_flag("--orthonormalize", conv.orthonormalize,
                      "Replace an input matrix by its nearest rotation (reflections are still errors)");
    convert->add_option("--tolerance", conv.tolerance,
                        "Largest accepted entry of |M^T M - I| for input matrices (default 1e-6)");
    convert->add_option("values", conv.values, "The numbers of one rotation (otherwise read from standard input)");

    orient::cli::InterpolateOptions interp;
    auto* interpolate = app.add_subcommand(
        "interpolate", "Sample a curve through (or near) key rotations: rotation, angular velocity and acceleration");
    interpolate->add_option("--method", interp.method, "slerp, nlerp, squad, bezier, bspline, spline or hermite")
        ->required();
    interpolate->add_option("--keys", interp.keys,
                            "Key file, one key per line: [time] rotation [angular velocity for hermite]; - for "
                            "standard input")
        ->required();
    interpolate->add_option("--from", interp.from, "Representation of the keys (as for convert; default wxyz)");
    interpolate->add_option("--times", interp.times, "Key times T0,T1,... (otherwise a leading time column)");
    auto* at = interpolate->add_option("--at", interp.at, "Sample times T,T,...");
    interpolate->add_option("--samples", interp.samples, "Number of evenly spaced samples (default 11)")->excludes(at);
    interpolate->add_flag("--degrees", interp.degrees, "Angles and angular rates in degrees");
    interpolate->add_flag("--json", interp.json, "One JSON object per sample");
    interpolate->add_option("--svg", interp.svg, "Draw the path of the body x axis and the angular speed to this file");

    orient::cli::BvhOptions bvh;
    auto* bvh_cmd = app.add_subcommand("bvh", "Motion-capture (BVH) files: report, convert, blend, pose");
    bvh_cmd->require_subcommand(1);
    auto* bvh_info = bvh_cmd->add_subcommand(
        "info", "Joints, hierarchy, channel orders, frames, frame time, and per joint: frames near gimbal lock and "
                "Euler discontinuities");
    bvh_info->add_option("FILE", bvh.input, "The BVH file")->required();
    bvh_info->add_flag("--json", bvh.json, "One JSON document");
    bvh_info->add_option("--lock-degrees", bvh.lock_degrees,
                         "Count a frame as near gimbal lock within this many degrees of the singularity (default 1)");
    auto* bvh_convert = bvh_cmd->add_subcommand(
        "convert", "Rewrite a BVH: another rotation order, another frame rate, continuous Euler angles");
    bvh_convert->add_option("IN", bvh.input, "The BVH file to read")->required();
    bvh_convert->add_option("OUT", bvh.output, "The BVH file to write (replaced only once complete)")->required();
    bvh_convert->add_option("--order", bvh.order, "Rotation order for every joint (ZXY), and/or for single joints (Hips=ZYX,LeftArm=XZY); default: keep each joint's");
    bvh_convert->add_option("--fps", bvh.fps, "Frame rate of the output (default: the input's)");
    bvh_convert->add_option("--method", bvh.method,
                            "Interpolation when resampling: step, slerp, nlerp, squad, bezier or spline (default slerp)");
    bvh_convert->add_flag("--filter-euler", bvh.filter_euler, "Make every joint's Euler angles continuous over time");
    bvh_convert->add_option("--precision", bvh.precision, "Significant digits (default: shortest exact)");
    auto* bvh_blend = bvh_cmd->add_subcommand("blend", "Blend two clips of the same skeleton, frame by frame");
    bvh_blend->add_option("A", bvh.input, "The base clip")->required();
    bvh_blend->add_option("B", bvh.input2, "The clip blended in")->required();
    bvh_blend->add_option("OUT", bvh.output, "The BVH file to write")->required();
    bvh_blend->add_option("--weight", bvh.weight, "B's weight, 0 to 1")->required();
    bvh_blend->add_option("--mask", bvh.mask, "Blend only these joints (comma-separated) and the joints below them");
    bvh_blend->add_option("--method", bvh.method, "Interpolation of each clip between its frames (default slerp)");
    bvh_blend->add_option("--precision", bvh.precision, "Significant digits (default: shortest exact)");
    auto* bvh_positions =
        bvh_cmd->add_subcommand("positions", "World-space joint positions by forward kinematics");
    bvh_positions->add_option("FILE", bvh.input, "The BVH file")->required();
    auto* frame_opt = bvh_positions->add_option("--frame", bvh.frame, "The frame (default 0)");
    bvh_positions->add_flag("--all", bvh.all, "Every frame")->excludes(frame_opt);
    bvh_positions->add_flag("--json", bvh.json, "One JSON document");
    bvh_positions->add_option("--precision", bvh.precision, "Significant digits (default: shortest exact)");
    auto* bvh_gltf = bvh_cmd->add_subcommand("to-gltf", "Export the skeleton and motion to glTF 2.0 (.gltf + .bin, or .glb)");
    bvh_gltf->add_option("IN", bvh.input, "The BVH file to read")->required();
    bvh_gltf->add_option("OUT", bvh.output, "OUT.gltf (with OUT.bin beside it) or OUT.glb")->required();
    bvh_gltf->add_option("--fps", bvh.fps, "Frame rate of the exported keys (default: the input's)");
    bvh_gltf->add_option("--method", bvh.method, "Interpolation when resampling (default slerp)");
    bvh_gltf->add_option("--scale", bvh.scale, "Multiply lengths by this (glTF is in metres: 0.01 for centimetres)");
    for (auto* c : {bvh_info, bvh_convert, bvh_blend, bvh_positions, bvh_gltf})
        c->add_flag("--lenient", bvh.lenient, "Accept a Frames: count that disagrees with the data (with a warning)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (demo->parsed()) return orient::cli::run_demo(demo_opt, stdout, stderr);
    if (convert->parsed()) return orient::cli::run_convert(conv, stdin, stdout, stderr);
    if (interpolate->parsed()) return orient::cli::run_interpolate(interp, stdin, stdout, stderr);
    if (bvh_info->parsed()) return orient::cli::run_bvh_info(bvh, stdout, stderr);
    if (bvh_convert->parsed()) return orient::cli::run_bvh_convert(bvh, stdout, stderr);
    if (bvh_blend->parsed()) return orient::cli::run_bvh_blend(bvh, stdout, stderr);
    if (bvh_positions->parsed()) return orient::cli::run_bvh_positions(bvh, stdout, stderr);
    if (bvh_gltf->parsed()) return orient::cli::run_bvh_to_gltf(bvh, stdout, stderr);
    return 2;
}
