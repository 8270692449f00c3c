#pragma once
/// \file anim/skeleton.hpp
/// Skeletons of quaternion joints, poses (the pose vector: per-joint rotations and
/// translations, plus named scalars), and forward kinematics from local to model space —
/// both by quaternion–translation composition and by matrices.

#include <orient/anim/transform.hpp>
#include <orient/detail/contiguous.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace orient::anim {

/// One joint as given to `Skeleton::create`: a unique non-empty name, the index of its parent
/// (−1 for a root), and its rest transform relative to the parent (for BVH: the OFFSET, no
/// rotation and no scale).
template <std::floating_point T>
struct RawJoint {
    /// Unique and not empty.
    std::string name;
    /// The parent's index, −1 for a root; parents come before their children.
    int parent = -1;
    /// The rest translation from the parent (BVH's OFFSET).
    Vec3<T> offset{};
    /// The rest rotation relative to the parent (normalised by `create`).
    Quat<T> rest_rotation = Quat<T>::identity();
    /// The rest scale per axis (glTF node scales; 1 for BVH).
    Vec3<T> rest_scale{T(1), T(1), T(1)};
};

/// An immutable, validated joint hierarchy: names unique and looked up by name, parents before
/// children (topological order), finite rest transforms with unit rotations.
template <std::floating_point T>
class Skeleton {
public:
    /// Validates and builds. Errors name the joint: an empty or duplicate name, a parent index
    /// out of range, a cycle (joint → parent → … → joint), a parent listed after its child (not
    /// topological), a non-finite offset or scale, or a zero/non-finite rest rotation.
    static Result<Skeleton> create(std::span<const RawJoint<T>> joints);

    /// The number of joints.
    [[nodiscard]] std::size_t size() const noexcept { return names_.size(); }
    /// The joint's name.
    [[nodiscard]] const std::string& name(std::size_t joint) const noexcept { return names_[joint]; }
    /// The parent's index, or −1 for a root.
    [[nodiscard]] int parent(std::size_t joint) const noexcept { return parents_[joint]; }
    /// The joint's rest transform relative to its parent.
    [[nodiscard]] const Transform<T>& rest(std::size_t joint) const noexcept { return rest_[joint]; }
    /// Every joint's parent index (−1 for roots), in joint order.
    [[nodiscard]] std::span<const int> parents() const noexcept { return parents_; }
    /// The joint called `name`, if there is one (O(log n)).
    [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
    /// Depth of a joint: 0 for a root.
    [[nodiscard]] std::size_t depth(std::size_t joint) const noexcept;

private:
    Skeleton() = default;
    std::vector<std::string> names_;
    std::vector<int> parents_;
    std::vector<Transform<T>> rest_;
    std::vector<std::size_t> by_name_;  // joint indices sorted by name
};

/// The pose vector: a local rotation, translation and scale for every joint of a skeleton, and
/// named scalar channels (their names live with whatever produces them, e.g. a `Clip`).
/// Blending treats the rotations as quaternions, never as four independent numbers.
template <std::floating_point T>
struct Pose {
    /// One local rotation per joint (unit quaternions).
    std::vector<Quat<T>> rotations;
    /// One local translation per joint.
    std::vector<Vec3<T>> translations;
    /// The named scalar channels' values, in the clip's order.
    std::vector<T> scalars;
    /// One per joint (1, 1, 1 unless a glTF file or a clip scales it).
    std::vector<Vec3<T>> scales;

    /// The skeleton's rest pose (with `scalar_count` zero scalars).
    [[nodiscard]] static Pose rest(const Skeleton<T>& skeleton, std::size_t scalar_count = 0);
    /// The number of joints.
    [[nodiscard]] std::size_t size() const noexcept { return rotations.size(); }
    /// The joint's local transform.
    [[nodiscard]] Transform<T> local(std::size_t joint) const noexcept {
        return {rotations[joint], translations[joint], scales[joint]};
    }
};

/// Forward kinematics by quaternion–translation composition: `model[j] = model[parent(j)] ·
/// local[j]` (`compose`: exact for uniform scales; the `Affine` form below is exact for any).
/// `out` has one element per joint (precondition); no allocation.
template <std::floating_point T>
void local_to_model(const Skeleton<T>& skeleton, const Pose<T>& pose, std::span<Transform<T>> out) noexcept;

/// The same by 3×3 matrices: each local rotation converted to a matrix (times its scale), then
/// chained.
template <std::floating_point T>
void local_to_model(const Skeleton<T>& skeleton, const Pose<T>& pose, std::span<Affine<T>> out) noexcept;

/// Either of the two, into any contiguous range of `Transform`s or `Affine`s that the caller
/// holds (a `std::vector`, a `std::array`, a C array), without spelling the span.
template <std::floating_point T, class Out>
    requires detail::contiguous_of<Out, Transform<T>> || detail::contiguous_of<Out, Affine<T>>
void local_to_model(const Skeleton<T>& skeleton, const Pose<T>& pose, Out& out) noexcept {
    local_to_model(skeleton, pose, std::span(std::data(out), std::size(out)));
}

/// The names among `names` that look most like `name`, best first, at most `count`: for the
/// message when `name` is not a joint. First those equal to it once a namespace prefix is set
/// aside (up to the last ':' or '|' on either side: Mixamo's "mixamorig:Hips" for "Hips") or
/// case is ignored, then those within an edit distance (Levenshtein, ignoring case) of a third
/// of the longer name's length, at least 2, nearest first; ties keep the order of `names`.
[[nodiscard]] std::vector<std::string> similar_names(std::span<const std::string> names, std::string_view name,
                                                     std::size_t count = 3);

}  // namespace orient::anim
