#pragma once
// Validation shared by everything built from keys (curves, tracks): errors that name the key,
// strictly increasing finite times, and normalised keys aligned into one hemisphere.

#include <orient/quat.hpp>
#include <orient/result.hpp>

#include "numeric.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace orient::detail {

inline Error key_error(std::size_t i, const std::string& what, const char* noun = "key") {
    return Error{ErrorCode::invalid_argument, std::string(noun) + " " + std::to_string(i) + ": " + what, 0, 0};
}

/// The first time that is not finite or not after the one before, as an error naming its key.
template <std::floating_point T>
std::optional<Error> check_times(std::span<const T> times) {
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (!std::isfinite(times[i])) return key_error(i, "time is not finite");
        if (i > 0 && !(times[i] > times[i - 1]))
            return key_error(i,
                             "time " + shortest(double(times[i])) + " is not after key " + std::to_string(i - 1) +
                                 "'s " + shortest(double(times[i - 1])));
    }
    return std::nullopt;
}

/// `in` normalised into `out`, each flipped into the hemisphere of the one before, or an error
/// naming the first zero or non-finite one (`noun` says what they are called).
template <std::floating_point T>
std::optional<Error> aligned_keys(std::span<const Quat<T>> in, std::vector<Quat<T>>& out, const char* noun = "key") {
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        auto n = try_normalize(in[i]);
        if (!n) return key_error(i, "rotation is zero or not finite", noun);
        if (!out.empty() && dot(out.back(), *n) < T(0)) *n = -*n;
        out.push_back(*n);
    }
    return std::nullopt;
}

/// The first of aligned keys that turns by π (less 0.1 %) or more from the one before, as an
/// error naming it: whichever way such a step goes is as short as the other, so curves whose
/// construction needs the shorter way refuse it (squad's inner points are then antipodal, and
/// its inner slerp undefined; the C² spline's segment midpoint is undefined).
template <std::floating_point T>
std::optional<Error> check_below_half_turns(std::span<const Quat<T>> aligned) {
    using C = Compute<T>;
    for (std::size_t i = 0; i + 1 < aligned.size(); ++i) {
        const Quat<C> a = convert<C>(aligned[i]), b = convert<C>(aligned[i + 1]);
        // The step's rotation angle, 4 atan2(|a − b|, |a + b|) (twice the angle between the unit
        // quaternions), accurate near π.
        const C angle = C(4) * std::atan2(norm(a - b), norm(a + b));
        if (!(angle < std::numbers::pi_v<C> * C(0.999)))
            return key_error(i + 1, "turns by π or more from the previous key: the shorter way is undefined");
    }
    return std::nullopt;
}

/// At least 2 keys with as many times, strictly increasing, and the keys normalised and aligned
/// into `aligned`; or the error (`what` names the curve: "squad needs at least 2 keys").
template <std::floating_point T>
std::optional<Error> check_keyed(const char* what, std::span<const Quat<T>> keys, std::span<const T> times,
                                 std::vector<Quat<T>>& aligned) {
    if (keys.size() < 2)
        return Error{ErrorCode::invalid_argument,
                     std::string(what) + " needs at least 2 keys, got " + std::to_string(keys.size()), 0, 0};
    if (times.size() != keys.size())
        return Error{ErrorCode::invalid_argument,
                     std::to_string(keys.size()) + " keys but " + std::to_string(times.size()) + " times", 0, 0};
    if (auto e = check_times(times)) return e;
    return aligned_keys(keys, aligned);
}

}  // namespace orient::detail
