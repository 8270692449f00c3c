#pragma once
// `orient bvh`: reading, reporting on, converting, blending and posing motion-capture files,
// and exporting them to glTF. One options struct per subcommand, built from shared parts.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <orient/interpolate.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/gltf.hpp>

namespace orient::cli {

/// A BVH file read by a subcommand.
struct BvhInput {
    std::string path;
    bool lenient = false;  // accept a Frames: count that disagrees with the data
};

/// A file written by a subcommand (replaced only once complete; never one of the inputs
/// unless `force`).
struct OutputFile {
    std::string path;
    bool force = false;
};

/// How a clip is sampled for output: the rate (unset: the input's own frames, one to one;
/// "nominal": the whole or NTSC rate the input's rounded Frame Time stands for) and the
/// interpolation between the input's frames.
struct Resampling {
    std::optional<std::string> fps;
    std::string method = "slerp";
};

struct BvhInfoOptions {
    BvhInput input;
    bool json = false;
    double lock_degrees = 1;  // a frame is near gimbal lock within this of the singularity
};

struct BvhConvertOptions {
    BvhInput input;
    OutputFile output;
    Resampling resampling;
    std::string order;  // SEQ for every joint and/or JOINT=SEQ, comma-separated
    std::string frames;  // "A:B": keep frames A to B − 1 only
    bool filter_euler = false;
    int precision = 0;
};

struct BvhBlendOptions {
    BvhInput a, b;
    OutputFile output;
    std::string method = "slerp";
    double weight = 0.5;  // b's weight
    std::string mask;  // comma-separated joints (with their descendants)
    bool filter_euler = false;
    int precision = 0;
};

struct BvhPositionsOptions {
    BvhInput input;
    int frame = 0;
    bool all = false;
    std::string frames;  // "A:B": frames A to B − 1 (either may be left out)
    std::string joints;  // comma-separated; empty: every joint
    std::optional<std::string> rotations;  // also each joint's world rotation, in this representation
    bool degrees = false;  // for the rotations
    bool csv = false;  // one comma-separated row per frame and joint, after a header
    bool json = false;
    int precision = 0;
};

struct BvhToGltfOptions {
    BvhInput input;
    OutputFile output;
    Resampling resampling;
    double scale = 1;  // multiply lengths (e.g. 0.01 for centimetres to metres)
};

struct BvhRetargetOptions {
    BvhInput input;
    std::string onto;  // the target skeleton's BVH file
    OutputFile output;  // .bvh (the target's channels) or .glb/.gltf
    std::string map;  // a map file (docs/animation.md); empty: the automatic map
    std::string rest = "tpose";  // the source's rest pose: tpose, frame:N, or a BVH of the source's skeleton
    std::string target_rest = "tpose";  // the target's: tpose, or a BVH of the target's skeleton
    std::string feet = "auto";  // auto or off
    double contact_height = 0.06, contact_speed = 0.25;  // fractions of the hip height (per second)
    std::string order;  // as for convert
    double scale = 1;  // glTF only
    int precision = 0;
    bool json = false;  // the report as one JSON document
};

struct BvhIkOptions {
    BvhInput input;
    OutputFile output;
    std::string solver = "two-bone";  // two-bone, ccd, fabrik or aim
    std::string end;  // the joint that reaches (two-bone: the wrist or ankle; aim: the joint turned)
    std::string root;  // ccd/fabrik: the chain's first joint; two-bone: the upper joint (default: end's grandparent)
    std::string target;  // X,Y,Z in world space
    std::string path;  // CSV of targets, one row per frame of the range: x,y,z (or frame,x,y,z)
    std::string pole;  // two-bone: X,Y,Z in world space
    std::string frames;  // A:B
    double weight = 1;
    double soften = 1;
    std::string axis = "0,0,1", up = "0,1,0", up_world = "0,1,0";  // aim
    int iterations = 64;
    double tolerance = 1e-10;
    int precision = 0;
};

// Parts the BVH commands share.

/// The BVH file of `in` (warnings printed), or none after reporting.
std::optional<io::Bvh> load(const BvhInput& in, std::FILE* err);
/// The joints' names in file order.
std::vector<std::string> joint_names(const io::Bvh& b);
/// The interpolation method called `m`, or none after reporting.
std::optional<Interpolation> method(const std::string& m, std::FILE* err);
/// The clip of `in`: keys at its frames, interpolated between them by `how`; none after reporting.
std::optional<io::Animation<double>> animate(const io::Bvh& in, const std::string& path, const std::string& how,
                                             std::FILE* err);
/// `A:B`, `A:`, `:B` or `A` into the frames first … last − 1 of `count`; false after reporting.
bool parse_frames(const std::string& text, std::size_t count, std::size_t& first, std::size_t& last, std::FILE* err);

// Parts the glTF commands share.

/// "1 frame", "2 frames".
std::string plural(std::size_t n, const char* one, const char* many);
/// The rate `--fps` asks for: a positive finite number, or unset (for no --fps, and, where
/// `nominal` allows it, for "nominal"); none after reporting anything else.
std::optional<std::optional<double>> parse_fps(const std::optional<std::string>& fps, bool nominal, std::FILE* err);
/// Whether `out` may be written (not one of `inputs` unless --force); false after reporting.
bool check_output(const OutputFile& out, const std::vector<std::string>& inputs, std::FILE* err);
/// `--order SEQ` and/or `JOINT=SEQ,…` into the orders of `co` for joints of `b`; false after reporting.
bool parse_orders(const std::string& list, const io::Bvh& b, io::BvhFromClipOptions& co, std::FILE* err);
/// Writes `to_gltf`'s files (each refused where it is one of `inputs`, unless --force) together
/// or not at all: 0 with `written` naming them ("a.gltf and a.bin"), or the exit status after
/// reporting.
int write_gltf_outputs(Result<std::vector<io::GltfFile>> files, const OutputFile& output,
                       const std::vector<std::string>& inputs, std::string& written, std::FILE* err);
/// Writes `b` to `o` atomically at `precision` significant digits (0: shortest exact); the error, if any.
std::optional<std::string> write_bvh_file(const OutputFile& o, int precision, const io::Bvh& b);

int run_bvh_info(const BvhInfoOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_convert(const BvhConvertOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_blend(const BvhBlendOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_positions(const BvhPositionsOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_to_gltf(const BvhToGltfOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_retarget(const BvhRetargetOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_ik(const BvhIkOptions& o, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
