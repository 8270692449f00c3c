#pragma once
// Writing output files safely: each through a temporary beside it, renamed into place only
// once complete, so an existing file is never replaced by a partial one. And a progress bar
// for long jobs, shown only on a terminal.

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace orient::cli {

/// Writes every (path, bytes) pair: all temporaries first, then the renames. On failure
/// nothing is replaced and the message says what failed.
std::optional<std::string> write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

inline std::optional<std::string> write_file_atomically(const std::string& path, std::string content) {
    return write_files_atomically({{path, std::move(content)}});
}

/// The whole of a file, or the error message.
std::optional<std::string> read_file(const std::string& path, std::string& content);

/// "label [#####     ]  45%" on stderr, redrawn in place; silent when stderr is not a terminal.
class Progress {
public:
    explicit Progress(std::string label);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void update(double fraction);
    /// Clears the bar, so that what is printed next starts a clean line.
    void done();

private:
    std::string label_;
    bool shown_ = false, active_ = false;
    int last_ = -1;
};

}  // namespace orient::cli
