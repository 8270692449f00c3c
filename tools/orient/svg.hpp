#pragma once
// The picture `orient interpolate --svg` draws: the paths a body axis traces on the unit sphere
// for one or several curves (front solid, back dashed), the keys marked, the angular speed over
// time beneath with the key times marked, and on request the Euler angles in one convention
// with the near-lock stretches and the ±180° wraps marked. No label is drawn over another.

#include <orient/vec3.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace orient::cli {

/// De Casteljau's construction at one time, as images of the same axis: the arcs of its
/// intermediate slerps, and the points of every level (the last one the curve's).
struct SvgConstruction {
    std::vector<std::vector<Vec3<double>>> arcs;
    std::vector<Vec3<double>> points;
    std::string label;
};

/// One curve, densely sampled: the axis's path, and per sample its time, angular speed and, for
/// the Euler plot, its three angles (degrees, in the plot's order) and whether it is near lock.
struct SvgCurve {
    std::string label;  // the method
    std::vector<Vec3<double>> path;  // unit vectors along the curve
    std::vector<double> times, speeds;
    std::vector<std::array<double, 3>> euler;
    std::vector<bool> near_lock;
};

struct SvgFigure {
    std::string title;
    std::vector<SvgCurve> curves;
    std::vector<Vec3<double>> keys;  // the keys' images of the same axis
    std::vector<double> key_times;
    std::vector<std::string> notes;  // said under the sphere (a curve's range)
    std::string speed_unit = "rad/s";
    SvgConstruction construction;  // drawn when it has points
    // The Euler plot, when `euler_name` is set: the convention, its angles' names, and the
    // distance from lock that counts as near.
    std::string euler_name;
    std::array<std::string, 3> euler_axes;
    double lock_degrees = 1;
};

/// The SVG document.
std::string render_svg(const SvgFigure& fig);

/// Writes `render_svg(fig)` to `path` through a temporary file renamed into place, so an
/// existing file is replaced only by a complete one. The error message, if any.
std::optional<std::string> write_svg_atomically(const std::string& path, const SvgFigure& fig);

/// The box a text element is given for placement: `width_em` ems per character (code point) at
/// `font_size`, one font size high. Tests measure the document's labels with the same rule.
inline constexpr double label_width_em = 0.62;

}  // namespace orient::cli
