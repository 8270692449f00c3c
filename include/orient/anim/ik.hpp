#pragma once
/// \file anim/ik.hpp
/// Inverse kinematics on quaternion joints: the analytic two-bone solver (law of cosines, with
/// a pole, softening and a weight), aim (look-at) with an offset and an up axis, and n-joint
/// chains by CCD (Wang & Chen 1991) and FABRIK (Aristidou & Lasenby 2011) with swing–twist
/// limits. The maths and conventions are in docs/animation.md ("Inverse kinematics").
///
/// Every solver returns finite numbers for finite input: an unreachable target gives the chain
/// stretched towards it, a degenerate configuration the best defined answer with a flag. The
/// solvers work in world (model) space; rotations they return are applied as documented on
/// each, and the `Pose` forms apply them to a skeleton's local rotations.

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/quat.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace orient::anim {

/// What the two-bone solver aims for.
template <std::floating_point T>
struct TwoBoneGoal {
    /// World position the end joint should reach.
    Vec3<T> target{};
    /// World position the mid joint (elbow, knee) bends towards. Unset: the chain keeps its
    /// current bend plane (turned as little as it can about the root→target line).
    std::optional<Vec3<T>> pole;
    /// World axis the mid joint bends about when the chain is straight, so that its current
    /// plane is undefined (right-hand rule: a positive turn of the lower bone folds it towards
    /// the upper one). Unset: the pole decides, or else a fixed perpendicular (flagged).
    std::optional<Vec3<T>> hinge;
    /// In (0, 1]: beyond `soften · (l₁ + l₂)` from the root, the reach approaches full
    /// extension exponentially instead of snapping straight (soft IK); 1 turns it off.
    T soften = T(1);
    /// In [0, 1]: 0 leaves the chain as it is, 1 solves fully; between, both rotations are
    /// scaled (slerp from the identity).
    T weight = T(1);
};

/// The answer of the two-bone solver, in world space.
template <std::floating_point T>
struct TwoBoneSolution {
    /// Turns the whole chain about the root joint: the root's new world rotation is
    /// `root_rotation · R_root`.
    Quat<T> root_rotation = Quat<T>::identity();
    /// The hinge: turns the lower bone about the mid joint, before `root_rotation`; the mid
    /// joint's new world rotation is `root_rotation · mid_rotation · R_mid`. Its axis is the
    /// bend axis, so neither bone's twist changes.
    Quat<T> mid_rotation = Quat<T>::identity();
    /// Where the mid joint is after the solve.
    Vec3<T> mid{};
    /// Where the end joint is after the solve.
    Vec3<T> end{};
    /// |end − target|.
    T error = T(0);
    /// The target lies within the chain's reach, [|l₁ − l₂|, l₁ + l₂] (to 8 ε of the reach).
    bool reachable = true;
    /// The bend plane is poorly defined: the pole (or, without one, the current bend axis)
    /// lies within 0.01 rad of the root→target line, or the chain is straight with neither a
    /// hinge nor a pole. The answer is then blended continuously towards the current plane
    /// rather than flipping, and a small move of the target may turn the plane a lot.
    bool ill_conditioned = false;
};

/// Two-bone IK from the joints' world positions: the interior angle at the mid joint from the
/// law of cosines, then one rotation of the chain about the root that points it at the target
/// and puts the bend plane through the pole. Lengths of both bones are kept exactly (the answer
/// is rotations). A bone of zero length or a non-finite input gives identities, `error` the
/// current distance and `reachable` false.
template <std::floating_point T>
[[nodiscard]] TwoBoneSolution<T> solve_two_bone(const Vec3<T>& root, const Vec3<T>& mid, const Vec3<T>& end,
                                                const TwoBoneGoal<T>& goal) noexcept;

/// Three joints of a skeleton for two-bone IK: `mid` below `root`, `end` below `mid` (not
/// necessarily their children: twist joints between are carried along).
struct TwoBoneJoints {
    std::size_t root = 0;  ///< shoulder, hip
    std::size_t mid = 0;  ///< elbow, knee
    std::size_t end = 0;  ///< wrist, ankle
};

/// Two-bone IK on a pose: solves from the pose's forward kinematics and writes the root's and
/// the mid joint's local rotations. With `keep_end_rotation`, the end joint's local rotation is
/// also set so that its world rotation stays what it was (a planted foot stays flat). Errors: a
/// joint out of range, or `mid` not below `root` or `end` not below `mid`.
template <std::floating_point T>
[[nodiscard]] Result<TwoBoneSolution<T>> two_bone_ik(const Skeleton<T>& skeleton, Pose<T>& pose,
                                                     const TwoBoneJoints& joints, const TwoBoneGoal<T>& goal,
                                                     bool keep_end_rotation = false);

/// What the aim solver aims for.
template <std::floating_point T>
struct AimGoal {
    /// World position to look at.
    Vec3<T> target{};
    /// The joint's local axis that should point at the target (unit length not needed).
    Vec3<T> forward{T(0), T(0), T(1)};
    /// The joint's local axis kept as near `pole` as it can go (into the plane of the aim line
    /// and the pole).
    Vec3<T> up{T(0), T(1), T(0)};
    /// World direction the up axis leans to.
    Vec3<T> pole{T(0), T(1), T(0)};
    /// A point in the joint's local frame from which the aim ray leaves, parallel to `forward`
    /// (the eyes of a head joint): the ray, not the joint's axis, passes through the target.
    Vec3<T> offset{};
    /// In [0, 1]: how much of the correction is applied (slerp from the identity).
    T weight = T(1);
};

/// The answer of the aim solver.
template <std::floating_point T>
struct AimSolution {
    /// In the joint's local frame: the new local rotation is `q · correction`.
    Quat<T> correction = Quat<T>::identity();
    /// The ray reaches the target: false when the target lies inside the sphere through the
    /// offset point (then the joint's own `forward` axis is aimed, ignoring the offset).
    bool reached = true;
    /// The pole lies within 0.01 rad of the aim line, so the roll is poorly defined (it is
    /// blended towards the least rotation instead of flipping).
    bool ill_conditioned = false;
};

/// Aim: the least rotation that makes the ray from `offset` along `forward` pass through the
/// target, then a roll about the joint→target line that brings `up` into the plane of that
/// line and the pole; `joint` is the joint's world transform (scale ignored). A zero axis, a
/// target on the joint or a non-finite input gives the identity with `reached` false.
template <std::floating_point T>
[[nodiscard]] AimSolution<T> solve_aim(const Transform<T>& joint, const AimGoal<T>& goal) noexcept;

/// A joint limit in swing–twist form. The joint's local rotation q is read relative to
/// `reference` (r = reference⁻¹ · q), split as r = swing · twist about `twist_axis`
/// (`swing_twist`), and held inside an elliptical cone for the swing and a range for the twist.
template <std::floating_point T>
struct SwingTwistLimit {
    /// The local rotation the limit is centred on (the rest rotation, usually).
    Quat<T> reference = Quat<T>::identity();
    /// The twist axis in the reference frame: the bone's direction to its child (unit).
    Vec3<T> twist_axis{T(0), T(1), T(0)};
    /// The first swing axis (made perpendicular to `twist_axis`); the second is
    /// `twist_axis × swing_axis`.
    Vec3<T> swing_axis{T(1), T(0), T(0)};
    /// The cone: the swing's rotation vector (s₁, s₂) on the two swing axes satisfies
    /// (s₁/swing_1)² + (s₂/swing_2)² ≤ 1 (radians; equal: a circular cone; 0: no swing there).
    T swing_1 = T(3.141592653589793);
    /// \copydoc swing_1
    T swing_2 = T(3.141592653589793);
    /// The twist angle (radians, in [−π, π]) stays in [twist_min, twist_max].
    T twist_min = T(-3.141592653589793);
    /// \copydoc twist_min
    T twist_max = T(3.141592653589793);
};

/// The nearest-in-kind rotation inside the limit: a swing outside the cone is scaled back to
/// its edge along the same direction, a twist outside the range clamped to the nearer end.
/// Inside, `q` is returned unchanged.
template <std::floating_point T>
[[nodiscard]] Quat<T> clamp(const SwingTwistLimit<T>& limit, const Quat<T>& q) noexcept;

/// How far `q` lies outside the limit (radians): the larger of the swing's excess over the
/// cone's edge along its direction and the twist's over the range; 0 inside, and for an excess
/// within rounding (32 ε rad), which is all a rotation on the edge shows when split again.
template <std::floating_point T>
[[nodiscard]] T violation(const SwingTwistLimit<T>& limit, const Quat<T>& q) noexcept;

/// An n-joint chain for CCD and FABRIK: joint i has local rotation `rotations[i]` and sits at
/// `offsets[i]` in its parent's frame (joint 0's parent is `base`); `offsets[n]` is the end
/// effector (a fingertip, the next joint) in the last joint's frame.
template <std::floating_point T>
struct IkChain {
    /// The world transform of joint 0's parent (scale ignored).
    Transform<T> base{};
    /// n + 1 offsets: the joints', then the effector's.
    std::vector<Vec3<T>> offsets;
    /// n local rotations: the solvers' input and output.
    std::vector<Quat<T>> rotations;
    /// Empty, or one per joint (unset: free).
    std::vector<std::optional<SwingTwistLimit<T>>> limits;
};

/// When the chain solvers stop.
template <std::floating_point T>
struct ChainOptions {
    /// At most this many sweeps over the chain.
    std::size_t max_iterations = 64;
    /// Stop once the effector is within `tolerance · reach` of the target, where `reach` is
    /// the sum of the chain's offsets' lengths after the first.
    T tolerance = T(1e-10);
};

/// What a chain solve reached.
template <std::floating_point T>
struct ChainSolution {
    /// |effector − target| after the solve (absolute, in the chain's units).
    T error = T(0);
    /// Sweeps done.
    std::size_t iterations = 0;
    /// Within the tolerance.
    bool converged = false;
};

/// The world positions of the chain's joints and its effector (n + 1 of them), by forward
/// kinematics. `out` has n + 1 elements (precondition).
template <std::floating_point T>
void chain_positions(const IkChain<T>& chain, std::span<Vec3<T>> out) noexcept;

/// Cyclic coordinate descent (Wang & Chen 1991): from the last joint to the first, each turns
/// by the least rotation that points its joint→effector line at the target, then is clamped to
/// its limit; sweeps repeat until the tolerance or the iteration count. Only rotations change,
/// so bone lengths are exact, and every limit holds after every step.
template <std::floating_point T>
ChainSolution<T> solve_ccd(IkChain<T>& chain, const Vec3<T>& target, const ChainOptions<T>& options = {});

/// FABRIK (Aristidou & Lasenby 2011): a backward pass from the target and a forward pass from
/// the fixed root over the joint positions, each keeping the bone lengths; then the positions
/// become rotations joint by joint from the root (the least rotation onto each new bone
/// direction), each clamped to its limit, and the positions are recomputed from the rotations
/// before the next sweep. An unreachable target gives the chain stretched towards it.
template <std::floating_point T>
ChainSolution<T> solve_fabrik(IkChain<T>& chain, const Vec3<T>& target, const ChainOptions<T>& options = {});

/// The chain of consecutive joints `path` of a skeleton (each the parent of the next; the
/// last is the effector, whose own rotation is not solved) in a pose: the base is the first
/// joint's parent's model transform. Errors: fewer than two joints, an index out of range, or
/// a joint that is not the parent of the next.
template <std::floating_point T>
[[nodiscard]] Result<IkChain<T>> chain_from_pose(const Skeleton<T>& skeleton, const Pose<T>& pose,
                                                 std::span<const std::size_t> path);

/// The skeleton's joints from `from` down to `to` (both included), when `from` is an ancestor
/// of `to`; none otherwise.
template <std::floating_point T>
[[nodiscard]] std::optional<std::vector<std::size_t>> joint_path(const Skeleton<T>& skeleton, std::size_t from,
                                                                 std::size_t to);

/// The solvers above, applied to a range of baked frames (what `orient bvh ik` and the Python
/// package's `BvhFile.ik` do).
template <std::floating_point T>
struct FramesIk {
    /// Which solver.
    enum class Solver { two_bone, ccd, fabrik, aim };
    Solver solver = Solver::two_bone;  ///< \copydoc Solver
    /// two-bone: the root, mid and end joints (`TwoBoneJoints`); ccd, fabrik: the joints from
    /// the chain's first down to the effector (`joint_path`); aim: the one joint turned.
    std::vector<std::size_t> joints;
    /// The frames solved: first … last − 1.
    std::size_t first = 0;
    std::size_t last = 0;  ///< \copydoc first
    /// One world target for every frame, or one per frame of the range.
    std::vector<Vec3<T>> targets;
    /// two-bone: `TwoBoneGoal::pole`.
    std::optional<Vec3<T>> pole;
    /// two-bone: `TwoBoneGoal::soften`.
    T soften = T(1);
    /// All solvers: the share applied (two-bone and aim: their weight; the chains: slerp from
    /// each joint's rotation towards the solved one).
    T weight = T(1);
    /// aim: `AimGoal::forward`.
    Vec3<T> forward{T(0), T(0), T(1)};
    /// aim: `AimGoal::up`.
    Vec3<T> up{T(0), T(1), T(0)};
    /// aim: `AimGoal::pole`, the world up.
    Vec3<T> world_up{T(0), T(1), T(0)};
    /// ccd, fabrik.
    ChainOptions<T> chain;
};

/// What `ik_frames` reached.
template <std::floating_point T>
struct FramesIkReport {
    /// The largest distance from the effector to its target (aim: the largest angle, radians).
    T worst = T(0);
    /// Frames out of reach (two-bone), not reached (aim), or not converged (chains).
    std::size_t missed = 0;
    /// Frames the solver flagged ill-conditioned (two-bone, aim).
    std::size_t ill_conditioned = 0;
};

/// Solves every frame of the range in `frames` (a clip of `skeleton` baked) and writes the
/// joints' new local rotations into it. Errors: joints that do not form the solver's chain, a
/// range outside the frames, or a target count that is neither 1 nor the range's length.
template <std::floating_point T>
[[nodiscard]] Result<FramesIkReport<T>> ik_frames(const Skeleton<T>& skeleton, BakedClip<T>& frames,
                                                  const FramesIk<T>& goal);

}  // namespace orient::anim
