#pragma once
// `orient interpolate`: a curve through (or near) key rotations, sampled at given times.

#include <cstdio>
#include <optional>
#include <string>

namespace orient::cli {

struct InterpolateOptions {
    std::string method = "slerp";  // or several, comma-separated
    std::string keys = "-";  // file, or - for standard input
    std::string from = "wxyz";  // representation of the keys
    std::string times;  // comma-separated; otherwise a leading time column
    std::string at;  // comma-separated sample times
    int samples = 0;  // or this many evenly spaced samples
    bool degrees = false;
    bool json = false;
    bool header = false;  // text: a first line naming the columns
    std::string svg;  // write a picture here
    std::string svg_euler;  // and in it the Euler angles in this representation
    double lock_degrees = 1;  // near gimbal lock, for the Euler plot
    // spline: the angular velocity (world frame) at the first and last key, "WX,WY,WZ"; empty
    // or "natural" for zero angular acceleration there
    std::string start_velocity, end_velocity;
    // bezier: de Casteljau's construction at this time, printed after the samples (and drawn)
    std::optional<double> construction;
};

int run_interpolate(const InterpolateOptions& options, std::FILE* in, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
