#pragma once
// Running one of the command line's subcommands on text in memory: its standard input from a
// string, its standard output and error captured (docs/web.md).

#include <cstdio>
#include <cstdlib>
#include <string>

namespace orient::web {

// The outcome of one run: the exit status, standard output and standard error.
struct Run {
    int status = 0;
    std::string out, err;
};

// A FILE* writing into memory, and its text once closed.
class Capture {
public:
    Capture() : file_(open_memstream(&data_, &size_)) {}
    Capture(const Capture&) = delete;
    Capture& operator=(const Capture&) = delete;
    ~Capture() {
        if (file_) std::fclose(file_);
        std::free(data_);
    }
    [[nodiscard]] std::FILE* file() const { return file_; }
    std::string take() {
        std::fclose(file_);
        file_ = nullptr;
        return data_ ? std::string(data_, size_) : std::string();
    }

private:
    char* data_ = nullptr;
    std::size_t size_ = 0;
    std::FILE* file_;
};

// Runs a subcommand, `run(in, out, err)`, with `input` as its standard input.
template <class F>
inline Run run_on(std::string input, F run) {
    Capture out, err;
    std::FILE* in = fmemopen(input.data(), input.size(), "r");
    if (!in || !out.file() || !err.file()) {
        if (in) std::fclose(in);
        return {2, "", "orient: could not open a memory stream\n"};
    }
    Run r;
    r.status = run(in, out.file(), err.file());
    std::fclose(in);
    r.out = out.take(), r.err = err.take();
    return r;
}

}  // namespace orient::web
