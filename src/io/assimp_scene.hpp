#pragma once
// What orient makes of an assimp scene (io/assimp.hpp), apart from reading the file: the
// importer boundary that tests/fuzz/fuzz_assimp.cpp feeds with scenes no reader would make.
#include <orient/io/assimp.hpp>

struct aiScene;

namespace orient::io::detail {

// `read_scene` after assimp has read the file.
template <std::floating_point T>
Result<SceneAnimation<T>> animation_from_scene(const aiScene& scene, const SceneReadOptions& options);

// `describe_scene` after assimp has read the file.
Result<SceneInfo> info_from_scene(const aiScene& scene);

}  // namespace orient::io::detail
