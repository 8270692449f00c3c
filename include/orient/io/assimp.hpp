#pragma once
/// \file io/assimp.hpp
/// FBX, Collada and the other interchange formats the Open Asset Import Library (assimp) reads,
/// as orient's skeletons and clips: a file's joints and one of its animations (takes), with the
/// file's units and up axis applied or kept, FBX's pivot helper nodes folded into their joints,
/// and keys at their own times. Part of the optional `orient::assimp` library (assimp inside;
/// nothing of it in this header). docs/file_formats.md says what is read and how.

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace orient::io {

/// Which way the result's axes point (`SceneReadOptions::up`).
enum class SceneUp : unsigned char {
    file,  ///< as the file stores them (a Collada file's axes, before assimp turns them Y-up)
    y,  ///< +Y up, +Z forward, +X to the side: orient's, glTF's and BVH's usual frame
    z,  ///< +Z up, −Y forward, +X to the side: Blender's and 3ds Max's
};

/// How `read_scene` reads.
struct SceneReadOptions {
    /// The take (FBX animation stack, Collada animation), by name or by index; empty: the first.
    std::string take;
    /// Metres per unit of the result's lengths (0.01 for centimetres); unset: the file's own unit,
    /// the numbers as the file holds them. A file that does not say its unit cannot be converted.
    std::optional<double> metres_per_unit;
    /// The result's axes.
    SceneUp up = SceneUp::y;
    /// Re-express every joint's frame so that the rest pose has no rotation (each frame its rest
    /// world frame; offsets and keys turned to match): BVH's convention, where all channels
    /// zero is the rest pose. Positions are unchanged. Not done (with a warning) when a joint
    /// has a scale.
    bool zero_rest = false;
};

/// One take of a file, for a report.
struct SceneTakeInfo {
    /// As the file names it.
    std::string name;
    /// Seconds from its first key to its last.
    double duration = 0;
    /// The first key's time in the file (seconds): the clip's time 0.
    double start = 0;
    /// The file's ticks per second (0 where it gives none and assimp's 25 was assumed).
    double ticks_per_second = 0;
    /// Animated nodes.
    std::size_t channels = 0;
    std::size_t rotation_keys = 0;  ///< over all its channels
    std::size_t position_keys = 0;  ///< over all its channels
    std::size_t scaling_keys = 0;  ///< over all its channels
    /// Frames per second when every channel's keys are evenly spaced at one spacing (`key_rate`).
    std::optional<double> key_rate;
};

/// One node of a file, for a report.
struct SceneNodeInfo {
    std::string name;  ///< as the file names it
    int parent = -1;  ///< its parent node (in this list), −1 for the scene's root
    /// Its joint in `read_scene`'s skeleton; −1 for a node that is not one (no bone at or below
    /// it), or a pivot helper (see `folded_into`).
    int joint = -1;
    /// For an FBX pivot helper (`X_$AssimpFbx$_PreRotation` and the like): the node it is folded
    /// into; −1 otherwise.
    int folded_into = -1;
    bool bone = false;  ///< a mesh's bone, a skeleton's bone or an animated node
    bool mesh = false;  ///< carries a mesh
};

/// What a file holds: its format, units, axes, nodes and takes.
struct SceneInfo {
    std::string format;  ///< assimp's name for the format ("Autodesk FBX Importer")
    std::string format_version;  ///< as the file says (FBX: 7400)
    std::string generator;  ///< the program that wrote it, where the file says
    /// Metres per unit of the file's lengths; none when the file does not say (OBJ, say).
    std::optional<double> metres_per_unit;
    /// Where that came from ("FBX UnitScaleFactor 1 (cm)", "Collada <unit meter=\"1\">").
    std::string unit_source;
    /// The file's up axis (a unit vector in its own coordinates); none when the file does not say.
    std::optional<Vec3<double>> up;
    /// The file's front axis, likewise.
    std::optional<Vec3<double>> front;
    std::size_t meshes = 0;  ///< how many meshes
    std::size_t bones = 0;  ///< distinct bones over the meshes' and skeletons'
    /// Every node, depth first from the root.
    std::vector<SceneNodeInfo> nodes;
    /// Every take, in the file's order.
    std::vector<SceneTakeInfo> takes;
    /// The joints `read_scene` makes (a skeleton needs bones or animated nodes).
    std::size_t joints = 0;
    std::vector<std::string> warnings;  ///< what was read but not used, and what was repaired
};

/// A file's skeleton and one take as a clip, as `read_scene` gives them.
template <std::floating_point T>
struct SceneAnimation {
    /// The file's bones and their ancestors, as joints; pivot helpers folded in.
    anim::Skeleton<T> skeleton;
    /// The take's keys, at their times less the take's start.
    anim::Clip<T> clip;
    /// The take read: its index and its report (none when the file has no animation: the clip
    /// is then the rest pose, of duration 0).
    std::optional<std::size_t> take;
    SceneTakeInfo take_info;  ///< the take's report (empty without a take)
    /// Metres per unit of the skeleton's lengths; none when the file does not say its unit and
    /// the numbers were kept.
    std::optional<double> metres_per_unit;
    /// The rest pose: "bind pose" (the meshes' inverse bind matrices) or "node transforms".
    std::string rest;
    /// Every time at which the take has a key (seconds from its start, increasing): the file's
    /// own times, uneven where the file's are.
    std::vector<double> key_times;
    /// The uncertainty of the clip's duration (seconds): a difference of the file's times, known
    /// to a few of a double's roundings. Pass it as `anim::BakeOptions::duration_slack`.
    double duration_slack = 0;
    std::vector<std::string> warnings;  ///< what was read but not used, and what was repaired
};

/// Reads a file through assimp (FBX binary and ASCII, Collada, and whatever else assimp reads):
/// - joints are the nodes that are bones (of a mesh or a skeleton) or are animated, and their
///   ancestors below the scene's root, depth first; names made unique with `#index` where the
///   file repeats them;
/// - FBX pivot helper nodes are folded into the node they belong to (their transforms, animated
///   or not, multiplied into its rest and keys), never kept as joints;
/// - the rest pose is the meshes' bind pose where they have one (a joint without keys whose node
///   transform differs from it gets one key of its node transform), else the node transforms;
/// - uniform scales that do not change over time (Blender's armature scale) are applied to the
///   lengths below them; others are kept as scales;
/// - the take's rotation keys become slerp tracks and its position and scaling keys linear ones
///   (assimp's keys have no interpolation of their own: both are how assimp means them played),
///   at their own times less the take's start; channels that never change become rest values;
/// - units and axes are converted to `options` (the roots' rotations and translations turned,
///   every length scaled).
/// Errors name the file and assimp's reason, a take that is not there, a key that is not finite
/// or not a rotation, key times that go backwards, and a file without bones or animation.
template <std::floating_point T>
[[nodiscard]] Result<SceneAnimation<T>> read_scene(const std::string& path, const SceneReadOptions& options = {});

/// Reads a file through assimp and reports what it holds (`SceneInfo`).
[[nodiscard]] Result<SceneInfo> describe_scene(const std::string& path);

}  // namespace orient::io
