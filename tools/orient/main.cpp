// orient: the command-line tool. Subcommands live in their own files.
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

    auto* demo = app.add_subcommand("demo", "Show one orientation in every representation and a gimbal-lock case");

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

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (demo->parsed()) return orient::cli::run_demo(stdout);
    if (convert->parsed()) return orient::cli::run_convert(conv, stdin, stdout, stderr);
    if (interpolate->parsed()) return orient::cli::run_interpolate(interp, stdin, stdout, stderr);
    return 2;
}
