// Skeleton validation, rest poses and forward kinematics.
#include <orient/anim/skeleton.hpp>
#include <orient/rotation_matrix.hpp>

#include "../numeric.hpp"

#include <algorithm>
#include <cmath>

namespace orient::anim {

namespace {
Error joint_error(std::size_t i, const std::string& name, const std::string& what) {
    std::string m = "joint " + std::to_string(i);
    if (!name.empty()) m.append(" '").append(name).append("'");
    m.append(": ").append(what);
    return Error{ErrorCode::invalid_argument, m, 0, 0};
}
}  // namespace

template <std::floating_point T>
Result<Skeleton<T>> Skeleton<T>::create(std::span<const RawJoint<T>> joints) {
    const std::size_t n = joints.size();
    Skeleton s;
    for (std::size_t i = 0; i < n; ++i) {
        const RawJoint<T>& j = joints[i];
        if (j.name.empty()) return joint_error(i, j.name, "the name is empty");
        const int p = j.parent;
        if (p < -1 || p >= static_cast<int>(n))
            return joint_error(
                i, j.name,
                "parent index " + std::to_string(p) + " is not a joint (there are " + std::to_string(n) + ")");
        if (p >= static_cast<int>(i)) {
            // Either a cycle or merely out of order: follow the chain to tell which.
            std::size_t k = i, steps = 0;
            while (joints[k].parent >= 0 && steps <= n) k = static_cast<std::size_t>(joints[k].parent), ++steps;
            if (steps > n) return joint_error(i, j.name, "its parents form a cycle");
            return joint_error(
                i, j.name, "its parent (joint " + std::to_string(p) + ") comes after it; list parents before children");
        }
        const Vec3<T>& o = j.offset;
        if (!std::isfinite(o.x + o.y + o.z)) return joint_error(i, j.name, "the offset is not finite");
        const Vec3<T>& sc = j.rest_scale;
        if (!std::isfinite(sc.x + sc.y + sc.z)) return joint_error(i, j.name, "the rest scale is not finite");
        const auto r = try_normalize(j.rest_rotation);
        if (!r) return joint_error(i, j.name, "the rest rotation is zero or not finite");
        s.names_.push_back(j.name);
        s.parents_.push_back(p);
        s.rest_.push_back({*r, o, sc});
    }
    s.by_name_.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.by_name_[i] = i;
    std::sort(s.by_name_.begin(), s.by_name_.end(),
              [&](std::size_t a, std::size_t b) { return s.names_[a] < s.names_[b]; });
    for (std::size_t k = 1; k < n; ++k)
        if (s.names_[s.by_name_[k]] == s.names_[s.by_name_[k - 1]]) {
            const std::size_t i = std::max(s.by_name_[k], s.by_name_[k - 1]);
            return joint_error(
                i, s.names_[i],
                "the name is already used by joint " + std::to_string(std::min(s.by_name_[k], s.by_name_[k - 1])));
        }
    return s;
}

template <std::floating_point T>
std::optional<std::size_t> Skeleton<T>::find(std::string_view name) const {
    const auto it = std::lower_bound(by_name_.begin(), by_name_.end(), name, [&](std::size_t j, std::string_view v) {
        return std::string_view(names_[j]) < v;
    });
    if (it == by_name_.end() || std::string_view(names_[*it]) != name) return std::nullopt;
    return *it;
}

template <std::floating_point T>
std::size_t Skeleton<T>::depth(std::size_t joint) const noexcept {
    std::size_t d = 0;
    for (int p = parents_[joint]; p >= 0; p = parents_[static_cast<std::size_t>(p)]) ++d;
    return d;
}

template <std::floating_point T>
Pose<T> Pose<T>::rest(const Skeleton<T>& skeleton, std::size_t scalar_count) {
    Pose p;
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        p.rotations.push_back(skeleton.rest(j).rotation);
        p.translations.push_back(skeleton.rest(j).translation);
        p.scales.push_back(skeleton.rest(j).scale);
    }
    p.scalars.assign(scalar_count, T(0));
    return p;
}

template <std::floating_point T>
void local_to_model(const Skeleton<T>& skeleton, const Pose<T>& pose, std::span<Transform<T>> out) noexcept {
    const std::span<const int> parents = skeleton.parents();
    // The previous joint's model transform stays in registers: in a chain (the parent is the
    // joint just before) it is read from there, not from the store just made, which the
    // processor cannot forward to loads that straddle its pieces.
    Transform<T> previous;
    for (std::size_t j = 0; j < parents.size(); ++j) {
        const Transform<T> local{pose.rotations[j], pose.translations[j], pose.scales[j]};
        const int p = parents[j];
        if (p < 0)
            previous = local;
        else if (std::size_t(p) + 1 == j)
            previous = compose(previous, local);
        else
            previous = compose(out[static_cast<std::size_t>(p)], local);
        out[j] = previous;
    }
}

template <std::floating_point T>
void local_to_model(const Skeleton<T>& skeleton, const Pose<T>& pose, std::span<Affine<T>> out) noexcept {
    const std::span<const int> parents = skeleton.parents();
    for (std::size_t j = 0; j < parents.size(); ++j) {
        Affine<T> local{to_matrix(pose.rotations[j]), pose.translations[j]};
        const Vec3<T>& sc = pose.scales[j];
        for (int r = 0; r < 3; ++r) local.linear(r, 0) *= sc.x, local.linear(r, 1) *= sc.y, local.linear(r, 2) *= sc.z;
        out[j] = parents[j] < 0 ? local : compose(out[static_cast<std::size_t>(parents[j])], local);
    }
}

#define ORIENT_ANIM_SKELETON(T)                                                                         \
    template class Skeleton<T>;                                                                         \
    template struct Pose<T>;                                                                            \
    template void local_to_model(const Skeleton<T>&, const Pose<T>&, std::span<Transform<T>>) noexcept; \
    template void local_to_model(const Skeleton<T>&, const Pose<T>&, std::span<Affine<T>>) noexcept;
ORIENT_ANIM_SKELETON(float)
ORIENT_ANIM_SKELETON(double)
#undef ORIENT_ANIM_SKELETON

namespace {
std::string_view without_namespace(std::string_view s) {
    const std::size_t k = s.find_last_of(":|");
    return k == std::string_view::npos ? s : s.substr(k + 1);
}
char lower(char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; }
bool same_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (lower(a[i]) != lower(b[i])) return false;
    return true;
}
// Levenshtein distance, ignoring case (two rows of the dynamic programme).
std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            row[j] = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1)});
        std::swap(prev, row);
    }
    return prev[b.size()];
}
}  // namespace

std::vector<std::string> similar_names(std::span<const std::string> names, std::string_view name, std::size_t count) {
    // Rank 0: the same name without namespaces or case; then 1 + the edit distance.
    std::vector<std::pair<std::size_t, std::size_t>> ranked;  // (rank, index)
    const std::string_view bare = without_namespace(name);
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string_view n = names[i];
        if (n == name) continue;
        if (same_ignoring_case(without_namespace(n), bare) || same_ignoring_case(n, name)) {
            ranked.emplace_back(0, i);
            continue;
        }
        const std::size_t limit = std::max<std::size_t>(2, std::max(n.size(), name.size()) / 3);
        // Long names cannot be near: skip the quadratic work when the lengths alone say so.
        const std::size_t gap = n.size() > name.size() ? n.size() - name.size() : name.size() - n.size();
        if (gap > limit) continue;
        const std::size_t d = edit_distance(n, name);
        if (d <= limit) ranked.emplace_back(1 + d, i);
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> out;
    for (std::size_t k = 0; k < ranked.size() && k < count; ++k) out.push_back(names[ranked[k].second]);
    return out;
}

}  // namespace orient::anim
