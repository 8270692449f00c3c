#pragma once
#include <cstdio>
#include <string>

namespace orient::cli {

struct DemoOptions {
    std::string clip;  // the motion-capture clip toured; empty: the bundled CMU walk
    std::string out = "orient-demo";  // the folder the outputs go to
};

/// `orient demo`: a motion-capture clip end to end (skeleton, channel orders, gimbal lock and
/// Euler discontinuities, resampling two ways, forward kinematics, glTF; outputs in a folder),
/// then one orientation in every representation and all 24 Euler conventions, gimbal lock
/// worked, and the interpolation methods. Returns the exit status.
int run_demo(const DemoOptions& options, std::FILE* out, std::FILE* err);

/// The bundled clip: `share/orient/cmu_walk.bvh` beside the folder of the running executable
/// (`bin/`), in an install tree and in the build tree alike.
std::string bundled_clip();

/// The motion-capture part, appended to `s`.
int run_mocap_tour(const DemoOptions& options, std::string& s, std::FILE* err);

}  // namespace orient::cli
