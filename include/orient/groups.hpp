#pragma once
/// \file groups.hpp
/// The finite groups of rotations — cyclic, dihedral, and those of the Platonic solids — and
/// the reduction of rotations by symmetry (the smallest rotation equivalent to a given one
/// under left and right symmetries), as crystallography and symmetric-object tracking need.

#include <orient/euler.hpp>
#include <orient/quat.hpp>
#include <orient/result.hpp>

#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace orient {

/// The rotations of group `name`: "I" (icosahedral, 60 rotations: those of an icosahedron with
/// vertices at the cyclic permutations of (0, ±1, ±φ)), "O" (octahedral, 24: those of the cube
/// with faces on the axes), "T" (tetrahedral, 12: those of the tetrahedron (1, 1, 1), (1, −1,
/// −1), …), "Cn" (cyclic, n turns by 2πk/n about `axis`) or "Dn" (dihedral, 2n: Cn and n half
/// turns about axes perpendicular to `axis` at angles πk/n from the next axis in x → y → z
/// order). One quaternion per rotation (w ≥ 0), the identity first. Errors name the problem: an
/// unknown name, n < 1 or not a number.
template <std::floating_point T>
[[nodiscard]] Result<std::vector<Quat<T>>> rotation_group(std::string_view name, Axis axis = Axis::z);

/// The reduction of rotation p by symmetries: `l p r` of smallest angle over l in `left` and
/// r in `right` (either empty means the identity alone), and which l and r give it (the first
/// in l-major order among equals).
template <std::floating_point T>
struct Reduction {
    /// The reduced rotation.
    Quat<T> rotation;
    std::size_t left = 0;  ///< the index of the group element used on the left
    std::size_t right = 0;  ///< and on the right
};

/// \overload
template <std::floating_point T>
[[nodiscard]] Reduction<T> reduce(const Quat<T>& p, std::span<const Quat<T>> left,
                                  std::span<const Quat<T>> right) noexcept;

}  // namespace orient
