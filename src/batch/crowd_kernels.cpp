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
#include "batch/driver-inl.h"  // the quaternion arithmetic shared with the batch kernels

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
        const float* times =
            (b + 1 == job.blocks && job.last_times) ? job.last_times : job.times + b * detail::kCrowdBlock;
        for (std::size_t s = 0; s < detail::kCrowdBlock; s += N) {
            hn::Vec<decltype(di)> i0, i1;
            VF alpha = zero;
            if (sample) {
                const auto u =
                    hn::Min(hn::Max(hn::Mul(hn::LoadU(d, times + s), hn::Set(d, job.fps)), zero), last_frame);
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
                    const auto dot =
                        hn::MulAdd(a[3], e[3], hn::MulAdd(a[2], e[2], hn::MulAdd(a[1], e[1], hn::Mul(a[0], e[0]))));
                    const auto w1 = hn::Sub(one, alpha);
                    const auto w2 = hn::IfThenElse(hn::Lt(dot, zero), hn::Neg(alpha), alpha);
                    for (unsigned k = 0; k < 4; ++k) c[k] = hn::MulAdd(w2, e[k], hn::Mul(w1, a[k]));
                    const auto inv =
                        hn::Div(one,
                                hn::Sqrt(hn::MulAdd(
                                    c[3], c[3], hn::MulAdd(c[2], c[2], hn::MulAdd(c[1], c[1], hn::Mul(c[0], c[0]))))));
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
                namespace hb = orient::batch::HWY_NAMESPACE;
                VF r[7];
                const hb::Q<decltype(d)> q = hb::Mul<decltype(d)>({m[0], m[1], m[2], m[3]}, {c[0], c[1], c[2], c[3]});
                r[0] = q.x, r[1] = q.y, r[2] = q.z, r[3] = q.w;
                hb::RotateVector(d, m[0], m[1], m[2], m[3], c[4], c[5], c[6], r + 4);
                for (unsigned k = 4; k < 7; ++k) r[k] = hn::Add(m[k], r[k]);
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
