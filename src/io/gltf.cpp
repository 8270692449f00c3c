// glTF 2.0 export of skeletal animation (io/gltf.hpp); the import is in gltf_read.cpp.
#include <orient/io/gltf.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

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

}  // namespace

template <std::floating_point T>
Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<T>& skeleton, const anim::Clip<T>& clip,
                                      const std::string& path, const GltfExportOptions& options) {
    if (!(options.scale > 0) || !std::isfinite(options.scale))
        return Error{ErrorCode::invalid_argument, "the scale must be positive and finite", 0, 0};
    if (clip.joint_count() != skeleton.size())
        return Error{ErrorCode::invalid_argument, "the clip and the skeleton have different joint counts", 0, 0};
    const bool binary = ends_with(path, ".glb");
    if (!binary && !ends_with(path, ".gltf"))
        return Error{ErrorCode::invalid_argument, "the file name must end in .gltf or .glb: " + path, 0, 0};
    auto baked = anim::bake(clip, options.bake);
    if (!baked) return baked.error();
    const anim::BakedClip<T>& b = *baked;

    GltfBuilder g;
    g.doc["asset"] = {{"version", "2.0"}, {"generator", options.generator}};
    g.doc["scene"] = 0;
    const double s = options.scale;
    auto& nodes = g.doc["nodes"] = nlohmann::ordered_json::array();
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        nlohmann::ordered_json n = {{"name", skeleton.name(j)}};
        const auto& rest = skeleton.rest(j);
        const Vec3<T>& t = rest.translation;
        if (t.x != 0 || t.y != 0 || t.z != 0) n["translation"] = {double(t.x) * s, double(t.y) * s, double(t.z) * s};
        const Quat<T>& r = rest.rotation;
        if (r != Quat<T>::identity()) n["rotation"] = {double(r.x), double(r.y), double(r.z), double(r.w)};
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

    std::vector<float> times(b.frames);
    for (std::size_t f = 0; f < b.frames; ++f) times[f] = float(b.time(f));
    auto samplers = nlohmann::ordered_json::array(), channels = nlohmann::ordered_json::array();
    int input = -1;
    std::vector<float> data;
    const auto channel = [&](std::size_t j, const char* type, const char* target) {
        if (input < 0) input = g.accessor(times, "SCALAR", b.frames, true);
        samplers.push_back(
            {{"input", input}, {"interpolation", "LINEAR"}, {"output", g.accessor(data, type, b.frames, false)}});
        channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", j}, {"path", target}}}});
    };
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        if (clip.joint(j).rotation) {
            data.clear();
            Quat<T> prev = Quat<T>::identity();
            for (std::size_t f = 0; f < b.frames; ++f) {
                Quat<T> q = b.rotation(f, j);
                // The hemisphere of the previous key: LINEAR slerps between them as stored.
                if (f > 0 && dot(prev, q) < T(0)) q = -q;
                prev = q;
                for (T c : {q.x, q.y, q.z, q.w}) data.push_back(float(c));
            }
            channel(j, "VEC4", "rotation");
        }
        if (clip.joint(j).translation) {
            data.clear();
            for (std::size_t f = 0; f < b.frames; ++f) {
                const Vec3<T>& t = b.translation(f, j);
                for (T c : {t.x, t.y, t.z}) data.push_back(float(double(c) * s));
            }
            channel(j, "VEC3", "translation");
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

template Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<float>&, const anim::Clip<float>&,
                                               const std::string&, const GltfExportOptions&);
template Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<double>&, const anim::Clip<double>&,
                                               const std::string&, const GltfExportOptions&);

}  // namespace orient::io
