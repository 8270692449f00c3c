#include "files.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace orient::cli {

std::optional<std::string> write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
    std::vector<std::string> temps;
    const auto cleanup = [&] {
        for (const auto& t : temps) std::remove(t.c_str());
    };
    for (const auto& [path, content] : files) {
        const std::string tmp = path + ".tmp-orient";
        std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
        if (!o) {
            const std::string why = std::strerror(errno);
            cleanup();
            return "cannot write " + path + " (" + why + ")";
        }
        temps.push_back(tmp);
        o.write(content.data(), static_cast<std::streamsize>(content.size()));
        o.close();
        if (!o) {
            const std::string why = std::strerror(errno);
            cleanup();
            return "cannot write " + path + " (" + why + ")";
        }
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        std::error_code ec;
        std::filesystem::rename(temps[i], files[i].first, ec);
        if (ec) {
            cleanup();
            return "cannot replace " + files[i].first + ": " + ec.message();
        }
    }
    return std::nullopt;
}

std::optional<std::string> read_file(const std::string& path, std::string& content) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "cannot open the file (" + std::string(std::strerror(errno)) + ")";
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) return "reading the file failed";
    content = ss.str();
    return std::nullopt;
}

Progress::Progress(std::string label) : label_(std::move(label)), active_(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { done(); }

void Progress::done() {
    if (shown_) std::fprintf(stderr, "\r%*s\r", static_cast<int>(label_.size() + 40), "");
    shown_ = false;
    active_ = false;
}

void Progress::update(double fraction) {
    if (!active_) return;
    const int pct = static_cast<int>(fraction * 100 + 0.5);
    if (pct == last_) return;
    last_ = pct;
    shown_ = true;
    const int filled = pct * 30 / 100;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(30, ' ');
    std::fprintf(stderr, "\r%s [%s] %3d%%", label_.c_str(), bar.c_str(), pct);
    std::fflush(stderr);
}

}  // namespace orient::cli
