#pragma once
/// \file batch/ik.hpp
/// Two-bone IK for many chains at once (the legs of a crowd), in float, by the SIMD kernels of
/// `orient::batch` (part of that library): the solver of `anim::solve_two_bone` lane by lane,
/// over structure-of-arrays inputs, dispatched to the best target of the machine.

#include <cstddef>
#include <cstdint>

namespace orient::anim {

/// Flags of `TwoBoneBatch::flags`, one byte per chain.
enum TwoBoneFlag : std::uint8_t {
    /// `TwoBoneSolution::reachable`.
    two_bone_reachable = 1,
    /// `TwoBoneSolution::ill_conditioned`.
    two_bone_ill_conditioned = 2,
};

/// `count` two-bone problems as arrays: each pointer holds `count` floats (x, y, z of each
/// point in its own array). The optional arrays are null when not wanted.
struct TwoBoneBatch {
    std::size_t count = 0;
    const float* root[3]{};  ///< the root joints' world positions
    const float* mid[3]{};  ///< the mid joints'
    const float* end[3]{};  ///< the end joints'
    const float* target[3]{};  ///< the targets
    /// The poles (all three or none: `TwoBoneGoal::pole` unset for every chain).
    const float* pole[3]{};
    float soften = 1;  ///< `TwoBoneGoal::soften`, for every chain
    float weight = 1;  ///< `TwoBoneGoal::weight`, for every chain
    float* root_rotation[4]{};  ///< out: `TwoBoneSolution::root_rotation`, x, y, z, w
    float* mid_rotation[4]{};  ///< out: `TwoBoneSolution::mid_rotation`, x, y, z, w
    float* mid_out[3]{};  ///< out (optional): `TwoBoneSolution::mid`
    float* end_out[3]{};  ///< out (optional): `TwoBoneSolution::end`
    float* error = nullptr;  ///< out (optional): `TwoBoneSolution::error`
    std::uint8_t* flags = nullptr;  ///< out (optional): `TwoBoneFlag` bits
};

/// Solves every chain of `batch` as `solve_two_bone<float>` does (no hinge: a straight chain
/// without a pole bends about a fixed perpendicular and is flagged). Agrees with the scalar
/// solver to float rounding (tests/batch: positions within 2·10⁻⁵ of the chain's reach).
void solve_two_bone(const TwoBoneBatch& batch) noexcept;

}  // namespace orient::anim
