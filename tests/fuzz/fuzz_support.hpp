#pragma once
// What the libFuzzer targets share: the first bytes of an input choose the options (so that one
// corpus file is one whole invocation), the rest is the input; the tool's streams go to memory
// or to /dev/null; a scratch directory of this process for files.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace orient::fuzz {

/// Bytes of the input as options: `take()` consumes one (0 once they run out).
struct Options {
    const std::uint8_t* data;
    std::size_t size, used = 0;
    std::uint8_t take() { return used < size ? data[used++] : 0; }
    template <class T, std::size_t N>
    const T& pick(const T (&list)[N]) {
        return list[take() % N];
    }
    [[nodiscard]] std::string_view rest() const {
        return {reinterpret_cast<const char*>(data + used), size - used};
    }
};

/// A stream reading `text` (fmemopen cannot open an empty buffer: an empty file then).
inline std::FILE* reading(std::string_view text) {
    if (text.empty()) return std::tmpfile();
    return fmemopen(const_cast<char*>(text.data()), text.size(), "r");
}

inline std::FILE* null_stream() {
    static std::FILE* f = std::fopen("/dev/null", "w");
    return f;
}

/// This process's scratch folder (created once).
inline const std::filesystem::path& scratch() {
    static const std::filesystem::path p = [] {
        auto d = std::filesystem::temp_directory_path() / ("orient_fuzz_" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return p;
}

/// The tool's exit status must be one it documents: 0 (done), 1 (a file could not be read or
/// written) or 2 (bad input or usage); anything else is a defect.
inline void expect_status(int status) {
    if (status != 0 && status != 1 && status != 2) __builtin_trap();
}

}  // namespace orient::fuzz
