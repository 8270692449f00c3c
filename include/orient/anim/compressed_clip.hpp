#pragma once
/// \file anim/compressed_clip.hpp
/// Error-bounded compression of a clip: its frames at a fixed rate, cut into segments, each
/// track of each segment range-reduced and quantised at the fewest bits that keep every
/// virtual vertex (points at a distance from each joint, in object space through the
/// hierarchy, as the Animation Compression Library measures) within a bound — verified at every
/// frame and every midpoint between frames, with forward kinematics in double on the decoded
/// values (a float pipeline adds its own rounding, about 2⁻²⁴ of the positions' magnitude per
/// joint). Sampled at any time into a `Pose` without allocation. Issue 32's first step: the
/// ratio targets, the crowd on compressed clips and the CLI are still to come.
/// docs/animation.md ("Compression") gives the method, the choices measured and the figures.

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/result.hpp>

#include <cstdint>
#include <vector>

namespace orient::anim {

/// How `CompressedClip::compress` compresses.
struct CompressionOptions {
    /// The largest displacement of a virtual vertex allowed, in the clip's length units (0.01 cm
    /// for a centimetre clip: 0.01).
    double error = 0.01;
    /// The virtual vertices' distance from each joint, in the same units (3 cm: 3).
    double distance = 3;
    /// The frames compressed: the clip baked at this rate (`bake`); the bound holds against
    /// those frames and the slerp (rotations) and lines (translations) between them.
    BakeOptions bake;
    /// Frames per segment (each segment also holds the next one's first frame), 2 to 256.
    std::size_t segment_frames = 16;
};

/// What the compressor measured.
struct CompressionReport {
    std::size_t raw_bytes = 0;  ///< 10 float32 per joint per frame (rotation, translation, scale)
    /// The compressed motion as a serialised form holds it: each moving channel's range over the
    /// clip (six float32), per segment its range in 255ths of that (six bytes) and bit count (one
    /// byte), the packed values, and still channels other than the rest (float32). In memory,
    /// each segment's track also keeps its bit offset, and the still values are T.
    std::size_t compressed_bytes = 0;
    double ratio = 0;  ///< raw ÷ compressed
    double max_error = 0;  ///< the largest virtual-vertex displacement at any frame or midpoint
    std::size_t samples_checked = 0;  ///< frames and midpoints, times joints, times vertices
    double seconds = 0;  ///< the compressor's time
};

/// A clip compressed with a guaranteed error bound (see the file's comment). Rotations and
/// translations are compressed; a clip with scale tracks or scalar channels is refused.
template <std::floating_point T>
class CompressedClip {
public:
    /// Compresses `clip` (of `skeleton`): errors for options out of range, a clip that scales
    /// or has scalar channels, or one `bake` refuses.
    static Result<CompressedClip> compress(const Skeleton<T>& skeleton, const Clip<T>& clip,
                                           const CompressionOptions& options = {});

    /// Seconds: the clip runs over [0, duration].
    [[nodiscard]] T duration() const noexcept { return T(end_time_); }
    /// The number of joints.
    [[nodiscard]] std::size_t joint_count() const noexcept { return rest_rotation_.size(); }
    /// The frames compressed.
    [[nodiscard]] std::size_t frame_count() const noexcept { return frames_; }
    /// Seconds between frames.
    [[nodiscard]] double frame_time() const noexcept { return frame_time_; }
    /// What the compressor measured.
    [[nodiscard]] const CompressionReport& report() const noexcept { return report_; }
    /// Writes every joint's local rotation and translation at time `t` (clamped to the clip)
    /// into `out`, which has the clip's joint count (scales set to 1); allocates nothing.
    void sample(T t, Pose<T>& out) const noexcept;

private:
    CompressedClip() = default;
    struct Track {  // one channel (a joint's rotation or translation) of one segment
        // Its range per component, in 255ths of the channel's range over the clip.
        std::uint8_t lo[3], extent[3];
        std::uint8_t bits;  // per component: 0 to 16, or 32 for raw floats
        std::uint32_t offset;  // into data_, in bits
    };
    enum Kind : std::uint8_t { rest_value, constant, animated };
    void decode(std::size_t segment, std::size_t local_frame, std::size_t joint, Quat<T>& r, Vec3<T>& t) const noexcept;
    friend struct CompressedClipBuilder;

    std::vector<Quat<T>> rest_rotation_;
    std::vector<Vec3<T>> rest_translation_;
    std::vector<Kind> rotation_kind_, translation_kind_;
    std::vector<Track> tracks_;  // segments × joints × 2 (rotation, translation), animated ones used
    std::vector<float> range_;  // joints × 2 × 6: each channel's minimum and extent per component over the clip
    std::vector<std::uint8_t> data_;
    std::size_t frames_ = 0, segment_frames_ = 16, segments_ = 0;
    double frame_time_ = 0, end_time_ = 0;
    CompressionReport report_;
};

}  // namespace orient::anim
