// A sampler keeps a pointer to its clip: built from a temporary (the clip of a Result that is
// destroyed at the end of the statement) it would dangle, so that must not compile.
#include <orient/anim/blend.hpp>
#include <orient/anim/clip.hpp>

orient::Result<orient::anim::Clip<float>> load();

void play(const orient::anim::Skeleton<float>& skeleton) {
#ifdef ORIENT_ACCEPTED
    const auto clip = load().value();
    orient::anim::ClipSampler<float> sampler(clip);
    orient::anim::Crossfade<float> fade(skeleton, clip, clip, 0.f, 1.f);
#else
    orient::anim::ClipSampler<float> sampler(load().value());
#endif
    (void)sampler;
}

void fade_from_temporary(const orient::anim::Skeleton<float>& skeleton, const orient::anim::Clip<float>& clip) {
#ifndef ORIENT_ACCEPTED
    orient::anim::Crossfade<float> fade(skeleton, load().value(), clip, 0.f, 1.f);
    (void)fade;
#else
    (void)skeleton, (void)clip;
#endif
}
