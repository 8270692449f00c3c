#pragma once
// Variants of BVH files for the invariant tests, the Python suite and the fuzzers' seed corpora
// (docs/design.md, "Invariants over generated variants"): from one file, the same motion with
// its Frame Time written with 1 to 9 significant digits at every common rate, CRLF or LF line
// ends, tabs, trailing blanks, and 1, 2 or 10⁴ frames. The text of the hierarchy and of each
// value is kept; only what the variant names changes. One generator for every consumer:
// tests/cli/test_variants.cpp calls it, tools/bvh_variants.cpp writes its files for Python and
// the fuzzers.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace orient::test {

/// One generated file: its text, a name that says what was varied ("cmu_walk.ft120-3"), and
/// the figures the variant was made to have.
struct BvhVariant {
    std::string name;
    std::string base;  ///< the file it was made from
    std::string kind;  ///< "frame-time", "crlf", "lf", "tabs", "trailing-blanks", "frames"
    std::string text;
    std::string frame_time_text;  ///< as written in the variant
    double rate = 0;  ///< the rate the Frame Time was written for (frame-time variants), else 0
    std::size_t frames = 0;  ///< motion lines in the variant
};

/// The rates of the frame-time variants (29.97 is NTSC's 30000/1001).
inline const std::vector<double>& variant_rates() {
    static const std::vector<double> r{8, 10, 24, 25, 30000.0 / 1001, 30, 50, 60, 100, 120, 125, 240};
    return r;
}

namespace detail_variants {

// A BVH text cut into the part up to and including "MOTION"'s line, the Frames and Frame Time
// lines' values, and the motion lines (without their line ends).
struct Parts {
    std::string head;  // through the MOTION line and its end
    std::string frames_label = "Frames:", time_label = "Frame Time:";
    std::string time_text;
    std::vector<std::string> lines;
    std::string eol = "\n";
    bool ok = false;
};

inline std::string trim(std::string_view s) {
    std::size_t a = 0, b = s.size();
    while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
    while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
    return std::string(s.substr(a, b - a));
}

inline Parts split(const std::string& text) {
    Parts p;
    const std::size_t m = text.find("MOTION");
    if (m == std::string::npos) return p;
    std::size_t nl = text.find('\n', m);
    if (nl == std::string::npos) return p;
    p.head = text.substr(0, nl + 1);
    if (nl > 0 && text[nl - 1] == '\r') p.eol = "\r\n";
    std::vector<std::string> rest;
    std::size_t at = nl + 1;
    while (at < text.size()) {
        std::size_t e = text.find('\n', at);
        if (e == std::string::npos) e = text.size();
        rest.push_back(text.substr(at, e - at));
        at = e + 1;
    }
    std::size_t k = 0;
    const auto next_nonblank = [&] {
        while (k < rest.size() && trim(rest[k]).empty()) ++k;
        return k < rest.size();
    };
    if (!next_nonblank() || trim(rest[k]).rfind("Frames:", 0) != 0) return p;
    ++k;
    if (!next_nonblank()) return p;
    const std::string ft = trim(rest[k]);
    if (ft.rfind("Frame Time:", 0) != 0) return p;
    p.time_text = trim(ft.substr(11));
    ++k;
    for (; k < rest.size(); ++k) {
        const std::string t = trim(rest[k]);
        if (!t.empty()) p.lines.push_back(t);
    }
    p.ok = true;
    return p;
}

inline std::string join(const Parts& p, const std::vector<std::string>& lines, const std::string& time_text,
                        const std::string& eol) {
    std::string head = p.head;
    if (eol != p.eol) {  // the hierarchy's line ends too
        std::string h;
        for (std::size_t i = 0; i < head.size(); ++i) {
            if (head[i] == '\r') continue;
            if (head[i] == '\n') h += eol;
            else h += head[i];
        }
        head = h;
    }
    std::string out = head + "Frames: " + std::to_string(lines.size()) + eol + "Frame Time: " + time_text + eol;
    for (const std::string& l : lines) out += l + eol;
    return out;
}

inline std::string significant(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

}  // namespace detail_variants

/// Every variant of the BVH `text` (called `base`), in a fixed order: the Frame Time at each
/// of `variant_rates()` with 1 to 9 significant digits (distinct texts only), CRLF and LF, tabs
/// between values, trailing blanks on every line, and the motion cut to 1 and 2 frames or
/// repeated to `long_frames` (when not 0). None for a text without a MOTION section.
inline std::vector<BvhVariant> bvh_variants(const std::string& base, const std::string& text,
                                            std::size_t long_frames = 10000) {
    using namespace detail_variants;
    const Parts p = split(text);
    std::vector<BvhVariant> out;
    if (!p.ok) return out;
    const auto add = [&](std::string name, std::string kind, const std::vector<std::string>& lines,
                         const std::string& time, const std::string& eol, double rate) {
        out.push_back({base + "." + name, base, std::move(kind), join(p, lines, time, eol), time, rate, lines.size()});
    };
    for (double rate : variant_rates()) {
        std::vector<std::string> seen;
        for (int d = 1; d <= 9; ++d) {
            const std::string t = significant(1 / rate, d);
            if (std::find(seen.begin(), seen.end(), t) != seen.end()) continue;
            seen.push_back(t);
            add("ft" + significant(rate, 5) + "-" + std::to_string(d), "frame-time", p.lines, t, p.eol, rate);
        }
    }
    add("crlf", "crlf", p.lines, p.time_text, "\r\n", 0);
    add("lf", "lf", p.lines, p.time_text, "\n", 0);
    std::vector<std::string> tabs, blanks;
    for (const std::string& l : p.lines) {
        std::string t;
        bool space = false;
        for (char c : l) {
            if (c == ' ' || c == '\t') {
                space = true;
                continue;
            }
            if (space && !t.empty()) t += '\t';
            space = false;
            t += c;
        }
        tabs.push_back(t);
        blanks.push_back(l + " \t ");
    }
    add("tabs", "tabs", tabs, p.time_text, p.eol, 0);
    add("trailing-blanks", "trailing-blanks", blanks, p.time_text + " ", p.eol, 0);
    if (!p.lines.empty()) {
        for (std::size_t n : {std::size_t(1), std::size_t(2), long_frames}) {
            if (n == 0) continue;
            std::vector<std::string> lines;
            for (std::size_t k = 0; k < n; ++k) lines.push_back(p.lines[k % p.lines.size()]);
            add("frames" + std::to_string(n), "frames", lines, p.time_text, p.eol, 0);
        }
    }
    return out;
}

/// The BVH files the variants are made from: every readable .bvh of `folders` (the project's
/// data/bvh and, when present, ../shared/data/bvh) whose name does not say it is malformed
/// (`bad_`, `truncated_`, `short_`), sorted by name. Each as (name, text).
inline std::vector<std::pair<std::string, std::string>> variant_sources(const std::vector<std::string>& folders) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string& f : folders) {
        if (!std::filesystem::is_directory(f)) continue;
        std::vector<std::filesystem::path> files;
        for (const auto& e : std::filesystem::directory_iterator(f))
            if (e.path().extension() == ".bvh") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& path : files) {
            const std::string stem = path.stem().string();
            if (stem.rfind("bad_", 0) == 0 || stem.rfind("truncated_", 0) == 0 || stem.rfind("short_", 0) == 0)
                continue;
            std::ifstream in(path, std::ios::binary);
            std::stringstream s;
            s << in.rdbuf();
            out.emplace_back(stem, s.str());
        }
    }
    return out;
}

}  // namespace orient::test
