#pragma once
/// \file io/gltf.hpp
/// glTF 2.0 skeletal animation: export of a skeleton with a clip as a node hierarchy with
/// rotation (quaternion, LINEAR) and translation channels, as `.gltf` + `.bin` or one `.glb`;
/// and import of a file's node hierarchy and one of its animations, with STEP, LINEAR and
/// CUBICSPLINE tracks exactly as the specification defines them. Part of the `orient::gltf`
/// library (tinygltf inside; nothing of it in this header).

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/result.hpp>

#include <optional>
#include <string>
#include <vector>

namespace orient::io {

struct GltfExportOptions {
    /// The keys written (`anim::bake`): their frame time, the slack of the clip's duration, and
    /// a progress callback.
    anim::BakeOptions bake;
    double scale = 1;  ///< lengths are multiplied by this (glTF is in metres: 0.01 for centimetres)
    std::string generator = "orient";
};

/// A file to write: its path and its bytes.
struct GltfFile {
    std::string path;
    std::string bytes;
};

/// The glTF for `path`: a `.glb` (one file) when `path` ends in `.glb`, the `.gltf` and a
/// `.bin` beside it with the same stem when it ends in `.gltf` (any other name is an error). One node per joint (name, rest translation and
/// rotation, children), one scene of the roots, one animation with a LINEAR rotation channel
/// for every joint with a rotation track and a LINEAR translation channel for every joint with
/// a translation track, keyed at the frames of `options.bake` (the whole duration, the last key
/// at its end); consecutive quaternions kept in one hemisphere.
template <std::floating_point T>
[[nodiscard]] Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>& skeleton, const anim::Clip<T>& clip,
                                                    const std::string& path, const GltfExportOptions& options = {});

template <std::floating_point T>
struct GltfAnimation {
    anim::Skeleton<T> skeleton;
    anim::Clip<T> clip;
    std::vector<std::string> warnings;  ///< what was read but not used (scale channels, morph weights)
    /// The uncertainty of the clip's duration (seconds): key times are float32 in glTF, so the
    /// last key may lie a float's rounding past a whole frame. Pass it as
    /// `anim::BakeOptions::duration_slack` when baking at the keys' rate.
    double duration_slack = 0;
};

/// Reads `.gltf` or `.glb`: the default scene's node hierarchy (depth first; names made unique
/// with `#index` where the file repeats them; a node matrix is split into rotation and
/// translation) and animation `animation`'s rotation and translation channels. STEP becomes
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
    std::size_t keys = 0;
    double start = 0, end = 0;  ///< its first and last key time (seconds)
};

struct GltfAnimationInfo {
    std::string name;
    std::vector<GltfChannelInfo> channels;
    double start = 0, end = 0;  ///< the first and last key time over its channels
    /// Frames per second, when the keys of every channel with two or more keys are evenly spaced
    /// (each within a thousandth of a frame of its place), all at one spacing: snapped to the
    /// whole or NTSC rate that spacing stands for within float precision (`nominal_frame_rate`),
    /// or else 1 / spacing. None otherwise.
    std::optional<double> key_rate;
};

struct GltfNodeInfo {
    std::string name;  ///< for a node of the default scene, its joint's name in `read_gltf`
    int parent = -1;  ///< the parent node, −1 for a root
    int joint = -1;  ///< its joint in `read_gltf`'s skeleton, −1 for a node outside the scene
    bool mesh = false, camera = false, skin = false;  ///< what the node carries
};

/// What a glTF file holds, for a report: the asset, its nodes, and every animation's channels.
struct GltfInfo {
    std::string version, generator;
    std::size_t scenes = 0, meshes = 0, skins = 0;
    std::vector<GltfNodeInfo> nodes;
    std::vector<GltfAnimationInfo> animations;
    std::vector<std::string> warnings;  ///< the loader's
};

/// Reads `.gltf` or `.glb` and reports what it holds (`GltfInfo`). Errors: an unreadable file, a
/// hierarchy `read_gltf` cannot read, a channel with no target node or sampler, or key times it
/// cannot read.
[[nodiscard]] Result<GltfInfo> describe_gltf(const std::string& path);

}  // namespace orient::io
