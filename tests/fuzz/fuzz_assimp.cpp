// libFuzzer target for the importer boundary (src/io/assimp_scene.hpp): assimp's readers are
// assimp's, but what orient does with the scene they hand it must survive any scene. The input is
// a program that builds one in memory (tests/support/ai_scene.hpp): nodes with names from a small
// pool (repeats, pivot helpers, helpers that lead nowhere), transforms with NaN, infinities and
// huge numbers, cycles, takes whose channels have no keys, NaN keys, keys going backwards and
// names of no node, meshes whose bones name no node or have singular offsets, and FBX or Collada
// metadata of any value. Every scene must give a result or an error with a message, never a
// crash, a hang or a sanitizer report; a result holds no value that is not finite.
#include "fuzz_support.hpp"
#include "io/assimp_scene.hpp"
#include "support/ai_scene.hpp"

#include <cmath>
#include <limits>

namespace {

using namespace orient;

float number(fuzz::Options& in) {
    static const float special[] = {0.0f, 1.0f, -1.0f, 0.5f, 100.0f, 1e-30f, 3e38f, -3e38f,
                                    std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()};
    const std::uint8_t b = in.take();
    if (b < 40) return special[b % 10];
    return float(int(b) - 148) / 16.0f;
}

aiQuaternion rotation(fuzz::Options& in) {
    const std::uint8_t b = in.take();
    if (b < 16) return aiQuaternion(number(in), number(in), number(in), number(in));  // anything
    const float angle = float(b) / 20.0f;
    return aiQuaternion(aiVector3D(float(b & 1), float((b >> 1) & 1), float((b >> 2) & 1) + 0.1f), angle);
}

template <class T>
void check(const io::SceneAnimation<T>& a) {
    const auto finite = [](auto x) { return std::isfinite(double(x)); };
    for (std::size_t j = 0; j < a.skeleton.size(); ++j) {
        const auto& r = a.skeleton.rest(j);
        for (T x : {r.rotation.w, r.rotation.x, r.translation.x, r.translation.y, r.scale.x, r.scale.z})
            if (!finite(x)) __builtin_trap();
    }
    anim::Pose<T> pose = anim::Pose<T>::rest(a.skeleton);
    anim::ClipSampler<T> sampler(a.clip);
    for (T t : {T(0), a.clip.duration() / 2, a.clip.duration()}) {
        sampler.sample(t, pose);
        for (std::size_t j = 0; j < a.skeleton.size(); ++j)
            if (!finite(pose.rotations[j].w) || !finite(pose.translations[j].x) || !finite(pose.scales[j].y))
                __builtin_trap();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::Options in{data, size};
    test::Scene s;
    static const char* const names[] = {"Hips", "Spine", "Arm", "Arm_$AssimpFbx$_Translation",
                                        "Arm_$AssimpFbx$_PreRotation", "Arm_$AssimpFbx$_Rotation",
                                        "Spine_$AssimpFbx$_PostRotation", "", "Hips"};
    static const char* const formats[] = {"Autodesk FBX Importer", "Collada Importer", "Wavefront Object Importer"};
    if (in.take() & 1) {
        s.meta("SourceAsset_Format", std::string(in.pick(formats)));
        s.meta("UnitScaleFactor", number(in));
        for (const char* key : {"UpAxis", "UpAxisSign", "FrontAxis", "FrontAxisSign", "CoordAxis", "CoordAxisSign"})
            s.meta(key, int(in.take() % 5) - 1);
    }
    aiMatrix4x4& root = s.root()->mTransformation;
    if (in.take() & 1) root = aiMatrix4x4(aiVector3D(number(in), number(in), number(in)), rotation(in), {});
    const std::size_t count = in.take() % 12;
    for (std::size_t i = 0; i < count; ++i) {
        const auto& nodes = s.nodes();
        aiNode* parent = nodes[in.take() % nodes.size()];
        aiNode* n = s.node(in.pick(names), parent, aiVector3D(number(in), number(in), number(in)), rotation(in));
        if (in.take() < 16) n->mTransformation.a1 = number(in);  // a scale, a shear or worse
    }
    if (in.take() < 8 && s.nodes().size() > 2) s.loop(s.nodes()[1 + in.take() % (s.nodes().size() - 1)], s.nodes()[1]);
    const std::size_t takes = in.take() % 3;
    for (std::size_t t = 0; t < takes; ++t) {
        aiAnimation* a = s.take(in.pick(names), double(in.take() % 4) * 10);
        const std::size_t channels = in.take() % 6;
        for (std::size_t c = 0; c < channels; ++c) {
            std::vector<std::pair<double, aiQuaternion>> r;
            std::vector<std::pair<double, aiVector3D>> p, sc;
            for (std::size_t k = in.take() % 5; k > 0; --k) r.push_back({double(number(in)) * 4, rotation(in)});
            for (std::size_t k = in.take() % 4; k > 0; --k)
                p.push_back({double(number(in)) * 4, aiVector3D(number(in), number(in), number(in))});
            for (std::size_t k = in.take() % 3; k > 0; --k)
                sc.push_back({double(number(in)) * 4, aiVector3D(number(in), number(in), number(in))});
            s.channel(a, in.pick(names), r, p, sc);
        }
    }
    if (in.take() & 1) {
        std::vector<std::pair<std::string, aiMatrix4x4>> bones;
        for (std::size_t b = in.take() % 4; b > 0; --b)
            bones.push_back({in.pick(names), aiMatrix4x4(aiVector3D(number(in), 1, 1), rotation(in),
                                                          aiVector3D(number(in), number(in), number(in)))});
        s.mesh(bones, s.nodes()[in.take() % s.nodes().size()]);
    }
    io::SceneReadOptions o;
    static const char* const take_names[] = {"", "0", "1", "Hips", "7"};
    o.take = in.pick(take_names);
    if (in.take() & 1) o.metres_per_unit = double(number(in));
    o.up = static_cast<io::SceneUp>(in.take() % 3);
    o.zero_rest = in.take() & 1;

    const auto info = io::detail::info_from_scene(s.get());
    if (!info && info.error().message.empty()) __builtin_trap();
    const auto d = io::detail::animation_from_scene<double>(s.get(), o);
    if (d)
        check(*d);
    else if (d.error().message.empty())
        __builtin_trap();
    const auto f = io::detail::animation_from_scene<float>(s.get(), o);
    if (f)
        check(*f);
    else if (f.error().message.empty())
        __builtin_trap();
    return 0;
}
