// glTF 2.0 import (io/gltf.hpp): a file's node hierarchy and one animation as a skeleton
// with a clip (`read_gltf`), and a report of what the file holds (`describe_gltf`), both
// through tinygltf and one walk of the scene.
#include <orient/io/bvh.hpp>
#include <orient/io/gltf.hpp>
#include <orient/rotation_matrix.hpp>

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace orient::io {

namespace {

bool ends_with(const std::string& s, const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    return s.size() >= n && std::equal(s.end() - static_cast<std::ptrdiff_t>(n), s.end(), suffix, [](char a, char b) {
               return std::tolower(static_cast<unsigned char>(a)) == b;
           });
}

// The file into `m` (a .glb as binary, anything else as JSON); tinygltf's warnings appended.
std::optional<Error> load(const std::string& path, tinygltf::Model& m, std::vector<std::string>& warnings) {
    tinygltf::TinyGLTF loader;
    // Images are not decoded: orient uses none of them, and a decoder is attack surface.
    loader.SetImageLoader(
        [](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
            return true;
        },
        nullptr);
    std::string err, warn;
    const bool ok = ends_with(path, ".glb") ? loader.LoadBinaryFromFile(&m, &err, &warn, path)
                                            : loader.LoadASCIIFromFile(&m, &err, &warn, path);
    if (!ok) {
        std::string why = err.empty() ? warn : err;
        while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back()))) why.pop_back();
        return Error{ErrorCode::parse_error, "not a readable glTF file: " + why, 0, 0};
    }
    if (!warn.empty()) warnings.push_back(warn);
    return std::nullopt;
}

// The default scene's nodes as joints, depth first from its roots (all parentless nodes when the
// file has no scene): per joint its node, unique name and parent joint; per node its joint (−1
// outside the scene).
struct Hierarchy {
    std::vector<int> node_of_joint, parents, joint_of_node;
    std::vector<std::string> names;
};

Result<Hierarchy> walk(const tinygltf::Model& m) {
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
    Hierarchy h;
    h.joint_of_node.assign(m.nodes.size(), -1);
    std::vector<std::pair<int, int>> stack;  // (node, parent joint)
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, -1});
    while (!stack.empty()) {
        const auto [node, parent] = stack.back();
        stack.pop_back();
        if (node < 0 || std::size_t(node) >= m.nodes.size())
            return Error{ErrorCode::parse_error, "node " + std::to_string(node) + " does not exist", 0, 0};
        if (h.joint_of_node[std::size_t(node)] >= 0)
            return Error{ErrorCode::parse_error, "node " + std::to_string(node) + " has two parents (or a cycle)", 0,
                         0};
        const tinygltf::Node& n = m.nodes[std::size_t(node)];
        h.joint_of_node[std::size_t(node)] = int(h.names.size());
        std::string name = n.name.empty() ? "node" + std::to_string(node) : n.name;
        if (std::find(h.names.begin(), h.names.end(), name) != h.names.end()) {
            name += "#";
            name += std::to_string(node);
        }
        h.names.push_back(std::move(name));
        h.parents.push_back(parent);
        h.node_of_joint.push_back(node);
        for (auto c = n.children.rbegin(); c != n.children.rend(); ++c)
            stack.push_back({*c, h.joint_of_node[std::size_t(node)]});
    }
    return h;
}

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
    // The last element's end, start + stride · (count − 1) + elem, within the view and the
    // buffer — computed without overflow (a count or offset near 2^64 must not wrap to pass).
    const auto past_end = [&] { return "accessor " + std::to_string(index) + " reaches past the end of its buffer"; };
    if (v.byteOffset > data.size()) return past_end();
    const std::size_t view_end = v.byteOffset + std::min(v.byteLength, data.size() - v.byteOffset);
    if (a.byteOffset > view_end - v.byteOffset) return past_end();
    const std::size_t start = v.byteOffset + a.byteOffset, room = view_end - start;
    if (a.count > 0 && (room < elem || (a.count - 1) > (room - elem) / stride)) return past_end();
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
    std::vector<std::string> warnings;
    if (auto e = load(path, m, warnings)) return *e;
    auto h = walk(m);
    if (!h) return h.error();
    const std::vector<int>& joint_of = h->joint_of_node;
    std::vector<anim::RawJoint<T>> raw;
    for (std::size_t j = 0; j < h->node_of_joint.size(); ++j) {
        const tinygltf::Node& n = m.nodes[std::size_t(h->node_of_joint[j])];
        anim::RawJoint<T> r;
        r.name = h->names[j];
        r.parent = h->parents[j];
        if (n.matrix.size() == 16) {  // column-major: M = T·R·S, each column's length its axis's scale
            Mat3<T> rot;
            double len[3];
            for (int c = 0; c < 3; ++c) {
                len[c] = std::hypot(n.matrix[std::size_t(4 * c)], n.matrix[std::size_t(4 * c + 1)],
                                    n.matrix[std::size_t(4 * c + 2)]);
                for (int row = 0; row < 3; ++row)
                    rot(row, c) = T(n.matrix[std::size_t(4 * c + row)] / (len[c] > 0 ? len[c] : 1));
            }
            // A reflection (negative determinant) is a negative scale of x.
            if (determinant(rot) < T(0)) {
                len[0] = -len[0];
                for (int row = 0; row < 3; ++row) rot(row, 0) = -rot(row, 0);
            }
            r.rest_rotation = to_quat(rot);
            r.offset = {T(n.matrix[12]), T(n.matrix[13]), T(n.matrix[14])};
            r.rest_scale = {T(len[0]), T(len[1]), T(len[2])};
        } else {
            if (n.translation.size() == 3) r.offset = {T(n.translation[0]), T(n.translation[1]), T(n.translation[2])};
            if (n.rotation.size() == 4)
                r.rest_rotation =
                    Quat<T>::from_xyzw(T(n.rotation[0]), T(n.rotation[1]), T(n.rotation[2]), T(n.rotation[3]));
            if (n.scale.size() == 3) r.rest_scale = {T(n.scale[0]), T(n.scale[1]), T(n.scale[2])};
        }
        raw.push_back(std::move(r));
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
            if (ch.target_path != "rotation" && ch.target_path != "translation" && ch.target_path != "scale") {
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
                        times, v, smp.interpolation == "STEP" ? Interpolation::step : Interpolation::slerp);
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
                (ch.target_path == "scale" ? tracks[j].scale : tracks[j].translation) = std::move(track).value();
            }
        }
    }
    auto clip = anim::Clip<T>::create(*skeleton, duration, std::move(tracks));
    if (!clip) return clip.error();
    // Key times are float32: the duration is known to a float's rounding (half an ulp, 2^-24 of
    // it; twice that for the time's own conversion from text or arithmetic in the exporter).
    const double slack = std::ldexp(double(duration), -23);
    return GltfAnimation<T>{std::move(skeleton).value(), std::move(clip).value(), std::move(warnings), slack};
}


Result<GltfInfo> describe_gltf(const std::string& path) {
    tinygltf::Model m;
    GltfInfo info;
    if (auto e = load(path, m, info.warnings)) return *e;
    auto h = walk(m);
    if (!h) return h.error();
    info.version = m.asset.version;
    info.generator = m.asset.generator;
    info.scenes = m.scenes.size();
    info.meshes = m.meshes.size();
    info.skins = m.skins.size();
    std::vector<int> parent(m.nodes.size(), -1);
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
        for (int c : m.nodes[i].children)
            if (c >= 0 && std::size_t(c) < m.nodes.size()) parent[std::size_t(c)] = int(i);
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const tinygltf::Node& n = m.nodes[i];
        GltfNodeInfo node;
        node.joint = h->joint_of_node[i];
        node.name = node.joint >= 0 ? h->names[std::size_t(node.joint)]
                                    : (n.name.empty() ? "node" + std::to_string(i) : n.name);
        node.parent = parent[i];
        node.mesh = n.mesh >= 0, node.camera = n.camera >= 0, node.skin = n.skin >= 0;
        info.nodes.push_back(std::move(node));
    }
    for (std::size_t ai = 0; ai < m.animations.size(); ++ai) {
        const tinygltf::Animation& a = m.animations[ai];
        GltfAnimationInfo out;
        out.name = a.name;
        std::vector<std::vector<double>> times;
        for (std::size_t ci = 0; ci < a.channels.size(); ++ci) {
            const auto& ch = a.channels[ci];
            const std::string where = "animation " + std::to_string(ai) + " channel " + std::to_string(ci) + ": ";
            if (ch.target_node < 0 || std::size_t(ch.target_node) >= m.nodes.size())
                return Error{ErrorCode::parse_error, where + "its target node does not exist", 0, 0};
            if (ch.sampler < 0 || std::size_t(ch.sampler) >= a.samplers.size())
                return Error{ErrorCode::parse_error, where + "its sampler does not exist", 0, 0};
            const auto& smp = a.samplers[std::size_t(ch.sampler)];
            std::vector<double> t;
            if (auto e = read_accessor(m, smp.input, 1, t)) return Error{ErrorCode::parse_error, where + *e, 0, 0};
            GltfChannelInfo c;
            c.node = std::size_t(ch.target_node);
            c.path = ch.target_path;
            c.interpolation = smp.interpolation.empty() ? "LINEAR" : smp.interpolation;
            c.keys = t.size();
            if (!t.empty()) {
                c.start = t.front(), c.end = t.back();
                out.start = out.channels.empty() ? c.start : std::min(out.start, c.start);
                out.end = out.channels.empty() ? c.end : std::max(out.end, c.end);
            }
            out.channels.push_back(std::move(c));
            times.push_back(std::move(t));
        }
        out.key_rate = even_key_rate(times, std::ldexp(1.0, -24));  // float32 key times
        info.animations.push_back(std::move(out));
    }
    return info;
}

template Result<GltfAnimation<float>> read_gltf(const std::string&, std::size_t);
template Result<GltfAnimation<double>> read_gltf(const std::string&, std::size_t);

}  // namespace orient::io
