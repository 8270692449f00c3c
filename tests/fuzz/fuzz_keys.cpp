// libFuzzer target for the key-file reader of `orient interpolate` (tools/orient/interpolate.cpp):
// the first bytes choose the method(s), the key representation, the sample times and the
// options; the rest is the key file on standard input. It must finish with a documented status
// and never print a NaN for keys it accepted.
#include "fuzz_support.hpp"

#include "../../tools/orient/interpolate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace orient;
    fuzz::Options opt{data, size};
    static const char* const methods[] = {"slerp", "nlerp", "squad", "bezier", "bezier-curve", "bspline",
                                          "spline", "hermite", "slerp,spline,bspline", "squad,hermite"};
    static const char* const reps[] = {"wxyz", "xyzw", "rotvec", "axis-angle", "matrix", "euler:ZYX", "mrp", "unity"};
    static const char* const velocities[] = {"", "natural", "0,0,1", "1,2", "nan,0,0"};
    static const char* const times[] = {"", "", "0,1,2", "0,0.5,0.5", "2,1"};
    cli::InterpolateOptions o;
    o.method = opt.pick(methods);
    o.from = opt.pick(reps);
    const std::uint8_t flags = opt.take();
    o.degrees = flags & 1, o.json = flags & 2, o.header = flags & 4;
    if (flags & 8) o.construction = 0.5;
    o.times = opt.pick(times);
    const std::uint8_t s = opt.take();
    if (s & 1) o.at = "0,0.25,1,100,-1";
    else o.samples = 1 + s % 9;
    o.start_velocity = opt.pick(velocities);
    o.end_velocity = opt.pick(velocities);
    std::FILE* input = fuzz::reading(opt.rest());
    if (!input) return 0;
    char* out_text = nullptr;
    std::size_t out_size = 0;
    std::FILE* out = open_memstream(&out_text, &out_size);
    const int status = cli::run_interpolate(o, input, out, fuzz::null_stream());
    std::fclose(input);
    std::fclose(out);
    fuzz::expect_status(status);
    const std::string_view printed(out_text, out_size);
    if (status == 0 && printed.find("nan") != std::string_view::npos) __builtin_trap();
    std::free(out_text);
    return 0;
}
