// io/bvh_report.hpp: per joint, how close the Euler channels come to gimbal lock and where they
// jump to another representation of nearby rotations.
#include <orient/io/bvh_report.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace orient;
using namespace orient::io;

namespace {

Bvh parse(const std::string& motion, std::size_t frames) {
    const std::string text =
        "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
        " JOINT b\n {\n  OFFSET 0 1 0\n  CHANNELS 2 Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n"
        "MOTION\nFrames: " +
        std::to_string(frames) + "\nFrame Time: 0.1\n" + motion;
    auto r = read_bvh(text);
    EXPECT_TRUE(r.ok()) << r.error().message;
    return r ? r->bvh : Bvh{};
}

}  // namespace

TEST(BvhReport, NearLockFramesAndJumps) {
    // a: ZXY, its middle (X) angle 0, 89.5, 90, 30 degrees; Z wraps from 170 to -170 at frame 4.
    const Bvh b = parse("170 0 0 0 0\n170 89.5 0 0 0\n170 90 0 0 0\n170 30 0 0 0\n-170 30 0 0 0\n", 5);
    const auto r = analyze(b, 1.0);
    ASSERT_EQ(r.size(), 2u);
    ASSERT_TRUE(r[0].order);
    EXPECT_EQ(to_string(*r[0].order), "ZXY");
    EXPECT_EQ(r[0].near_lock, (std::vector<std::size_t>{1, 2}));  // 89.5° and 90°
    EXPECT_NEAR(r[0].closest_to_lock_degrees, 0, 1e-9);
    EXPECT_EQ(r[0].discontinuities, (std::vector<std::size_t>{4}));  // the wrap
    // A tighter threshold counts only the frame at the lock.
    EXPECT_EQ(analyze(b, 0.25)[0].near_lock, (std::vector<std::size_t>{2}));
    // b has two rotation channels: no Euler order, nothing to report.
    EXPECT_FALSE(r[1].order);
    EXPECT_TRUE(r[1].near_lock.empty());
    EXPECT_TRUE(r[1].discontinuities.empty());
}

TEST(BvhReport, SmoothMotionHasNoJumpsAndNoFramesIsEmpty) {
    const Bvh b = parse("10 20 30 0 0\n11 21 31 0 0\n12 22 32 0 0\n", 3);
    const auto r = analyze(b);
    EXPECT_TRUE(r[0].discontinuities.empty());
    EXPECT_TRUE(r[0].near_lock.empty());
    EXPECT_NEAR(r[0].closest_to_lock_degrees, 90 - 22, 1e-9);
    const auto none = analyze(parse("", 0));
    EXPECT_TRUE(none[0].near_lock.empty());
    EXPECT_EQ(none[0].closest_to_lock_degrees, 180);  // nothing measured
}

// Jumps are events, whatever their kind; the frames the filter changes are counted apart. A
// wrap changes every frame after it (until undone), an alternate-solution stretch every frame
// of it, and each is counted as the jumps into and out of it — over generated stretches of
// every length and place, for both kinds.
TEST(BvhReport, JumpsAreEventsAndChangedFramesAreTheFiltersOwn) {
    const auto line = [](double z, double x, double y) {
        return std::to_string(z) + " " + std::to_string(x) + " " + std::to_string(y) + " 0 0\n";
    };
    for (std::size_t frames : {6u, 12u, 40u})
        for (std::size_t first = 1; first + 1 < frames; first += 3)
            for (std::size_t last = first; last + 1 < frames; last += 4) {
                // ZXY with a smooth motion; frames [first, last] written in the alternate solution
                // (z + 180, 180 − x, y + 180), which is the same rotation.
                std::string alt, wrap;
                for (std::size_t f = 0; f < frames; ++f) {
                    const double z = 10 + 2.0 * double(f), x = 20 + 1.5 * double(f), y = -30 + double(f);
                    const bool in = f >= first && f <= last;
                    alt += in ? line(z + 180, 180 - x, y + 180) : line(z, x, y);
                    // The same motion with z written 360° lower from `first` on (one wrap).
                    wrap += line(f >= first ? z - 360 : z, x, y);
                }
                const auto a = analyze(parse(alt, frames))[0];
                std::vector<std::size_t> stretch;
                for (std::size_t f = first; f <= last; ++f) stretch.push_back(f);
                EXPECT_EQ(a.filter_changes, stretch) << frames << " frames, alternate " << first << "–" << last;
                EXPECT_EQ(a.discontinuities, (std::vector<std::size_t>{first, last + 1}))
                    << frames << " frames, alternate " << first << "–" << last;
                const auto w = analyze(parse(wrap, frames))[0];
                std::vector<std::size_t> after;
                for (std::size_t f = first; f < frames; ++f) after.push_back(f);
                EXPECT_EQ(w.filter_changes, after) << frames << " frames, wrap at " << first;
                EXPECT_EQ(w.discontinuities, (std::vector<std::size_t>{first})) << frames << " frames, wrap at " << first;
            }
    // A single frame flipped at frame 1 is one stretch: two jumps, one frame changed.
    const auto one = analyze(parse("10 20 30 0 0\n190 160 210 0 0\n12 22 32 0 0\n13 23 33 0 0\n", 4))[0];
    EXPECT_EQ(one.discontinuities, (std::vector<std::size_t>{1, 2}));
    EXPECT_EQ(one.filter_changes, (std::vector<std::size_t>{1}));
}
