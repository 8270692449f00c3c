// An assimp scene as orient's skeleton and clip (io/assimp.hpp, docs/file_formats.md "FBX and
// Collada"). Everything is computed in double and converted to T at the end. The steps:
//   1. walk the node tree (depth first, every node once: a cycle is an error);
//   2. fold FBX pivot helper chains (`X_$AssimpFbx$_Rotation` → … → `X`) into their node;
//   3. joints: bones (meshes', skeletons'), animated nodes, and their ancestors below the root;
//   4. the rest pose: node transforms, or the meshes' bind pose where they have one;
//   5. the take's channels as keys (a helper chain's keys composed at the union of its times);
//   6. channels that never change become rest values;
//   7. the file's units and axes → the options' (a similarity applied to the roots, lengths
//      scaled), then static uniform scales applied to the lengths below them.
#include "assimp_scene.hpp"

#include <orient/interpolate.hpp>
#include <orient/io/bvh.hpp>
#include <orient/rotation_matrix.hpp>

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace orient::io::detail {

namespace {

using Affine = anim::Affine<double>;
using Tr = anim::Transform<double>;
using V3 = Vec3<double>;
using Q = Quat<double>;

constexpr const char* helper_tag = "_$AssimpFbx$_";

Affine affine(const aiMatrix4x4& m) {
    Affine a;
    for (unsigned r = 0; r < 3; ++r)
        for (unsigned c = 0; c < 3; ++c) a.linear(int(r), int(c)) = double(m[r][c]);
    a.translation = {double(m.a4), double(m.b4), double(m.c4)};
    return a;
}

Affine affine(const Tr& x) {
    const Mat3<double> r = to_matrix(x.rotation);
    Affine a;
    for (int row = 0; row < 3; ++row) {
        a.linear(row, 0) = r(row, 0) * x.scale.x;
        a.linear(row, 1) = r(row, 1) * x.scale.y;
        a.linear(row, 2) = r(row, 2) * x.scale.z;
    }
    a.translation = x.translation;
    return a;
}

bool finite(const Affine& a) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(a.linear(r, c))) return false;
    return std::isfinite(a.translation.x) && std::isfinite(a.translation.y) && std::isfinite(a.translation.z);
}

// Translation, rotation and scale of an affine map whose linear part is a rotation times a
// scale (each column's length its axis's scale; a reflection is a negative x scale), as
// read_gltf splits a node matrix. A shear is not representable: the nearest TRS is taken.
Tr decompose(const Affine& a) {
    Tr x;
    x.translation = a.translation;
    double len[3];
    Mat3<double> rot;
    for (int c = 0; c < 3; ++c) {
        len[c] = std::hypot(a.linear(0, c), a.linear(1, c), a.linear(2, c));
        for (int r = 0; r < 3; ++r) rot(r, c) = len[c] > 0 ? a.linear(r, c) / len[c] : (r == c ? 1 : 0);
    }
    if (determinant(rot) < 0) {
        len[0] = -len[0];
        for (int r = 0; r < 3; ++r) rot(r, 0) = -rot(r, 0);
    }
    const auto nearest = orthonormalize(rot);  // a shear leaves the columns not quite orthogonal
    x.rotation = to_quat(nearest ? nearest.rotation : rot);
    x.scale = {len[0], len[1], len[2]};
    return x;
}

// The inverse of an affine map (Cramer's rule on the linear part); none when it is singular.
std::optional<Affine> invert(const Affine& a) {
    const Mat3<double>& m = a.linear;
    const double det = determinant(m);
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return std::nullopt;
    Affine inv;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
            inv.linear(r, c) = (m(r1, c1) * m(r2, c2) - m(r1, c2) * m(r2, c1)) / det;
        }
    inv.translation = -(inv.linear * a.translation);
    return inv;
}

// A number from the scene's metadata, of whichever numeric type the reader stored it as.
std::optional<double> meta_number(const aiMetadata* md, const char* key) {
    if (!md || !md->mKeys || !md->mValues) return std::nullopt;
    for (unsigned i = 0; i < md->mNumProperties; ++i) {
        if (std::string(md->mKeys[i].C_Str()) != key) continue;
        const aiMetadataEntry& e = md->mValues[i];
        if (!e.mData) return std::nullopt;
        switch (e.mType) {
            case AI_INT32: return double(*static_cast<const int32_t*>(e.mData));
            case AI_UINT64: return double(*static_cast<const uint64_t*>(e.mData));
            case AI_FLOAT: return double(*static_cast<const float*>(e.mData));
            case AI_DOUBLE: return *static_cast<const double*>(e.mData);
            default: return std::nullopt;
        }
    }
    return std::nullopt;
}

std::optional<bool> meta_bool(const aiMetadata* md, const char* key) {
    if (!md || !md->mKeys || !md->mValues) return std::nullopt;
    for (unsigned i = 0; i < md->mNumProperties; ++i)
        if (std::string(md->mKeys[i].C_Str()) == key && md->mValues[i].mType == AI_BOOL && md->mValues[i].mData)
            return *static_cast<const bool*>(md->mValues[i].mData);
    return std::nullopt;
}

std::string meta_string(const aiMetadata* md, const char* key) {
    if (!md || !md->mKeys || !md->mValues) return {};
    for (unsigned i = 0; i < md->mNumProperties; ++i)
        if (std::string(md->mKeys[i].C_Str()) == key && md->mValues[i].mType == AI_AISTRING && md->mValues[i].mData)
            return static_cast<const aiString*>(md->mValues[i].mData)->C_Str();
    return {};
}

std::string str(const aiString& s) { return std::string(s.data, std::min<std::size_t>(s.length, MAXLEN - 1)); }

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
}

// assimp's stand-in for a scene without meshes (its SkeletonMeshBuilder: a mesh drawn from the
// nodes, with material "SkeletonMaterial"): its bones are the nodes again, not a bind pose.
bool placeholder(const aiScene& s, const aiMesh& mesh) {
    if (!s.mMaterials || mesh.mMaterialIndex >= s.mNumMaterials || !s.mMaterials[mesh.mMaterialIndex]) return false;
    aiString name;
    return s.mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_NAME, name) == aiReturn_SUCCESS &&
           std::string(name.C_Str()) == "SkeletonMaterial";
}

struct Node {
    std::string name;
    int parent = -1;
    Affine local;
    const aiNode* ai = nullptr;
    bool mesh = false, bone = false, animated = false;
    int owner = -1;  // a pivot helper: the node it folds into
    std::vector<int> chain;  // a node with helpers: them, top first, then itself
    int effective_parent = -1;  // the parent once helpers are folded
};

// The file's frame: metres per unit, its axes, and the transform from the coordinates below
// the root to metres, Y-up (rotation `to_y_up`, scale `metres_per_unit`).
struct Frame {
    std::optional<double> metres_per_unit;
    std::string unit_source;
    std::optional<V3> up, front;
    Mat3<double> to_y_up = Mat3<double>::identity();
    // What the root node's transform is: assimp's own conversion (Collada: unit and axes, which
    // `file` coordinates undo), or a placement that belongs to the scene (kept).
    bool root_is_conversion = false;
};

struct Model {
    std::vector<Node> nodes;  // depth first; 0 is the root
    std::unordered_map<std::string, int> by_name;  // the first node of each name
    std::unordered_map<const aiNode*, int> by_pointer;
    std::vector<int> joint_of_node, node_of_joint;
    std::vector<std::string> joint_names;
    Frame frame;
    std::string format, version, generator;
    std::size_t meshes = 0, bones = 0;
    std::vector<std::string> warnings;
};

Error error(std::string message) { return Error{ErrorCode::parse_error, std::move(message), 0, 0}; }

// Resolves a name to a node (first of that name), folding a helper into its owner.
int resolve(const Model& m, const std::string& name) {
    const auto it = m.by_name.find(name);
    if (it == m.by_name.end()) return -1;
    const Node& n = m.nodes[std::size_t(it->second)];
    return n.owner >= 0 ? n.owner : it->second;
}

std::optional<Error> walk(const aiScene& s, Model& m) {
    if (!s.mRootNode) return error("the scene has no root node");
    std::unordered_set<const aiNode*> seen;
    std::vector<std::pair<const aiNode*, int>> stack{{s.mRootNode, -1}};
    std::unordered_set<std::string> repeated;
    while (!stack.empty()) {
        const auto [ai, parent] = stack.back();
        stack.pop_back();
        if (!seen.insert(ai).second)
            return error("node '" + str(ai->mName) + "' is reached twice in the hierarchy (a cycle or a shared child)");
        Node n;
        n.name = str(ai->mName);
        n.parent = parent;
        n.ai = ai;
        n.local = affine(ai->mTransformation);
        if (!finite(n.local)) return error("node '" + n.name + "' has a transform that is not finite");
        n.mesh = ai->mNumMeshes > 0;
        const int index = int(m.nodes.size());
        if (!m.by_name.emplace(n.name, index).second) repeated.insert(n.name);
        m.by_pointer.emplace(ai, index);
        m.nodes.push_back(std::move(n));
        if (ai->mNumChildren > 0 && !ai->mChildren) return error("node '" + str(ai->mName) + "' has no child list");
        for (unsigned c = ai->mNumChildren; c-- > 0;)
            if (ai->mChildren[c]) stack.push_back({ai->mChildren[c], index});
    }
    for (const std::string& name : repeated)
        m.warnings.push_back("several nodes are named '" + name + "': channels and bones of that name go to the first");
    return std::nullopt;
}

// Pivot helpers: a chain of nodes `X_$AssimpFbx$_…`, each the only child of the one before, ending
// at the node `X`, is folded into `X`. A helper not in such a chain stays a node of its own.
void fold_helpers(Model& m) {
    const std::size_t n = m.nodes.size();
    std::vector<std::vector<int>> children(n);
    for (std::size_t i = 1; i < n; ++i) children[std::size_t(m.nodes[i].parent)].push_back(int(i));
    for (std::size_t i = 0; i < n; ++i) {
        const Node& top = m.nodes[i];
        const std::size_t at = top.name.find(helper_tag);
        if (at == std::string::npos || top.owner >= 0) continue;
        const std::string base = top.name.substr(0, at);
        // Only from the top of a chain: the parent is not a helper of the same base.
        if (top.parent >= 0 && m.nodes[std::size_t(top.parent)].name.rfind(base + helper_tag, 0) == 0) continue;
        std::vector<int> chain{int(i)};
        int cur = int(i);
        bool ok = false;
        while (children[std::size_t(cur)].size() == 1) {
            cur = children[std::size_t(cur)][0];
            const std::string& name = m.nodes[std::size_t(cur)].name;
            chain.push_back(cur);
            if (name == base) {
                ok = true;
                break;
            }
            if (name.rfind(base + helper_tag, 0) != 0) break;
        }
        if (!ok) {
            m.warnings.push_back("pivot helper '" + top.name + "' does not lead to a node '" + base +
                                 "': it is kept as a node of its own");
            continue;
        }
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) m.nodes[std::size_t(chain[k])].owner = chain.back();
        m.nodes[std::size_t(chain.back())].chain = chain;
    }
    for (std::size_t i = 0; i < n; ++i) {
        Node& node = m.nodes[i];
        int p = node.parent;
        while (p >= 0 && m.nodes[std::size_t(p)].owner >= 0) p = m.nodes[std::size_t(p)].parent;
        node.effective_parent = p;
    }
}

// Format, units and axes.
void read_frame(const aiScene& s, Model& m) {
    m.format = meta_string(s.mMetaData, "SourceAsset_Format");
    m.version = meta_string(s.mMetaData, "SourceAsset_FormatVersion");
    m.generator = meta_string(s.mMetaData, "SourceAsset_Generator");
    Frame& f = m.frame;
    if (m.format.find("FBX") != std::string::npos) {
        if (auto u = meta_number(s.mMetaData, "UnitScaleFactor"); u && std::isfinite(*u) && *u > 0) {
            f.metres_per_unit = *u / 100;
            f.unit_source = "FBX UnitScaleFactor " + number(*u) + ", in centimetres";
        }
        const auto axis = [&](const char* key, const char* sign) -> std::optional<V3> {
            const auto a = meta_number(s.mMetaData, key);
            const auto g = meta_number(s.mMetaData, sign);
            if (!a || !(*a == 0 || *a == 1 || *a == 2)) return std::nullopt;
            const double sg = g && *g < 0 ? -1 : 1;
            V3 v{0, 0, 0};
            (*a == 0 ? v.x : *a == 1 ? v.y : v.z) = sg;
            return v;
        };
        const auto up = axis("UpAxis", "UpAxisSign"), front = axis("FrontAxis", "FrontAxisSign"),
                   side = axis("CoordAxis", "CoordAxisSign");
        if (up && front && side) {
            Mat3<double> r;  // rows: the file's side, up and front axes → +X, +Y, +Z
            const V3 rows[3] = {*side, *up, *front};
            for (int i = 0; i < 3; ++i) r(i, 0) = rows[i].x, r(i, 1) = rows[i].y, r(i, 2) = rows[i].z;
            if (determinant(r) > 0.5) {
                f.up = up, f.front = front, f.to_y_up = r;
            } else {
                m.warnings.push_back("the file's axes (UpAxis, FrontAxis, CoordAxis) are not a right-handed frame: "
                                     "its axes are kept as they are");
            }
        }
    } else if (m.format.find("Collada") != std::string::npos && s.mRootNode) {
        // assimp's Collada reader puts the file's <unit> and <up_axis> into the root's transform.
        const Tr root = decompose(affine(s.mRootNode->mTransformation));
        const double sc = root.scale.x;
        if (sc > 0 && std::abs(root.scale.y - sc) <= 1e-6 * sc && std::abs(root.scale.z - sc) <= 1e-6 * sc) {
            f.root_is_conversion = true;
            f.metres_per_unit = sc;
            f.unit_source = "Collada <unit meter=\"" + number(sc) + "\">";
            const Mat3<double> r = to_matrix(root.rotation);
            f.to_y_up = r;
            f.up = transpose(r) * V3{0, 1, 0};
            f.front = transpose(r) * V3{0, 0, 1};
        }
    }
}

// Marks bones (meshes', skeletons') and animated nodes.
void mark(const aiScene& s, Model& m) {
    std::unordered_set<int> bones;
    std::unordered_set<std::string> missing;
    if (s.mMeshes)
        for (unsigned i = 0; i < s.mNumMeshes; ++i) {
            const aiMesh* mesh = s.mMeshes[i];
            if (!mesh || placeholder(s, *mesh)) continue;
            ++m.meshes;
            if (!mesh->mBones) continue;
            for (unsigned b = 0; b < mesh->mNumBones; ++b) {
                if (!mesh->mBones[b]) continue;
                const std::string name = str(mesh->mBones[b]->mName);
                const int node = resolve(m, name);
                if (node < 0) {
                    if (missing.insert(name).second)
                        m.warnings.push_back("bone '" + name + "' has no node: it is not a joint");
                    continue;
                }
                bones.insert(node);
            }
        }
    if (s.mSkeletons)
        for (unsigned i = 0; i < s.mNumSkeletons; ++i) {
            const aiSkeleton* sk = s.mSkeletons[i];
            if (!sk || !sk->mBones) continue;
            for (unsigned b = 0; b < sk->mNumBones; ++b) {
                const aiSkeletonBone* bone = sk->mBones[b];
                if (!bone) continue;
                int node = -1;
                if (const auto it = m.by_pointer.find(bone->mNode); bone->mNode && it != m.by_pointer.end()) {
                    node = it->second;
                    if (m.nodes[std::size_t(node)].owner >= 0) node = m.nodes[std::size_t(node)].owner;
                }
                if (node >= 0) bones.insert(node);
            }
        }
    m.bones = bones.size();
    for (int b : bones) m.nodes[std::size_t(b)].bone = true;
    // FBX skeleton nodes (LimbNode) of a rig without meshes: assimp gives them no bone, but says
    // which nodes are not Null ones; a node without a mesh that is not a Null is a skeleton's.
    if (m.format.find("FBX") != std::string::npos)
        for (Node& n : m.nodes) {
            if (n.ai->mNumMeshes == 0 && n.owner < 0 && meta_bool(n.ai->mMetaData, "IsNull") == false) n.bone = true;
        }
    if (s.mAnimations)
        for (unsigned a = 0; a < s.mNumAnimations; ++a) {
            const aiAnimation* an = s.mAnimations[a];
            if (!an || !an->mChannels) continue;
            for (unsigned c = 0; c < an->mNumChannels; ++c)
                if (an->mChannels[c]) {
                    const int node = resolve(m, str(an->mChannels[c]->mNodeName));
                    if (node >= 0) m.nodes[std::size_t(node)].animated = true;
                }
        }
}

// Joints: bones, animated nodes and their ancestors, below the root, helpers folded; names made
// unique.
void choose_joints(Model& m) {
    const std::size_t n = m.nodes.size();
    std::vector<bool> keep(n, false);
    for (std::size_t i = 1; i < n; ++i) {
        const Node& node = m.nodes[i];
        if (node.owner >= 0 || !(node.bone || node.animated)) continue;
        for (int j = int(i); j > 0 && !keep[std::size_t(j)]; j = m.nodes[std::size_t(j)].effective_parent)
            keep[std::size_t(j)] = true;
    }
    m.joint_of_node.assign(n, -1);
    std::unordered_set<std::string> used;
    for (std::size_t i = 1; i < n; ++i) {  // depth first: parents before children
        if (!keep[i]) continue;
        m.joint_of_node[i] = int(m.node_of_joint.size());
        m.node_of_joint.push_back(int(i));
        std::string name = m.nodes[i].name;
        if (name.empty()) name = std::string("node").append(std::to_string(i));
        if (used.count(name)) name.append("#").append(std::to_string(i));
        used.insert(name);
        m.joint_names.push_back(std::move(name));
    }
}

Result<Model> analyse(const aiScene& s) {
    Model m;
    if (auto e = walk(s, m)) return *e;
    fold_helpers(m);
    read_frame(s, m);
    mark(s, m);
    choose_joints(m);
    return m;
}

// A channel's keys in seconds, validated.
struct Keys {
    std::vector<double> times;
    std::vector<Q> rotations;
    std::vector<V3> values;
};

double ticks_per_second(const aiAnimation& a) { return a.mTicksPerSecond > 0 ? a.mTicksPerSecond : 25.0; }

template <class Key, class Convert>
std::optional<Error> read_keys(const Key* keys, unsigned count, double tps, double start, const std::string& where,
                               std::vector<double>& times, Convert&& convert) {
    if (count > 0 && !keys) return error(where + ": the key list is missing");
    for (unsigned k = 0; k < count; ++k) {
        const double t = (keys[k].mTime - start) / tps;
        if (!std::isfinite(t)) return error(where + ": key " + std::to_string(k) + " has a time that is not finite");
        if (!times.empty() && !(t >= times.back()))
            return error(where + ": key " + std::to_string(k) + " at " + number(keys[k].mTime) +
                         " ticks comes before the key before it");
        const bool repeat = !times.empty() && t == times.back();
        if (auto e = convert(keys[k], k, repeat)) return e;
        if (!repeat) times.push_back(t);
    }
    return std::nullopt;
}

std::optional<Error> rotation_keys(const aiNodeAnim& ch, double tps, double start, const std::string& where,
                                   Keys& out) {
    return read_keys(ch.mRotationKeys, ch.mNumRotationKeys, tps, start, where + " rotation", out.times,
                     [&](const aiQuatKey& key, unsigned k, bool repeat) -> std::optional<Error> {
                         const aiQuaternion& q = key.mValue;
                         const double w = q.w, x = q.x, y = q.y, z = q.z;
                         const double norm = std::sqrt(w * w + x * x + y * y + z * z);
                         if (!std::isfinite(norm) || std::abs(norm - 1) > 1e-3)
                             return error(where + " rotation: key " + std::to_string(k) +
                                          " is not a rotation (a quaternion of norm " + number(norm) + ")");
                         const Q u = Q::from_wxyz(w / norm, x / norm, y / norm, z / norm);
                         if (repeat)
                             out.rotations.back() = u;  // the later of two keys at one time
                         else
                             out.rotations.push_back(u);
                         return std::nullopt;
                     });
}

std::optional<Error> vector_keys(const aiVectorKey* keys, unsigned count, double tps, double start,
                                 const std::string& where, Keys& out) {
    return read_keys(keys, count, tps, start, where, out.times,
                     [&](const aiVectorKey& key, unsigned k, bool repeat) -> std::optional<Error> {
                         const V3 v{double(key.mValue.x), double(key.mValue.y), double(key.mValue.z)};
                         if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                             return error(where + ": key " + std::to_string(k) + " is not finite");
                         if (repeat)
                             out.values.back() = v;
                         else
                             out.values.push_back(v);
                         return std::nullopt;
                     });
}

// Per joint, in double: its rest and its keys.
struct JointData {
    Tr rest;
    Affine node_local;  // the node transform (helpers folded), for a joint without keys
    Keys rotation, translation, scale;
};

// A value of sorted keys at `t`, as assimp means keys played: slerp or linear between them,
// held beyond the ends.
Q sample(const Keys& k, double t, std::size_t& cursor) {
    if (t <= k.times.front()) return k.rotations.front();
    if (t >= k.times.back()) return k.rotations.back();
    while (cursor + 1 < k.times.size() && k.times[cursor + 1] <= t) ++cursor;
    const double u = (t - k.times[cursor]) / (k.times[cursor + 1] - k.times[cursor]);
    return slerp(k.rotations[cursor], k.rotations[cursor + 1], u);
}
V3 sample_value(const Keys& k, double t, std::size_t& cursor) {
    if (t <= k.times.front()) return k.values.front();
    if (t >= k.times.back()) return k.values.back();
    while (cursor + 1 < k.times.size() && k.times[cursor + 1] <= t) ++cursor;
    const double u = (t - k.times[cursor]) / (k.times[cursor + 1] - k.times[cursor]);
    return k.values[cursor] + (k.values[cursor + 1] - k.values[cursor]) * u;
}

// One node's keys of the take (any of the three may be empty).
struct NodeKeys {
    Keys rotation, translation, scale;
    bool any() const { return !rotation.times.empty() || !translation.times.empty() || !scale.times.empty(); }
};

// The composite transform of a helper chain at the union of its channels' key times.
void compose_chain(const std::vector<const NodeKeys*>& keys, const std::vector<Tr>& statics, JointData& out) {
    std::vector<double> times;
    for (const NodeKeys* k : keys)
        if (k)
            for (const Keys* c : {&k->rotation, &k->translation, &k->scale})
                times.insert(times.end(), c->times.begin(), c->times.end());
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    std::vector<std::size_t> cursors(keys.size() * 3, 0);
    for (double t : times) {
        Affine total;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            Tr x = statics[i];
            if (const NodeKeys* k = keys[i]) {
                if (!k->rotation.times.empty()) x.rotation = sample(k->rotation, t, cursors[3 * i]);
                if (!k->translation.times.empty()) x.translation = sample_value(k->translation, t, cursors[3 * i + 1]);
                if (!k->scale.times.empty()) x.scale = sample_value(k->scale, t, cursors[3 * i + 2]);
            }
            total = anim::compose(total, affine(x));
        }
        const Tr x = decompose(total);
        out.rotation.times.push_back(t), out.rotation.rotations.push_back(x.rotation);
        out.translation.times.push_back(t), out.translation.values.push_back(x.translation);
        out.scale.times.push_back(t), out.scale.values.push_back(x.scale);
    }
}

// Keys that all equal the rest value within 10⁻⁶ (relative; radians for rotations: some 16
// roundings of a float, in which the file stores both) are dropped for it, so that a file keying
// every bone at every frame (Blender's scale and location keys) does not give every joint tracks
// that hold nothing. Rotations are kept in one hemisphere.
constexpr double same_within = 1e-6;

void collapse(JointData& j) {
    auto& r = j.rotation;
    for (std::size_t k = 1; k < r.rotations.size(); ++k)
        if (dot(r.rotations[k - 1], r.rotations[k]) < 0) r.rotations[k] = -r.rotations[k];
    if (std::all_of(r.rotations.begin(), r.rotations.end(),
                    [&](const Q& q) { return angular_distance(q, j.rest.rotation) <= same_within; }))
        r = {};
    for (auto pair : {std::pair{&j.translation, &j.rest.translation}, std::pair{&j.scale, &j.rest.scale}}) {
        Keys& k = *pair.first;
        const V3& rest = *pair.second;
        if (std::all_of(k.values.begin(), k.values.end(),
                        [&](const V3& v) { return norm(v - rest) <= same_within * norm(rest); }))
            k = {};
    }
}

bool uniform(const V3& s) {
    return s.x > 0 && std::abs(s.y - s.x) <= 1e-6 * s.x && std::abs(s.z - s.x) <= 1e-6 * s.x;
}

// The take chosen by `options.take` (name or index).
Result<std::optional<std::size_t>> choose_take(const aiScene& s, const std::string& take) {
    const std::size_t count = s.mAnimations ? s.mNumAnimations : 0;
    if (take.empty()) return count ? std::optional<std::size_t>(0) : std::nullopt;
    std::string names;
    for (std::size_t a = 0; a < count; ++a) {
        const std::string name = s.mAnimations[a] ? str(s.mAnimations[a]->mName) : "";
        if (name == take) return std::optional<std::size_t>(a);
        if (a) names += ", ";
        names += std::to_string(a);
        names += " '";
        names += name;
        names += "'";
    }
    if (!take.empty() && std::all_of(take.begin(), take.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
        take.size() < 10) {
        const std::size_t a = std::stoul(take);
        if (a < count) return std::optional<std::size_t>(a);
    }
    return Error{ErrorCode::invalid_argument,
                 "there is no take '" + take + "': the file has " + std::to_string(count) +
                     (count == 1 ? " take" : " takes") + (count ? " (" + names + ")" : ""),
                 0, 0};
}

SceneTakeInfo take_info(const aiAnimation& a) {
    SceneTakeInfo t;
    t.name = str(a.mName);
    t.ticks_per_second = a.mTicksPerSecond > 0 ? a.mTicksPerSecond : 0;
    const double tps = ticks_per_second(a);
    double first = INFINITY, last = -INFINITY;
    std::vector<std::vector<double>> times;
    for (unsigned c = 0; a.mChannels && c < a.mNumChannels; ++c) {
        const aiNodeAnim* ch = a.mChannels[c];
        if (!ch) continue;
        ++t.channels;
        t.rotation_keys += ch->mNumRotationKeys, t.position_keys += ch->mNumPositionKeys;
        t.scaling_keys += ch->mNumScalingKeys;
        const auto add = [&](const auto* keys, unsigned n) {
            if (!keys || n == 0) return;
            std::vector<double> ts;
            for (unsigned k = 0; k < n; ++k) {
                const double x = keys[k].mTime / tps;
                if (!std::isfinite(x)) return;
                ts.push_back(x);
                first = std::min(first, x), last = std::max(last, x);
            }
            times.push_back(std::move(ts));
        };
        add(ch->mRotationKeys, ch->mNumRotationKeys);
        add(ch->mPositionKeys, ch->mNumPositionKeys);
        add(ch->mScalingKeys, ch->mNumScalingKeys);
    }
    if (first <= last) t.start = first, t.duration = last - first;
    t.key_rate = even_key_rate(times, 0x1p-50);  // double times, from the file's ticks
    return t;
}

}  // namespace

Result<SceneInfo> info_from_scene(const aiScene& s) {
    auto model = analyse(s);
    if (!model) return model.error();
    Model& m = *model;
    SceneInfo info;
    info.format = m.format, info.format_version = m.version, info.generator = m.generator;
    info.metres_per_unit = m.frame.metres_per_unit, info.unit_source = m.frame.unit_source;
    info.up = m.frame.up, info.front = m.frame.front;
    info.meshes = m.meshes, info.bones = m.bones;
    info.joints = m.node_of_joint.size();
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const Node& n = m.nodes[i];
        info.nodes.push_back({n.name, n.parent, m.joint_of_node[i], n.owner, n.bone || n.animated, n.mesh});
    }
    for (std::size_t a = 0; s.mAnimations && a < s.mNumAnimations; ++a)
        if (s.mAnimations[a]) info.takes.push_back(take_info(*s.mAnimations[a]));
    info.warnings = std::move(m.warnings);
    return info;
}

template <std::floating_point T>
Result<SceneAnimation<T>> animation_from_scene(const aiScene& s, const SceneReadOptions& options) {
    auto model = analyse(s);
    if (!model) return model.error();
    Model& m = *model;
    struct {  // SceneAnimation's fields other than the skeleton and clip
        std::optional<std::size_t> take;
        SceneTakeInfo take_info;
        std::optional<double> metres_per_unit;
        std::string rest;
        std::vector<double> key_times;
    } out;
    const std::size_t joints = m.node_of_joint.size();
    if (joints == 0)
        return error(m.nodes.size() <= 1 ? "the scene has no nodes"
                                         : "the scene has no skeleton: no node is a bone or animated");
    auto take = choose_take(s, options.take);
    if (!take) return take.error();
    out.take = *take;
    if (out.take && !s.mAnimations[*out.take]) return error("take " + std::to_string(*out.take) + " is missing");

    // Node transforms with helpers folded (static parts), and per joint its chain.
    std::vector<JointData> data(joints);
    std::vector<std::vector<int>> chains(joints);
    for (std::size_t j = 0; j < joints; ++j) {
        const Node& n = m.nodes[std::size_t(m.node_of_joint[j])];
        chains[j] = n.chain.empty() ? std::vector<int>{m.node_of_joint[j]} : n.chain;
        Affine local;
        for (int c : chains[j]) local = anim::compose(local, m.nodes[std::size_t(c)].local);
        data[j].node_local = local;
        data[j].rest = decompose(local);
    }

    // The rest pose: the bind pose where meshes have one (bind world = mesh node world ·
    // offset⁻¹), each joint's local rest relative to its parent's world.
    {
        std::vector<Affine> node_world(m.nodes.size());
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            node_world[i] = m.nodes[i].parent < 0 ? m.nodes[i].local
                                                  : anim::compose(node_world[std::size_t(m.nodes[i].parent)],
                                                                  m.nodes[i].local);
        std::vector<std::optional<Affine>> bind(joints);
        bool differs = false;
        for (unsigned i = 0; s.mMeshes && i < s.mNumMeshes; ++i) {
            const aiMesh* mesh = s.mMeshes[i];
            if (!mesh || !mesh->mBones || placeholder(s, *mesh)) continue;
            Affine mesh_world;  // the first node carrying this mesh
            for (std::size_t k = 0; k < m.nodes.size(); ++k) {
                const aiNode* ai = m.nodes[k].ai;
                if (ai->mMeshes && std::find(ai->mMeshes, ai->mMeshes + ai->mNumMeshes, i) != ai->mMeshes + ai->mNumMeshes) {
                    mesh_world = node_world[k];
                    break;
                }
            }
            for (unsigned b = 0; b < mesh->mNumBones; ++b) {
                const aiBone* bone = mesh->mBones[b];
                if (!bone) continue;
                const int node = resolve(m, str(bone->mName));
                if (node < 0 || m.joint_of_node[std::size_t(node)] < 0) continue;
                const auto inv = invert(affine(bone->mOffsetMatrix));
                if (!inv || !finite(*inv)) {
                    m.warnings.push_back("bone '" + str(bone->mName) + "' has an offset matrix that cannot be inverted: "
                                         "its node transform is its rest");
                    continue;
                }
                auto& slot = bind[std::size_t(m.joint_of_node[std::size_t(node)])];
                if (!slot) slot = anim::compose(mesh_world, *inv);
            }
        }
        std::vector<Affine> world(joints);
        for (std::size_t j = 0; j < joints; ++j) {
            const int pn = m.nodes[std::size_t(m.node_of_joint[j])].effective_parent;
            const int pj = pn >= 0 ? m.joint_of_node[std::size_t(pn)] : -1;
            const Affine parent = pj >= 0 ? world[std::size_t(pj)] : node_world[0];
            world[j] = bind[j] ? *bind[j] : anim::compose(parent, data[j].node_local);
            if (!bind[j]) continue;
            const auto parent_inv = invert(parent);
            if (!parent_inv) continue;
            const Tr rest = decompose(anim::compose(*parent_inv, world[j]));
            const Tr node = data[j].rest;
            const double size = 1 + norm(node.translation);
            if (norm(rest.translation - node.translation) > 1e-6 * size ||
                std::abs(std::abs(dot(rest.rotation, node.rotation)) - 1) > 1e-9 ||
                norm(rest.scale - node.scale) > 1e-6 * (1 + norm(node.scale)))
                differs = true;
            data[j].rest = rest;
        }
        out.rest = differs ? "bind pose" : "node transforms";
    }

    // The take's keys, per node, then per joint (chains composed).
    bool looping = false;  // every channel repeats after its end
    if (out.take) {
        const aiAnimation& a = *s.mAnimations[*out.take];
        out.take_info = take_info(a);
        const double tps = ticks_per_second(a);
        if (a.mTicksPerSecond <= 0)
            m.warnings.push_back("the take gives no ticks per second: 25 are assumed (assimp's convention)");
        const double start = out.take_info.start * tps;
        std::map<int, NodeKeys> keys;  // by node
        bool all_repeat = a.mNumChannels > 0;
        for (unsigned c = 0; a.mChannels && c < a.mNumChannels; ++c) {
            const aiNodeAnim* ch = a.mChannels[c];
            if (!ch) continue;
            const std::string name = str(ch->mNodeName);
            const auto it = m.by_name.find(name);
            if (it == m.by_name.end()) {
                m.warnings.push_back("channel '" + name + "' animates no node: it is not read");
                continue;
            }
            all_repeat = all_repeat && ch->mPostState == aiAnimBehaviour_REPEAT;
            NodeKeys& k = keys[it->second];
            if (k.any()) {
                m.warnings.push_back("node '" + name + "' has two channels: the second is not read");
                continue;
            }
            const std::string where = "take " + std::to_string(*out.take) + ", channel '" + name + "'";
            if (auto e = rotation_keys(*ch, tps, start, where, k.rotation)) return *e;
            if (auto e = vector_keys(ch->mPositionKeys, ch->mNumPositionKeys, tps, start, where + " position",
                                     k.translation))
                return *e;
            if (auto e = vector_keys(ch->mScalingKeys, ch->mNumScalingKeys, tps, start, where + " scaling", k.scale))
                return *e;
            if (!k.any()) m.warnings.push_back(where + " has no keys");
        }
        looping = all_repeat;
        for (const auto& [node, k] : keys)
            for (const Keys* c : {&k.rotation, &k.translation, &k.scale})
                out.key_times.insert(out.key_times.end(), c->times.begin(), c->times.end());
        std::sort(out.key_times.begin(), out.key_times.end());
        out.key_times.erase(std::unique(out.key_times.begin(), out.key_times.end()), out.key_times.end());
        for (std::size_t j = 0; j < joints; ++j) {
            const std::vector<int>& chain = chains[j];
            std::vector<const NodeKeys*> chain_keys;
            std::vector<Tr> statics;
            bool animated = false;
            for (int c : chain) {
                const auto it = keys.find(c);
                chain_keys.push_back(it != keys.end() && it->second.any() ? &it->second : nullptr);
                animated = animated || chain_keys.back();
                statics.push_back(decompose(m.nodes[std::size_t(c)].local));
            }
            if (!animated) continue;
            // assimp 5.2 (its issue 3390, fixed in 5.4 by pull request 5815) animates a joint
            // whose only extras are pre- and post-rotations by one channel on the joint's own
            // node, holding its whole local transform, while still giving it helper nodes: that
            // channel alone is the joint's. Its rotations are Rpre·R·Rpost where FBX means
            // Rpre·R·Rpost⁻¹ (the PostRotation helper holds Rpost⁻¹, rightly), so they are
            // multiplied by that helper's rotation twice. Helpers with channels of their own
            // (pivots, offsets, and every helper in a fixed assimp) are composed instead.
            if (chain.size() > 1 && chain_keys.back()) {
                const NodeKeys& k = *chain_keys.back();
                data[j].rotation = k.rotation, data[j].translation = k.translation, data[j].scale = k.scale;
                for (int c : chain)
                    if (m.nodes[std::size_t(c)].name.ends_with(std::string(helper_tag) + "PostRotation")) {
                        const Q post_inv = decompose(m.nodes[std::size_t(c)].local).rotation;
                        for (Q& q : data[j].rotation.rotations) q = normalize(q * post_inv * post_inv);
                    }
                continue;
            }
            if (chain.size() == 1) {
                const NodeKeys& k = *chain_keys[0];
                data[j].rotation = k.rotation, data[j].translation = k.translation, data[j].scale = k.scale;
            } else {
                compose_chain(chain_keys, statics, data[j]);
            }
        }
    }
    // A joint without keys whose node transform is not its (bind) rest keeps its node transform.
    for (JointData& j : data) {
        const Tr node = decompose(j.node_local);
        if (j.rotation.times.empty() && angular_distance(node.rotation, j.rest.rotation) > 1e-12)
            j.rotation.times = {0}, j.rotation.rotations = {node.rotation};
        if (j.translation.times.empty() && !(node.translation == j.rest.translation))
            j.translation.times = {0}, j.translation.values = {node.translation};
        if (j.scale.times.empty() && !(node.scale == j.rest.scale)) j.scale.times = {0}, j.scale.values = {node.scale};
    }
    for (JointData& j : data) collapse(j);

    // Units and axes: the result is P · (the coordinates below the root), P = σ R. For Collada the
    // root's transform is assimp's conversion of the file's unit and axes (undone for `file`);
    // elsewhere it is the scene's own placement, kept.
    const Frame& f = m.frame;
    Mat3<double> rot = Mat3<double>::identity();
    if (options.up != SceneUp::file) {
        rot = f.to_y_up;
        if (options.up == SceneUp::z) rot = to_matrix(Q::from_wxyz(std::sqrt(0.5), std::sqrt(0.5), 0, 0)) * rot;
        if (!f.up && !f.root_is_conversion)
            m.warnings.push_back("the file does not say which way is up: its axes are kept as they are");
    }
    double sigma = 1;
    out.metres_per_unit = f.metres_per_unit;
    if (options.metres_per_unit) {
        if (!(*options.metres_per_unit > 0) || !std::isfinite(*options.metres_per_unit))
            return Error{ErrorCode::invalid_argument,
                         "the unit must be a positive number of metres, not " + number(*options.metres_per_unit), 0, 0};
        if (!f.metres_per_unit)
            return Error{ErrorCode::invalid_argument,
                         "the file does not say its unit of length, so it cannot be converted to another", 0, 0};
        sigma = *f.metres_per_unit / *options.metres_per_unit;
        out.metres_per_unit = options.metres_per_unit;
    }
    Affine place;  // σ R, then the root's own transform where it is the scene's
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) place.linear(r, c) = rot(r, c) * sigma;
    if (!f.root_is_conversion) place = anim::compose(place, m.nodes[0].local);
    const Tr placed = decompose(place);
    const bool similarity = uniform(placed.scale);
    for (std::size_t j = 0; j < joints; ++j) {
        if (m.nodes[std::size_t(m.node_of_joint[j])].effective_parent > 0) continue;
        JointData& d = data[j];
        if (similarity) {  // exact for every key and between keys (slerp and lines commute with it)
            const Tr rigid{placed.rotation, placed.translation, {1, 1, 1}};
            const double k = placed.scale.x;
            d.rest.rotation = placed.rotation * d.rest.rotation;
            d.rest.translation = anim::apply(rigid, d.rest.translation * k);
            for (Q& q : d.rotation.rotations) q = placed.rotation * q;
            for (V3& v : d.translation.values) v = anim::apply(rigid, v * k);
            d.rest.scale = d.rest.scale * k;
            for (V3& v : d.scale.values) v = v * k;
        } else {  // a shearing placement: the nearest TRS at the rest, the keys turned by its rotation
            m.warnings.push_back("the scene's root transform is not a rotation and one scale: its nearest "
                                 "rotation and scales are applied");
            d.rest = decompose(anim::compose(place, affine(d.rest)));
            for (Q& q : d.rotation.rotations) q = placed.rotation * q;
            for (V3& v : d.translation.values) v = anim::apply(placed, v);
        }
    }

    // Static uniform scales (Blender's armature object, the unit just applied) multiply the
    // lengths below them instead: positions and rotations are unchanged, and BVH can hold it.
    std::vector<double> factor(joints, 1);  // the scale applied to joint j's own lengths
    std::vector<int> parent(joints, -1);
    for (std::size_t j = 0; j < joints; ++j) {
        const int pn = m.nodes[std::size_t(m.node_of_joint[j])].effective_parent;
        parent[j] = pn > 0 ? m.joint_of_node[std::size_t(pn)] : -1;
        JointData& d = data[j];
        const double above = parent[j] >= 0 ? factor[std::size_t(parent[j])] : 1;
        d.rest.translation = d.rest.translation * above;
        for (V3& v : d.translation.values) v = v * above;
        factor[j] = above;
        if (d.scale.times.empty() && uniform(d.rest.scale)) {
            factor[j] = above * d.rest.scale.x;
            d.rest.scale = {1, 1, 1};
        }
    }

    // Rest rotations to the identity (BVH's convention): joint j's frame becomes its rest world
    // frame F_j, so q' = F_p q F_j⁻¹ (keys too: slerp commutes with both products) and
    // t' = F_p t; positions are unchanged. Needs scales that do not turn with the frame.
    if (options.zero_rest) {
        bool scaled = false;
        for (const JointData& d : data) scaled = scaled || !d.scale.times.empty() || !uniform(d.rest.scale);
        if (scaled) {
            m.warnings.push_back("a joint has a scale: the rest rotations are kept (a scale does not turn with its "
                                 "joint's frame)");
        } else {
            std::vector<Q> frame(joints);
            for (std::size_t j = 0; j < joints; ++j) {
                JointData& d = data[j];
                const Q fp = parent[j] >= 0 ? frame[std::size_t(parent[j])] : Q::identity();
                frame[j] = normalize(fp * d.rest.rotation);
                const Q fj_inv = conjugate(frame[j]);
                d.rest.rotation = Q::identity();
                d.rest.translation = rotate(fp, d.rest.translation);
                for (Q& q : d.rotation.rotations) q = fp * q * fj_inv;
                for (V3& v : d.translation.values) v = rotate(fp, v);
            }
        }
    }

    // Every number must fit T with room to interpolate (a difference of two keys, a sum of
    // offsets along a chain): a result of infinities would be garbage passed off as motion.
    const double largest = double(std::numeric_limits<T>::max()) / 1024;
    for (std::size_t j = 0; j < joints; ++j) {
        const JointData& d = data[j];
        double worst = std::max({norm(d.rest.translation), norm(d.rest.scale)});
        for (const Keys* k : {&d.translation, &d.scale})
            for (const V3& v : k->values) worst = std::max(worst, norm(v));
        for (const Keys* k : {&d.rotation, &d.translation, &d.scale})
            for (double t : k->times) worst = std::max(worst, std::abs(t));
        if (!(worst <= largest))
            return error("joint '" + m.joint_names[j] + "': a length, scale or time of " + number(worst) +
                         " is too large for " + (sizeof(T) == 4 ? "float" : "double") + " results");
    }

    // Orient's skeleton and clip.
    std::vector<anim::RawJoint<T>> raw(joints);
    for (std::size_t j = 0; j < joints; ++j) {
        const Tr& r = data[j].rest;
        raw[j].name = m.joint_names[j];
        raw[j].parent = parent[j];
        raw[j].offset = {T(r.translation.x), T(r.translation.y), T(r.translation.z)};
        raw[j].rest_rotation = Quat<T>::from_wxyz(T(r.rotation.w), T(r.rotation.x), T(r.rotation.y), T(r.rotation.z));
        raw[j].rest_scale = {T(r.scale.x), T(r.scale.y), T(r.scale.z)};
    }
    auto skeleton = anim::Skeleton<T>::create(raw);
    if (!skeleton) return skeleton.error();
    std::vector<anim::JointTracks<T>> tracks(joints);
    const auto fail = [&](std::size_t j, const Error& e) {
        return error("joint '" + m.joint_names[j] + "': " + e.message);
    };
    for (std::size_t j = 0; j < joints; ++j) {
        const JointData& d = data[j];
        if (!d.rotation.times.empty()) {
            std::vector<T> t(d.rotation.times.begin(), d.rotation.times.end());
            std::vector<Quat<T>> q;
            for (const Q& x : d.rotation.rotations) q.push_back(Quat<T>::from_wxyz(T(x.w), T(x.x), T(x.y), T(x.z)));
            auto track = RotationTrack<T>::create(t, q, Interpolation::slerp);
            if (!track) return fail(j, track.error());
            tracks[j].rotation = std::move(track).value();
        }
        for (auto pair : {std::pair{&d.translation, &tracks[j].translation}, std::pair{&d.scale, &tracks[j].scale}}) {
            const Keys& k = *pair.first;
            if (k.times.empty()) continue;
            std::vector<T> t(k.times.begin(), k.times.end());
            std::vector<Vec3<T>> v;
            for (const V3& x : k.values) v.push_back({T(x.x), T(x.y), T(x.z)});
            auto track = anim::TranslationTrack<T>::create(t, v, anim::ValueInterpolation::linear);
            if (!track) return fail(j, track.error());
            *pair.second = std::move(track).value();
        }
    }
    auto clip = anim::Clip<T>::create(*skeleton, T(out.take_info.duration), std::move(tracks), {}, looping);
    if (!clip) return clip.error();
    return SceneAnimation<T>{std::move(skeleton).value(), std::move(clip).value(), out.take, std::move(out.take_info),
                             out.metres_per_unit, std::move(out.rest), std::move(out.key_times),
                             std::ldexp(out.take_info.start + out.take_info.duration, -40), std::move(m.warnings)};
}

template Result<SceneAnimation<float>> animation_from_scene(const aiScene&, const SceneReadOptions&);
template Result<SceneAnimation<double>> animation_from_scene(const aiScene&, const SceneReadOptions&);

}  // namespace orient::io::detail
