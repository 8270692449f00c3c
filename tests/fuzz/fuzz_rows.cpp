// libFuzzer target for `orient convert`'s row reader (tools/orient/convert.cpp): the first bytes
// choose the input representation (every one, other tools' too), the output list and the
// options (--degrees, --csv, --header, --keep, --columns, --on-error, --json, ...); the rest is
// standard input. It must finish with a documented status, and a run that reports no error
// and does not ask for NaN rows must not print a NaN or an infinity.
#include "fuzz_support.hpp"

#include "../../tools/orient/convert.hpp"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace orient;
    fuzz::Options opt{data, size};
    static const char* const reps[] = {"wxyz", "quat", "xyzw", "matrix", "axis-angle", "rotvec", "mrp",
                                       "euler:ZYX", "euler:xyz", "euler:XZX", "euler:zyz", "ros:rpy",
                                       "aerospace", "threejs:YXZ", "blender:XYZ", "maya:zxy", "unity",
                                       "unreal", "glm", "eigen", "euler:XXY", "bogus"};
    static const char* const outs[] = {"wxyz", "matrix,rotvec", "euler:ZYX,axis-angle", "mrp,xyzw,unity",
                                       "euler:zxz,ros:rpy,maya:xyz", "unreal,aerospace,threejs:ZYX"};
    static const char* const errors[] = {"skip", "nan", "fail", "bogus"};
    static const char* const columns[] = {"", "", "1-4", "2,3,4,5", "3-", "9-1", "1,1,1"};
    cli::ConvertOptions o;
    o.from = opt.pick(reps);
    o.to = opt.pick(outs);
    const std::uint8_t flags = opt.take();
    o.degrees = flags & 1, o.csv = flags & 2, o.header = flags & 4, o.json = flags & 8;
    o.canonical = flags & 16, o.orthonormalize = flags & 32, o.line_numbers = flags & 64;
    o.quiet_lock = flags & 128;
    o.on_error = opt.pick(errors);
    o.keep = opt.take() % 4;
    o.columns = opt.pick(columns);
    if (opt.take() % 3 == 0) o.lock_degrees = 1.0;
    const std::string_view in = opt.rest();
    std::FILE* input = fuzz::reading(in);
    if (!input) return 0;
    char* out_text = nullptr;
    std::size_t out_size = 0;
    std::FILE* out = open_memstream(&out_text, &out_size);
    char* err_text = nullptr;
    std::size_t err_size = 0;
    std::FILE* err = open_memstream(&err_text, &err_size);
    const int status = cli::run_convert(o, input, out, err);
    std::fclose(input);
    std::fclose(out);
    std::fclose(err);
    fuzz::expect_status(status);
    const std::string_view printed(out_text, out_size), errors_printed(err_text, err_size);
    // No NaN passed off as a result: without --on-error nan, and without an error reported,
    // every number printed is finite.
    if (status == 0 && o.on_error != "nan" && errors_printed.find("error") == std::string_view::npos &&
        (printed.find("nan") != std::string_view::npos || printed.find("inf") != std::string_view::npos) &&
        in.find("nan") == std::string_view::npos && in.find("inf") == std::string_view::npos &&
        in.find("NAN") == std::string_view::npos && in.find("INF") == std::string_view::npos && o.keep == 0)
        __builtin_trap();
    std::free(out_text);
    std::free(err_text);
    return 0;
}
