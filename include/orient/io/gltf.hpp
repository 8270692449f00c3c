#pragma once
/// \file io/gltf.hpp
/// glTF 2.0 skeletal animation: export of a skeleton with a clip, baked frames or a pose as a
/// node hierarchy with rotation (quaternion, LINEAR), translation and scale channels, as
/// `.gltf` + `.bin` or one `.glb`, and writing those files atomically;
/// and import of a file's node hierarchy and one of its animations, with STEP, LINEAR and
/// CUBICSPLINE tracks exactly as the specification defines them. Part of the `orient::gltf`
/// library (tinygltf inside; nothing of it in this header).

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/result.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace orient::io {

/// How `to_gltf` writes.
struct GltfExportOptions {
    /// The keys written (`anim::bake`): their frame time, the slack of the clip's duration, and
    /// a progress callback.
    anim::BakeOptions bake;
    double scale = 1;  ///< lengths are multiplied by this (glTF is in metres: 0.01 for centimetres)
    /// The asset's `generator`.
    std::string generator = "orient";
    /// `write_gltf_files` replaces existing files only when this is set (otherwise an existing
    /// file is an error and nothing is written).
    bool overwrite = false;
};

/// A file to write: its path and its bytes.
struct GltfFile {
    /// Where it goes.
    std::string path;
    /// What it holds.
    std::string bytes;
};

/// The glTF for `path`: a `.glb` (one file) when `path` ends in `.glb`, the `.gltf` and a
/// `.bin` beside it with the same stem when it ends in `.gltf` (any other name is an error).
/// One node per joint (name, rest translation, rotation and scale, children), one scene of the
/// roots, one animation with a LINEAR rotation, translation and scale channel for every joint
/// with such a track, keyed at the frames of `options.bake` (the whole duration, the last key
/// at its end); consecutive quaternions kept in one hemisphere.
template <std::floating_point T>
[[nodiscard]] Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>& skeleton, const anim::Clip<T>& clip,
                                                    const std::string& path, const GltfExportOptions& options = {});

/// The same for frames already baked (`anim::bake`, or frames edited after it, as
/// `anim::blend_into` does): keyed at the frames' times, with a channel for each joint's
/// rotation, translation and scale that moves off its rest value in any frame.
/// (`options.bake` is not used.)
template <std::floating_point T>
[[nodiscard]] Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>& skeleton,
                                                    const anim::BakedClip<T>& frames, const std::string& path,
                                                    const GltfExportOptions& options = {});

/// One pose, no animation: the nodes hold the pose's local transforms (a character posed for a
/// still, a rest pose corrected).
template <std::floating_point T>
[[nodiscard]] Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>& skeleton, const anim::Pose<T>& pose,
                                                    const std::string& path, const GltfExportOptions& options = {});

/// Writes files (`to_gltf`'s, or any path and bytes) so that none is ever left half written:
/// each goes to a temporary beside it (`.tmp-orient`), and only when all are written are they
/// renamed into place. A symbolic link is written through (its target replaced, the link kept).
/// Errors, with nothing replaced: an existing file when `overwrite` is false, a missing folder,
/// a failed write. Gives the number of files written.
[[nodiscard]] Result<std::size_t> write_files(std::span<const GltfFile> files, bool overwrite = false);

/// `to_gltf` then `write_files` (with `options.overwrite`): `path` ending in `.glb` gives one
/// file, in `.gltf` the `.gltf` and its `.bin`, written together or not at all. (Overloads
/// without options rather than a default argument: GCC 12 warns, wrongly, about a default
/// `GltfExportOptions{}` built at the call.)
template <std::floating_point T>
[[nodiscard]] Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                                   const anim::Clip<T>& clip, const GltfExportOptions& options);
/// \overload
template <std::floating_point T>
[[nodiscard]] Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                                   const anim::BakedClip<T>& frames, const GltfExportOptions& options);
/// \overload
template <std::floating_point T>
[[nodiscard]] Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                                   const anim::Pose<T>& pose, const GltfExportOptions& options);
/// \overload
template <std::floating_point T>
[[nodiscard]] Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                                   const anim::Clip<T>& clip);
/// \overload
template <std::floating_point T>
[[nodiscard]] Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                                   const anim::BakedClip<T>& frames);
/// \overload
template <std::floating_point T>
[[nodiscard]] Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                                   const anim::Pose<T>& pose);

/// A glTF file's hierarchy and one animation, as `read_gltf` gives them.
template <std::floating_point T>
struct GltfAnimation {
    /// The default scene's nodes as joints.
    anim::Skeleton<T> skeleton;
    /// The animation's channels as tracks.
    anim::Clip<T> clip;
    std::vector<std::string> warnings;  ///< what was read but not used (morph weights, nodes outside the scene)
    /// The uncertainty of the clip's duration (seconds): key times are float32 in glTF, so the
    /// last key may lie a float's rounding past a whole frame. Pass it as
    /// `anim::BakeOptions::duration_slack` when baking at the keys' rate.
    double duration_slack = 0;
};

/// Reads `.gltf` or `.glb`: the default scene's node hierarchy (depth first; names made unique
/// with `#index` where the file repeats them; a node matrix is split into translation,
/// rotation and scale, a reflection being a negative x scale) and animation `animation`'s
/// rotation, translation and scale channels. STEP becomes
/// `Interpolation::step`, LINEAR `Interpolation::slerp` (slerp), CUBICSPLINE
/// `Interpolation::cubic_spline` with the file's tangents. Times are kept as they are (the
/// clip runs from 0 to the last key). Float and normalised-integer accessors are read.
template <std::floating_point T>
[[nodiscard]] Result<GltfAnimation<T>> read_gltf(const std::string& path, std::size_t animation = 0);

/// One channel of an animation, as the file holds it.
struct GltfChannelInfo {
    std::size_t node = 0;  ///< the target node's index
    std::string path;  ///< "rotation", "translation", "scale" or "weights"
    std::string interpolation;  ///< "STEP", "LINEAR" or "CUBICSPLINE"
    /// How many key times.
    std::size_t keys = 0;
    double start = 0;  ///< its first key time (seconds)
    double end = 0;  ///< its last key time
};

/// One animation of a glTF file.
struct GltfAnimationInfo {
    /// As the file names it (may be empty).
    std::string name;
    /// Its channels, in the file's order.
    std::vector<GltfChannelInfo> channels;
    double start = 0;  ///< the first key time over its channels
    double end = 0;  ///< the last
    /// Frames per second, when the keys of every channel with two or more keys are evenly spaced
    /// (each within a thousandth of a frame of its place), all at one spacing: snapped to the
    /// whole or NTSC rate that spacing stands for within float precision (`nominal_frame_rate`),
    /// or else 1 / spacing. None otherwise.
    std::optional<double> key_rate;
};

/// One node of a glTF file.
struct GltfNodeInfo {
    std::string name;  ///< for a node of the default scene, its joint's name in `read_gltf`
    int parent = -1;  ///< the parent node, −1 for a root
    int joint = -1;  ///< its joint in `read_gltf`'s skeleton, −1 for a node outside the scene
    bool mesh = false;  ///< whether the node carries a mesh
    bool camera = false;  ///< a camera
    bool skin = false;  ///< a skin
};

/// What a glTF file holds, for a report: the asset, its nodes, and every animation's channels.
struct GltfInfo {
    std::string version;  ///< the asset's version ("2.0")
    std::string generator;  ///< and generator
    std::size_t scenes = 0;  ///< how many scenes
    std::size_t meshes = 0;  ///< meshes
    std::size_t skins = 0;  ///< and skins
    /// Every node, in the file's order.
    std::vector<GltfNodeInfo> nodes;
    /// Every animation, in the file's order.
    std::vector<GltfAnimationInfo> animations;
    std::vector<std::string> warnings;  ///< the loader's
};

/// Reads `.gltf` or `.glb` and reports what it holds (`GltfInfo`). Errors: an unreadable file, a
/// hierarchy `read_gltf` cannot read, a channel with no target node or sampler, or key times it
/// cannot read.
[[nodiscard]] Result<GltfInfo> describe_gltf(const std::string& path);

}  // namespace orient::io
