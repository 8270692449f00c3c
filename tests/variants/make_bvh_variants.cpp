// orient_bvh_variants OUT_DIR [SOURCE_DIR...]: writes every variant of every BVH source
// (tests/support/bvh_variants.hpp) into OUT_DIR as NAME.bvh, and a manifest, variants.tsv (name,
// base, kind, frames, the Frame Time as written, the rate it was written for). The Python suite
// and the fuzzers' seed corpora take their variants from here, so that every consumer sees the
// same generator. Without SOURCE_DIRs: the project's data/bvh and ../shared/data/bvh.
#include "support/bvh_variants.hpp"

#include <cstdio>
#include <fstream>

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUT_DIR [SOURCE_DIR...]\n", argv[0]);
        return 2;
    }
    const std::filesystem::path out = argv[1];
    std::vector<std::string> folders;
    for (int i = 2; i < argc; ++i) folders.emplace_back(argv[i]);
    if (folders.empty()) folders = {ORIENT_SOURCE_DIR "/data/bvh", ORIENT_SHARED_BVH_DIR};
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) {
        std::fprintf(stderr, "%s: cannot create: %s\n", out.c_str(), ec.message().c_str());
        return 1;
    }
    std::ofstream manifest(out / "variants.tsv");
    manifest << "name\tbase\tkind\tframes\tframe_time\trate\n";
    std::size_t n = 0;
    std::vector<std::string> texts;
    for (const auto& [name, text] : orient::test::variant_sources(folders)) {
        bool copy = false;  // ../shared repeats some of data/bvh byte for byte
        for (const auto& t : texts) copy = copy || t == text;
        if (copy) continue;
        texts.push_back(text);
        for (const auto& v : orient::test::bvh_variants(name, text, text.size() < 100'000 ? 10000 : 0)) {
            std::ofstream(out / (v.name + ".bvh"), std::ios::binary) << v.text;
            manifest << v.name << '\t' << v.base << '\t' << v.kind << '\t' << v.frames << '\t' << v.frame_time_text
                     << '\t' << v.rate << '\n';
            ++n;
        }
    }
    std::printf("%zu variants of %zu files in %s\n", n, texts.size(), out.c_str());
    return n > 0 ? 0 : 1;
}
