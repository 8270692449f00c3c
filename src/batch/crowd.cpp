// Crowd playback (orient/batch/crowd.hpp): the clip's frame layout, the pose storage, and the
// worker threads that take a share of the blocks. The arithmetic is in crowd_kernels.cpp.
#include <orient/batch/crowd.hpp>

#include "batch/crowd_job.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>

namespace orient::anim {

using detail::crowd_index;
using detail::kCrowdBlock;
using detail::kCrowdComponents;

Result<CrowdClip> CrowdClip::create(const Skeleton<float>& skeleton, const Clip<float>& clip, double fps) {
    if (clip.joint_count() != skeleton.size())
        return Error{ErrorCode::invalid_argument,
                     "crowd clip: the clip has " + std::to_string(clip.joint_count()) + " joints, the skeleton " +
                         std::to_string(skeleton.size()),
                     0, 0};
    BakeOptions bo;
    bo.frame_time = 1 / fps;
    auto baked = bake(clip, bo);
    if (!baked) return Error{ErrorCode::invalid_argument, "crowd clip: " + baked.error().message, 0, 0};
    // Crowd playback has no scale: a clip whose scale moves off 1 would play wrong.
    for (std::size_t f = 0; f < baked->frames && !baked->scales.empty(); ++f)
        for (std::size_t j = 0; j < skeleton.size(); ++j) {
            const Vec3<float> s = baked->scale(f, j);
            if (std::fabs(s.x - 1) > 1e-6f || std::fabs(s.y - 1) > 1e-6f || std::fabs(s.z - 1) > 1e-6f)
                return Error{ErrorCode::invalid_argument,
                             "crowd clip: joint '" + skeleton.name(j) + "' is scaled (" + std::to_string(s.x) + " " +
                                 std::to_string(s.y) + " " + std::to_string(s.z) + " at frame " + std::to_string(f) +
                                 "), and crowd playback has no scale: use ClipSampler and local_to_model",
                             0, 0};
        }
    CrowdClip c;
    c.joints_ = skeleton.size();
    c.frames_ = baked->frames;
    c.fps_ = float(fps);
    c.keys_.assign(c.joints_ * kCrowdComponents * c.frames_, 0.0f);
    for (std::size_t f = 0; f < c.frames_; ++f)
        for (std::size_t j = 0; j < c.joints_; ++j) {
            const Quat<float>& q = baked->rotation(f, j);
            const Vec3<float>& t = baked->translation(f, j);
            const float v[7] = {q.x, q.y, q.z, q.w, t.x, t.y, t.z};
            for (unsigned k = 0; k < kCrowdComponents; ++k) c.keys_[(j * kCrowdComponents + k) * c.frames_ + f] = v[k];
        }
    return c;
}

// Workers wait for a new generation number, run their share of the posted job, and count down.
struct Crowd::Pool {
    std::vector<std::thread> workers;
    std::atomic<std::uint64_t> generation{0};
    std::atomic<unsigned> pending{0};
    std::atomic<bool> stop{false};
    detail::CrowdJob job;
    unsigned parts = 1;

    // Waking a sleeping thread costs tens of microseconds here, as much as a whole update of
    // a thousand characters; so both sides spin for a while before they sleep.
    template <class Atomic, class Value>
    static void await_change(const Atomic& a, Value old) {
        for (int i = 0; i < kSpins; ++i) {
            if (a.load(std::memory_order_acquire) != old) return;
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        }
        a.wait(old, std::memory_order_acquire);
    }
    static constexpr int kSpins = 1 << 16;

    void work(unsigned index) {
        std::uint64_t seen = 0;
        for (;;) {
            await_change(generation, seen);
            seen = generation.load(std::memory_order_acquire);
            if (stop.load(std::memory_order_acquire)) return;
            const auto [begin, end] = share(index);
            detail::crowd_run(job, begin, end);
            if (pending.fetch_sub(1, std::memory_order_acq_rel) == 1) pending.notify_one();
        }
    }
    [[nodiscard]] std::pair<std::size_t, std::size_t> share(unsigned index) const {
        return {job.blocks * index / parts, job.blocks * (index + 1) / parts};
    }
};

Crowd::Crowd(const Skeleton<float>& skeleton, std::size_t characters, unsigned threads)
    : parents_(skeleton.parents().begin(), skeleton.parents().end()),
      characters_(characters),
      blocks_((characters + kCrowdBlock - 1) / kCrowdBlock) {
    const std::size_t pose_floats = blocks_ * parents_.size() * kCrowdComponents * kCrowdBlock;
    storage_.assign(2 * pose_floats + 16, 0.0f);
    const auto misalign = reinterpret_cast<std::uintptr_t>(storage_.data()) % 64 / sizeof(float);
    local_ = storage_.data() + (16 - misalign) % 16;
    model_ = local_ + pose_floats;
    // Rest pose everywhere, local and model.
    std::vector<Transform<float>> rest_model(parents_.size());
    for (std::size_t j = 0; j < parents_.size(); ++j) {
        const int p = parents_[j];
        rest_model[j] = p < 0 ? skeleton.rest(j) : compose(rest_model[std::size_t(p)], skeleton.rest(j));
    }
    for (std::size_t b = 0; b < blocks_; ++b)
        for (std::size_t j = 0; j < parents_.size(); ++j) {
            const Transform<float>& r = skeleton.rest(j);
            const Transform<float>& m = rest_model[j];
            const float lv[7] = {r.rotation.x,    r.rotation.y,    r.rotation.z,   r.rotation.w,
                                 r.translation.x, r.translation.y, r.translation.z};
            const float mv[7] = {m.rotation.x,    m.rotation.y,    m.rotation.z,   m.rotation.w,
                                 m.translation.x, m.translation.y, m.translation.z};
            for (unsigned k = 0; k < kCrowdComponents; ++k)
                for (std::size_t l = 0; l < kCrowdBlock; ++l) {
                    local_[crowd_index(parents_.size(), b, j, k) + l] = lv[k];
                    model_[crowd_index(parents_.size(), b, j, k) + l] = mv[k];
                }
        }
    padded_times_.assign(kCrowdBlock, 0.0f);
    if (threads > 1 && blocks_ > 1) {
        pool_ = std::make_unique<Pool>();
        pool_->parts = threads;
        for (unsigned i = 1; i < threads; ++i) pool_->workers.emplace_back([this, i] { pool_->work(i); });
    }
}

Crowd::~Crowd() {
    if (!pool_) return;
    pool_->stop.store(true, std::memory_order_release);
    pool_->generation.fetch_add(1, std::memory_order_acq_rel);
    pool_->generation.notify_all();
    for (auto& w : pool_->workers) w.join();
}

void Crowd::run(int mode, const CrowdClip* clip, std::span<const float> times) noexcept {
    detail::CrowdJob job;
    job.mode = mode;
    job.parents = parents_.data();
    job.joints = parents_.size();
    job.blocks = blocks_;
    job.local = local_;
    job.model = model_;
    if (clip) {
        ORIENT_ASSERT(clip->joints() == parents_.size(), "crowd: the clip is for another skeleton");
        ORIENT_ASSERT(times.size() >= characters_, "crowd: one time per character");
        job.keys = clip->data();
        job.frames = clip->frames();
        job.fps = clip->fps();
        job.times = times.data();
        if (characters_ % kCrowdBlock != 0 && blocks_ > 0) {
            const std::size_t first = (blocks_ - 1) * kCrowdBlock;
            for (std::size_t l = 0; l < kCrowdBlock; ++l)
                padded_times_[l] = first + l < characters_ ? times[first + l] : 0.0f;
            job.last_times = padded_times_.data();
        }
    }
    if (!pool_) return detail::crowd_run(job, 0, blocks_);
    pool_->job = job;
    const unsigned workers = static_cast<unsigned>(pool_->workers.size());
    pool_->pending.store(workers, std::memory_order_release);
    pool_->generation.fetch_add(1, std::memory_order_acq_rel);
    pool_->generation.notify_all();
    const auto [begin, end] = pool_->share(0);
    detail::crowd_run(job, begin, end);
    for (unsigned left = pool_->pending.load(std::memory_order_acquire); left != 0;
         left = pool_->pending.load(std::memory_order_acquire))
        Pool::await_change(pool_->pending, left);
}

void Crowd::update(const CrowdClip& clip, std::span<const float> times) noexcept {
    run(detail::kSample | detail::kLocalToModel, &clip, times);
}
void Crowd::sample(const CrowdClip& clip, std::span<const float> times) noexcept { run(detail::kSample, &clip, times); }
void Crowd::local_to_model() noexcept { run(detail::kLocalToModel, nullptr, {}); }

Transform<float> Crowd::read(const float* base, std::size_t character, std::size_t joint) const noexcept {
    const std::size_t b = character / kCrowdBlock, l = character % kCrowdBlock;
    float v[7];
    for (unsigned k = 0; k < kCrowdComponents; ++k) v[k] = base[crowd_index(parents_.size(), b, joint, k) + l];
    return {Quat<float>::from_xyzw(v[0], v[1], v[2], v[3]), {v[4], v[5], v[6]}};
}
Transform<float> Crowd::local(std::size_t character, std::size_t joint) const noexcept {
    return read(local_, character, joint);
}
Transform<float> Crowd::model(std::size_t character, std::size_t joint) const noexcept {
    return read(model_, character, joint);
}

}  // namespace orient::anim
