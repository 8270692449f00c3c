#pragma once
// `orient fbx`: FBX and Collada (and the other formats assimp reads) through orient::assimp —
// reporting on a file, and converting one of its takes to BVH or glTF (docs/file_formats.md).

#include "bvh.hpp"

#include <cstdio>
#include <optional>
#include <string>

namespace orient::cli {

/// How the file is read, shared by the subcommands.
struct FbxRead {
    std::string take;  // its name or index; empty: the first
    std::string units;  // file, m, cm, mm, in, ft or metres per unit; empty: the subcommand's default
    std::string up = "y";  // y, z or file
    std::string rest;  // zero or keep; empty: the subcommand's default
};

struct FbxInfoOptions {
    std::string path;
    bool json = false;
};

struct FbxToBvhOptions {
    std::string input;
    OutputFile output;
    FbxRead read;  // units default file, rest default zero
    std::optional<std::string> fps;  // unset: the keys' own rate when they are evenly spaced, else 30
    std::string order;  // SEQ for every joint and/or JOINT=SEQ, comma-separated
    bool filter_euler = false;
    int precision = 0;
};

struct FbxToGltfOptions {
    std::string input;
    OutputFile output;
    FbxRead read;  // units default m (glTF's), rest default keep
    std::optional<std::string> fps;
};

int run_fbx_info(const FbxInfoOptions& o, std::FILE* out, std::FILE* err);
int run_fbx_to_bvh(const FbxToBvhOptions& o, std::FILE* out, std::FILE* err);
int run_fbx_to_gltf(const FbxToGltfOptions& o, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
