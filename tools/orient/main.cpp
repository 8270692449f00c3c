// orient: the command-line tool. Subcommands live in their own files.
#include "convert.hpp"
#include "demo.hpp"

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

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (demo->parsed()) return orient::cli::run_demo(stdout);
    if (convert->parsed()) return orient::cli::run_convert(conv, stdin, stdout, stderr);
    return 2;
}
