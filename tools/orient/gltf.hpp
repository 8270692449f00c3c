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

int run_gltf_info(const GltfInfoOptions& o, std::FILE* out, std::FILE* err);
int run_gltf_to_bvh(const GltfToBvhOptions& o, std::FILE* out, std::FILE* err);
int run_gltf_validate(const GltfValidateOptions& o, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
