#include "common.hpp"

#include "numbers.hpp"

#include <orient/anim/skeleton.hpp>

#include <filesystem>

namespace orient::cli {

void report(std::FILE* err, std::string_view where, const Error& e) {
    const std::string w = where.empty() ? std::string("orient") : std::string(where);
    if (e.line > 0)
        std::fprintf(err, "%s:%zu:%zu: error: %s\n", w.c_str(), e.line, e.column, e.message.c_str());
    else
        std::fprintf(err, "%s: error: %s\n", w.c_str(), e.message.c_str());
}

void report(std::FILE* err, std::string_view where, std::string_view message) {
    report(err, where, Error{ErrorCode::invalid_argument, std::string(message), 0, 0});
}

std::vector<std::string> split_list(std::string_view text, char sep) {
    std::vector<std::string> items;
    for (;;) {
        const std::size_t at = text.find(sep);
        items.emplace_back(text.substr(0, at));
        if (at == std::string_view::npos) return items;
        text.remove_prefix(at + 1);
    }
}

std::filesystem::path beside_executable(std::string_view relative) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ((ec ? fs::path("bin") : exe.parent_path()) / ".." / relative).lexically_normal();
}

std::string refuse_overwrite(const std::string& output, const std::vector<std::string>& inputs, bool force) {
    if (force) return {};
    namespace fs = std::filesystem;
    for (const std::string& in : inputs) {
        std::error_code ec;
        const bool same = fs::exists(output, ec) ? fs::equivalent(output, in, ec)
                                                 : fs::weakly_canonical(output, ec) == fs::weakly_canonical(in, ec);
        if (same && !ec) return "is also the input " + in + ": refusing to write over it (--force to allow)";
    }
    return {};
}

}  // namespace orient::cli

namespace orient::cli {

std::string unknown_joint(std::string_view name, std::string_view where, const std::vector<std::string>& names) {
    std::string m = "no joint called '" + printable(name) + "' in " + std::string(where);
    const auto close = anim::similar_names(names, name);
    for (std::size_t k = 0; k < close.size(); ++k) m += (k ? ", '" : "; the closest: '") + printable(close[k]) + "'";
    return m;
}

}  // namespace orient::cli
