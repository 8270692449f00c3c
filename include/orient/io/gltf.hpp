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
};

/// Reads `.gltf` or `.glb`: the default scene's node hierarchy (depth first; names made unique
/// with `#index` where the file repeats them; a node matrix is split into rotation and
/// translation) and animation `animation`'s rotation and translation channels. STEP becomes
/// `Interpolation::step`, LINEAR `Interpolation::linear` (slerp), CUBICSPLINE
/// `Interpolation::cubic_spline` with the file's tangents. Times are kept as they are (the
/// clip runs from 0 to the last key). Float and normalised-integer accessors are read.
template <std::floating_point T>
[[nodiscard]] Result<GltfAnimation<T>> read_gltf(const std::string& path, std::size_t animation = 0);

}  // namespace orient::io
