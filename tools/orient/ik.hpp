#pragma once
// `orient ik`: one inverse-kinematics problem given on the command line, solved and printed.

#include <orient/vec3.hpp>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace orient::cli {

struct IkTwoBoneOptions {
    std::string root, mid, end, target;  // X,Y,Z world positions
    std::string pole, hinge;  // optional
    double soften = 1, weight = 1;
    bool json = false;
};

struct IkChainOptions {
    std::string solver = "fabrik";  // ccd or fabrik
    std::string offsets;  // "x,y,z;x,y,z;…": joint 0 from the origin, then each next joint, then the effector
    std::string target;
    std::vector<std::string> limits;  // JOINT:SWING1,SWING2,TWISTMIN,TWISTMAX
    bool degrees = false;  // for the limits
    int iterations = 64;
    double tolerance = 1e-10;
    int cones = 0;  // rays per limit cone in the output
    bool json = false;
};

/// "X,Y,Z" (or with spaces) as a point; none after reporting the problem under `option`.
std::optional<Vec3<double>> parse_point(const std::string& text, const char* option, std::FILE* err);

int run_ik_two_bone(const IkTwoBoneOptions& o, std::FILE* out, std::FILE* err);
int run_ik_chain(const IkChainOptions& o, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
