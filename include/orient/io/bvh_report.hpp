#pragma once
/// \file io/bvh_report.hpp
/// What `orient bvh info` reports about a BVH file's Euler channels, joint by joint: how close
/// they come to gimbal lock, and where they jump to another representation of nearby
/// rotations.

#include <orient/io/bvh.hpp>

#include <cstddef>
#include <optional>
#include <vector>

namespace orient::io {

/// What `orient bvh info` reports for one joint's rotation channels.
struct BvhJointReport {
    std::optional<EulerOrder> order;  ///< none unless exactly three rotation channels in a valid order
    /// The frames (ascending) whose middle angle lies within the threshold of its singularity
    /// (±90° for Tait–Bryan orders, 0° or 180° for proper ones), where Euler curves turn
    /// unstable.
    std::vector<std::size_t> near_lock;
    double closest_to_lock_degrees = 180;  ///< over all frames
    /// The jumps, as events: the frames (ascending) where the Euler angles jump to another
    /// representation of nearby rotations (a ±360° wrap, or into or out of the sequence's
    /// alternate solution), i.e. where the difference between the angles and their
    /// `euler_filter`ed curve changes by more than 90° in some angle from one frame to the next.
    /// A stretch of frames written in the alternate solution is two events, its entry and its
    /// exit, however long it is.
    std::vector<std::size_t> discontinuities;
    /// The frames (ascending) whose angles `euler_filter` changes (by more than 10⁻⁶°): every
    /// frame after a wrap until it is undone, every frame of an alternate-solution stretch.
    std::vector<std::size_t> filter_changes;
};

/// One report per joint (in joint order); `lock_degrees` is the near-lock threshold.
[[nodiscard]] std::vector<BvhJointReport> analyze(const Bvh& bvh, double lock_degrees = 1.0);

}  // namespace orient::io
