#pragma once
// The curves of `orient interpolate`: one built from keys by method name, with the time range
// it covers; and de Casteljau's construction at a time, for the Bézier methods.

#include <orient/orient.hpp>

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace orient::cli {

/// Keys as read: their times, rotations and (hermite) world angular velocities.
struct Keyed {
    std::vector<double> times;
    std::vector<Quat<double>> keys;
    std::vector<Vec3<double>> velocities;  // hermite only
};

/// The methods `build_curve` knows, in the order --help lists them.
inline constexpr const char* curve_methods[] = {"slerp",        "nlerp",   "squad",  "bezier",
                                                "bezier-curve", "bspline", "spline", "hermite"};

/// A curve and the times it covers (samples outside are clamped to it); `domain` says why the
/// range is not the keys' when it is not (the B-spline approximates: its range is the second
/// key's time to the last but one's).
struct BuiltCurve {
    std::function<CurvePoint<double>(double)> at;
    double t0 = 0, t1 = 0;
    std::string domain;
};

/// The curve of `method` through (or near) `k`, with the spline's `ends`; none after reporting
/// a problem (at `name`, the keys' file).
std::optional<BuiltCurve> build_curve(const std::string& method, const Keyed& k, const SplineEnds<double>& ends,
                                      const std::string& name, std::FILE* err);

/// Hermite keys without angular velocities: central differences of the keys, the world-frame
/// rotation vector of q_{i+1}·q_{i−1}⁻¹ over t_{i+1} − t_{i−1} (one-sided at the two ends).
/// Exact for a constant angular velocity; for others a second-order estimate.
std::vector<Vec3<double>> estimated_velocities(const Keyed& k);

/// De Casteljau's construction at time t, of the Bézier spline through the keys (`bezier`: the
/// segment there and its four controls) or of the Bézier curve whose controls are the keys
/// (`bezier-curve`: segment 0): the segment, t's parameter u on it, the levels (the controls,
/// then the slerps between them at u), and the arcs those slerps run along (each neighbouring
/// pair of a level but the last, sampled).
struct Construction {
    double t = 0, u = 0;
    std::size_t segment = 0;
    std::vector<std::vector<Quat<double>>> levels;
    std::vector<std::vector<Quat<double>>> arcs;
};

std::optional<Construction> construct(const Keyed& k, bool whole_curve, double t, const std::string& name,
                                      std::FILE* err);

/// The construction after the samples: `# ` comment lines, or one JSON object.
void print_construction(const Construction& c, bool json, std::string& buf);

}  // namespace orient::cli
