#pragma once
// `orient gltf`: reporting on a glTF file, converting one of its animations to BVH, and
// validating files with the Khronos glTF-Validator when it is installed.

#include "bvh.hpp"

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace orient::cli {

struct GltfInfoOptions {
    std::string path;
    bool json = false;
};

struct GltfToBvhOptions {
    std::string input;
    OutputFile output;
    std::string animation = "0";  // its index or its name
    std::optional<std::string> fps;  // unset: the keys' own rate when they are evenly spaced, else 30
    std::string order;  // SEQ for every joint and/or JOINT=SEQ, comma-separated
    double scale = 1;  // multiply lengths (100 for metres to centimetres)
    bool filter_euler = false;
    int precision = 0;
};

struct GltfValidateOptions {
    std::vector<std::string> files;
    std::string validator;  // the directory holding node_modules/gltf-validator
};

/// How a skeleton and clip from another format (glTF, FBX) become a BVH file.
struct ClipToBvh {
    std::optional<double> fps;  // unset: the keys' own rate when they are evenly spaced, else 30
    std::string order;  // SEQ for every joint and/or JOINT=SEQ, comma-separated
    double scale = 1;  // multiply lengths
    bool filter_euler = false;
    int precision = 0;
};

/// The rate of fixed-rate output from keys: `fps` (--fps), else the keys' own `key_rate` when
/// they are evenly spaced, else 30; `note` says which (" (the keys' own rate)").
double output_rate(const std::optional<double>& fps, const std::optional<double>& key_rate, std::string& note);

/// Writes `clip` of `skeleton` (read from `input`) as the BVH file `output`: warnings for the
/// scales BVH cannot hold, the rate, the orders, every joint whose translation is animated with
/// position channels. 0 with `summary` ("wrote OUT: 20 joints, 101 frames at 24 fps (the keys'
/// own rate)"), or the exit status after reporting.
int write_clip_as_bvh(const std::string& input, const OutputFile& output, const anim::Skeleton<double>& skeleton,
                      const anim::Clip<double>& clip, std::optional<double> key_rate, double slack, const ClipToBvh& c,
                      std::string& summary, std::FILE* err);

int run_gltf_info(const GltfInfoOptions& o, std::FILE* out, std::FILE* err);
int run_gltf_to_bvh(const GltfToBvhOptions& o, std::FILE* out, std::FILE* err);
int run_gltf_validate(const GltfValidateOptions& o, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
