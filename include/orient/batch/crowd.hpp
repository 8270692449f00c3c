#pragma once
/// \file batch/crowd.hpp
/// Animation at scale: many characters of one skeleton, sampled from clips and taken from
/// local to model space together, in float, by the SIMD kernels of `orient::batch` (part of
/// that library). Characters go in blocks of 16, structure of arrays across the characters of
/// a block (one lane per character), so that each joint of 16 characters is one short run of
/// vector arithmetic: the hierarchy is walked once per block, parents before children, with
/// no dependency between lanes. Nothing allocates after construction; `threads > 1` splits
/// the blocks between that many threads (the calling one and workers started once).

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/result.hpp>

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace orient::anim {

/// A clip prepared for crowd playback: every joint's rotation and translation baked at `fps`
/// (`bake`: frames k/fps over the whole duration, the last at its end), stored per joint and component
/// across frames. Between frames, playback interpolates rotations by nlerp (hemisphere
/// aligned) and translations linearly; times outside [0, duration] are clamped.
class CrowdClip {
public:
    /// Errors: a clip for another skeleton (joint count), a joint whose scale moves off 1 (crowd
    /// playback has no scale), or an `fps` that is not positive and finite or gives more values
    /// than `bake` allows.
    static Result<CrowdClip> create(const Skeleton<float>& skeleton, const Clip<float>& clip, double fps);

    /// The skeleton's joint count.
    [[nodiscard]] std::size_t joints() const noexcept { return joints_; }
    /// The number of baked frames.
    [[nodiscard]] std::size_t frames() const noexcept { return frames_; }
    /// Frames per second.
    [[nodiscard]] float fps() const noexcept { return fps_; }
    /// Seconds from the first frame to the last.
    [[nodiscard]] float duration() const noexcept { return float(frames_ - 1) / fps_; }
    /// Component `k` (0–3: rotation x, y, z, w; 4–6: translation x, y, z) of `joint` at `frame`.
    [[nodiscard]] float key(std::size_t joint, unsigned k, std::size_t frame) const noexcept {
        return keys_[(joint * 7 + k) * frames_ + frame];
    }
    /// All keys: per joint and component, then per frame (`key`).
    [[nodiscard]] const float* data() const noexcept { return keys_.data(); }

private:
    CrowdClip() = default;
    std::vector<float> keys_;
    std::size_t joints_ = 0, frames_ = 0;
    float fps_ = 1;
};

/// Many characters of one skeleton: their local and model poses, updated together (see the file's comment).
class Crowd {
public:
    /// Characters per SIMD block.
    static constexpr std::size_t kBlock = 16;

    /// `characters` characters of `skeleton`, all in the rest pose; `threads` ≥ 1.
    Crowd(const Skeleton<float>& skeleton, std::size_t characters, unsigned threads = 1);
    ~Crowd();
    Crowd(const Crowd&) = delete;
    Crowd& operator=(const Crowd&) = delete;

    /// Samples `clip` at `times[c]` for every character c (local poses), then local → model.
    /// `times` has one entry per character; the clip must be for this skeleton.
    void update(const CrowdClip& clip, std::span<const float> times) noexcept;
    /// Only the sampling step (local poses).
    void sample(const CrowdClip& clip, std::span<const float> times) noexcept;
    /// Only local → model, from the current local poses.
    void local_to_model() noexcept;

    /// The number of characters.
    [[nodiscard]] std::size_t size() const noexcept { return characters_; }
    /// The skeleton's joint count.
    [[nodiscard]] std::size_t joints() const noexcept { return parents_.size(); }
    /// A character's joint, local (after `sample` or `update`).
    [[nodiscard]] Transform<float> local(std::size_t character, std::size_t joint) const noexcept;
    /// A character's joint, in model space (after `local_to_model` or `update`).
    [[nodiscard]] Transform<float> model(std::size_t character, std::size_t joint) const noexcept;

private:
    struct Pool;
    void run(int mode, const CrowdClip* clip, std::span<const float> times) noexcept;
    [[nodiscard]] Transform<float> read(const float* base, std::size_t character, std::size_t joint) const noexcept;

    std::vector<int> parents_;
    std::size_t characters_ = 0, blocks_ = 0;
    std::vector<float> storage_;  // local then model poses, 64-byte aligned inside
    float* local_ = nullptr;
    float* model_ = nullptr;
    std::vector<float> padded_times_;  // the last block's times, padded to kBlock
    std::unique_ptr<Pool> pool_;
};

}  // namespace orient::anim
