// Finite rotation groups and reduction by symmetry (groups.hpp).
#include <orient/groups.hpp>

#include "numeric.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

namespace orient {
namespace {

// Components (x, y, z) rolled so that what is built about x lies about `axis`.
template <class C>
Quat<C> about(C w, C x, C y, C z, Axis axis) {
    switch (axis) {
        case Axis::x: return Quat<C>::from_xyzw(x, y, z, w);
        case Axis::y: return Quat<C>::from_xyzw(z, x, y, w);
        case Axis::z: break;
    }
    return Quat<C>::from_xyzw(y, z, x, w);
}

template <class C>
void add(std::vector<Quat<C>>& g, Quat<C> q) {
    g.push_back(canonical(normalize(q)));
}

// The tetrahedral group: identity, half turns about the axes, thirds of turns about the
// diagonals (±½, ±½, ±½, ½).
template <class C>
void tetrahedral(std::vector<Quat<C>>& g) {
    add(g, Quat<C>::identity());
    for (int k = 0; k < 3; ++k) add(g, Quat<C>::from_xyzw(C(k == 0), C(k == 1), C(k == 2), C(0)));
    for (int s = 0; s < 8; ++s)
        add(g,
            Quat<C>::from_xyzw(s & 1 ? C(-0.5) : C(0.5), s & 2 ? C(-0.5) : C(0.5), s & 4 ? C(-0.5) : C(0.5), C(0.5)));
}

}  // namespace

template <std::floating_point T>
Result<std::vector<Quat<T>>> rotation_group(std::string_view name, Axis axis) {
    using C = detail::Compute<T>;
    const auto bad = [&](const std::string& why) {
        return Error{ErrorCode::invalid_argument, "rotation group '" + std::string(name) + "': " + why, 0, 0};
    };
    std::vector<Quat<C>> g;
    if (name == "T") {
        tetrahedral(g);
    } else if (name == "O") {
        tetrahedral(g);
        const C s = std::numbers::sqrt2_v<C> / 2;
        for (int k = 0; k < 3; ++k)  // quarter turns about the axes
            for (C sign : {C(1), C(-1)})
                add(g, Quat<C>::from_xyzw(k == 0 ? sign * s : 0, k == 1 ? sign * s : 0, k == 2 ? sign * s : 0, s));
        for (int k = 0; k < 3; ++k)  // half turns about the face diagonals
            for (C sign : {C(1), C(-1)}) {
                C v[3] = {0, 0, 0};
                v[k] = s, v[(k + 1) % 3] = sign * s;
                add(g, Quat<C>::from_xyzw(v[0], v[1], v[2], C(0)));
            }
    } else if (name == "I") {
        // The tetrahedral group, and the 48 rotations ½(±φ, ±1, ±1/φ, 0) over the odd
        // permutations of (w, x, y, z) (icosians, up to sign; the even permutations give the
        // group of the mirror-image icosahedron, with vertices at (0, ±φ, ±1) and its cycles).
        tetrahedral(g);
        const C phi = std::numbers::phi_v<C>;
        const C base[4] = {phi / 2, C(0.5), 1 / (2 * phi), C(0)};
        static constexpr int even[12][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2},
                                            {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 1, 3, 0},
                                            {2, 3, 0, 1}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 2, 1, 0}};
        for (const auto& p : even)
            for (int s = 0; s < 8; ++s) {
                C v[4];  // (w, x, y, z): v[p[i]] = ±base[i]
                for (int i = 0; i < 4; ++i) v[p[i < 2 ? 1 - i : i]] = (i < 3 && (s >> i & 1)) ? -base[i] : base[i];
                const Quat<C> q = Quat<C>::from_xyzw(v[1], v[2], v[3], v[0]);
                // ±q are one rotation: keep the half of the sign patterns with w > 0, or w = 0
                // and the first non-zero positive.
                if (q.w < 0 || (q.w == 0 && canonical(q) != q)) continue;
                add(g, q);
            }
    } else if (!name.empty() && (name[0] == 'C' || name[0] == 'D')) {
        int n = 0;
        const auto digits = name.substr(1);
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
        if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size())
            return bad("must be one of 'I', 'O', 'T', 'Dn', 'Cn'");
        if (n < 1) return bad("the group order must be positive");
        for (int k = 0; k < n; ++k) {  // turns by 2πk/n about the axis
            const C h = std::numbers::pi_v<C> * C(k) / C(n);
            add(g, about(std::cos(h), std::sin(h), C(0), C(0), axis));
        }
        if (name[0] == 'D')
            for (int k = 0; k < n; ++k) {  // half turns about perpendicular axes at πk/n
                const C h = std::numbers::pi_v<C> * C(k) / C(n);
                add(g, about(C(0), C(0), std::cos(h), std::sin(h), axis));
            }
    } else {
        return bad("must be one of 'I', 'O', 'T', 'Dn', 'Cn'");
    }
    std::vector<Quat<T>> out;
    out.reserve(g.size());
    for (const auto& q : g) out.push_back(Quat<T>::from_xyzw(T(q.x), T(q.y), T(q.z), T(q.w)));
    return out;
}

template <std::floating_point T>
Reduction<T> reduce(const Quat<T>& p, std::span<const Quat<T>> left, std::span<const Quat<T>> right) noexcept {
    using C = detail::Compute<T>;
    const auto conv = [](const Quat<T>& q) { return Quat<C>::from_xyzw(C(q.x), C(q.y), C(q.z), C(q.w)); };
    const Quat<C> pc = conv(p);
    const std::size_t nl = left.empty() ? 1 : left.size(), nr = right.empty() ? 1 : right.size();
    Reduction<T> best{p, 0, 0};
    C best_w = -1;
    Quat<C> best_q = pc;
    for (std::size_t i = 0; i < nl; ++i) {
        const Quat<C> lp = left.empty() ? pc : conv(left[i]) * pc;
        for (std::size_t j = 0; j < nr; ++j) {
            const Quat<C> r = right.empty() ? Quat<C>::identity() : conv(right[j]);
            // |w| of lp · r: the cosine of half the angle, largest for the smallest rotation.
            const C w = std::abs(lp.w * r.w - lp.x * r.x - lp.y * r.y - lp.z * r.z);
            if (w > best_w) best_w = w, best.left = i, best.right = j, best_q = right.empty() ? lp : lp * r;
        }
    }
    best.rotation = Quat<T>::from_xyzw(T(best_q.x), T(best_q.y), T(best_q.z), T(best_q.w));
    return best;
}

#define ORIENT_INST(T)                                                               \
    template Result<std::vector<Quat<T>>> rotation_group<T>(std::string_view, Axis); \
    template Reduction<T> reduce(const Quat<T>&, std::span<const Quat<T>>, std::span<const Quat<T>>) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
