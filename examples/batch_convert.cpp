// Many rotations at once: a million quaternions to Euler angles (yaw, pitch, roll) and back, by
// the SIMD kernels chosen at run time for this CPU, with gimbal lock flagged per rotation; the
// arrays are std::vectors of orient's types as they lie in memory.
#include <orient/batch.hpp>
#include <orient/random.hpp>

#include <cstdio>
#include <random>
#include <vector>

int main() {
    using namespace orient;
    const std::size_t n = 1'000'000;
    std::mt19937_64 gen(28);
    std::vector<Quat<float>> q(n), back(n);
    for (auto& x : q) x = random_rotation<float>(gen);
    q[7] = to_quat(EulerAngles<float>{{0.3f, 1.5707964f, 0.1f}, intrinsic::ZYX});  // one at the lock

    std::vector<Vec3<float>> ypr(n);
    std::vector<float> lock(n);
    batch::to_euler(q, intrinsic::ZYX, ypr, lock);
    batch::to_quat(ypr, intrinsic::ZYX, back);
    std::vector<float> error(n);
    batch::angular_distance(q, back, error);

    float worst = 0;
    std::size_t locked = 0;
    for (std::size_t i = 0; i < n; ++i) worst = std::fmax(worst, error[i]), locked += lock[i] != 0;
    std::printf("%zu rotations to yaw/pitch/roll and back: worst %.1e rad, %zu at gimbal lock\n", n, worst, locked);
    return worst < 1e-6f && locked >= 1 ? 0 : 1;
}
