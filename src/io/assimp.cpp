// Reading files through assimp (io/assimp.hpp): the importer's settings, its errors, then the
// scene to orient's skeleton and clip (assimp_scene.cpp).
#include "assimp_scene.hpp"

#include <orient/io/assimp.hpp>

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <filesystem>

namespace orient::io {

namespace {

// The importer for `path`, with orient's settings: FBX pivots kept as helper nodes (orient folds
// them, exactly), Collada names rather than ids, no geometry post-processing.
const aiScene* load(Assimp::Importer& importer, const std::string& path, Error& error) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = Error{ErrorCode::io_error, "cannot read the file: it does not exist or is not a file", 0, 0};
        return nullptr;
    }
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, true);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, true);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_MATERIALS, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_TEXTURES, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_CAMERAS, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_LIGHTS, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_OPTIMIZE_EMPTY_ANIMATION_CURVES, true);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
    const aiScene* scene = importer.ReadFile(path, 0);
    if (!scene) {
        std::string why = importer.GetErrorString();
        while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
        error = Error{ErrorCode::parse_error, "assimp cannot read it: " + (why.empty() ? "no reason given" : why), 0,
                      0};
    }
    return scene;
}

}  // namespace

template <std::floating_point T>
Result<SceneAnimation<T>> read_scene(const std::string& path, const SceneReadOptions& options) {
    Assimp::Importer importer;
    Error e;
    const aiScene* scene = load(importer, path, e);
    if (!scene) return e;
    return detail::animation_from_scene<T>(*scene, options);
}

Result<SceneInfo> describe_scene(const std::string& path) {
    Assimp::Importer importer;
    Error e;
    const aiScene* scene = load(importer, path, e);
    if (!scene) return e;
    return detail::info_from_scene(*scene);
}

template Result<SceneAnimation<float>> read_scene(const std::string&, const SceneReadOptions&);
template Result<SceneAnimation<double>> read_scene(const std::string&, const SceneReadOptions&);

}  // namespace orient::io
