#pragma once
/// \file batch/ik.hpp
/// IK for many characters at once (the legs of a crowd), in float, by the SIMD kernels of
/// `orient::batch` (part of that library): the solvers of `anim::solve_two_bone` and
/// `anim::solve_fabrik` lane by lane, over structure-of-arrays inputs, dispatched to the best
/// target of the machine.

#include <orient/anim/ik.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>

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
    std::size_t count = 0;  ///< how many chains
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

/// One chain (a skeleton's arm or leg) for `count` characters: the offsets and limits shared,
/// as a crowd shares its skeleton; each character's base, rotations and target its own. Arrays
/// are per component, then per joint, then per character: rotation component c of joint j of
/// character i is `rotations[c][j * count + i]`.
struct ChainBatch {
    std::size_t count = 0;  ///< characters
    std::size_t joints = 0;  ///< n (at least 1)
    const float* offsets = nullptr;  ///< (n + 1) × 3: each joint's offset in its parent's frame, then the effector's
    const std::optional<SwingTwistLimit<float>>* limits = nullptr;  ///< n, or null for none
    const float* base_rotation[4]{};  ///< per character x, y, z, w (all null: identity)
    const float* base_position[3]{};  ///< per character (all null: the origin)
    float* rotations[4]{};  ///< in and out: the joints' local rotations, x, y, z, w
    const float* target[3]{};  ///< per character
    std::size_t max_iterations = 64;  ///< `ChainOptions::max_iterations`
    float tolerance = 1e-5f;  ///< `ChainOptions::tolerance`: a fraction of the reach
    float* error = nullptr;  ///< out (optional): |effector − target| per character
};

/// FABRIK (`anim::solve_fabrik`) for every character of `batch`, the same steps lane by lane: the
/// backward and forward passes over the positions, the positions turned into rotations joint by
/// joint and clamped to their limits (in float lanes), until every lane of a vector is within the
/// tolerance or the iterations run out. Bone lengths are kept (only rotations change) and every
/// limit holds to float rounding. Precondition: the arrays hold what `count` and `joints` say.
void solve_fabrik(const ChainBatch& batch);

}  // namespace orient::anim
