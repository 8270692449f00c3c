// libFuzzer target for the BVH reader: any bytes must give a result or an error with a
// position, never a crash, hang or sanitizer report; what reads must write and read back to
// the same data, convert to a clip, and be analysed.
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/bvh_report.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto r = orient::io::read_bvh(text, "fuzz");
    if (!r) {
        if (r.error().line == 0 || r.error().column == 0 || r.error().message.empty()) __builtin_trap();
        return 0;
    }
    const orient::io::Bvh& b = r->bvh;
    const auto back = orient::io::read_bvh(orient::io::write_bvh(b), "rewritten");
    if (!back) __builtin_trap();
    const orient::io::Bvh& c = back->bvh;
    if (c.joints.size() != b.joints.size() || c.frames != b.frames || c.motion != b.motion ||
        c.frame_time != b.frame_time)
        __builtin_trap();
    for (std::size_t j = 0; j < b.joints.size(); ++j)
        if (c.joints[j].name != b.joints[j].name || c.joints[j].parent != b.joints[j].parent ||
            c.joints[j].channels != b.joints[j].channels || c.joints[j].end_sites != b.joints[j].end_sites)
            __builtin_trap();
    (void)orient::io::analyze(b);
    (void)orient::io::to_animation<double>(b);
    return 0;
}
