// The crowd kernel, compiled once per SIMD target (Highway foreach_target) and dispatched at
// run time: for each block of 16 characters, the frame pair and blend weight of every lane
// from its time, then per joint (parents first) the sampled local transform — two gathers
// per component, nlerp for the rotation, lerp for the translation — and the model transform
// from the parent's: q = q_parent q_local, t = t_parent + q_parent t_local q_parent*.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "batch/crowd_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "batch/crowd_job.hpp"

#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace orient::anim::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void CrowdRun(const detail::CrowdJob& job, std::size_t block_begin, std::size_t block_end) {
    using detail::crowd_index;
    const hn::ScalableTag<float> d;
    const hn::RebindToSigned<decltype(d)> di;
    using VF = hn::Vec<decltype(d)>;
    const std::size_t N = hn::Lanes(d);
    const bool sample = (job.mode & detail::kSample) != 0, to_model = (job.mode & detail::kLocalToModel) != 0;
    const auto one = hn::Set(d, 1.0f), zero = hn::Zero(d);
    const auto last_frame = hn::Set(d, float(job.frames - 1));
    const auto last_start = hn::Set(d, float(job.frames >= 2 ? job.frames - 2 : 0));
    const auto next = hn::Set(di, job.frames >= 2 ? 1 : 0);
    const std::size_t J = job.joints;

    for (std::size_t b = block_begin; b < block_end; ++b) {
        const float* times = (b + 1 == job.blocks && job.last_times) ? job.last_times : job.times + b * detail::kCrowdBlock;
        for (std::size_t s = 0; s < detail::kCrowdBlock; s += N) {
            hn::Vec<decltype(di)> i0, i1;
            VF alpha = zero;
            if (sample) {
                const auto u = hn::Min(hn::Max(hn::Mul(hn::LoadU(d, times + s), hn::Set(d, job.fps)), zero), last_frame);
                const auto f = hn::Min(hn::Floor(u), last_start);
                alpha = hn::Min(hn::Sub(u, f), one);
                i0 = hn::ConvertTo(di, f);
                i1 = hn::Add(i0, next);
            }
            for (std::size_t j = 0; j < J; ++j) {
                float* local = job.local + crowd_index(J, b, j, 0) + s;
                VF c[7];
                if (sample) {
                    const float* key = job.keys + j * detail::kCrowdComponents * job.frames;
                    VF a[7], e[7];
                    for (unsigned k = 0; k < 7; ++k) {
                        a[k] = hn::GatherIndex(d, key + k * job.frames, i0);
                        e[k] = hn::GatherIndex(d, key + k * job.frames, i1);
                    }
                    // nlerp, b into a's hemisphere, then the translations' lerp.
                    const auto dot = hn::MulAdd(a[3], e[3], hn::MulAdd(a[2], e[2], hn::MulAdd(a[1], e[1], hn::Mul(a[0], e[0]))));
                    const auto w1 = hn::Sub(one, alpha);
                    const auto w2 = hn::IfThenElse(hn::Lt(dot, zero), hn::Neg(alpha), alpha);
                    for (unsigned k = 0; k < 4; ++k) c[k] = hn::MulAdd(w2, e[k], hn::Mul(w1, a[k]));
                    const auto inv = hn::Div(one, hn::Sqrt(hn::MulAdd(c[3], c[3], hn::MulAdd(c[2], c[2], hn::MulAdd(c[1], c[1], hn::Mul(c[0], c[0]))))));
                    for (unsigned k = 0; k < 4; ++k) c[k] = hn::Mul(c[k], inv);
                    for (unsigned k = 4; k < 7; ++k) c[k] = hn::MulAdd(alpha, hn::Sub(e[k], a[k]), a[k]);
                    for (unsigned k = 0; k < 7; ++k) hn::Store(c[k], d, local + k * detail::kCrowdBlock);
                } else {
                    for (unsigned k = 0; k < 7; ++k) c[k] = hn::Load(d, local + k * detail::kCrowdBlock);
                }
                if (!to_model) continue;
                float* model = job.model + crowd_index(J, b, j, 0) + s;
                const int p = job.parents[j];
                if (p < 0) {
                    for (unsigned k = 0; k < 7; ++k) hn::Store(c[k], d, model + k * detail::kCrowdBlock);
                    continue;
                }
                const float* pm = job.model + crowd_index(J, b, std::size_t(p), 0) + s;
                VF m[7];
                for (unsigned k = 0; k < 7; ++k) m[k] = hn::Load(d, pm + k * detail::kCrowdBlock);
                const auto x1 = m[0], y1 = m[1], z1 = m[2], w1 = m[3], x2 = c[0], y2 = c[1], z2 = c[2], w2 = c[3];
                VF r[7];
                r[3] = hn::NegMulAdd(z1, z2, hn::NegMulAdd(y1, y2, hn::NegMulAdd(x1, x2, hn::Mul(w1, w2))));
                r[0] = hn::NegMulAdd(z1, y2, hn::MulAdd(y1, z2, hn::MulAdd(x1, w2, hn::Mul(w1, x2))));
                r[1] = hn::MulAdd(z1, x2, hn::MulAdd(y1, w2, hn::NegMulAdd(x1, z2, hn::Mul(w1, y2))));
                r[2] = hn::MulAdd(z1, w2, hn::NegMulAdd(y1, x2, hn::MulAdd(x1, y2, hn::Mul(w1, z2))));
                // t = 2 u × v; v' = v + w t + u × t, for the parent's rotation (u, w) and v = t_local.
                const auto two = hn::Set(d, 2.0f);
                const auto vx = c[4], vy = c[5], vz = c[6];
                const auto tx = hn::Mul(two, hn::MulSub(y1, vz, hn::Mul(z1, vy)));
                const auto ty = hn::Mul(two, hn::MulSub(z1, vx, hn::Mul(x1, vz)));
                const auto tz = hn::Mul(two, hn::MulSub(x1, vy, hn::Mul(y1, vx)));
                r[4] = hn::Add(m[4], hn::Add(hn::MulAdd(w1, tx, vx), hn::MulSub(y1, tz, hn::Mul(z1, ty))));
                r[5] = hn::Add(m[5], hn::Add(hn::MulAdd(w1, ty, vy), hn::MulSub(z1, tx, hn::Mul(x1, tz))));
                r[6] = hn::Add(m[6], hn::Add(hn::MulAdd(w1, tz, vz), hn::MulSub(x1, ty, hn::Mul(y1, tx))));
                for (unsigned k = 0; k < 7; ++k) hn::Store(r[k], d, model + k * detail::kCrowdBlock);
            }
        }
    }
}

}  // namespace orient::anim::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace orient::anim::detail {
HWY_EXPORT(CrowdRun);
void crowd_run(const CrowdJob& job, std::size_t block_begin, std::size_t block_end) {
    HWY_DYNAMIC_DISPATCH(CrowdRun)(job, block_begin, block_end);
}
}  // namespace orient::anim::detail
#endif
