#pragma once
/// \file io/bvh.hpp
/// Biovision Hierarchy (BVH) motion-capture files: reading (every channel order, per joint;
/// 3- and 6-channel joints and position channels anywhere; End Sites; any whitespace and line
/// endings), writing, and conversion to and from a skeleton with a clip.
///
/// Conventions (docs/file_formats.md): a joint whose channels read `Zrotation Xrotation
/// Yrotation` has the local rotation `Rz · Rx · Ry` (intrinsic ZXY), angles in degrees in the
/// file and radians everywhere else; position channels give the joint's local translation on
/// their axes (replacing the OFFSET there, as for a root's `Xposition Yposition Zposition`);
/// lengths are in the file's units.

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/euler.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace orient::io {

enum class BvhChannel : unsigned char { x_position, y_position, z_position, x_rotation, y_rotation, z_rotation };

/// `"Xposition"` … `"Zrotation"`.
[[nodiscard]] std::string_view to_string(BvhChannel c) noexcept;

struct BvhJoint {
    std::string name;
    int parent = -1;  ///< index of the parent joint, −1 for a root
    Vec3<double> offset{};
    std::vector<BvhChannel> channels;
    std::vector<Vec3<double>> end_sites;  ///< offsets of the End Site blocks inside this joint
    std::size_t first_channel = 0;        ///< index of this joint's first channel in a frame
};

/// A BVH file as data: the hierarchy, and `frames × channel_count()` motion values (degrees
/// for rotations), frame by frame.
struct Bvh {
    std::vector<BvhJoint> joints;
    double frame_time = 1.0 / 30.0;
    std::size_t frames = 0;
    std::vector<double> motion;

    [[nodiscard]] std::size_t channel_count() const noexcept {
        return joints.empty() ? 0 : joints.back().first_channel + joints.back().channels.size();
    }
    [[nodiscard]] double value(std::size_t frame, std::size_t channel) const noexcept {
        return motion[frame * channel_count() + channel];
    }
};

struct BvhReadOptions {
    /// Accept a `Frames:` count that disagrees with the motion lines (use the lines there are)
    /// and report it in `warnings` instead of failing.
    bool lenient_frame_count = false;
};

struct BvhReadResult {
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

/// What `orient bvh info` reports for one joint's rotation channels.
struct BvhJointReport {
    std::optional<EulerOrder> order;
    /// Per-joint orders (one entry per joint, or empty): where set, they take precedence over
    /// `order` for that joint.
    std::vector<std::optional<EulerOrder>> joint_orders;  ///< none unless exactly three rotation channels in a valid order
    /// Frames whose middle angle lies within the threshold of its singularity (±90° for
    /// Tait–Bryan orders, 0° or 180° for proper ones), where Euler curves turn unstable.
    std::size_t near_lock_frames = 0;
    std::optional<std::size_t> first_near_lock;
    double closest_to_lock_degrees = 180;  ///< over all frames
    /// Frames where the Euler angles jump to another representation of nearby rotations (a
    /// ±360° wrap or the sequence's alternate solution): where `euler_filter` changes them.
    std::size_t discontinuities = 0;
    std::optional<std::size_t> first_discontinuity;
};

/// One report per joint (in joint order); `lock_degrees` is the near-lock threshold.
[[nodiscard]] std::vector<BvhJointReport> analyze(const Bvh& bvh, double lock_degrees = 1.0);

/// A skeleton with a clip, as converted from a BVH file.
template <std::floating_point T>
struct Animation {
    anim::Skeleton<T> skeleton;
    anim::Clip<T> clip;
    double frame_time;
};

/// The BVH's skeleton (OFFSETs as rest translations) and its motion as a clip with keys at
/// every frame (frame k at k · frame_time) interpolated by `mode`. Rotation channels, in
/// whatever number and order, become one quaternion per frame (the product of the axis
/// rotations in channel order). End Sites are not joints of the skeleton.
template <std::floating_point T>
[[nodiscard]] Result<Animation<T>> to_animation(const Bvh& bvh, Interpolation mode = Interpolation::linear);

struct BvhFromClipOptions {
    /// Frames per second of the written motion.
    double fps = 30.0;
    /// Rotation order for every joint (intrinsic, Tait–Bryan: BVH names each axis's channel
    /// once, so `ZXZ` cannot be written); unset: keep each joint's order from `like`, or ZXY
    /// for joints without one.
    std::optional<EulerOrder> order;
    /// Per-joint orders (one entry per joint, or empty): where set, they take precedence over
    /// `order` for that joint.
    std::vector<std::optional<EulerOrder>> joint_orders;
    /// Make each joint's Euler angles continuous over time (`euler_filter`).
    bool filter_euler = true;
    /// Called with the fraction of frames done, if set (a progress bar).
    std::function<void(double)> progress;
};

/// A BVH with the hierarchy of `like` (names, offsets, End Sites, which joints have position
/// channels) and the motion of `clip` sampled at `options.fps` (frames k/fps up to its
/// duration; none for a clip with nothing animated and no duration), with rotations written as
/// Euler angles in the chosen order (intrinsic; three rotation channels per joint).
template <std::floating_point T>
[[nodiscard]] Result<Bvh> to_bvh(const Bvh& like, const anim::Clip<T>& clip, const BvhFromClipOptions& options = {});

}  // namespace orient::io
