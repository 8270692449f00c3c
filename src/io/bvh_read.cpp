// BVH reader: a small lexer that tracks line and column, a recursive-descent parser for the
// hierarchy (depth-limited), and a line-oriented reader for the motion.
#include <orient/io/bvh.hpp>

#include <algorithm>
#include <orient/detail/charconv.hpp>

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace orient::io {

namespace {

constexpr std::size_t max_depth = 256;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
               return lower(x) == lower(y);
           });
}

// What the user sees of a token: quoted, control characters escaped, long ones cut.
std::string shown(std::string_view t) {
    std::string s = "'";
    for (char c : t.substr(0, 40)) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            static const char hex[] = "0123456789abcdef";
            s += "\\x";
            s += hex[(static_cast<unsigned char>(c) >> 4) & 0xf];
            s += hex[static_cast<unsigned char>(c) & 0xf];
        } else {
            s += c;
        }
    }
    if (t.size() > 40) s += "…";
    s += "'";
    return s;
}

// Half a unit in the last digit of a decimal number as written ("0.033333" → 5e-7, "1e-2" →
// 5e-3): how far the value it stands for may be from it, when it was rounded to that text.
double half_unit_in_last_digit(std::string_view t) {
    const std::size_t e = t.find_first_of("eE");
    const std::string_view mantissa = t.substr(0, e);
    const std::size_t dot = mantissa.find('.');
    const long decimals = dot == std::string_view::npos ? 0 : long(mantissa.size() - dot - 1);
    long exponent = 0;
    if (e != std::string_view::npos) {
        std::string_view x = t.substr(e + 1);
        if (!x.empty() && x.front() == '+') x.remove_prefix(1);
        std::from_chars(x.data(), x.data() + x.size(), exponent);
    }
    return 0.5 * std::pow(10.0, double(exponent - decimals));
}

struct Token {
    std::string_view text;
    std::size_t line = 0, column = 0;
};

class Lexer {
public:
    explicit Lexer(std::string_view text) : text_(text) {}

    // The next whitespace-separated token (empty text at the end).
    Token next() {
        skip_space(true);
        Token t{{}, line_, column_};
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_])) advance();
        t.text = text_.substr(start, pos_ - start);
        return t;
    }
    Token peek() {
        Lexer copy = *this;
        return copy.next();
    }
    // The rest of the current line, trimmed (for joint names, which may contain spaces).
    Token rest_of_line() {
        skip_space(false);
        Token t{{}, line_, column_};
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') advance();
        std::string_view s = text_.substr(start, pos_ - start);
        while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
        t.text = s;
        return t;
    }
    // The tokens of the next non-blank line; false at the end of the text.
    bool next_line(std::vector<Token>& out, std::size_t& line) {
        out.clear();
        for (;;) {
            if (pos_ >= text_.size()) return false;
            line = line_;
            while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') {
                if (is_space(text_[pos_])) {
                    advance();
                    continue;
                }
                Token t{{}, line_, column_};
                const std::size_t start = pos_;
                while (pos_ < text_.size() && !is_space(text_[pos_])) advance();
                t.text = text_.substr(start, pos_ - start);
                out.push_back(t);
            }
            if (pos_ < text_.size()) advance();  // the line end
            if (!out.empty()) return true;
        }
    }
    [[nodiscard]] std::size_t line() const { return line_; }
    [[nodiscard]] std::size_t column() const { return column_; }

private:
    void advance() {
        const char c = text_[pos_++];
        if (c == '\n' || (c == '\r' && (pos_ >= text_.size() || text_[pos_] != '\n'))) {
            ++line_;
            column_ = 1;
        } else if (c != '\r') {
            ++column_;
        }
    }
    void skip_space(bool newlines) {
        while (pos_ < text_.size() && is_space(text_[pos_]) &&
               (newlines || (text_[pos_] != '\n' && text_[pos_] != '\r')))
            advance();
    }
    std::string_view text_;
    std::size_t pos_ = 0, line_ = 1, column_ = 1;
};

class Parser {
public:
    Parser(std::string_view text, std::string_view source, const BvhReadOptions& options)
        : lex_(text), source_(source), options_(options), text_size_(text.size()) {}

    Result<BvhReadResult> run() {
        if (auto e = expect_keyword("HIERARCHY")) return *e;
        Token t = lex_.peek();
        if (!iequals(t.text, "ROOT")) return error(t, "expected ROOT, found " + found(t));
        while (iequals(lex_.peek().text, "ROOT")) {
            lex_.next();
            if (auto e = joint(-1, 0)) return *e;
        }
        if (auto e = expect_keyword("MOTION")) return *e;
        if (auto e = motion()) return *e;
        return BvhReadResult{std::move(bvh_), std::move(warnings_)};
    }

private:
    Error error(const Token& t, const std::string& what) const {
        return Error{ErrorCode::parse_error, what, t.line, t.column};
    }
    static std::string found(const Token& t) { return t.text.empty() ? "the end of the file" : shown(t.text); }
    std::optional<Error> expect_keyword(std::string_view k) {
        const Token t = lex_.next();
        if (!iequals(t.text, k)) return error(t, "expected " + std::string(k) + ", found " + found(t));
        return std::nullopt;
    }
    std::optional<Error> number(double& out, const char* what) {
        const Token t = lex_.next();
        return parse_number(t, out, what);
    }
    std::optional<Error> parse_number(const Token& t, double& out, const char* what) const {
        std::string_view s = t.text;
        if (!s.empty() && s.front() == '+') s.remove_prefix(1);
        const char* end = s.data() + s.size();
        const auto [ptr, ec] = detail::from_chars_double(s.data(), end, out);
        if (s.empty() || ec == std::errc::invalid_argument || ptr != end || (s.front() == '-' && s.size() == 1))
            return error(t, std::string("expected ") + what + ", found " + found(t));
        if (ec == std::errc::result_out_of_range || !std::isfinite(out))
            return error(t, std::string(what) + " " + shown(t.text) + " is out of range or not finite");
        return std::nullopt;
    }
    std::optional<Error> vec3(Vec3<double>& v) {
        for (double* c : {&v.x, &v.y, &v.z})
            if (auto e = number(*c, "an OFFSET coordinate")) return e;
        return std::nullopt;
    }

    std::optional<Error> joint(int parent, std::size_t depth) {
        const Token name = lex_.rest_of_line();
        if (name.text.empty()) return error(name, "the joint has no name");
        if (depth >= max_depth) return error(name, "joints nested more than " + std::to_string(max_depth) + " deep");
        BvhJoint j;
        j.name = std::string(name.text);
        j.parent = parent;
        j.first_channel = channel_count_;
        const std::size_t index = bvh_.joints.size();
        bvh_.joints.push_back(j);
        const Token open = lex_.next();
        if (open.text != "{")
            return error(open, "expected '{' after joint " + shown(name.text) + ", found " + found(open));
        bool have_offset = false, have_channels = false;
        for (;;) {
            const Token t = lex_.next();
            if (t.text == "}") return std::nullopt;
            if (t.text.empty() || iequals(t.text, "MOTION") || iequals(t.text, "ROOT"))
                // Reported where the brace opened: that is where the reader must look.
                return error(open,
                             "the '{' of joint " + shown(name.text) + " is not closed: " + found(t) + " at line " +
                                 std::to_string(t.line) +
                                 " comes first (a '}' is missing in this joint or in one inside it)");
            if (iequals(t.text, "OFFSET")) {
                if (have_offset) return error(t, "second OFFSET in joint " + shown(name.text));
                have_offset = true;
                Vec3<double> o;
                if (auto e = vec3(o)) return e;
                bvh_.joints[index].offset = o;
            } else if (iequals(t.text, "CHANNELS")) {
                if (have_channels) return error(t, "second CHANNELS in joint " + shown(name.text));
                if (index + 1 != bvh_.joints.size())
                    return error(t, "CHANNELS of joint " + shown(name.text) + " must come before its child joints");
                have_channels = true;
                if (auto e = channels(bvh_.joints[index])) return e;
            } else if (iequals(t.text, "JOINT")) {
                if (auto e = joint(static_cast<int>(index), depth + 1)) return e;
            } else if (iequals(t.text, "End")) {
                const Token site = lex_.next();
                if (!iequals(site.text, "Site")) return error(site, "expected Site after End, found " + found(site));
                const Token b = lex_.next();
                if (b.text != "{") return error(b, "expected '{' after End Site, found " + found(b));
                if (auto e = expect_keyword("OFFSET")) return e;
                Vec3<double> o;
                if (auto e = vec3(o)) return e;
                const Token c = lex_.next();
                if (c.text != "}") return error(c, "expected '}' to close the End Site, found " + found(c));
                bvh_.joints[index].end_sites.push_back(o);
            } else {
                return error(t,
                             "expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint " + shown(name.text) +
                                 ", found " + found(t));
            }
        }
    }

    std::optional<Error> channels(BvhJoint& j) {
        const Token t = lex_.next();
        std::size_t n = 0;
        const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), n);
        if (t.text.empty() || ec != std::errc() || ptr != t.text.data() + t.text.size() || n > 6)
            return error(t, "expected a channel count from 0 to 6, found " + found(t));
        static constexpr std::string_view names[] = {"Xposition", "Yposition", "Zposition",
                                                     "Xrotation", "Yrotation", "Zrotation"};
        for (std::size_t k = 0; k < n; ++k) {
            const Token c = lex_.next();
            std::size_t which = 6;
            for (std::size_t m = 0; m < 6; ++m)
                if (iequals(c.text, names[m])) which = m;
            if (which == 6)
                return error(c,
                             "expected a channel name (Xposition … Zrotation), found " + found(c) + " (" +
                                 std::to_string(n) + " channels declared)");
            const auto ch = static_cast<BvhChannel>(which);
            if (std::find(j.channels.begin(), j.channels.end(), ch) != j.channels.end())
                return error(c, "channel " + shown(c.text) + " appears twice in joint " + shown(j.name));
            j.channels.push_back(ch);
        }
        channel_count_ += n;
        return std::nullopt;
    }

    std::optional<Error> motion() {
        // "Frames:" N  (also "Frames :" and "Frames: N" split differently)
        Token t = lex_.next();
        if (iequals(t.text, "Frames")) {
            const Token colon = lex_.next();
            if (colon.text != ":") return error(colon, "expected ':' after Frames, found " + found(colon));
        } else if (!iequals(t.text, "Frames:")) {
            return error(t, "expected 'Frames:', found " + found(t));
        }
        const Token count = lex_.next();
        std::size_t declared = 0;
        {
            const auto [ptr, ec] = std::from_chars(count.text.data(), count.text.data() + count.text.size(), declared);
            if (count.text.empty() || ec != std::errc() || ptr != count.text.data() + count.text.size())
                return error(count, "expected the number of frames, found " + found(count));
        }
        t = lex_.next();
        if (!iequals(t.text, "Frame")) return error(t, "expected 'Frame Time:', found " + found(t));
        t = lex_.next();
        if (iequals(t.text, "Time")) {
            const Token colon = lex_.next();
            if (colon.text != ":") return error(colon, "expected ':' after Frame Time, found " + found(colon));
        } else if (!iequals(t.text, "Time:")) {
            return error(t, "expected 'Frame Time:', found " + found(t));
        }
        const Token ft = lex_.next();
        if (auto e = parse_number(ft, bvh_.frame_time, "the frame time")) return e;
        if (bvh_.frame_time < 0) return error(ft, "the frame time " + shown(ft.text) + " is negative");
        bvh_.frame_time_resolution = half_unit_in_last_digit(ft.text);

        const std::size_t c = channel_count_;
        // Reserve by what the text can hold, not by what the header claims.
        bvh_.motion.reserve(std::min(declared * c, text_size_ / 2 + 1));
        std::vector<Token> line;
        std::size_t lineno = 0, frames = 0;
        // Lenient: a last line cut short (a file truncated mid-write) is dropped with a warning;
        // a short line with more lines after it is an error all the same.
        std::optional<Token> cut;
        std::size_t cut_values = 0;
        const auto wrong_count = [&](const Token& at, std::size_t values, std::size_t frame) {
            return error(at, "frame " + std::to_string(frame) + " has " + std::to_string(values) +
                                 " values, but the hierarchy declares " + std::to_string(c) + " channels");
        };
        while (lex_.next_line(line, lineno)) {
            if (cut) return wrong_count(*cut, cut_values, frames + 1);
            if (frames == declared) {
                if (!options_.lenient_frame_count)
                    return error(line.front(),
                                 "more motion lines than 'Frames: " + std::to_string(declared) +
                                     "' declares (this would be frame " + std::to_string(frames + 1) +
                                     "; --lenient, or BvhReadOptions::lenient_frame_count, accepts them)");
            }
            if (line.size() != c) {
                const Token& at = line.size() > c ? line[c] : line.back();
                if (options_.lenient_frame_count && line.size() < c) {
                    cut = at, cut_values = line.size();
                    continue;
                }
                return wrong_count(at, line.size(), frames + 1);
            }
            for (const Token& v : line) {
                double x = 0;
                if (auto e = parse_number(v, x, "a motion value")) return e;
                bvh_.motion.push_back(x);
            }
            ++frames;
        }
        if (cut)
            warnings_.push_back(std::string(source_) + ":" + std::to_string(cut->line) + ": warning: frame " +
                                std::to_string(frames + 1) + " is cut short (" + std::to_string(cut_values) + " of " +
                                std::to_string(c) + " values): dropped");
        if (frames != declared) {
            const std::string what = "'Frames: " + std::to_string(declared) + "' but the file has " +
                std::to_string(frames) + " motion lines";
            if (!options_.lenient_frame_count)
                return error(count,
                             what +
                                 " (truncated or extra lines; --lenient, or BvhReadOptions::lenient_frame_count, "
                                 "accepts them)");
            warnings_.push_back(std::string(source_) + ":" + std::to_string(count.line) + ": warning: " + what +
                                "; using " + std::to_string(frames));
        }
        bvh_.frames = frames;
        return std::nullopt;
    }

    Lexer lex_;
    std::string_view source_;
    BvhReadOptions options_;
    std::size_t text_size_;
    std::size_t channel_count_ = 0;
    Bvh bvh_;
    std::vector<std::string> warnings_;
};

}  // namespace

Result<BvhReadResult> read_bvh(std::string_view text, std::string_view source, const BvhReadOptions& options) {
    Parser p(text, source, options);
    return p.run();
}

Result<BvhReadResult> read_bvh_file(const std::string& path, const BvhReadOptions& options) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return Error{ErrorCode::io_error, "cannot read the file: it is a directory", 0, 0};
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Error{ErrorCode::io_error,
                     "cannot open the file for reading (" + std::string(std::strerror(errno)) + ")", 0, 0};
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad())
        return Error{ErrorCode::io_error, "reading the file failed (" + std::string(std::strerror(errno)) + ")", 0, 0};
    const std::string text = ss.str();
    return read_bvh(text, path, options);
}

}  // namespace orient::io
