#pragma once
/// `contiguous_of<R, E>`: `R` holds its elements of type `E` (cv aside) one after the other, as
/// a `std::vector`, `std::array`, C array or `std::span` does: `std::data(r)` and `std::size(r)`.
/// For the overloads that take what the caller holds (`blend_poses`, `local_to_model`) without
/// <ranges>, which not every standard library orient builds with has complete.

#include <concepts>
#include <cstddef>
#include <iterator>
#include <type_traits>

namespace orient::detail {

template <class R, class E>
concept contiguous_of = requires(R& r) {
    { std::data(r) } -> std::convertible_to<E*>;
    { std::size(r) } -> std::convertible_to<std::size_t>;
} && std::same_as<std::remove_cvref_t<decltype(*std::data(std::declval<R&>()))>, std::remove_cv_t<E>>;

}  // namespace orient::detail
