// libFuzzer target for the glTF importer: the input is written as a .glb (when it starts with the
// binary magic "glTF") or a .gltf beside an external buffer file (buffer.bin, which the seeds'
// .gltf files name), then read as `orient gltf info` (text and --json) and `gltf to-bvh` read it,
// and by io::read_gltf for every animation index the file could have. Any bytes must give a
// result or an error, never a crash, a hang or a sanitizer report, with a documented status.
#include "fuzz_support.hpp"

#include "../../tools/orient/gltf.hpp"

#include <orient/io/gltf.hpp>

#include <fstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace orient;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const bool binary = bytes.substr(0, 4) == "glTF";
    const auto dir = fuzz::scratch();
    static const bool buffer_written = [&] {
        // 4 keys at 0, 1/3, 2/3, 1 s and 4 identity quaternions: what the seeds' external
        // buffer holds (tests/fuzz/corpus/gltf/*.gltf name it).
        std::ofstream b(dir / "buffer.bin", std::ios::binary);
        const float times[4] = {0, 1.0f / 3, 2.0f / 3, 1}, q[16] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
        b.write(reinterpret_cast<const char*>(times), sizeof times);
        b.write(reinterpret_cast<const char*>(q), sizeof q);
        return true;
    }();
    (void)buffer_written;
    const auto path = dir / (binary ? "in.glb" : "in.gltf");
    {
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f.write(bytes.data(), std::streamsize(bytes.size()));
    }
    cli::GltfInfoOptions info;
    info.path = path.string();
    fuzz::expect_status(cli::run_gltf_info(info, fuzz::null_stream(), fuzz::null_stream()));
    info.json = true;
    fuzz::expect_status(cli::run_gltf_info(info, fuzz::null_stream(), fuzz::null_stream()));
    cli::GltfToBvhOptions to;
    to.input = path.string();
    to.output.path = (dir / "out.bvh").string();
    to.output.force = true;
    fuzz::expect_status(cli::run_gltf_to_bvh(to, fuzz::null_stream(), fuzz::null_stream()));
    for (std::size_t a = 0; a < 3; ++a) {
        const auto r = io::read_gltf<double>(path.string(), a);
        if (!r && r.error().message.empty()) __builtin_trap();
    }
    return 0;
}
