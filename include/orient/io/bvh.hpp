#pragma once
/// \file io/bvh.hpp
/// Biovision Hierarchy (BVH) motion-capture files: reading (every channel order, per joint;
/// 3- and 6-channel joints and position channels anywhere; End Sites; any whitespace and line
/// endings) and writing: the file as data. Its conversion to and from a skeleton with a clip
/// is `io/bvh_animation.hpp`; the per-joint report of `orient bvh info` is `io/bvh_report.hpp`.
///
/// Conventions (docs/file_formats.md): a joint whose channels read `Zrotation Xrotation
/// Yrotation` has the local rotation `Rz · Rx · Ry` (intrinsic ZXY), angles in degrees in the
/// file and radians everywhere else; position channels give the joint's local translation on
/// their axes (replacing the OFFSET there, as for a root's `Xposition Yposition Zposition`);
/// lengths are in the file's units.

#include <orient/euler.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace orient::io {

/// A BVH channel: a position or a rotation (degrees) along or about one axis.
enum class BvhChannel : unsigned char { x_position, y_position, z_position, x_rotation, y_rotation, z_rotation };

/// `"Xposition"` … `"Zrotation"`.
[[nodiscard]] std::string_view to_string(BvhChannel c) noexcept;

/// One joint of a BVH hierarchy (an End Site too, with no channels).
struct BvhJoint {
    /// As the file names it.
    std::string name;
    int parent = -1;  ///< index of the parent joint, −1 for a root
    /// OFFSET: the rest translation from the parent.
    Vec3<double> offset{};
    /// CHANNELS, in the file's order.
    std::vector<BvhChannel> channels;
    std::vector<Vec3<double>> end_sites;  ///< offsets of the End Site blocks inside this joint
    std::size_t first_channel = 0;  ///< index of this joint's first channel in a frame
};

/// A BVH file as data: the hierarchy, and `frames × channel_count()` motion values (degrees
/// for rotations), frame by frame.
struct Bvh {
    /// Depth first, as in the file.
    std::vector<BvhJoint> joints;
    /// Seconds per frame (`Frame Time:`).
    double frame_time = 1.0 / 30.0;
    /// How far the true frame time may lie from `frame_time`: half a unit in the last digit of
    /// the `Frame Time` as written in the file (0.033333: 5·10⁻⁷), 0 when not read from text.
    double frame_time_resolution = 0;
    /// `Frames:`.
    std::size_t frames = 0;
    /// frames × channel_count() values, frame by frame.
    std::vector<double> motion;

    /// The channels of all joints together.
    [[nodiscard]] std::size_t channel_count() const noexcept {
        return joints.empty() ? 0 : joints.back().first_channel + joints.back().channels.size();
    }
    /// The index of the (first) joint called `name`, if there is one.
    [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const noexcept {
        for (std::size_t j = 0; j < joints.size(); ++j)
            if (joints[j].name == name) return j;
        return std::nullopt;
    }
    /// The value of `channel` (a joint's `first_channel` + its index) in `frame`.
    [[nodiscard]] double value(std::size_t frame, std::size_t channel) const noexcept {
        return motion[frame * channel_count() + channel];
    }
    /// \overload
    [[nodiscard]] double& value(std::size_t frame, std::size_t channel) noexcept {
        return motion[frame * channel_count() + channel];
    }
};

/// How a BVH file is read.
struct BvhReadOptions {
    /// Accept a `Frames:` count that disagrees with the motion lines (use the lines there are),
    /// and a last motion line cut short (a file truncated mid-write: the line is dropped), and
    /// report them in `warnings` instead of failing. A short line before the last is an error
    /// all the same.
    bool lenient_frame_count = false;
};

/// A read file, and what was noticed about it.
struct BvhReadResult {
    /// The file's contents.
    Bvh bvh;
    std::vector<std::string> warnings;  ///< "file:line: warning: …"
};

/// Parses BVH text. `source` names the text in warnings (a file name). Errors carry the line
/// and column (1-based) and a message that names what was expected and what was found; a
/// caller prints them as `file:line:column: error: message`.
[[nodiscard]] Result<BvhReadResult> read_bvh(std::string_view text, std::string_view source = "<bvh>",
                                             const BvhReadOptions& options = {});

/// Reads a file (errors: the file cannot be read, or as `read_bvh`).
[[nodiscard]] Result<BvhReadResult> read_bvh_file(const std::string& path, const BvhReadOptions& options = {});

/// How a BVH file is written.
struct BvhWriteOptions {
    /// Significant digits for motion values; 0: the shortest text that reads back exactly.
    int precision = 0;
};

/// The BVH text of `bvh` (tab indentation, LF line endings). Reading it back gives the same
/// data (exactly, with the default precision).
[[nodiscard]] std::string write_bvh(const Bvh& bvh, const BvhWriteOptions& options = {});

/// The rotation channels of a joint as an intrinsic Euler order, when there are exactly three
/// forming a valid sequence (`ZXY`, or a proper one such as `ZXZ`); otherwise none.
[[nodiscard]] std::optional<EulerOrder> rotation_order(const BvhJoint& joint) noexcept;

/// The nominal frame rate a rounded frame time stands for: the one whole number of frames per
/// second whose frame time lies within `resolution` of `frame_time` (0.033333 ± 5·10⁻⁷: 30),
/// or else the one NTSC rate n · 1000/1001 that does (0.0333667: 29.97…). None when no such
/// rate lies within it, or more than one does (0.03 ± 0.005 could be 29 to 40 fps); a
/// `resolution` of 0 allows the rounding of a double.
[[nodiscard]] std::optional<double> nominal_frame_rate(double frame_time, double resolution) noexcept;

/// The frame rate of keys that are evenly spaced: every channel (its key times, in seconds) with
/// two or more keys has each key within a thousandth of a frame of its place, and all share one
/// spacing within what times of relative precision `precision` allow (2⁻²⁴ for glTF's float32
/// times). Snapped to the nominal rate that spacing stands for (`nominal_frame_rate`), or else
/// 1 / spacing. None when there are no such channels, or the keys are not evenly spaced.
[[nodiscard]] std::optional<double> even_key_rate(const std::vector<std::vector<double>>& channel_times,
                                                  double precision);

}  // namespace orient::io
