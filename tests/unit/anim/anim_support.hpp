#pragma once
// What the animation tests share: typed suites over float and double, random skeletons and
// poses, and an allocation counter (operator new is replaced in allocations.cpp) to check
// that sampling and blending allocate nothing.
#include <orient/anim/blend.hpp>
#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/rotation_matrix.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "support/support.hpp"

namespace orient::test {
/// While set, every operator new adds one to `allocations`.
extern std::atomic<bool> counting;
extern std::atomic<long> allocations;
}  // namespace orient::test

using namespace orient;
using namespace orient::anim;
using orient::test::allocations;
using orient::test::counting;
using orient::test::eps;

template <class T>
class AnimTest : public ::testing::Test {};
using AnimTypes = ::testing::Types<float, double>;

namespace anim_test {
template <class T>
Skeleton<T> random_skeleton(test::Random& rng, std::size_t n) {
    std::vector<RawJoint<T>> raw;
    for (std::size_t i = 0; i < n; ++i) {
        const int parent = i == 0 ? -1 : int(rng.uniform(0, double(i) - 1e-9));
        std::string name = "j";  // appended, not "j" + …: GCC 12's -Wrestrict false positive
        name += std::to_string(i);
        raw.push_back({name, parent, Vec3<T>{T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1))},
                       rng.unit_quat<T>()});
    }
    return *Skeleton<T>::create(raw);
}
template <class T>
Pose<T> random_pose(test::Random& rng, const Skeleton<T>& s, std::size_t scalars = 0) {
    Pose<T> p = Pose<T>::rest(s, scalars);
    for (std::size_t j = 0; j < s.size(); ++j) {
        p.rotations[j] = rng.unit_quat<T>();
        p.translations[j] = Vec3<T>{T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1))};
    }
    for (auto& v : p.scalars) v = T(rng.uniform(-1, 1));
    return p;
}
}  // namespace anim_test
using anim_test::random_pose;
using anim_test::random_skeleton;
