// Clips (anim/clip.hpp): value tracks, sampling without allocation, looping, baking, resampling.
#include "anim_support.hpp"

template <class T>
class ClipTest : public AnimTest<T> {};
TYPED_TEST_SUITE(ClipTest, AnimTypes);

TYPED_TEST(ClipTest, ValueTracksStepLinearCubic) {
    using T = TypeParam;
    const std::vector<T> times{T(0), T(0.5), T(2), T(2.25), T(3)};
    std::vector<T> quad;
    for (T t : times) quad.push_back(T(1) + T(2) * t - T(0.75) * t * t);
    const auto step = *ScalarTrack<T>::create(times, quad, ValueInterpolation::step);
    const auto lin = *ScalarTrack<T>::create(times, quad, ValueInterpolation::linear);
    const auto cub = *ScalarTrack<T>::create(times, quad, ValueInterpolation::cubic);
    const T tol = sizeof(T) == 4 ? T(1e-5) : T(1e-13);
    for (std::size_t i = 0; i < times.size(); ++i)
        for (const auto* tr : {&step, &lin, &cub}) EXPECT_NEAR(tr->evaluate(times[i]), quad[i], tol);
    EXPECT_EQ(step.evaluate(T(1.9)), quad[1]);
    EXPECT_NEAR(lin.evaluate(T(1.25)), (quad[1] + quad[2]) / 2, tol);
    // Inner segments of the cubic reproduce a quadratic exactly (the tangents are exact there).
    for (T t = T(0.5); t <= T(2.25); t += T(0.0625))
        EXPECT_NEAR(cub.evaluate(t), T(1) + T(2) * t - T(0.75) * t * t, tol * 4) << t;
    EXPECT_EQ(lin.evaluate(T(-1)), quad.front());
    EXPECT_EQ(lin.evaluate(T(9)), quad.back());
    const std::vector<T> bad{T(0), T(0)};
    EXPECT_EQ(ScalarTrack<T>::create(bad, std::vector<T>{T(1), T(2)}).error().message,
              "key 1: time 0 is not after key 0's 0");
    EXPECT_FALSE(ScalarTrack<T>::create(std::vector<T>{T(0)}, std::vector<T>{T(NAN)}).ok());
}

TYPED_TEST(ClipTest, ClipSamplingLoopingAndResampling) {
    using T = TypeParam;
    test::Random rng(202);
    const auto s = random_skeleton<T>(rng, 6);
    std::vector<T> times;
    for (int k = 0; k <= 10; ++k) times.push_back(T(k) * T(0.1));
    std::vector<JointTracks<T>> tracks(s.size());
    std::vector<Quat<T>> q{rng.unit_quat<T>()};
    std::vector<Vec3<T>> v;
    for (std::size_t k = 1; k < times.size(); ++k)
        q.push_back(q.back() * to_quat(AxisAngle<T>{rng.unit_vec<T>(), T(0.3)}));
    for (T t : times) v.push_back(Vec3<T>{t, T(2) * t, T(-1)});
    tracks[1].rotation = *RotationTrack<T>::create(times, q, Interpolation::spline);
    tracks[2].translation = *TranslationTrack<T>::create(times, v, ValueInterpolation::linear);
    std::vector<T> sv{T(1), T(3)};
    std::vector<NamedScalarTrack<T>> scalars;
    scalars.push_back({"blink", *ScalarTrack<T>::create(std::vector<T>{T(0), T(1)}, sv)});
    const auto clip = *Clip<T>::create(s, T(1), tracks, scalars, true);
    ClipSampler<T> sampler(clip);
    Pose<T> pose = Pose<T>::rest(s, 1);
    const T tol = sizeof(T) == 4 ? T(2e-6) : T(1e-14);
    std::vector<Transform<T>> model(s.size());
    allocations = 0;
    counting = true;
    for (T t = T(0); t < T(3); t += T(0.05)) {
        sampler.sample(t, pose);
        local_to_model(s, pose, std::span<Transform<T>>(model));
    }
    sampler.sample(T(0.25), pose);
    counting = false;
    EXPECT_EQ(allocations.load(), 0) << "sampling or forward kinematics allocated";
    EXPECT_LT(angular_distance(pose.rotations[1], tracks[1].rotation->sample(T(0.25))), tol);
    EXPECT_LT(norm(pose.translations[2] - Vec3<T>{T(0.25), T(0.5), T(-1)}), tol);
    EXPECT_NEAR(pose.scalars[0], T(1.5), tol);
    EXPECT_EQ(pose.rotations[0], s.rest(0).rotation);  // un-animated joints at rest
    EXPECT_EQ(pose.translations[3], s.rest(3).translation);
    // Looping: t and t + duration give the same pose.
    sampler.sample(T(1.25), pose);
    EXPECT_LT(angular_distance(pose.rotations[1], tracks[1].rotation->sample(T(0.25))), tol * 4);
    EXPECT_EQ(clip.clip_time(T(-0.25)), T(0.75));

    // Resampling at 40 fps: the values at the new frames are the clip's.
    BakeOptions at40;
    at40.frame_time = 1.0 / 40;
    const auto r = *resample(s, clip, at40);
    EXPECT_NEAR(r.duration(), T(1), tol);
    ClipSampler<T> rs(r);
    Pose<T> rp = Pose<T>::rest(s, 1);
    for (int k = 0; k <= 40; ++k) {
        const T t = T(k) / T(40);
        rs.sample(t, rp);
        sampler.sample(t, pose);
        EXPECT_LT(angular_distance(rp.rotations[1], pose.rotations[1]), tol * 8) << k;
        EXPECT_LT(norm(rp.translations[2] - pose.translations[2]), tol * 4) << k;
    }
    // Frames edited and made a clip again: baking it at the same rate gives the frames back.
    at40.frame_time = 1.0 / 40;
    auto frames = *bake(clip, at40);
    frames.rotation(3, 2) = to_quat(AxisAngle<T>{rng.unit_vec<T>(), T(1)});
    frames.translation(5, 0) = Vec3<T>{T(7), T(8), T(9)};
    const auto edited = *clip_from_frames(s, frames);
    EXPECT_NEAR(edited.duration(), T(1), tol);
    EXPECT_TRUE(edited.joint(0).translation.has_value());  // moved from its rest at frame 5
    EXPECT_FALSE(edited.joint(3).translation.has_value());  // never moved
    const auto again = *bake(edited, at40);
    ASSERT_EQ(again.frames, frames.frames);
    for (std::size_t k = 0; k < frames.frames; ++k)
        for (std::size_t j = 0; j < s.size(); ++j) {
            EXPECT_LT(angular_distance(again.rotation(k, j), frames.rotation(k, j)), tol * 4) << k << " " << j;
            EXPECT_LT(norm(again.translation(k, j) - frames.translation(k, j)), tol * 4) << k << " " << j;
        }
    EXPECT_FALSE(clip_from_frames(random_skeleton<T>(rng, 7), frames).ok());
    at40.frame_time = 0;
    EXPECT_FALSE(resample(s, clip, at40).ok());
    EXPECT_FALSE(Clip<T>::create(s, T(1), std::vector<JointTracks<T>>(2)).ok());
}

TEST(FrameCount, CoversTheWholeDurationAndNeverDropsTheEnd) {
    // A BVH's rounded frame time: 15 intervals of 0.033333 s are 0.499995 s, a hair short of
    // 15 frames at 30 fps; the last frame must still be there.
    EXPECT_EQ(frame_count(15 * 0.033333, 1.0 / 30), 16u);
    EXPECT_EQ(frame_count(0.49998, 1.0 / 30), 16u);
    EXPECT_EQ(frame_count(0.5, 1.0 / 30), 16u);  // exactly 15 frames: no extra one
    EXPECT_EQ(frame_count(1.0, 0.1), 11u);  // 1.0 / 0.1 rounds to 10.000000000000002
    EXPECT_EQ(frame_count(0.51, 1.0 / 30), 17u);  // not a whole number: the end gets a frame
    // A duration a hair over 15 frames counts as 15 within the slack, not otherwise.
    EXPECT_EQ(frame_count(0.50001, 1.0 / 30), 17u);
    EXPECT_EQ(frame_count(0.50001, 1.0 / 30, 2e-5), 16u);
    EXPECT_EQ(frame_count(0.0, 1.0 / 30), 1u);
    EXPECT_FALSE(frame_count(1.0, 0.0));
    EXPECT_FALSE(frame_count(1.0, -0.1));
    EXPECT_FALSE(frame_count(1.0, std::nan("")));
    EXPECT_FALSE(frame_count(std::nan(""), 0.1));
    EXPECT_FALSE(frame_count(1.0, 1e-9, 0, 1000));  // 10⁹ frames over the limit
}

TYPED_TEST(ClipTest, BakeKeepsKeysExactlyAndEndsAtTheDuration) {
    using T = TypeParam;
    test::Random rng;
    const auto s = random_skeleton<T>(rng, 3);
    // Keys as a BVH has them: at k · frame_time, frame time rounded in the text.
    const double ft = 0.033333;
    std::vector<T> times;
    std::vector<Quat<T>> keys;
    std::vector<Vec3<T>> moves;
    for (int k = 0; k < 16; ++k) {
        times.push_back(T(double(k) * ft));
        keys.push_back(rng.unit_quat<T>());
        moves.push_back(Vec3<T>{T(k), T(2 * k), T(-k)});
    }
    for (std::size_t i = 1; i < keys.size(); ++i)
        if (dot(keys[i], keys[i - 1]) < T(0)) keys[i] = -keys[i];  // as stored: one hemisphere
    for (const Interpolation mode : {Interpolation::slerp, Interpolation::spline}) {
        std::vector<JointTracks<T>> tracks(3);
        tracks[1].rotation = *RotationTrack<T>::create(times, keys, mode);
        tracks[2].translation = *TranslationTrack<T>::create(times, moves, value_interpolation(mode));
        for (const bool looping : {false, true}) {
            const auto clip = *Clip<T>::create(s, times.back(), tracks, {}, looping);
            // At the keys' own frame time: one frame per key, each the track at its key's own
            // time bit for bit (no time between keys), which is the key.
            BakeOptions own;
            own.frame_time = ft;
            const auto b = *bake(clip, own);
            ASSERT_EQ(b.frames, keys.size());
            for (std::size_t k = 0; k < keys.size(); ++k) {
                EXPECT_EQ(b.rotation(k, 1), tracks[1].rotation->sample(times[k])) << k;
                EXPECT_LT(angular_distance(b.rotation(k, 1), keys[k]), 4 * eps<T>) << k;
                EXPECT_EQ(b.translation(k, 2), moves[k]) << k;
                EXPECT_EQ(b.rotation(k, 0), s.rest(0).rotation);  // not animated: the rest pose
            }
            // At 30 fps, 0.499995 s: 16 frames, the last one the last key (also when looping,
            // where the duration would wrap to the first).
            BakeOptions thirty;
            thirty.frame_time = 1.0 / 30;
            const auto c = *bake(clip, thirty);
            ASSERT_EQ(c.frames, 16u);
            EXPECT_EQ(c.rotation(15, 1), tracks[1].rotation->sample(times.back()));
            EXPECT_EQ(c.time(15), double(times.back()));
            EXPECT_EQ(c.time(3), 3.0 / 30);
            // A progress callback sees every frame.
            int calls = 0;
            thirty.progress = [&](double) { ++calls; };
            EXPECT_TRUE(bake(clip, thirty).ok());
            EXPECT_EQ(calls, 16);
            // Too many values: an error naming the size, not an allocation.
            BakeOptions huge;
            huge.frame_time = 1e-9;
            const auto e = bake(clip, huge);
            ASSERT_FALSE(e.ok());
            EXPECT_NE(e.error().message.find("more than the limit"), std::string::npos) << e.error().message;
        }
    }
}

// The invariant defect 1 of issue 27 broke: a file's frames baked at the file's own frame time
// are the file's frames, however many there are and however the frame time is written (its
// resolution, half a unit in its last digit, makes a slack of (frames − 1) × resolution, which
// may count at most half a frame). Over generated counts and frame times.
TEST(FrameCount, AtItsOwnFrameTimeEveryFrameIsKeptWhateverTheClipsLength) {
    test::Random rng(31);
    const double rates[] = {8, 10, 24, 25, 30000.0 / 1001, 30, 50, 60, 100, 120, 125, 240};
    for (double rate : rates)
        for (int digits = 1; digits <= 9; ++digits) {
            char text[32];
            std::snprintf(text, sizeof text, "%.*g", digits, 1 / rate);
            const double ft = std::strtod(text, nullptr);
            // Half a unit in the last written digit.
            const double resolution = 0.5 * std::pow(10.0, std::floor(std::log10(ft)) - (digits - 1));
            for (std::size_t frames : {std::size_t(1), std::size_t(2), std::size_t(344), std::size_t(422),
                                       std::size_t(3070), std::size_t(10000), std::size_t(100000),
                                       std::size_t(rng.uniform(3, 200000))}) {
                const double duration = double(frames - 1) * ft;
                const double slack = double(frames - 1) * resolution;
                EXPECT_EQ(frame_count(duration, ft, slack), frames) << text << " s, " << frames << " frames";
                // The duration as a float clip holds it.
                EXPECT_EQ(frame_count(double(float(duration)), ft, slack + 4 * 1.2e-7 * duration), frames)
                    << text << " s, " << frames << " frames (float)";
                // Resampling: the slack never counts more than half an output frame.
                const double out = 1.0 / 30;
                const auto n = frame_count(duration, out, slack);
                ASSERT_TRUE(n);
                EXPECT_GE(double(*n - 1) * out, duration - 0.5 * out - 1e-9) << text << " s, " << frames;
                EXPECT_LT(double(*n - 1) * out, duration + out) << text << " s, " << frames;
            }
        }
}

// At a clip's own key times the frames are its keys bit for bit, for every count of keys, in the
// modes that pass through them by construction (no rounding of a + 1·(b − a) or of slerp at 1).
TYPED_TEST(ClipTest, BakedAtItsKeyTimesEveryFrameIsItsKeyExactly) {
    using T = TypeParam;
    test::Random rng(32);
    const auto s = random_skeleton<T>(rng, 2);
    for (std::size_t n : {std::size_t(2), std::size_t(3), std::size_t(101), std::size_t(10000)}) {
        const double ft = rng.uniform(0.004, 0.13);
        std::vector<T> times(n);
        std::vector<Quat<T>> keys(n);
        std::vector<Vec3<T>> moves(n);
        for (std::size_t k = 0; k < n; ++k) {
            times[k] = T(double(k) * ft);
            keys[k] = rng.unit_quat<T>();
            if (k && dot(keys[k], keys[k - 1]) < T(0)) keys[k] = -keys[k];
            moves[k] = Vec3<T>{T(rng.uniform(-100, 100)), T(rng.uniform(-100, 100)), T(rng.uniform(-1e4, 1e4))};
        }
        for (const Interpolation mode : {Interpolation::step, Interpolation::slerp, Interpolation::nlerp}) {
            std::vector<JointTracks<T>> tracks(2);
            tracks[0].rotation = *RotationTrack<T>::create(times, keys, mode);
            tracks[1].translation = *TranslationTrack<T>::create(times, moves, value_interpolation(mode));
            const auto clip = *Clip<T>::create(s, times.back(), tracks);
            BakeOptions own;
            own.frame_time = ft;
            const auto b = *bake(clip, own);
            ASSERT_EQ(b.frames, n);
            std::size_t wrong = 0;
            for (std::size_t k = 0; k < n; ++k) {
                // The key as the track stores it: normalised (try_normalize), in one hemisphere.
                const Quat<T> key = *try_normalize(keys[k]);
                const bool bad = !(b.rotation(k, 0) == key) || !(b.translation(k, 1) == moves[k]);
                if (bad && wrong < 3)
                    ADD_FAILURE() << n << " keys, mode " << int(mode) << ", frame " << k << ": rotation "
                                  << (b.rotation(k, 0) == key) << ", translation " << (b.translation(k, 1) == moves[k]);
                wrong += bad;
            }
            EXPECT_EQ(wrong, 0u) << n << " keys, mode " << int(mode);
        }
    }
}
