// glTF 2.0 export of skeletal animation (io/gltf.hpp); the import is in gltf_read.cpp.
#include <orient/io/gltf.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace orient::io {

namespace {

std::string stem_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::size_t dot = name.find_last_of('.');
    return dot == std::string::npos ? name : name.substr(0, dot);
}
bool ends_with(const std::string& s, const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    return s.size() >= n && std::equal(s.end() - static_cast<std::ptrdiff_t>(n), s.end(), suffix, [](char a, char b) {
               return std::tolower(static_cast<unsigned char>(a)) == b;
           });
}

// The glTF JSON document and its binary buffer as they are built: each float array becomes a
// buffer view and an accessor.
struct GltfBuilder {
    nlohmann::ordered_json doc;
    std::string bin;

    int accessor(const std::vector<float>& data, const char* type, std::size_t count, bool min_max) {
        while (bin.size() % 4) bin.push_back('\0');
        auto& views = doc["bufferViews"];
        views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", data.size() * sizeof(float)}});
        bin.append(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(float));
        nlohmann::ordered_json a = {
            {"bufferView", views.size() - 1}, {"componentType", 5126 /* FLOAT */}, {"count", count}, {"type", type}};
        if (min_max) {
            const auto [lo, hi] = std::minmax_element(data.begin(), data.end());
            a["min"] = nlohmann::ordered_json::array({double(*lo)});
            a["max"] = nlohmann::ordered_json::array({double(*hi)});
        }
        auto& accessors = doc["accessors"];
        accessors.push_back(std::move(a));
        return int(accessors.size() - 1);
    }
};

void append_u32(std::string& s, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) s.push_back(char((v >> (8 * k)) & 0xff));
}

// The GLB container (glTF 2.0 § 4.4): a 12-byte header, the JSON chunk padded with spaces and
// the BIN chunk padded with zeros, each to 4 bytes.
std::string glb(std::string json, std::string bin) {
    while (json.size() % 4) json.push_back(' ');
    while (bin.size() % 4) bin.push_back('\0');
    std::string out;
    append_u32(out, 0x46546C67);  // "glTF"
    append_u32(out, 2);
    append_u32(out, std::uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
    append_u32(out, std::uint32_t(json.size()));
    append_u32(out, 0x4E4F534A);  // "JSON"
    out += json;
    if (!bin.empty()) {
        append_u32(out, std::uint32_t(bin.size()));
        append_u32(out, 0x004E4942);  // "BIN\0"
        out += bin;
    }
    return out;
}

// Which channels each joint gets: rotation, translation, scale.
struct Channels {
    std::vector<std::array<bool, 3>> of_joint;
};

// The glTF of `skeleton` whose nodes hold `node(j)` (the rest or a pose), with the channels
// `channels` says from the frames `b` (none when `b` is null).
template <std::floating_point T, class Node>
Result<std::vector<GltfFile>> gltf_of(const anim::Skeleton<T>& skeleton, Node node, const anim::BakedClip<T>* b,
                                      const Channels& channels_of, const std::string& path,
                                      const GltfExportOptions& options) {
    if (!(options.scale > 0) || !std::isfinite(options.scale))
        return Error{ErrorCode::invalid_argument, "the scale must be positive and finite", 0, 0};
    const bool binary = ends_with(path, ".glb");
    if (!binary && !ends_with(path, ".gltf"))
        return Error{ErrorCode::invalid_argument, "the file name must end in .gltf or .glb: " + path, 0, 0};
    GltfBuilder g;
    g.doc["asset"] = {{"version", "2.0"}, {"generator", options.generator}};
    g.doc["scene"] = 0;
    const double s = options.scale;
    auto& nodes = g.doc["nodes"] = nlohmann::ordered_json::array();
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        nlohmann::ordered_json n = {{"name", skeleton.name(j)}};
        const anim::Transform<T> x = node(j);
        const Vec3<T>& t = x.translation;
        if (t.x != 0 || t.y != 0 || t.z != 0) n["translation"] = {double(t.x) * s, double(t.y) * s, double(t.z) * s};
        const Quat<T>& r = x.rotation;
        if (r != Quat<T>::identity()) n["rotation"] = {double(r.x), double(r.y), double(r.z), double(r.w)};
        const Vec3<T>& sc = x.scale;
        if (sc.x != 1 || sc.y != 1 || sc.z != 1) n["scale"] = {double(sc.x), double(sc.y), double(sc.z)};
        nodes.push_back(std::move(n));
    }
    auto roots = nlohmann::ordered_json::array();
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        const int p = skeleton.parent(j);
        if (p < 0)
            roots.push_back(j);
        else
            nodes[std::size_t(p)]["children"].push_back(j);
    }
    // Arrays spelled out: a braced list of one element is that element to some compilers.
    g.doc["scenes"] = nlohmann::ordered_json::array({nlohmann::ordered_json{{"name", "skeleton"}, {"nodes", roots}}});

    auto samplers = nlohmann::ordered_json::array(), channels = nlohmann::ordered_json::array();
    if (b) {
        std::vector<float> times(b->frames);
        for (std::size_t f = 0; f < b->frames; ++f) times[f] = float(b->time(f));
        int input = -1;
        std::vector<float> data;
        const auto channel = [&](std::size_t j, const char* type, const char* target) {
            if (input < 0) input = g.accessor(times, "SCALAR", b->frames, true);
            samplers.push_back(
                {{"input", input}, {"interpolation", "LINEAR"}, {"output", g.accessor(data, type, b->frames, false)}});
            channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", j}, {"path", target}}}});
        };
        for (std::size_t j = 0; j < skeleton.size(); ++j) {
            const auto [rotation, translation, scale] = channels_of.of_joint[j];
            if (rotation) {
                data.clear();
                Quat<T> prev = Quat<T>::identity();
                for (std::size_t f = 0; f < b->frames; ++f) {
                    Quat<T> q = b->rotation(f, j);
                    // The hemisphere of the previous key: LINEAR slerps between them as stored.
                    if (f > 0 && dot(prev, q) < T(0)) q = -q;
                    prev = q;
                    for (T c : {q.x, q.y, q.z, q.w}) data.push_back(float(c));
                }
                channel(j, "VEC4", "rotation");
            }
            if (translation) {
                data.clear();
                for (std::size_t f = 0; f < b->frames; ++f) {
                    const Vec3<T>& t = b->translation(f, j);
                    for (T c : {t.x, t.y, t.z}) data.push_back(float(double(c) * s));
                }
                channel(j, "VEC3", "translation");
            }
            if (scale) {
                data.clear();
                for (std::size_t f = 0; f < b->frames; ++f) {
                    const Vec3<T> v = b->scale(f, j);
                    for (T c : {v.x, v.y, v.z}) data.push_back(float(c));
                }
                channel(j, "VEC3", "scale");
            }
        }
    }
    if (!channels.empty())
        g.doc["animations"] = nlohmann::ordered_json::array(
            {nlohmann::ordered_json{{"name", "clip"}, {"samplers", samplers}, {"channels", channels}}});
    if (!g.bin.empty()) {
        nlohmann::ordered_json buffer = {{"byteLength", g.bin.size()}};
        if (!binary) buffer["uri"] = stem_of(path) + ".bin";
        g.doc["buffers"] = nlohmann::ordered_json::array({buffer});
    }
    if (binary) return std::vector<GltfFile>{{path, glb(g.doc.dump(), std::move(g.bin))}};
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    std::vector<GltfFile> files{{path, g.doc.dump(2) + "\n"}};
    if (!g.bin.empty()) files.push_back({dir + stem_of(path) + ".bin", std::move(g.bin)});
    return files;
}

}  // namespace

template <std::floating_point T>
Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>& skeleton, const anim::Clip<T>& clip,
                                      const std::string& path, const GltfExportOptions& options) {
    if (clip.joint_count() != skeleton.size())
        return Error{ErrorCode::invalid_argument, "the clip and the skeleton have different joint counts", 0, 0};
    auto baked = anim::bake(clip, options.bake);
    if (!baked) return baked.error();
    Channels c;
    for (std::size_t j = 0; j < skeleton.size(); ++j)
        c.of_joint.push_back({bool(clip.joint(j).rotation), bool(clip.joint(j).translation), bool(clip.joint(j).scale)});
    return gltf_of(skeleton, [&](std::size_t j) { return skeleton.rest(j); }, &*baked, c, path, options);
}

template <std::floating_point T>
Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>& skeleton, const anim::BakedClip<T>& frames,
                                      const std::string& path, const GltfExportOptions& options) {
    if (frames.joints != skeleton.size())
        return Error{ErrorCode::invalid_argument, "the frames and the skeleton have different joint counts", 0, 0};
    if (frames.frames == 0) return Error{ErrorCode::invalid_argument, "there are no frames", 0, 0};
    Channels c;
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        const anim::Transform<T>& rest = skeleton.rest(j);
        std::array<bool, 3> moves{};
        for (std::size_t f = 0; f < frames.frames; ++f) {
            moves[0] = moves[0] || frames.rotation(f, j) != rest.rotation;
            moves[1] = moves[1] || frames.translation(f, j) != rest.translation;
            moves[2] = moves[2] || frames.scale(f, j) != rest.scale;
        }
        c.of_joint.push_back(moves);
    }
    return gltf_of(skeleton, [&](std::size_t j) { return skeleton.rest(j); }, &frames, c, path, options);
}

template <std::floating_point T>
Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>& skeleton, const anim::Pose<T>& pose,
                                      const std::string& path, const GltfExportOptions& options) {
    if (pose.size() != skeleton.size() || pose.translations.size() != skeleton.size() ||
        pose.scales.size() != skeleton.size())
        return Error{ErrorCode::invalid_argument, "the pose and the skeleton have different joint counts", 0, 0};
    return gltf_of(skeleton, [&](std::size_t j) { return pose.local(j); }, static_cast<const anim::BakedClip<T>*>(nullptr),
                   Channels{}, path, options);
}

Result<std::size_t> write_files(std::span<const GltfFile> files, bool overwrite) {
    namespace fs = std::filesystem;
    std::vector<std::string> targets, temps;
    for (const GltfFile& f : files) {
        std::error_code ec;
        const fs::path p(f.path);
        if (!overwrite && fs::exists(p, ec))
            return Error{ErrorCode::io_error, f.path + ": the file exists (nothing was written)", 0, 0};
        const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
        if (!fs::is_directory(folder, ec))
            return Error{ErrorCode::io_error, f.path + ": no such folder " + folder.string(), 0, 0};
        // A symbolic link is written through: its target is replaced, the link kept.
        targets.push_back(fs::is_symlink(p, ec) ? fs::weakly_canonical(p, ec).string() : f.path);
    }
    const auto fail = [&](const std::string& message) {
        for (const std::string& t : temps) std::remove(t.c_str());
        return Error{ErrorCode::io_error, message, 0, 0};
    };
    for (std::size_t k = 0; k < files.size(); ++k) {
        temps.push_back(targets[k] + ".tmp-orient");
        std::ofstream out(temps.back(), std::ios::binary | std::ios::trunc);
        out.write(files[k].bytes.data(), static_cast<std::streamsize>(files[k].bytes.size()));
        out.close();
        if (!out) return fail(files[k].path + ": cannot write (" + std::strerror(errno) + ")");
    }
    for (std::size_t k = 0; k < files.size(); ++k) {
        std::error_code ec;
        fs::rename(temps[k], targets[k], ec);
        if (ec) return fail(files[k].path + ": cannot replace it (" + ec.message() + ")");
    }
    return files.size();
}

namespace {
// `to_gltf`'s files, then written (`write_gltf_files`).
auto writer(const GltfExportOptions& options) {
    return [overwrite = options.overwrite](const std::vector<GltfFile>& files) { return write_files(files, overwrite); };
}
}  // namespace

template <std::floating_point T>
Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                     const anim::Clip<T>& clip, const GltfExportOptions& options) {
    return to_gltf(skeleton, clip, path, options).and_then(writer(options));
}
template <std::floating_point T>
Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                     const anim::BakedClip<T>& frames, const GltfExportOptions& options) {
    return to_gltf(skeleton, frames, path, options).and_then(writer(options));
}
template <std::floating_point T>
Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                     const anim::Pose<T>& pose, const GltfExportOptions& options) {
    return to_gltf(skeleton, pose, path, options).and_then(writer(options));
}

template <std::floating_point T>
Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                     const anim::Clip<T>& clip) {
    return write_gltf_files(path, skeleton, clip, GltfExportOptions{});
}
template <std::floating_point T>
Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                     const anim::BakedClip<T>& frames) {
    return write_gltf_files(path, skeleton, frames, GltfExportOptions{});
}
template <std::floating_point T>
Result<std::size_t> write_gltf_files(const std::string& path, const anim::Skeleton<T>& skeleton,
                                     const anim::Pose<T>& pose) {
    return write_gltf_files(path, skeleton, pose, GltfExportOptions{});
}

#define ORIENT_GLTF_EXPORT(T)                                                                                    \
    template Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>&, const anim::Clip<T>&,               \
                                                   const std::string&, const GltfExportOptions&);                \
    template Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>&, const anim::BakedClip<T>&,          \
                                                   const std::string&, const GltfExportOptions&);                \
    template Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>&, const anim::Pose<T>&,               \
                                                   const std::string&, const GltfExportOptions&);                \
    template Result<std::size_t> write_gltf_files(const std::string&, const anim::Skeleton<T>&,                 \
                                                  const anim::Clip<T>&, const GltfExportOptions&);              \
    template Result<std::size_t> write_gltf_files(const std::string&, const anim::Skeleton<T>&,                 \
                                                  const anim::BakedClip<T>&, const GltfExportOptions&);         \
    template Result<std::size_t> write_gltf_files(const std::string&, const anim::Skeleton<T>&,                 \
                                                  const anim::Pose<T>&, const GltfExportOptions&);              \
    template Result<std::size_t> write_gltf_files(const std::string&, const anim::Skeleton<T>&,                 \
                                                  const anim::Clip<T>&);                                        \
    template Result<std::size_t> write_gltf_files(const std::string&, const anim::Skeleton<T>&,                 \
                                                  const anim::BakedClip<T>&);                                   \
    template Result<std::size_t> write_gltf_files(const std::string&, const anim::Skeleton<T>&,                 \
                                                  const anim::Pose<T>&);
ORIENT_GLTF_EXPORT(float)
ORIENT_GLTF_EXPORT(double)
#undef ORIENT_GLTF_EXPORT

}  // namespace orient::io
