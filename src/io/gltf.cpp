// glTF 2.0 export and import of skeletal animation through tinygltf.
#include <orient/io/gltf.hpp>
#include <orient/rotation_matrix.hpp>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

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

namespace {

// The accessor's elements as doubles (`components` per element), floats or normalised integers.
std::optional<std::string> read_accessor(const tinygltf::Model& m, int index, int components,
                                         std::vector<double>& out) {
    if (index < 0 || std::size_t(index) >= m.accessors.size())
        return "accessor " + std::to_string(index) + " does not exist";
    const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
    if (a.sparse.isSparse) return "accessor " + std::to_string(index) + " is sparse, which is not supported";
    if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)) != components)
        return "accessor " + std::to_string(index) + " has the wrong type for its channel";
    if (a.bufferView < 0 || std::size_t(a.bufferView) >= m.bufferViews.size())
        return "accessor " + std::to_string(index) + " has no buffer view";
    const tinygltf::BufferView& v = m.bufferViews[std::size_t(a.bufferView)];
    if (v.buffer < 0 || std::size_t(v.buffer) >= m.buffers.size()) return "a buffer view points past the buffers";
    const auto& data = m.buffers[std::size_t(v.buffer)].data;
    const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    if (csize <= 0) return "accessor " + std::to_string(index) + " has an unknown component type";
    const std::size_t elem = std::size_t(csize) * std::size_t(components);
    const std::size_t stride = v.byteStride ? v.byteStride : elem;
    const std::size_t start = v.byteOffset + a.byteOffset;
    if (a.count > 0 &&
        (start + stride * (a.count - 1) + elem > data.size() ||
         start + stride * (a.count - 1) + elem > v.byteOffset + v.byteLength))
        return "accessor " + std::to_string(index) + " reaches past the end of its buffer";
    out.resize(a.count * std::size_t(components));
    for (std::size_t i = 0; i < a.count; ++i)
        for (std::size_t c = 0; c < std::size_t(components); ++c) {
            const unsigned char* p = data.data() + start + i * stride + c * std::size_t(csize);
            double x = 0;
            switch (a.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                    float f;
                    std::memcpy(&f, p, 4);
                    x = f;
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_BYTE:
                    x = std::max(double(static_cast<signed char>(*p)) / 127.0, -1.0);
                    break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: x = double(*p) / 255.0; break;
                case TINYGLTF_COMPONENT_TYPE_SHORT: {
                    int16_t s;
                    std::memcpy(&s, p, 2);
                    x = std::max(double(s) / 32767.0, -1.0);
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                    uint16_t s;
                    std::memcpy(&s, p, 2);
                    x = double(s) / 65535.0;
                    break;
                }
                default: return "accessor " + std::to_string(index) + " has a component type animations cannot use";
            }
            if (!std::isfinite(x)) return "accessor " + std::to_string(index) + " holds a value that is not finite";
            out[i * std::size_t(components) + c] = x;
        }
    return std::nullopt;
}

}  // namespace

template <std::floating_point T>
Result<GltfAnimation<T>> read_gltf(const std::string& path, std::size_t animation) {
    tinygltf::Model m;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    const bool ok = ends_with(path, ".glb") ? loader.LoadBinaryFromFile(&m, &err, &warn, path)
                                            : loader.LoadASCIIFromFile(&m, &err, &warn, path);
    if (!ok) return Error{ErrorCode::parse_error, "not a readable glTF file: " + (err.empty() ? warn : err), 0, 0};
    std::vector<std::string> warnings;
    if (!warn.empty()) warnings.push_back(warn);
    // The hierarchy, depth first from the scene's roots.
    std::vector<int> roots;
    if (!m.scenes.empty()) {
        const std::size_t sc =
            m.defaultScene >= 0 && std::size_t(m.defaultScene) < m.scenes.size() ? std::size_t(m.defaultScene) : 0;
        roots = m.scenes[sc].nodes;
    } else {
        std::vector<bool> child(m.nodes.size(), false);
        for (const auto& n : m.nodes)
            for (int c : n.children)
                if (c >= 0 && std::size_t(c) < child.size()) child[std::size_t(c)] = true;
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            if (!child[i]) roots.push_back(int(i));
    }
    std::vector<int> joint_of(m.nodes.size(), -1);
    std::vector<anim::RawJoint<T>> raw;
    std::vector<std::pair<int, int>> stack;  // (node, parent joint)
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, -1});
    while (!stack.empty()) {
        const auto [node, parent] = stack.back();
        stack.pop_back();
        if (node < 0 || std::size_t(node) >= m.nodes.size())
            return Error{ErrorCode::parse_error, "node " + std::to_string(node) + " does not exist", 0, 0};
        if (joint_of[std::size_t(node)] >= 0)
            return Error{ErrorCode::parse_error, "node " + std::to_string(node) + " has two parents (or a cycle)", 0,
                         0};
        const tinygltf::Node& n = m.nodes[std::size_t(node)];
        joint_of[std::size_t(node)] = int(raw.size());
        anim::RawJoint<T> j;
        j.name = n.name.empty() ? "node" + std::to_string(node) : n.name;
        for (const auto& other : raw)
            if (other.name == j.name) {
                j.name += "#";
                j.name += std::to_string(node);
                break;
            }
        j.parent = parent;
        if (n.matrix.size() == 16) {  // column-major; rotation part normalised column by column
            Mat3<T> r;
            for (int c = 0; c < 3; ++c) {
                const double len = std::hypot(n.matrix[std::size_t(4 * c)], n.matrix[std::size_t(4 * c + 1)],
                                              n.matrix[std::size_t(4 * c + 2)]);
                for (int row = 0; row < 3; ++row)
                    r(row, c) = T(n.matrix[std::size_t(4 * c + row)] / (len > 0 ? len : 1));
            }
            j.rest_rotation = to_quat(r);
            j.offset = {T(n.matrix[12]), T(n.matrix[13]), T(n.matrix[14])};
        } else {
            if (n.translation.size() == 3) j.offset = {T(n.translation[0]), T(n.translation[1]), T(n.translation[2])};
            if (n.rotation.size() == 4)
                j.rest_rotation =
                    Quat<T>::from_xyzw(T(n.rotation[0]), T(n.rotation[1]), T(n.rotation[2]), T(n.rotation[3]));
        }
        raw.push_back(j);
        for (auto c = n.children.rbegin(); c != n.children.rend(); ++c)
            stack.push_back({*c, joint_of[std::size_t(node)]});
    }
    auto skeleton = anim::Skeleton<T>::create(raw);
    if (!skeleton) return skeleton.error();
    std::vector<anim::JointTracks<T>> tracks(skeleton->size());
    T duration = T(0);
    if (animation >= m.animations.size() && !(m.animations.empty() && animation == 0))
        return Error{ErrorCode::invalid_argument,
                     "the file has " + std::to_string(m.animations.size()) + " animations, there is no animation " +
                         std::to_string(animation),
                     0, 0};
    if (animation < m.animations.size()) {
        const tinygltf::Animation& a = m.animations[animation];
        for (std::size_t ci = 0; ci < a.channels.size(); ++ci) {
            const auto& ch = a.channels[ci];
            const std::string where =
                "animation " + std::to_string(animation) + " channel " + std::to_string(ci) + ": ";
            if (ch.target_path != "rotation" && ch.target_path != "translation") {
                warnings.push_back(where + "'" + ch.target_path + "' channels are not read");
                continue;
            }
            if (ch.target_node < 0 || std::size_t(ch.target_node) >= m.nodes.size() ||
                joint_of[std::size_t(ch.target_node)] < 0) {
                warnings.push_back(where + "targets a node outside the scene");
                continue;
            }
            if (ch.sampler < 0 || std::size_t(ch.sampler) >= a.samplers.size())
                return Error{ErrorCode::parse_error, where + "its sampler does not exist", 0, 0};
            const auto& smp = a.samplers[std::size_t(ch.sampler)];
            const bool rotation = ch.target_path == "rotation";
            const int comps = rotation ? 4 : 3;
            std::vector<double> in, outv;
            if (auto e = read_accessor(m, smp.input, 1, in)) return Error{ErrorCode::parse_error, where + *e, 0, 0};
            if (auto e = read_accessor(m, smp.output, comps, outv))
                return Error{ErrorCode::parse_error, where + *e, 0, 0};
            const bool cubic = smp.interpolation == "CUBICSPLINE";
            const std::size_t n = in.size();
            if (outv.size() != n * std::size_t(comps) * (cubic ? 3 : 1))
                return Error{ErrorCode::parse_error,
                             where + "the output has " + std::to_string(outv.size() / std::size_t(comps)) +
                                 " elements for " + std::to_string(n) + " key times",
                             0, 0};
            std::vector<T> times(in.begin(), in.end());
            for (T t : times) duration = std::max(duration, t);
            const std::size_t j = std::size_t(joint_of[std::size_t(ch.target_node)]);
            const auto element = [&](std::size_t k) { return &outv[k * std::size_t(comps)]; };
            const auto fail = [&](const Error& e) { return Error{ErrorCode::parse_error, where + e.message, 0, 0}; };
            if (rotation) {
                const auto quat = [&](std::size_t k) {
                    const double* p = element(k);
                    return Quat<T>::from_xyzw(T(p[0]), T(p[1]), T(p[2]), T(p[3]));
                };
                Result<RotationTrack<T>> track = Error{};
                if (cubic) {
                    std::vector<Quat<T>> ai(n), v(n), bo(n);
                    for (std::size_t k = 0; k < n; ++k)
                        ai[k] = quat(3 * k), v[k] = quat(3 * k + 1), bo[k] = quat(3 * k + 2);
                    track = RotationTrack<T>::create_cubic_spline(times, ai, v, bo);
                } else {
                    std::vector<Quat<T>> v(n);
                    for (std::size_t k = 0; k < n; ++k) v[k] = quat(k);
                    track = RotationTrack<T>::create(
                        times, v, smp.interpolation == "STEP" ? Interpolation::step : Interpolation::linear);
                }
                if (!track) return fail(track.error());
                tracks[j].rotation = std::move(track).value();
            } else {
                const auto vec = [&](std::size_t k) {
                    const double* p = element(k);
                    return Vec3<T>{T(p[0]), T(p[1]), T(p[2])};
                };
                Result<anim::TranslationTrack<T>> track = Error{};
                if (cubic) {
                    std::vector<Vec3<T>> ai(n), v(n), bo(n);
                    for (std::size_t k = 0; k < n; ++k)
                        ai[k] = vec(3 * k), v[k] = vec(3 * k + 1), bo[k] = vec(3 * k + 2);
                    track = anim::TranslationTrack<T>::create_cubic_spline(times, ai, v, bo);
                } else {
                    std::vector<Vec3<T>> v(n);
                    for (std::size_t k = 0; k < n; ++k) v[k] = vec(k);
                    track = anim::TranslationTrack<T>::create(times, v,
                                                              smp.interpolation == "STEP"
                                                                  ? anim::ValueInterpolation::step
                                                                  : anim::ValueInterpolation::linear);
                }
                if (!track) return fail(track.error());
                tracks[j].translation = std::move(track).value();
            }
        }
    }
    auto clip = anim::Clip<T>::create(*skeleton, duration, std::move(tracks));
    if (!clip) return clip.error();
    return GltfAnimation<T>{std::move(skeleton).value(), std::move(clip).value(), std::move(warnings)};
}

template Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<float>&, const anim::Clip<float>&,
                                               const std::string&, const GltfExportOptions&);
template Result<std::vector<GltfFile>> to_gltf(const anim::Skeleton<double>&, const anim::Clip<double>&,
                                               const std::string&, const GltfExportOptions&);
template Result<GltfAnimation<float>> read_gltf(const std::string&, std::size_t);
template Result<GltfAnimation<double>> read_gltf(const std::string&, std::size_t);

}  // namespace orient::io
