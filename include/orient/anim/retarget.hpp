#pragma once
/// \file anim/retarget.hpp
/// Retargeting motion from one skeleton onto another: joint maps (automatic, by the naming
/// schemes of common rigs, or from a two-column file), rest-pose alignment (bone directions,
/// up axis, units, proportions), the world rotations carried across and made local again,
/// joints between mapped ones sharing the change, and foot contacts held by two-bone IK. The
/// maths and the map file format are in docs/animation.md ("Retargeting").

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/result.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace orient::anim {

/// The role a joint name plays in a humanoid rig, as a canonical name ("hips", "spine",
/// "neck", "head", "left_shoulder" (the clavicle), "left_upper_arm", "left_lower_arm",
/// "left_hand", "left_upper_leg", "left_lower_leg", "left_foot", "left_toes", fingers as
/// "left_index_1" …, and the same for "right_"), one per joint of `names` (empty where none).
/// The names of CMU/cgspeed, Mixamo (with or without `mixamorig:`), Biovision, 3ds Max Biped
/// (`Bip01 L Thigh`), MotionBuilder/Daz (`lShldr`), H36M and SMPL are read; a word that means
/// different joints in different schemes is read from the skeleton's other names ("shoulder"
/// is the upper arm where the same side has a collar or an elbow; "foot" is the toes where
/// there is an ankle; "hand" the hand's end where there is a wrist). Spines and necks of
/// several joints are "spine" and "neck" (their order is the depth).
[[nodiscard]] std::vector<std::string> joint_roles(std::span<const std::string> names);

/// Pairs of (source joint, target joint) indices, and the joints left out on each side.
struct JointMap {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;  ///< by target joint order
    std::vector<std::size_t> unmapped_source;  ///< source joints in no pair
    std::vector<std::size_t> unmapped_target;  ///< target joints in no pair
};

/// The automatic map: joints with the same role, each once, and joints without a role that
/// have the same name (namespace set aside, case ignored); a spine or neck of as many joints on
/// both sides joint by joint, and otherwise the first with the first and the last with the last (one joint
/// meets the last: a single chest is where the arms hang), the ones between left to share
/// the change (`retarget`).
template <std::floating_point T>
[[nodiscard]] JointMap auto_map(const Skeleton<T>& source, const Skeleton<T>& target);

/// A user's map file (docs/animation.md): one pair per line, the source joint's name, then
/// the target's, separated by a tab or by spaces (a name with spaces is written in double
/// quotes); `#` starts a comment; blank lines are skipped. Errors carry the line and column
/// and name the problem: a joint the skeleton does not have (with the names most like it), a
/// missing or third column, an unclosed quote, a joint mapped twice.
template <std::floating_point T>
[[nodiscard]] Result<JointMap> read_joint_map(std::string_view text, const Skeleton<T>& source,
                                              const Skeleton<T>& target);

/// Which pose of a skeleton stands for its rest pose in the alignment.
template <std::floating_point T>
struct RestPose {
    /// `skeleton`: the skeleton's own rest (a BVH's zero pose, usually a T-pose); `frame`: that
    /// frame of the clip (`frame`); `pose`: the given pose.
    enum class Kind { skeleton, frame, pose };
    Kind kind = Kind::skeleton;  ///< which of the three
    std::size_t frame = 0;  ///< with Kind::frame
    Pose<T> pose;  ///< with Kind::pose
};

/// When a foot is in contact with the ground, and how a contact is held.
struct ContactOptions {
    /// A foot is slow when its speed (over 1/30 s either side) is at most this many hip heights
    /// per second (25 cm/s for a 1 m hip height) …
    double speed = 0.25;
    /// … and low when its height above its lowest slow point within a second either side is at
    /// most this fraction of the hip height (6 cm).
    double height = 0.06;
    /// A contact lasts at least this long (seconds); shorter runs of low, slow frames are not.
    double min_duration = 0.05;
    /// The IK is blended in before a contact and out after it over this long (seconds; at least
    /// one frame): the foot moves smoothly to its planted place and back.
    double blend = 0.1;
};

/// How a clip is retargeted.
template <std::floating_point T>
struct RetargetOptions {
    /// Unset: `auto_map`.
    std::optional<JointMap> map;
    /// The source's rest pose (`RestPose`).
    RestPose<T> source_rest;
    /// The target's (`RestPose`; a frame is not allowed: the target has no clip).
    RestPose<T> target_rest;
    /// Hold foot contacts with two-bone IK (needs each side's upper leg, lower leg and foot in
    /// the target, and the foot in the source, by role).
    bool feet = true;
    /// The contact thresholds.
    ContactOptions contacts;
};

/// What a foot did, before and after the contacts were held.
template <std::floating_point T>
struct FootReport {
    std::string source_joint;  ///< the source's foot (ankle) by name
    std::string target_joint;  ///< the target's foot (ankle) by name
    std::size_t contacts = 0;  ///< how many contacts
    std::size_t contact_frames = 0;  ///< frames inside them
    /// Foot skate: the foot's horizontal movement from one contact frame to the next (target
    /// units per frame), mean and largest, in the retargeted clip without IK and with it.
    T skate_before_mean = 0;
    T skate_before_max = 0;  ///< \copydoc skate_before_mean
    T skate_after_mean = 0;  ///< \copydoc skate_before_mean
    T skate_after_max = 0;  ///< \copydoc skate_before_mean
    /// Per frame: 1 inside a contact, 0 outside.
    std::vector<unsigned char> contact;
};

/// What `retarget` did.
template <std::floating_point T>
struct RetargetReport {
    JointMap map;  ///< the map used
    T scale = 1;  ///< target hip height ÷ source hip height: the root path's scale
    T source_hip_height = 0;  ///< in the source's units
    T target_hip_height = 0;  ///< in the target's units
    Vec3<T> source_up{};  ///< the source's up axis found (a unit coordinate axis)
    Vec3<T> target_up{};  ///< the target's
    Quat<T> axes = Quat<T>::identity();  ///< the rotation from the source's axes to the target's
    std::vector<FootReport<T>> feet;  ///< one per foot held (left, then right)
    /// The most the hips were lowered to bring a held foot within its leg's reach (target units).
    T lowest_hips = 0;
};

/// A retargeted clip with its report.
template <std::floating_point T>
struct Retargeted {
    BakedClip<T> frames;  ///< the target's frames, at the source's frame times
    RetargetReport<T> report;  ///< what was done, and the figures
};

/// Retargets `frames` of `source` onto `target`. For each mapped pair (j, k), the target's world
/// rotation at frame f is A · Δⱼ(f) · A⁻¹ · Qₖ · Wₖ, where Δⱼ(f) = Wⱼ(f) · Wⱼ(rest)⁻¹ is the
/// source joint's world change from its rest, A the rotation between the two skeletons' axes
/// (up, then left), Wₖ the target's rest world rotation and Qₖ the rotation that lays the
/// target's rest bones (to its mapped children) along the source's; local rotations follow
/// from the parents. Unmapped target joints between mapped ones take the slerp of their
/// neighbours' world changes by depth; the others keep their rest rotation. The hips' path is
/// the source's times the hip-height ratio, turned by A, the ground kept at each skeleton's
/// rest foot height. With `options.feet`, each contact found on the source is held on the
/// target by two-bone IK (the foot's world rotation kept), blended in and out. Errors: a
/// `frames` of another joint count, a rest frame out of range or a pose of the wrong size, a
/// map that pairs joints out of range, or no mapped joint.
template <std::floating_point T>
[[nodiscard]] Result<Retargeted<T>> retarget(const Skeleton<T>& source, const BakedClip<T>& frames,
                                             const Skeleton<T>& target, const RetargetOptions<T>& options = {});

}  // namespace orient::anim
