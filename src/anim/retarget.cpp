// Retargeting (orient/anim/retarget.hpp; the maths in docs/animation.md, "Retargeting"): joint
// roles from names, joint maps, the rest-pose alignment, world rotations carried from one
// skeleton to the other, and foot contacts held by two-bone IK (anim/ik.hpp).
#include <orient/align.hpp>
#include <orient/anim/ik.hpp>
#include <orient/anim/retarget.hpp>
#include <orient/construct.hpp>
#include <orient/interpolate.hpp>
#include <orient/rotation_matrix.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace orient::anim {
namespace {

// ---- Joint roles -------------------------------------------------------------------------

struct ParsedName {
    int side = 0;  // 0: none, 1: left, 2: right
    std::string key;  // the words without the side, lower case, run together ("upleg")
};

bool is_upper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool is_lower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// The words of a name: split at anything not a letter or digit, before a capital that follows a
// small letter ("LeftUpLeg"), before a capital followed by a small letter after capitals
// ("LHip"), and between letters and digits ("Spine1", "Toe0"); lower case.
std::vector<std::string> words(std::string_view name) {
    std::vector<std::string> out;
    std::string w;
    const auto flush = [&] {
        if (!w.empty()) out.push_back(w);
        w.clear();
    };
    for (std::size_t i = 0; i < name.size(); ++i) {
        const char c = name[i];
        if (!is_alnum(c)) {
            flush();
            continue;
        }
        if (!w.empty()) {
            const char p = name[i - 1];
            const bool camel = is_upper(c) && is_lower(p);
            const bool acronym_end = is_upper(c) && is_upper(p) && i + 1 < name.size() && is_lower(name[i + 1]);
            const bool digits = is_digit(c) != is_digit(p);
            if (camel || acronym_end || digits) flush();
        }
        w.push_back(char(std::tolower(static_cast<unsigned char>(c))));
    }
    flush();
    return out;
}

ParsedName parse_name(std::string_view name) {
    // A namespace ("mixamorig:Hips", "Armature|Hips") is set aside.
    const std::size_t cut = name.find_last_of(":|");
    if (cut != std::string_view::npos) name = name.substr(cut + 1);
    std::vector<std::string> w = words(name);
    // 3ds Max Biped's "Bip01"/"Bip001" and Blender rigs' "DEF" prefix name the rig, not the joint.
    std::erase_if(w, [](const std::string& s) { return s == "bip" || s == "def" || s == "mixamorig"; });
    ParsedName p;
    const auto side_of = [](const std::string& s) {
        if (s == "l" || s == "left" || s == "lft") return 1;
        if (s == "r" || s == "right" || s == "rt") return 2;
        return 0;
    };
    // The Biped's number ("Bip01 L Thigh" splits as bip, 01, l, thigh): a leading number goes.
    if (w.size() > 1 && is_digit(w.front()[0]) && name.size() > 0 && !is_digit(name[0])) w.erase(w.begin());
    if (!w.empty() && side_of(w.front())) {
        p.side = side_of(w.front());
        w.erase(w.begin());
    } else if (!w.empty() && side_of(w.back())) {
        p.side = side_of(w.back());
        w.pop_back();
    }
    for (const auto& s : w) p.key += s;
    // All in one word ("leftupleg", "righthand").
    if (p.side == 0) {
        for (const auto& [prefix, side] : {std::pair{"left", 1}, std::pair{"right", 2}}) {
            const std::string_view pre(prefix);
            if (p.key.size() > pre.size() && p.key.compare(0, pre.size(), pre) == 0) {
                p.side = side;
                p.key.erase(0, pre.size());
                break;
            }
        }
    }
    return p;
}

// The key without its trailing number, and the number (0 when none).
std::pair<std::string, int> split_number(const std::string& key) {
    std::size_t e = key.size();
    while (e > 0 && is_digit(key[e - 1])) --e;
    int n = 0;
    for (std::size_t i = e; i < key.size(); ++i) n = n * 10 + (key[i] - '0');
    return {key.substr(0, e), n};
}

bool one_of(const std::string& s, std::initializer_list<std::string_view> set) {
    return std::find(set.begin(), set.end(), s) != set.end();
}

std::string sided_role(const std::string& base, int number, const std::set<std::string>& side_keys) {
    const auto has = [&](std::initializer_list<std::string_view> keys) {
        for (const auto k : keys)
            if (side_keys.count(std::string(k))) return true;
        return false;
    };
    if (one_of(base, {"collar", "clavicle", "collarbone"})) return "shoulder";
    if (one_of(base, {"shoulder", "shldr"}))
        return has({"collar", "clavicle", "collarbone", "elbow"}) ? "upper_arm" : "shoulder";
    if (one_of(base, {"arm", "uparm", "upperarm", "humerus"})) return "upper_arm";
    if (one_of(base, {"forearm", "lowarm", "lowerarm", "elbow"})) return "lower_arm";
    if (base == "wrist") return "hand";
    if (base == "hand") return has({"wrist"}) ? "" : "hand";
    if (one_of(base, {"upleg", "upperleg", "thigh", "femur"})) return "upper_leg";
    if (base == "hip") return has({"upleg", "upperleg", "thigh", "femur"}) ? "" : "upper_leg";
    if (one_of(base, {"leg", "lowleg", "lowerleg", "knee", "calf", "shin"})) return "lower_leg";
    if (base == "ankle") return "foot";
    if (base == "foot") return has({"ankle"}) ? "toes" : "foot";
    if (one_of(base, {"toe", "toes", "toebase", "ball"})) return "toes";
    // Fingers: "HandIndex1", "Thumb", "index_02", "Pinky3", "finger1"… (the number is the
    // phalanx, 1 when none).
    std::string f = base;
    if (f.compare(0, 4, "hand") == 0) f.erase(0, 4);
    if (f.size() > 6 && f.compare(f.size() - 6, 6, "finger") == 0) f.erase(f.size() - 6);
    if (f == "little" || f == "pinkie") f = "pinky";
    if (one_of(f, {"thumb", "index", "middle", "ring", "pinky"})) return f + "_" + std::to_string(std::max(number, 1));
    return "";
}

}  // namespace

std::vector<std::string> joint_roles(std::span<const std::string> names) {
    std::vector<ParsedName> parsed;
    for (const auto& n : names) parsed.push_back(parse_name(n));
    std::array<std::set<std::string>, 3> keys;  // the bases each side has
    for (const auto& p : parsed) keys[std::size_t(p.side)].insert(split_number(p.key).first);
    std::vector<std::string> roles(names.size());
    std::set<std::string> taken;
    for (std::size_t j = 0; j < names.size(); ++j) {
        const auto& p = parsed[j];
        const auto [base, number] = split_number(p.key);
        std::string role;
        if (p.side == 0) {
            if (one_of(base, {"hips", "hip", "pelvis"}))
                role = "hips";
            else if (one_of(base,
                            {"spine", "lowerback", "chest", "upperchest", "thorax", "torso", "abdomen", "back",
                             "upperback", "waist"}))
                role = "spine";
            else if (base == "neck")
                role = "neck";
            else if (base == "head")
                role = "head";
        } else {
            role = sided_role(base, number, keys[std::size_t(p.side)]);
            if (!role.empty()) role = (p.side == 1 ? "left_" : "right_") + role;
        }
        // Chains take any number of joints; any other role goes to its first joint only.
        if (!role.empty() && role != "spine" && role != "neck" && !taken.insert(role).second) role.clear();
        roles[j] = role;
    }
    return roles;
}

namespace {

template <class T>
std::vector<std::string> names_of(const Skeleton<T>& s) {
    std::vector<std::string> n;
    for (std::size_t j = 0; j < s.size(); ++j) n.push_back(s.name(j));
    return n;
}

void fill_unmapped(JointMap& m, std::size_t source_size, std::size_t target_size) {
    std::sort(m.pairs.begin(), m.pairs.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    std::vector<bool> s(source_size), t(target_size);
    for (const auto& [j, k] : m.pairs) s[j] = true, t[k] = true;
    m.unmapped_source.clear();
    m.unmapped_target.clear();
    for (std::size_t j = 0; j < source_size; ++j)
        if (!s[j]) m.unmapped_source.push_back(j);
    for (std::size_t k = 0; k < target_size; ++k)
        if (!t[k]) m.unmapped_target.push_back(k);
}

}  // namespace

template <std::floating_point T>
JointMap auto_map(const Skeleton<T>& source, const Skeleton<T>& target) {
    const auto sn = names_of(source), tn = names_of(target);
    const auto sr = joint_roles(sn), tr = joint_roles(tn);
    JointMap m;
    std::map<std::string, std::size_t> by_role;
    std::map<std::string, std::vector<std::size_t>> source_chain, target_chain;
    for (std::size_t j = 0; j < sr.size(); ++j) {
        if (sr[j] == "spine" || sr[j] == "neck")
            source_chain[sr[j]].push_back(j);
        else if (!sr[j].empty())
            by_role[sr[j]] = j;
    }
    for (std::size_t k = 0; k < tr.size(); ++k) {
        if (tr[k] == "spine" || tr[k] == "neck") {
            target_chain[tr[k]].push_back(k);
        } else if (!tr[k].empty()) {
            const auto it = by_role.find(tr[k]);
            if (it != by_role.end()) m.pairs.emplace_back(it->second, k);
        }
    }
    // Joints that no role names pair by name (namespace set aside, case ignored): a rig's own
    // helpers (CMU's LHipJoint) onto the same rig.
    std::map<std::string, std::vector<std::size_t>> source_plain;
    const auto plain = [](const std::string& n) {
        std::string s = n.substr(n.find_last_of(":|") == std::string::npos ? 0 : n.find_last_of(":|") + 1);
        for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
        return s;
    };
    for (std::size_t j = 0; j < sr.size(); ++j)
        if (sr[j].empty()) source_plain[plain(sn[j])].push_back(j);
    std::map<std::string, std::vector<std::size_t>> target_plain;
    for (std::size_t k = 0; k < tr.size(); ++k)
        if (tr[k].empty()) target_plain[plain(tn[k])].push_back(k);
    for (const auto& [name, ks] : target_plain) {
        const auto it = source_plain.find(name);
        if (ks.size() == 1 && it != source_plain.end() && it->second.size() == 1)
            m.pairs.emplace_back(it->second[0], ks[0]);
    }
    for (const auto& [role, tc] : target_chain) {
        const auto it = source_chain.find(role);
        if (it == source_chain.end()) continue;
        const auto& sc = it->second;
        if (sc.size() == tc.size()) {  // the same chain: joint by joint
            for (std::size_t i = 0; i < sc.size(); ++i) m.pairs.emplace_back(sc[i], tc[i]);
            continue;
        }
        m.pairs.emplace_back(sc.back(), tc.back());
        if (sc.size() > 1 && tc.size() > 1) m.pairs.emplace_back(sc.front(), tc.front());
    }
    fill_unmapped(m, source.size(), target.size());
    return m;
}

namespace {

Error map_error(std::size_t line, std::size_t column, const std::string& message) {
    return Error{ErrorCode::invalid_argument, message, line, column};
}

}  // namespace

template <std::floating_point T>
Result<JointMap> read_joint_map(std::string_view text, const Skeleton<T>& source, const Skeleton<T>& target) {
    JointMap m;
    std::vector<bool> source_used(source.size()), target_used(target.size());
    const auto sn = names_of(source), tn = names_of(target);
    std::size_t line_number = 0, start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        ++line_number;
        start = end + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        // Fields: quoted, or up to a tab (when the line has one) or a space.
        const bool tabs = line.find('\t') != std::string_view::npos;
        std::vector<std::pair<std::string, std::size_t>> fields;  // text, column
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            if (i >= line.size() || line[i] == '#') break;
            const std::size_t column = i + 1;
            std::string f;
            if (line[i] == '"') {
                const std::size_t close = line.find('"', i + 1);
                if (close == std::string_view::npos)
                    return map_error(line_number, column, "a quoted name has no closing '\"'");
                f = std::string(line.substr(i + 1, close - i - 1));
                i = close + 1;
            } else {
                const std::size_t stop = tabs ? line.find_first_of("\t#", i) : line.find_first_of(" \t#", i);
                const std::size_t e = stop == std::string_view::npos ? line.size() : stop;
                f = std::string(line.substr(i, e - i));
                while (!f.empty() && f.back() == ' ') f.pop_back();
                i = e;
            }
            fields.emplace_back(f, column);
        }
        if (fields.empty()) continue;
        if (fields.size() != 2)
            return map_error(line_number, fields.size() > 2 ? fields[2].second : fields[0].second + 1,
                             fields.size() > 2
                                 ? "expected two names (source, target), found a third: '" + fields[2].first + "'"
                                 : "expected two names (source, target), found one: '" + fields[0].first + "'");
        const auto unknown = [&](const std::string& name, const char* which, const std::vector<std::string>& names) {
            std::string message = std::string("the ") + which + " skeleton has no joint '" + name + "'";
            const auto like = similar_names(names, name);
            if (!like.empty()) {
                message += " (did you mean";
                for (std::size_t k = 0; k < like.size(); ++k) message += (k ? ", '" : " '") + like[k] + "'";
                message += "?)";
            }
            return message;
        };
        const auto j = source.find(fields[0].first);
        if (!j) return map_error(line_number, fields[0].second, unknown(fields[0].first, "source", sn));
        const auto k = target.find(fields[1].first);
        if (!k) return map_error(line_number, fields[1].second, unknown(fields[1].first, "target", tn));
        if (target_used[*k])
            return map_error(line_number, fields[1].second,
                             "the target joint '" + fields[1].first + "' is mapped twice");
        if (source_used[*j])
            return map_error(line_number, fields[0].second,
                             "the source joint '" + fields[0].first + "' is mapped twice");
        source_used[*j] = target_used[*k] = true;
        m.pairs.emplace_back(*j, *k);
    }
    fill_unmapped(m, source.size(), target.size());
    return m;
}

namespace {

// ---- Retargeting ---------------------------------------------------------------------------

Error retarget_error(const std::string& message) {
    return Error{ErrorCode::invalid_argument, "retarget: " + message, 0, 0};
}

template <class T>
Pose<T> frame_pose(const BakedClip<T>& frames, std::size_t f, std::size_t joints) {
    Pose<T> p;
    for (std::size_t j = 0; j < joints; ++j) {
        p.rotations.push_back(frames.rotation(f, j));
        p.translations.push_back(frames.translation(f, j));
        p.scales.push_back(frames.scale(f, j));
    }
    return p;
}

template <class T>
Result<Pose<T>> rest_pose(const RestPose<T>& rest, const Skeleton<T>& skeleton, const BakedClip<T>* frames,
                          const char* which) {
    using K = typename RestPose<T>::Kind;
    switch (rest.kind) {
        case K::skeleton: return Pose<T>::rest(skeleton);
        case K::frame:
            if (!frames)
                return retarget_error(std::string("the ") + which +
                                      " has no frames: its rest pose is the skeleton's or a given pose");
            if (rest.frame >= frames->frames)
                return retarget_error(std::string("the ") + which + "'s rest frame " + std::to_string(rest.frame) +
                                      " is out of range (the clip has " + std::to_string(frames->frames) + " frames)");
            return frame_pose(*frames, rest.frame, skeleton.size());
        case K::pose:
            if (rest.pose.size() != skeleton.size() || rest.pose.translations.size() != skeleton.size())
                return retarget_error(std::string("the ") + which + "'s rest pose has " +
                                      std::to_string(rest.pose.size()) + " joints, the skeleton " +
                                      std::to_string(skeleton.size()));
            {
                Pose<T> p = rest.pose;
                if (p.scales.size() != p.size()) p.scales.assign(p.size(), Vec3<T>{1, 1, 1});
                return p;
            }
    }
    return Pose<T>::rest(skeleton);
}

template <class T>
std::vector<Transform<T>> model_of(const Skeleton<T>& s, const Pose<T>& p) {
    std::vector<Transform<T>> m(s.size());
    local_to_model(s, p, std::span<Transform<T>>(m));
    return m;
}

std::optional<std::size_t> role_joint(const std::vector<std::string>& roles, std::string_view role) {
    for (std::size_t j = 0; j < roles.size(); ++j)
        if (roles[j] == role) return j;
    return std::nullopt;
}

// The coordinate axis (±x, ±y, ±z) nearest to v; none for a zero vector. With `across`, only
// the axes perpendicular to it count.
template <class T>
std::optional<Vec3<T>> snap(const Vec3<T>& v, const Vec3<T>* across = nullptr) {
    int best = -1;
    T best_value = 0;
    for (int i = 0; i < 3; ++i) {
        if (across && (*across)[i] != T(0)) continue;
        if (std::abs(v[i]) > best_value) best_value = std::abs(v[i]), best = i;
    }
    if (best < 0) return std::nullopt;
    Vec3<T> a{};
    a[best] = v[best] > 0 ? T(1) : T(-1);
    return a;
}

template <class T>
struct Frame {
    Vec3<T> up{0, 1, 0};
    std::optional<Vec3<T>> left;
};

// The skeleton's up axis (hips to head, or feet to hips) and left axis (right leg to left leg,
// or the arms, or the feet), snapped to coordinate axes.
template <class T>
Frame<T> axes_of(const std::vector<Transform<T>>& rest, const std::vector<std::string>& roles, std::size_t hips) {
    Frame<T> f;
    const auto pos = [&](std::string_view r) -> std::optional<Vec3<T>> {
        const auto j = role_joint(roles, r);
        if (!j) return std::nullopt;
        return rest[*j].translation;
    };
    std::optional<Vec3<T>> up;
    if (const auto head = pos("head")) {
        up = *head - rest[hips].translation;
    } else {
        const auto lf = pos("left_foot"), rf = pos("right_foot");
        if (lf && rf) up = rest[hips].translation - (*lf + *rf) * T(0.5);
    }
    if (up)
        if (const auto s = snap(*up)) f.up = *s;
    for (const auto& [l, r] : {std::pair{"left_upper_leg", "right_upper_leg"},
                               std::pair{"left_upper_arm", "right_upper_arm"}, std::pair{"left_foot", "right_foot"}}) {
        const auto a = pos(l), b = pos(r);
        if (!a || !b) continue;
        if (const auto s = snap(*a - *b, &f.up)) {
            f.left = *s;
            break;
        }
    }
    return f;
}

template <class T>
Quat<T> frame_rotation(const Vec3<T>& up, const Vec3<T>& left) {
    const Vec3<T> third = cross(up, left);
    Mat3<T> m;
    for (int r = 0; r < 3; ++r) m(r, 0) = up[r], m(r, 1) = left[r], m(r, 2) = third[r];
    return to_quat(m);
}

// The rotation from the source's axes to the target's.
template <class T>
Quat<T> axes_rotation(const Frame<T>& s, const Frame<T>& t) {
    if (s.left && t.left) return normalize(frame_rotation(t.up, *t.left) * conjugate(frame_rotation(s.up, *s.left)));
    return from_two_vectors(s.up, t.up);
}

// Height of the hips above the lowest foot or toe (or any joint) in the rest pose.
template <class T>
std::pair<T, T> hip_height_and_ground(const std::vector<Transform<T>>& rest, const std::vector<std::string>& roles,
                                      std::size_t hips, const Vec3<T>& up) {
    T ground = std::numeric_limits<T>::infinity();
    for (std::size_t j = 0; j < roles.size(); ++j)
        if (roles[j].find("foot") != std::string::npos || roles[j].find("toes") != std::string::npos)
            ground = std::min(ground, dot(rest[j].translation, up));
    if (!std::isfinite(ground))
        for (const auto& x : rest) ground = std::min(ground, dot(x.translation, up));
    return {dot(rest[hips].translation, up) - ground, ground};
}

template <class T>
std::vector<int> nearest_mapped_ancestor(const Skeleton<T>& s, const std::vector<int>& partner) {
    std::vector<int> a(s.size(), -1);
    for (std::size_t j = 0; j < s.size(); ++j) {
        const int p = s.parent(j);
        if (p < 0) continue;
        a[j] = partner[std::size_t(p)] >= 0 ? p : a[std::size_t(p)];
    }
    return a;
}

template <class T>
T smoothstep(T x) {
    x = std::clamp(x, T(0), T(1));
    return x * x * (3 - 2 * x);
}

struct Contact {
    std::size_t first, last;
};

template <class T>
Vec3<T> horizontal(const Vec3<T>& v, const Vec3<T>& up) {
    return v - dot(v, up) * up;
}

template <class T>
std::pair<T, T> skate(const std::vector<Vec3<T>>& p, const std::vector<Contact>& contacts, const Vec3<T>& up) {
    T sum = 0, largest = 0;
    std::size_t n = 0;
    for (const auto& c : contacts)
        for (std::size_t f = c.first + 1; f <= c.last; ++f) {
            const T d = norm(horizontal(p[f] - p[f - 1], up));
            sum += d, largest = std::max(largest, d), ++n;
        }
    return {n ? sum / T(n) : T(0), largest};
}

// Foot contacts: found on the source's feet (low and slow), then held on the target by
// two-bone IK on each leg; where a held foot is out of its leg's reach, the hips are lowered
// just enough (the lowering spread over the blend so that it does not pop).
template <class T>
void hold_contacts(const Skeleton<T>& source, const BakedClip<T>& frames, const Skeleton<T>& target,
                   const std::vector<std::string>& sr, const std::vector<std::string>& tr, const Vec3<T>& source_up,
                   const Vec3<T>& up, T source_hip_height, const ContactOptions& options, Retargeted<T>& out) {
    BakedClip<T>& b = out.frames;
    const T dt = T(b.frame_time > 0 ? b.frame_time : 1.0 / 30);
    const std::size_t min_frames = std::max<std::size_t>(2, std::size_t(std::ceil(options.min_duration / double(dt))));
    const std::size_t blend = std::max<std::size_t>(1, std::size_t(std::lround(options.blend / double(dt))));
    const auto target_model = [&](std::size_t f) { return model_of(target, frame_pose(b, f, target.size())); };
    std::vector<std::vector<Transform<T>>> source_model(b.frames);
    for (std::size_t f = 0; f < b.frames; ++f) source_model[f] = model_of(source, frame_pose(frames, f, source.size()));

    struct Foot {
        std::size_t hip, knee, foot;
        std::vector<Contact> contacts;
        std::vector<Vec3<T>> plant;
        std::vector<T> weight;  // per frame, of the contact `which`
        std::vector<std::size_t> which;
        FootReport<T> report;
    };
    std::vector<Foot> feet;
    for (const char* side : {"left_", "right_"}) {
        const std::string s(side);
        const auto foot_s = role_joint(sr, s + "foot");
        const auto hip_t = role_joint(tr, s + "upper_leg"), knee_t = role_joint(tr, s + "lower_leg"),
                   foot_t = role_joint(tr, s + "foot");
        if (!foot_s || !hip_t || !knee_t || !foot_t) continue;
        Foot ft{*hip_t, *knee_t, *foot_t, {}, {}, {}, {}, {}};
        ft.report.source_joint = source.name(*foot_s);
        ft.report.target_joint = target.name(*foot_t);
        // Slow, and low on the source. The ground under a foot is its lowest point within a
        // second either side among the slow frames (a long clip may walk up a slope, or its
        // capture drift; a first frame in a T-pose is far from the rest and fast).
        std::vector<Vec3<T>> p(b.frames);
        for (std::size_t f = 0; f < b.frames; ++f) p[f] = source_model[f][*foot_s].translation;
        // Speeds over about 1/30 s either side: at 120 fps a frame's step is mostly noise.
        const std::size_t span = std::max<std::size_t>(1, std::size_t(std::lround(1.0 / (30.0 * double(dt)))));
        std::vector<unsigned char> slow(b.frames), planted(b.frames);
        for (std::size_t f = 0; f < b.frames; ++f) {
            const std::size_t f0 = f > span ? f - span : 0, f1 = std::min(f + span, b.frames - 1);
            slow[f] = norm(p[f1] - p[f0]) / (T(f1 - f0) * dt) <= T(options.speed) * source_hip_height;
        }
        const std::size_t window = std::max<std::size_t>(1, std::size_t(std::lround(1.0 / double(dt))));
        for (std::size_t f = 0; f < b.frames; ++f) {
            if (!slow[f]) continue;
            T lowest = std::numeric_limits<T>::infinity();
            for (std::size_t g = f > window ? f - window : 0; g < std::min(b.frames, f + window + 1); ++g)
                if (slow[g]) lowest = std::min(lowest, dot(p[g], source_up));
            planted[f] = dot(p[f], source_up) - lowest <= T(options.height) * source_hip_height;
        }
        for (std::size_t f = 0; f < b.frames;) {
            if (!planted[f]) {
                ++f;
                continue;
            }
            std::size_t e = f;
            while (e + 1 < b.frames && planted[e + 1]) ++e;
            if (e - f + 1 >= min_frames) ft.contacts.push_back({f, e});
            f = e + 1;
        }
        ft.report.contacts = ft.contacts.size();
        ft.report.contact.assign(b.frames, 0);
        for (const auto& c : ft.contacts)
            for (std::size_t f = c.first; f <= c.last; ++f) ft.report.contact[f] = 1, ++ft.report.contact_frames;
        // The target's foot before IK, and where each contact plants it (the mean).
        std::vector<Vec3<T>> q(b.frames);
        for (std::size_t f = 0; f < b.frames; ++f) q[f] = target_model(f)[*foot_t].translation;
        std::tie(ft.report.skate_before_mean, ft.report.skate_before_max) = skate(q, ft.contacts, up);
        for (const auto& c : ft.contacts) {
            Vec3<T> sum{};
            for (std::size_t f = c.first; f <= c.last; ++f) sum = sum + q[f];
            ft.plant.push_back(sum / T(c.last - c.first + 1));
        }
        // The IK's weight per frame: 1 in a contact, easing in before it and out after it.
        ft.weight.assign(b.frames, 0);
        ft.which.assign(b.frames, 0);
        for (std::size_t f = 0; f < b.frames; ++f)
            for (std::size_t c = 0; c < ft.contacts.size(); ++c) {
                const auto& k = ft.contacts[c];
                T wc = 0;
                if (f >= k.first && f <= k.last)
                    wc = 1;
                else if (f < k.first && k.first - f <= blend)
                    wc = smoothstep(T(blend + 1 - (k.first - f)) / T(blend + 1));
                else if (f > k.last && f - k.last <= blend)
                    wc = smoothstep(T(blend + 1 - (f - k.last)) / T(blend + 1));
                if (wc > ft.weight[f]) ft.weight[f] = wc, ft.which[f] = c;
            }
        feet.push_back(std::move(ft));
    }
    if (feet.empty()) return;

    // Where a held foot lies beyond its leg's reach (99.9 % of it), the hips go down by the
    // least amount that brings it back; the lowering is widened to a tent over the blend on
    // either side, so that it eases in and out.
    std::vector<T> lower(b.frames, 0);
    std::vector<std::vector<Vec3<T>>> goals(feet.size(), std::vector<Vec3<T>>(b.frames));
    for (std::size_t f = 0; f < b.frames; ++f) {
        const auto m = target_model(f);
        for (std::size_t i = 0; i < feet.size(); ++i) {
            const Foot& ft = feet[i];
            const Vec3<T> now = m[ft.foot].translation;
            goals[i][f] =
                now + ft.weight[f] * horizontal(ft.plant.empty() ? Vec3<T>{} : ft.plant[ft.which[f]] - now, up);
            if (ft.weight[f] <= T(0)) continue;
            const T reach = T(0.999) *
                (norm(m[ft.knee].translation - m[ft.hip].translation) +
                 norm(m[ft.foot].translation - m[ft.knee].translation));
            const Vec3<T> d = goals[i][f] - m[ft.hip].translation;
            const T across = norm(horizontal(d, up)), along = dot(d, up);
            if (across >= reach) continue;  // no lowering brings it within reach
            lower[f] = std::max(lower[f], -std::sqrt(reach * reach - across * across) - along);
        }
    }
    std::vector<T> eased(b.frames, 0);
    for (std::size_t g = 0; g < b.frames; ++g) {
        if (lower[g] <= T(0)) continue;
        for (std::size_t f = g > blend ? g - blend : 0; f < std::min(b.frames, g + blend + 1); ++f) {
            const T distance = T(f > g ? f - g : g - f);
            eased[f] = std::max(eased[f], lower[g] * smoothstep(T(1) - distance / T(blend + 1)));
        }
    }
    for (std::size_t f = 0; f < b.frames; ++f) {
        if (eased[f] <= T(0)) continue;
        for (std::size_t k = 0; k < target.size(); ++k)
            if (target.parent(k) < 0) b.translation(f, k) = b.translation(f, k) - eased[f] * up;
    }

    for (std::size_t i = 0; i < feet.size(); ++i) {
        Foot& ft = feet[i];
        for (std::size_t f = 0; f < b.frames; ++f) {
            if (ft.weight[f] <= T(0)) continue;
            Pose<T> pose = frame_pose(b, f, target.size());
            TwoBoneGoal<T> goal;
            // Held across the ground; up and down the foot moves as the source's (a heel
            // lifting), so that the planted place stays within the leg's reach.
            goal.target = goals[i][f];
            const auto solved = two_bone_ik(target, pose, TwoBoneJoints{ft.hip, ft.knee, ft.foot}, goal, true);
            if (!solved) break;  // the roles put the joints out of line: the leg is left as it is
            for (const std::size_t k : {ft.hip, ft.knee, ft.foot}) b.rotation(f, k) = pose.rotations[k];
        }
        std::vector<Vec3<T>> q(b.frames);
        for (std::size_t f = 0; f < b.frames; ++f) q[f] = target_model(f)[ft.foot].translation;
        std::tie(ft.report.skate_after_mean, ft.report.skate_after_max) = skate(q, ft.contacts, up);
        out.report.lowest_hips = std::max(out.report.lowest_hips, *std::max_element(eased.begin(), eased.end()));
        out.report.feet.push_back(std::move(ft.report));
    }
}

}  // namespace

template <std::floating_point T>
Result<Retargeted<T>> retarget(const Skeleton<T>& source, const BakedClip<T>& frames, const Skeleton<T>& target,
                               const RetargetOptions<T>& options) {
    if (frames.joints != source.size())
        return retarget_error("the frames have " + std::to_string(frames.joints) + " joints, the source skeleton " +
                              std::to_string(source.size()));
    Retargeted<T> out;
    RetargetReport<T>& report = out.report;
    report.map = options.map ? *options.map : auto_map(source, target);
    for (const auto& [j, k] : report.map.pairs)
        if (j >= source.size() || k >= target.size())
            return retarget_error("the map pairs joint " + std::to_string(j) + " with " + std::to_string(k) +
                                  ", out of range (" + std::to_string(source.size()) + " and " +
                                  std::to_string(target.size()) + " joints)");
    if (report.map.pairs.empty())
        return retarget_error("no joint of '" + target.name(0) + "'s skeleton is mapped to the source's: give a map");
    fill_unmapped(report.map, source.size(), target.size());

    auto sp = rest_pose(options.source_rest, source, &frames, "source");
    if (!sp) return sp.error();
    auto tp = rest_pose(options.target_rest, target, static_cast<const BakedClip<T>*>(nullptr), "target");
    if (!tp) return tp.error();
    const Pose<T>& target_rest = *tp;
    const std::vector<Transform<T>> ws = model_of(source, *sp), wt = model_of(target, target_rest);
    const auto sr = joint_roles(names_of(source)), tr = joint_roles(names_of(target));

    std::vector<int> partner_t(target.size(), -1), partner_s(source.size(), -1);
    for (const auto& [j, k] : report.map.pairs) partner_t[k] = int(j), partner_s[j] = int(k);
    // The hips: the mapped "hips" pair, else the roots.
    std::size_t hips_s = 0, hips_t = 0;
    for (const auto& [j, k] : report.map.pairs)
        if (tr[k] == "hips") hips_s = j, hips_t = k;

    const Frame<T> fs = axes_of(ws, sr, hips_s), ft = axes_of(wt, tr, hips_t);
    const Quat<T> A = axes_rotation(fs, ft);
    report.axes = A;
    report.source_up = fs.up;
    report.target_up = ft.up;
    const auto [hs, gs] = hip_height_and_ground(ws, sr, hips_s, fs.up);
    const auto [ht, gt] = hip_height_and_ground(wt, tr, hips_t, ft.up);
    report.source_hip_height = hs;
    report.target_hip_height = ht;
    report.scale = hs > T(0) && ht > T(0) ? ht / hs : T(1);
    const T scale = report.scale;

    // Q per mapped target joint: the target's rest bones (to its nearest mapped descendants)
    // laid along the source's, turned by A.
    const std::vector<int> up_s = nearest_mapped_ancestor(source, partner_s),
                           up_t = nearest_mapped_ancestor(target, partner_t);
    std::vector<Quat<T>> Q(target.size(), Quat<T>::identity());
    for (const auto& [j, k] : report.map.pairs) {
        std::vector<Vec3<T>> a, b;  // source (turned), target
        for (std::size_t k2 = 0; k2 < target.size(); ++k2) {
            if (up_t[k2] != int(k) || partner_t[k2] < 0) continue;
            const std::size_t j2 = std::size_t(partner_t[k2]);
            if (up_s[j2] != int(j)) continue;
            const Vec3<T> ds = rotate(A, ws[j2].translation - ws[j].translation),
                          dt = wt[k2].translation - wt[k].translation;
            const T ns = norm(ds), nt = norm(dt);
            if (!(ns > T(0)) || !(nt > T(0))) continue;
            a.push_back(ds / ns);
            b.push_back(dt / nt);
        }
        if (a.size() == 1) {
            Q[k] = from_two_vectors(b[0], a[0]);
        } else if (a.size() > 1) {
            const auto fit = align_vectors<T>(a, b);
            if (fit) Q[k] = fit->rotation;
        }
    }

    // For unmapped target joints between mapped ones: the mapped ancestor, the nearest mapped
    // descendant (by depth; first in joint order on ties) and the fraction between them.
    struct Share {
        int from = -1, to = -1;
        T fraction = 0;
    };
    std::vector<Share> share(target.size());
    for (std::size_t m = 0; m < target.size(); ++m) {
        if (partner_t[m] >= 0 || up_t[m] < 0) continue;
        std::size_t best_depth = std::numeric_limits<std::size_t>::max();
        int best = -1;
        for (std::size_t k = m + 1; k < target.size(); ++k) {
            if (partner_t[k] < 0) continue;
            // k below m, with no mapped joint between.
            int p = target.parent(k);
            bool below = false;
            while (p >= 0) {
                if (std::size_t(p) == m) {
                    below = true;
                    break;
                }
                if (partner_t[std::size_t(p)] >= 0) break;
                p = target.parent(std::size_t(p));
            }
            if (below && target.depth(k) < best_depth) best_depth = target.depth(k), best = int(k);
        }
        if (best < 0) continue;
        const T da = T(target.depth(m) - target.depth(std::size_t(up_t[m])));
        const T db = T(best_depth - target.depth(m));
        share[m] = {up_t[m], best, da / (da + db)};
    }

    // The frames.
    BakedClip<T>& b = out.frames;
    b.frame_time = frames.frame_time;
    b.end_time = frames.end_time;
    b.frames = frames.frames;
    b.joints = target.size();
    b.rotations.resize(b.frames * b.joints);
    b.translations.resize(b.frames * b.joints);
    const Quat<T> Ai = conjugate(A);
    std::vector<Quat<T>> E(target.size()), W(target.size());
    std::vector<Vec3<T>> source_hips(b.frames);
    for (std::size_t f = 0; f < b.frames; ++f) {
        const std::vector<Transform<T>> wf = model_of(source, frame_pose(frames, f, source.size()));
        source_hips[f] = wf[hips_s].translation;
        for (const auto& [j, k] : report.map.pairs)
            E[k] = normalize(A * wf[j].rotation * conjugate(ws[j].rotation) * Ai * Q[k]);
        for (std::size_t k = 0; k < target.size(); ++k) {
            const int p = target.parent(k);
            const Quat<T> wp = p < 0 ? Quat<T>::identity() : W[std::size_t(p)];
            if (partner_t[k] < 0) {
                if (share[k].from >= 0) {
                    E[k] = slerp(E[std::size_t(share[k].from)], E[std::size_t(share[k].to)], share[k].fraction);
                    W[k] = normalize(E[k] * wt[k].rotation);
                } else {
                    W[k] = normalize(wp * target_rest.rotations[k]);
                }
            } else {
                W[k] = normalize(E[k] * wt[k].rotation);
            }
            b.rotation(f, k) = normalize(conjugate(wp) * W[k]);
            b.translation(f, k) = target_rest.translations[k];
        }
        // The hips' path, scaled, turned and put on the target's ground; the root carries it.
        const Vec3<T> wanted = scale * (rotate(A, source_hips[f]) - gs * ft.up) + gt * ft.up;
        Pose<T> pose = frame_pose(b, f, target.size());
        const Vec3<T> now = model_of(target, pose)[hips_t].translation;
        for (std::size_t k = 0; k < target.size(); ++k)
            if (target.parent(k) < 0) b.translation(f, k) = b.translation(f, k) + (wanted - now);
    }

    // Foot contacts, found on the source and held on the target.
    if (options.feet && b.frames > 2)
        hold_contacts(source, frames, target, sr, tr, fs.up, ft.up, hs, options.contacts, out);
    return out;
}

#define ORIENT_RETARGET(T)                                                                               \
    template JointMap auto_map(const Skeleton<T>&, const Skeleton<T>&);                                  \
    template Result<JointMap> read_joint_map(std::string_view, const Skeleton<T>&, const Skeleton<T>&);  \
    template Result<Retargeted<T>> retarget(const Skeleton<T>&, const BakedClip<T>&, const Skeleton<T>&, \
                                            const RetargetOptions<T>&);
ORIENT_RETARGET(float)
ORIENT_RETARGET(double)
#undef ORIENT_RETARGET

}  // namespace orient::anim
