#pragma once
// Running the `orient` executable in the CLI tests: its exit status and outputs, and reading
// them back.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace orient::test {

struct Outcome {
    int status = -1;
    std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// `orient ARGS` (a shell command line) with `input` as its standard input, in the working
/// directory `cwd` (empty: the test's own).
inline Outcome run(const std::string& args, const std::string& input = "", const std::string& cwd = "") {
    static int counter = 0;
    const auto dir = std::filesystem::temp_directory_path() /
        ("orient_cli_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
    { std::ofstream(dir / "in", std::ios::binary) << input; }
    const std::string cmd = (cwd.empty() ? std::string() : "cd '" + cwd + "' && ") + "'" + ORIENT_BIN + "' " + args +
        " < '" + (dir / "in").string() + "' > '" + (dir / "out").string() + "' 2> '" + (dir / "err").string() + "'";
    const int rc = std::system(cmd.c_str());
    Outcome r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(dir / "out");
    r.err = slurp(dir / "err");
    std::filesystem::remove_all(dir);
    return r;
}

/// A BVH file of the project's data/bvh/.
inline std::string data(const std::string& name) { return std::string(ORIENT_SOURCE_DIR) + "/data/bvh/" + name; }

/// A path in this test process's scratch directory (created).
inline std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("orient_cli_files_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / name;
}

inline std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> v;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
}

inline std::vector<double> numbers(const std::string& line) {
    std::vector<double> v;
    std::istringstream in(line);
    for (double d; in >> d;) v.push_back(d);
    return v;
}

}  // namespace orient::test
