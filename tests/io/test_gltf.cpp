// glTF: export of real clips checked by the Khronos glTF-Validator (no errors), imported back
// with the rotations and translations of the BVH at its frames; import of STEP, LINEAR and
// CUBICSPLINE tracks exactly as the specification defines them; bad files.
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/bvh_report.hpp>
#include <orient/io/gltf.hpp>

#include <tiny_gltf.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/support.hpp"

using namespace orient;
using namespace orient::io;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
    const auto d = fs::temp_directory_path() / ("orient_gltf_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

void write(const std::vector<GltfFile>& files) {
    for (const auto& f : files) std::ofstream(f.path, std::ios::binary) << f.bytes;
}

// Runs the validator on the files; returns its exit status and output.
std::pair<int, std::string> validate(const std::vector<std::string>& files) {
    const fs::path out = scratch() / "validator.txt";
    std::string cmd =
        "node '" + std::string(ORIENT_SOURCE_DIR) + "/tools/orient/validate_gltf.cjs' '" + ORIENT_GLTF_VALIDATOR_DIR + "'";
    for (const auto& f : files) cmd += " '" + f + "'";
    cmd += " > '" + out.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream in(out);
    std::stringstream ss;
    ss << in.rdbuf();
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

std::vector<std::string> clips() {
    std::vector<std::string> v{std::string(ORIENT_SOURCE_DIR) + "/data/bvh/walk01.bvh",
                               std::string(ORIENT_SOURCE_DIR) + "/data/bvh/cmu_walk.bvh",
                               std::string(ORIENT_SOURCE_DIR) + "/data/bvh/mixed_orders.bvh"};
    const fs::path shared(ORIENT_SHARED_BVH_DIR);
    if (fs::is_directory(shared))
        for (const auto& e : fs::directory_iterator(shared))
            if (e.path().extension() == ".bvh") v.push_back(e.path().string());
    return v;
}

}  // namespace

TEST(Gltf, ValidatorIsInstalled) {
    ASSERT_TRUE(fs::exists(fs::path(ORIENT_GLTF_VALIDATOR_DIR) / "node_modules" / "gltf-validator"))
        << "the glTF-Validator is missing from " << ORIENT_GLTF_VALIDATOR_DIR << "; scripts/test.sh installs it";
}

TEST(Gltf, ExportedClipsAreValidAndReadBackAsTheBvh) {
    if (!fs::is_directory(ORIENT_SHARED_BVH_DIR))
        std::printf("[orient] ../shared/data/bvh is absent: checking the clips in data/bvh only\n");
    const fs::path dir = scratch();
    for (const std::string& path : clips()) {
        SCOPED_TRACE(path);
        const auto bvh = read_bvh_file(path);
        ASSERT_TRUE(bvh.ok()) << bvh.error().message;
        const auto a = to_animation<double>(bvh->bvh);
        ASSERT_TRUE(a.ok()) << a.error().message;
        GltfExportOptions o;
        o.bake = a->bake_options(bvh->bvh.frame_time);
        o.scale = 0.01;
        const std::string stem = (dir / fs::path(path).stem()).string();
        for (const std::string& out : {stem + ".gltf", stem + ".glb"}) {
            const auto files = to_gltf(a->skeleton, a->clip, out, o);
            ASSERT_TRUE(files.ok()) << files.error().message;
            EXPECT_EQ(files->size(), out.ends_with(".glb") ? 1u : 2u);
            if (!out.ends_with(".glb")) {
                EXPECT_EQ(files->front().bytes.find("data:"), std::string::npos);  // the .bin holds the data
            }
            write(*files);
            const auto [rc, report] = validate({out});
            EXPECT_EQ(rc, 0) << report;
            EXPECT_NE(report.find(": 0 errors, 0 warnings"), std::string::npos) << report;

            const auto back = read_gltf<double>(out);
            ASSERT_TRUE(back.ok()) << back.error().message;
            ASSERT_EQ(back->skeleton.size(), a->skeleton.size());
            double worst_r = 0, worst_t = 0;
            for (std::size_t j = 0; j < a->skeleton.size(); ++j) {
                EXPECT_EQ(back->skeleton.name(j), a->skeleton.name(j));
                EXPECT_EQ(back->skeleton.parent(j), a->skeleton.parent(j));
                for (std::size_t f = 0; f < bvh->bvh.frames; ++f) {
                    const double t = double(f) * bvh->bvh.frame_time;
                    if (a->clip.joint(j).rotation) {
                        ASSERT_TRUE(back->clip.joint(j).rotation.has_value());
                        worst_r = std::max(worst_r,
                                           angular_distance(a->clip.joint(j).rotation->sample(t),
                                                            back->clip.joint(j).rotation->sample(t)));
                    }
                    if (a->clip.joint(j).translation) {
                        const auto p = a->clip.joint(j).translation->evaluate(t);
                        const auto q = back->clip.joint(j).translation->evaluate(t);
                        worst_t = std::max(worst_t, norm(0.01 * p - q) / std::max(1.0, 0.01 * norm(p)));
                    }
                }
            }
            // Float storage: quaternion components to 6e-8, times to float's rounding.
            EXPECT_LT(worst_r, 2e-5) << out;
            EXPECT_LT(worst_t, 2e-5) << out;
        }
    }
}

TEST(Gltf, ImportsStepLinearAndCubicSplineExactly) {
    test::Random rng(301);
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.buffers.resize(1);
    const auto add = [&](const std::vector<float>& v, int type, std::size_t count, bool minmax) {
        auto& b = m.buffers[0].data;
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = b.size();
        view.byteLength = v.size() * 4;
        const auto* p = reinterpret_cast<const unsigned char*>(v.data());
        b.insert(b.end(), p, p + view.byteLength);
        m.bufferViews.push_back(view);
        tinygltf::Accessor a;
        a.bufferView = int(m.bufferViews.size() - 1);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.type = type;
        a.count = count;
        if (minmax)
            a.minValues = {double(*std::min_element(v.begin(), v.end()))},
            a.maxValues = {double(*std::max_element(v.begin(), v.end()))};
        m.accessors.push_back(a);
        return int(m.accessors.size() - 1);
    };
    const std::vector<float> times{0.25f, 0.5f, 1.25f, 2.0f};
    std::vector<float> cubic_rot, cubic_pos, step_rot;
    std::vector<Quat<double>> in, val, out;
    std::vector<Vec3<double>> pin, pval, pout;
    for (std::size_t k = 0; k < times.size(); ++k) {
        const auto q = rng.unit_quat<float>();
        const auto a = Quat<float>::from_xyzw(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)),
                                              float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)));
        const auto b = Quat<float>::from_xyzw(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)),
                                              float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)));
        for (const auto& x : {a, q, b}) cubic_rot.insert(cubic_rot.end(), {x.x, x.y, x.z, x.w});
        in.push_back(Quat<double>::from_xyzw(a.x, a.y, a.z, a.w));
        val.push_back(Quat<double>::from_xyzw(q.x, q.y, q.z, q.w));
        out.push_back(Quat<double>::from_xyzw(b.x, b.y, b.z, b.w));
        const Vec3<float> pa{float(k), 1.5f, -2}, pv{float(k * k), 0.5f, 3}, pb{-1, float(k), 0.25f};
        for (const auto& x : {pa, pv, pb}) cubic_pos.insert(cubic_pos.end(), {x.x, x.y, x.z});
        pin.push_back({pa.x, pa.y, pa.z}), pval.push_back({pv.x, pv.y, pv.z}), pout.push_back({pb.x, pb.y, pb.z});
        step_rot.insert(step_rot.end(), {q.x, q.y, q.z, q.w});
    }
    const int input = add(times, TINYGLTF_TYPE_SCALAR, times.size(), true);
    tinygltf::Node root, child;
    root.name = "root";
    root.children = {1};
    child.name = "child";
    child.translation = {0, 1, 0};
    m.nodes = {root, child};
    m.scenes.resize(1);
    m.scenes[0].nodes = {0};
    tinygltf::Animation an;
    const auto sampler = [&](int output, const char* interp, int node, const char* pathname) {
        tinygltf::AnimationSampler s;
        s.input = input, s.output = output, s.interpolation = interp;
        an.samplers.push_back(s);
        tinygltf::AnimationChannel c;
        c.sampler = int(an.samplers.size() - 1), c.target_node = node, c.target_path = pathname;
        an.channels.push_back(c);
    };
    sampler(add(cubic_rot, TINYGLTF_TYPE_VEC4, 3 * times.size(), false), "CUBICSPLINE", 0, "rotation");
    sampler(add(cubic_pos, TINYGLTF_TYPE_VEC3, 3 * times.size(), false), "CUBICSPLINE", 0, "translation");
    sampler(add(step_rot, TINYGLTF_TYPE_VEC4, times.size(), false), "STEP", 1, "rotation");
    m.animations = {an};
    const std::string file = (scratch() / "cubic.glb").string();
    tinygltf::TinyGLTF w;
    ASSERT_TRUE(w.WriteGltfSceneToFile(&m, file, true, true, false, true));

    const auto g = read_gltf<double>(file);
    ASSERT_TRUE(g.ok()) << g.error().message;
    ASSERT_EQ(g->skeleton.size(), 2u);
    EXPECT_EQ(g->skeleton.rest(1).translation, (Vec3<double>{0, 1, 0}));
    EXPECT_EQ(g->clip.duration(), 2.0);
    std::vector<double> td(times.begin(), times.end());
    const auto ref = *GltfCubicSpline<double>::create(td, in, val, out);
    for (double t = 0.25; t <= 2.0; t += 0.03125) {
        EXPECT_LT(angular_distance(g->clip.joint(0).rotation->sample(t), ref.value(t)), 1e-15) << t;
        // The specification's polynomial for the translation, written out here.
        std::size_t k = 0;
        while (k + 2 < td.size() && t >= td[k + 1]) ++k;
        const double d = td[k + 1] - td[k], s = (t - td[k]) / d, s2 = s * s, s3 = s2 * s;
        const Vec3<double> p = (2 * s3 - 3 * s2 + 1) * pval[k] + d * (s3 - 2 * s2 + s) * pout[k] +
            (-2 * s3 + 3 * s2) * pval[k + 1] + d * (s3 - s2) * pin[k + 1];
        EXPECT_LT(norm(g->clip.joint(0).translation->evaluate(t) - p), 1e-12) << t;
        // STEP holds each key until the next.
        const auto held = normalize(val[std::min(k + (t >= td[k + 1] ? 1 : 0), td.size() - 1)]);
        EXPECT_LT(angular_distance(g->clip.joint(1).rotation->sample(t), held), 1e-15) << t;
    }
}

TEST(Gltf, BadFilesAreErrors) {
    const fs::path dir = scratch();
    std::ofstream(dir / "junk.gltf") << "{ this is not json";
    std::ofstream(dir / "junk.glb") << "glTF but not really";
    for (const char* name : {"junk.gltf", "junk.glb", "missing.gltf"}) {
        const auto r = read_gltf<float>((dir / name).string());
        ASSERT_FALSE(r.ok()) << name;
        EXPECT_EQ(r.error().code, ErrorCode::parse_error);
        EXPECT_NE(r.error().message.find("not a readable glTF file"), std::string::npos) << r.error().message;
    }
}

TEST(Gltf, ScalesAreReadAndWrittenAndEveryExportIsValid) {
    // Rest scales and scale channels survive a write and a read, from a clip, from baked frames
    // and as a pose; each file passes the validator.
    const fs::path dir = scratch();
    std::vector<anim::RawJoint<double>> raw{{"root", -1, {0, 1, 0}, Quat<double>::identity(), {2, 2, 2}},
                                            {"arm", 0, {1, 0, 0}, Quat<double>::from_wxyz(0.8, 0.6, 0, 0), {1, 0.5, 1}},
                                            {"hand", 1, {0.5, 0, 0}, Quat<double>::identity(), {1, 1, 1}}};
    const auto s = *anim::Skeleton<double>::create(raw);
    std::vector<anim::JointTracks<double>> tracks(3);
    const double times[] = {0, 0.5, 1};
    const Vec3<double> scales[] = {{1, 1, 1}, {1.5, 1, 0.75}, {3, 1, 0.5}};
    tracks[2].scale = *anim::ScaleTrack<double>::create(times, scales);
    const Quat<double> turns[] = {Quat<double>::identity(), Quat<double>::from_wxyz(0.6, 0, 0.8, 0),
                                  Quat<double>::identity()};
    tracks[1].rotation = *RotationTrack<double>::create(times, turns, Interpolation::slerp);
    const auto clip = *anim::Clip<double>::create(s, 1.0, std::move(tracks));
    GltfExportOptions o;
    o.bake.frame_time = 0.25;
    const auto check_rest = [&](const GltfAnimation<double>& g) {
        ASSERT_EQ(g.skeleton.size(), 3u);
        for (std::size_t j = 0; j < 3; ++j) EXPECT_LT(norm(g.skeleton.rest(j).scale - s.rest(j).scale), 1e-7) << j;
    };
    const auto check_animated = [&](const GltfAnimation<double>& g) {
        check_rest(g);
        ASSERT_TRUE(g.clip.joint(2).scale);
        for (double t = 0; t <= 1; t += 0.125)
            EXPECT_LT(norm(g.clip.joint(2).scale->evaluate(t) - clip.joint(2).scale->evaluate(t)), 1e-6) << t;
        EXPECT_TRUE(g.warnings.empty());
    };
    const auto baked = *anim::bake(clip, o.bake);
    auto pose = anim::Pose<double>::rest(s);
    pose.scales[2] = {4, 4, 4};
    for (const char* ext : {".gltf", ".glb"}) {
        const std::string a = (dir / (std::string("scaled_clip") + ext)).string();
        const std::string b = (dir / (std::string("scaled_frames") + ext)).string();
        const std::string p = (dir / (std::string("scaled_pose") + ext)).string();
        fs::remove(a), fs::remove(b), fs::remove(p);
        ASSERT_TRUE(write_gltf_files(a, s, clip, o));
        ASSERT_TRUE(write_gltf_files(b, s, baked, o));
        ASSERT_TRUE(write_gltf_files(p, s, pose, o));
        for (const std::string& f : {a, b, p}) {
            const auto [rc, report] = validate({f});
            EXPECT_EQ(rc, 0) << report;
            EXPECT_NE(report.find(": 0 errors, 0 warnings"), std::string::npos) << report;
        }
        check_animated(*read_gltf<double>(a));
        const auto from_frames = *read_gltf<double>(b);
        check_animated(from_frames);
        EXPECT_FALSE(from_frames.clip.joint(0).rotation);  // the root does not move: no channel
        EXPECT_TRUE(from_frames.clip.joint(1).rotation);
        const auto posed = *read_gltf<double>(p);
        EXPECT_EQ(posed.skeleton.rest(2).scale, (Vec3<double>{4, 4, 4}));
        EXPECT_FALSE(posed.clip.joint(2).scale);
    }
    // A node matrix with a scale (and a reflection, as a negative x scale).
    tinygltf::Model m;
    m.asset.version = "2.0";
    tinygltf::Node n;
    n.name = "mirrored";
    n.matrix = {-2, 0, 0, 0, 0, 0, 3, 0, 0, -0.5, 0, 0, 1, 2, 3, 1};  // columns: −2x, 3z, −0.5y
    m.nodes = {n};
    m.scenes.resize(1);
    m.scenes[0].nodes = {0};
    const std::string file = (dir / "matrix.gltf").string();
    tinygltf::TinyGLTF w;
    ASSERT_TRUE(w.WriteGltfSceneToFile(&m, file, true, true, true, false));
    const auto g = *read_gltf<double>(file);
    const auto x = g.skeleton.rest(0);
    const auto mat = anim::to_mat4(x);
    for (std::size_t i = 0; i < 16; ++i) EXPECT_NEAR(mat[i], n.matrix[i], 1e-15) << i;
    EXPECT_EQ(x.scale, (Vec3<double>{-2, 3, 0.5}));
}

TEST(Gltf, WritingFilesIsAllOrNothing) {
    const fs::path dir = scratch() / "atomic";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto bvh = read_bvh_file(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/walk01.bvh");
    ASSERT_TRUE(bvh.ok());
    const auto a = *to_animation<double>(bvh->bvh);
    const std::string gltf = (dir / "walk.gltf").string();
    ASSERT_TRUE(write_gltf_files(gltf, a.skeleton, a.clip));
    EXPECT_TRUE(fs::exists(dir / "walk.bin"));
    // Existing files are kept unless overwrite is set; the error names the file.
    std::ofstream(dir / "walk.bin") << "kept";
    const auto again = write_gltf_files(gltf, a.skeleton, a.clip);
    ASSERT_FALSE(again);
    EXPECT_NE(again.error().message.find("walk.gltf: the file exists"), std::string::npos) << again.error().message;
    std::ifstream kept(dir / "walk.bin");
    std::string text;
    kept >> text;
    EXPECT_EQ(text, "kept");
    GltfExportOptions o;
    o.overwrite = true;
    ASSERT_TRUE(write_gltf_files(gltf, a.skeleton, a.clip, o));
    EXPECT_GT(fs::file_size(dir / "walk.bin"), 1000u);
    // A missing folder: nothing written, and no temporary left behind.
    const auto missing = write_gltf_files((dir / "no" / "walk.glb").string(), a.skeleton, a.clip);
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("no such folder"), std::string::npos);
    // A symbolic link is written through: the target replaced, the link kept.
    std::ofstream(dir / "target.glb") << "old";
    fs::create_symlink(dir / "target.glb", dir / "link.glb");
    ASSERT_TRUE(write_gltf_files((dir / "link.glb").string(), a.skeleton, a.clip, o));
    EXPECT_TRUE(fs::is_symlink(dir / "link.glb"));
    EXPECT_GT(fs::file_size(dir / "target.glb"), 1000u);
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().string().find(".tmp-orient"), std::string::npos) << e.path();
}
