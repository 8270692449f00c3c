#pragma once
// One crowd step over a range of blocks, as crowd.cpp hands it to the per-target kernel in
// crowd_kernels.cpp. Layout of the poses: block, joint, component (7: rotation x y z w,
// translation x y z), then kBlock lanes (one per character of the block).
#include <cstddef>

namespace orient::anim::detail {

enum CrowdMode : int { kSample = 1, kLocalToModel = 2 };

struct CrowdJob {
    int mode = 0;
    const float* keys = nullptr;  // CrowdClip::data(): joint, component, frame
    std::size_t frames = 0;
    float fps = 1;
    const int* parents = nullptr;
    std::size_t joints = 0;
    const float* times = nullptr;  // one per character, the last block padded
    const float* last_times = nullptr;  // the last block's kBlock times, or null when it is full
    std::size_t blocks = 0;
    float* local = nullptr;
    float* model = nullptr;
};

constexpr std::size_t kCrowdBlock = 16;
constexpr std::size_t kCrowdComponents = 7;

inline std::size_t crowd_index(std::size_t joints, std::size_t block, std::size_t joint, unsigned k) {
    return ((block * joints + joint) * kCrowdComponents + k) * kCrowdBlock;
}

void crowd_run(const CrowdJob& job, std::size_t block_begin, std::size_t block_end);

}  // namespace orient::anim::detail
