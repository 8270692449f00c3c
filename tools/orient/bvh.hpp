#pragma once
// `orient bvh`: reading, reporting on, converting, blending and posing motion-capture files.

#include <cstdio>
#include <string>
#include <vector>

namespace orient::cli {

struct BvhOptions {
    std::string input, input2, output;
    bool json = false;
    bool lenient = false;      // accept a Frames: count that disagrees with the data
    double lock_degrees = 1;   // info: a frame is near gimbal lock within this of the singularity
    std::string order;         // convert: rotation order for every joint
    double fps = 0;            // 0: the input's rate
    std::string method = "slerp";
    bool filter_euler = false;
    int precision = 0;
    double weight = 0.5;       // blend
    std::string mask;          // blend: comma-separated joints (with their descendants)
    int frame = 0;             // positions
    bool all = false;
    double scale = 1;          // to-gltf: multiply lengths (e.g. 0.01 for centimetres to metres)
};

int run_bvh_info(const BvhOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_convert(const BvhOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_blend(const BvhOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_positions(const BvhOptions& o, std::FILE* out, std::FILE* err);
int run_bvh_to_gltf(const BvhOptions& o, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
