#pragma once
/// \file glm.hpp
/// Conversions between orient's types and GLM's (0.9.9). Optional: include it only where
/// GLM is available; the rest of orient does not depend on GLM.
///
/// GLM's `quat(w, x, y, z)` constructor takes w first; its storage is x, y, z, w unless
/// `GLM_FORCE_QUAT_DATA_WXYZ` is defined. These functions go through the named members, so
/// they are right either way. `glm::mat3` is column-major (`m[column][row]`) and, like
/// orient, acts on column vectors: the rotation is the same, only the indexing differs.

#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace orient {

/// As GLM's quaternion (the same rotation; GLM's constructor takes w first).
template <std::floating_point T>
[[nodiscard]] glm::qua<T> to_glm(const Quat<T>& q) {
    return glm::qua<T>(q.w, q.x, q.y, q.z);
}
/// From GLM's quaternion.
template <std::floating_point T>
[[nodiscard]] Quat<T> from_glm(const glm::qua<T>& q) {
    return Quat<T>::from_wxyz(q.w, q.x, q.y, q.z);
}

/// \overload
template <std::floating_point T>
[[nodiscard]] glm::mat<3, 3, T> to_glm(const Mat3<T>& m) {
    glm::mat<3, 3, T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[j][i] = m(i, j);
    return r;
}
/// From GLM's column-major 3×3 matrix (the same matrix, row-major).
template <std::floating_point T>
[[nodiscard]] Mat3<T> from_glm(const glm::mat<3, 3, T>& m) {
    Mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m[j][i];
    return r;
}

/// As GLM's 3-vector.
template <std::floating_point T>
[[nodiscard]] glm::vec<3, T> to_glm(const Vec3<T>& v) {
    return glm::vec<3, T>(v.x, v.y, v.z);
}
/// From GLM's 3-vector.
template <std::floating_point T>
[[nodiscard]] Vec3<T> from_glm(const glm::vec<3, T>& v) {
    return {v.x, v.y, v.z};
}

}  // namespace orient
