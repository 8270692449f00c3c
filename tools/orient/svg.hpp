#pragma once
// The picture `orient interpolate --svg` draws: the path a body axis traces on the unit
// sphere (front solid, back dashed), the keys marked, and the angular speed over time beneath.

#include <orient/vec3.hpp>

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

struct SvgFigure {
    std::string title;
    std::vector<Vec3<double>> path;  // unit vectors along the curve
    std::vector<Vec3<double>> keys;  // the keys' images of the same axis
    std::vector<double> times, speeds;
    std::string speed_unit = "rad/s";
    SvgConstruction construction;  // drawn when it has points
};

/// The SVG document.
std::string render_svg(const SvgFigure& fig);

/// Writes `render_svg(fig)` to `path` through a temporary file renamed into place, so an
/// existing file is replaced only by a complete one. The error message, if any.
std::optional<std::string> write_svg_atomically(const std::string& path, const SvgFigure& fig);

}  // namespace orient::cli
