#include "svg.hpp"

#include "files.hpp"
#include "numbers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

namespace orient::cli {

namespace {

// Orthographic view from a direction above and to the side, z up on the page.
struct View {
    Vec3<double> f, r, u;
    View() {
        f = Vec3<double>{1.0, 0.7, 0.55} / norm(Vec3<double>{1.0, 0.7, 0.55});
        r = cross(Vec3<double>{0, 0, 1}, f);
        r = r / norm(r);
        u = cross(f, r);
    }
};

constexpr double width = 600, cx = 300, radius = 240;
constexpr const char* palette[] = {"#1f5fbf", "#d9480f", "#2b8a3e", "#862e9c",
                                   "#0b7285", "#c2255c", "#5c940d", "#495057"};
const char* color(std::size_t i) { return palette[i % std::size(palette)]; }

std::string num(double v) { return format_number(std::round(v * 100) / 100); }

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&')
            o += "&amp;";
        else if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '"')
            o += "&quot;";
        else
            o += c;
    }
    return o;
}

std::size_t code_points(const std::string& s) {
    return std::size_t(
        std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
}

struct Point {
    double x, y;
};

// The view's image of a point of the unit sphere, the sphere's centre at (cx, cy).
Point project(const View& v, double cy, const Vec3<double>& p) {
    return {cx + radius * dot(p, v.r), cy - radius * dot(p, v.u)};
}

std::string xy(const Point& p) { return num(p.x) + "," + num(p.y); }

struct Box {
    double x0, y0, x1, y1;
    [[nodiscard]] bool overlaps(const Box& b) const { return x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1; }
};

enum class Anchor { start, middle, end };

// The box of a text with its baseline at y: one font size high (0.8 above the baseline,
// 0.2 below), `label_width_em` per character wide.
Box text_box(double x, double y, const std::string& text, double size, Anchor a) {
    const double w = label_width_em * size * double(code_points(text));
    const double left = a == Anchor::start ? x : a == Anchor::middle ? x - w / 2 : x - w;
    return {left, y - 0.8 * size, left + w, y + 0.2 * size};
}

// `text` broken at spaces into lines no wider than `max_width` at `size`.
std::vector<std::string> wrap(const std::string& text, double size, double max_width) {
    const std::size_t chars = std::max<std::size_t>(8, std::size_t(max_width / (label_width_em * size)));
    std::vector<std::string> lines;
    std::string line;
    std::size_t at = 0;
    while (at <= text.size()) {
        std::size_t end = text.find(' ', at);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(at, end - at);
        if (!line.empty() && code_points(line) + 1 + code_points(word) > chars) {
            lines.push_back(line);
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        at = end + 1;
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

// The document, with the boxes of the labels drawn so far: a label is only ever placed where it
// overlaps none of them and no solid mark (a key's dot), and where a choice is left, no light
// mark either (a curve's path).
class Canvas {
public:
    std::string s;

    void mark(const Box& b, bool solid) { (solid ? solid_ : light_).push_back(b); }

    // A text at a fixed place (the layout keeps these apart; the tests check it).
    void text(double x, double y, const std::string& t, double size, Anchor a, const std::string& attrs = "") {
        labels_.push_back(text_box(x, y, t, size, a));
        emit(x, y, t, size, a, attrs);
    }

    // A text at the first of `candidates` (x, y, anchor) that overlaps nothing, or else nothing
    // but light marks; false (nothing drawn) when every candidate overlaps a label or solid mark.
    bool place(const std::vector<std::pair<Point, Anchor>>& candidates, const std::string& t, double size,
               const std::string& attrs) {
        for (const bool avoid_light : {true, false})
            for (const auto& [p, a] : candidates) {
                const Box b = text_box(p.x, p.y, t, size, a);
                const auto hit = [&](const std::vector<Box>& boxes) {
                    return std::any_of(boxes.begin(), boxes.end(), [&](const Box& o) { return o.overlaps(b); });
                };
                if (hit(labels_) || hit(solid_) || (avoid_light && hit(light_)) || b.x0 < 0 || b.x1 > width) continue;
                labels_.push_back(b);
                emit(p.x, p.y, t, size, a, attrs);
                return true;
            }
        return false;
    }

private:
    std::vector<Box> labels_, solid_, light_;

    void emit(double x, double y, const std::string& t, double size, Anchor a, const std::string& attrs) {
        s += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) + "\"" +
            (a == Anchor::middle    ? " text-anchor=\"middle\""
                 : a == Anchor::end ? " text-anchor=\"end\""
                                    : "") +
            (attrs.empty() ? "" : " " + attrs) + ">" + escape(t) + "</text>\n";
    }
};

// Candidate places for a label beside a point: right, left, above, below, at growing distances.
std::vector<std::pair<Point, Anchor>> around(Point p) {
    std::vector<std::pair<Point, Anchor>> c;
    for (double d : {8.0, 16.0, 26.0, 40.0, 60.0, 85.0})
        for (const auto& [dx, dy, a] :
             {std::tuple{d, -0.6 * d, Anchor::start}, std::tuple{d, 1.6 * d, Anchor::start},
              std::tuple{-d, -0.6 * d, Anchor::end}, std::tuple{-d, 1.6 * d, Anchor::end},
              std::tuple{0.0, -d, Anchor::middle}, std::tuple{0.0, 1.0 + 2 * d, Anchor::middle}})
            c.push_back({{p.x + dx, p.y + dy}, a});
    return c;
}

// A time axis: maps t in [t0, t1] onto [x, x + w].
struct Axis {
    double t0, t1, x, w;
    [[nodiscard]] double at(double t) const { return x + (t1 > t0 ? (t - t0) / (t1 - t0) : 0) * w; }
};

// The frame of a plot, its time labels, and the key times as dashed lines with their numbers
// above the frame (staggered upwards where they would collide; `rows` rows of room).
void plot_frame(Canvas& c, const Axis& ax, double top, double height, const std::vector<double>& key_times, int rows) {
    c.s += "<rect x=\"" + num(ax.x) + "\" y=\"" + num(top) + "\" width=\"" + num(ax.w) + "\" height=\"" + num(height) +
        "\" fill=\"none\" stroke=\"#99a\"/>\n";
    c.text(ax.x, top + height + 16, format_number(ax.t0, 4), 13, Anchor::start);
    c.text(ax.x + ax.w, top + height + 16, format_number(ax.t1, 4), 13, Anchor::end);
    c.text(ax.x + ax.w / 2, top + height + 16, "time", 13, Anchor::middle);
    for (std::size_t i = 0; i < key_times.size(); ++i) {
        const double t = key_times[i];
        if (!(t >= ax.t0 && t <= ax.t1)) continue;
        const double x = ax.at(t);
        c.s += "<line class=\"key-time\" x1=\"" + num(x) + "\" y1=\"" + num(top) + "\" x2=\"" + num(x) + "\" y2=\"" +
            num(top + height) + "\" stroke=\"#a61e1e\" stroke-opacity=\"0.45\" stroke-dasharray=\"2,3\"/>\n";
        std::vector<std::pair<Point, Anchor>> spots;
        for (int r = 0; r < rows; ++r) spots.push_back({{x, top - 4 - 13.0 * r}, Anchor::middle});
        c.place(spots, std::to_string(i), 11, "class=\"key-time-label\" fill=\"#a61e1e\"");
    }
}

// Wrapped lines of legend text from (x, y) on, each 15 px below the last; the y after them.
double legend(Canvas& c, double x, double y, const std::string& text, const std::string& attrs,
              double max_width = width - 40) {
    for (const std::string& line : wrap(text, 12, max_width)) {
        c.text(x, y, line, 12, Anchor::start, attrs);
        y += 15;
    }
    return y;
}

}  // namespace

std::string render_svg(const SvgFigure& fig) {
    const View v;
    Canvas c;
    double y = 28;
    for (const std::string& line : wrap(fig.title, 14, width - 20)) {
        c.text(width / 2, y, line, 14, Anchor::middle);
        y += 18;
    }
    const double cy = y + 4 + radius;  // below the title and the z axis's label
    const auto project = [&](const View& view, const Vec3<double>& p) { return cli::project(view, cy, p); };
    // The sphere, its equator and two meridians, and the world axes.
    c.s += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(radius) +
        "\" fill=\"#f4f6fa\" stroke=\"#99a\" stroke-width=\"1.2\"/>\n";
    const auto great_circle = [&](const Vec3<double>& a, const Vec3<double>& b) {
        std::string front;  // the half facing the viewer (the sphere hides the back half)
        for (int i = 0; i <= 120; ++i) {
            const double t = 2 * std::numbers::pi * i / 120;
            const Vec3<double> p = std::cos(t) * a + std::sin(t) * b;
            if (dot(p, v.f) >= 0) front += xy(project(v, p)) + " ";
        }
        return front;
    };
    for (const auto& [a, b] : {std::pair{Vec3<double>{1, 0, 0}, Vec3<double>{0, 1, 0}},
                               std::pair{Vec3<double>{1, 0, 0}, Vec3<double>{0, 0, 1}},
                               std::pair{Vec3<double>{0, 1, 0}, Vec3<double>{0, 0, 1}}})
        c.s += "<polyline points=\"" + great_circle(a, b) + "\" fill=\"none\" stroke=\"#ccd\" stroke-width=\"0.8\"/>\n";
    for (int i = 0; i < 3; ++i) {
        Vec3<double> e{};
        e[i] = 1;
        const Point end = project(v, e);
        c.s += "<line x1=\"" + num(cx) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(end.x) + "\" y2=\"" + num(end.y) +
            "\" stroke=\"#bbc\" stroke-dasharray=\"3,3\"/>\n";
    }
    // Each curve's path: front half solid, back half dashed.
    for (std::size_t k = 0; k < fig.curves.size(); ++k) {
        const auto& path = fig.curves[k].path;
        std::string run;
        bool run_front = true;
        const auto flush = [&] {
            if (!run.empty())
                c.s += std::string("<polyline class=\"path\" points=\"") + run + "\" fill=\"none\" stroke=\"" +
                    color(k) + "\" stroke-width=\"" +
                    (run_front ? "2.2\"" : "1.3\" stroke-dasharray=\"5,4\" stroke-opacity=\"0.6\"") + "/>\n";
            run.clear();
        };
        for (std::size_t i = 0; i < path.size(); ++i) {
            const Point p = project(v, path[i]);
            c.mark({p.x - 1.5, p.y - 1.5, p.x + 1.5, p.y + 1.5}, false);
            const bool front = dot(path[i], v.f) >= 0;
            if (front != run_front) {
                if (!run.empty()) run += xy(p) + " ";
                flush();
                run_front = front;
                if (i > 0) run += xy(project(v, path[i - 1])) + " ";
            }
            run += xy(p) + " ";
        }
        flush();
    }
    const SvgConstruction& con = fig.construction;
    for (const auto& arc : con.arcs) {
        std::string pts;
        for (const auto& p : arc) pts += xy(project(v, p)) + " ";
        c.s += "<polyline class=\"construction\" points=\"" + pts +
            "\" fill=\"none\" stroke=\"#e38a00\" stroke-width=\"1.1\"/>\n";
    }
    for (std::size_t i = 0; i < con.points.size(); ++i) {
        const Point p = project(v, con.points[i]);
        const bool last = i + 1 == con.points.size();
        c.mark({p.x - 4, p.y - 4, p.x + 4, p.y + 4}, false);
        c.s += "<circle class=\"construction\" cx=\"" + num(p.x) + "\" cy=\"" + num(p.y) + "\" r=\"" +
            (last ? "5" : "3") + "\" fill=\"" + (last ? "#e38a00" : "white") + "\" stroke=\"#e38a00\"/>\n";
    }
    // The keys, then their numbers where they overlap no other label, key or (if possible) path.
    std::vector<Point> keys;
    for (const auto& k : fig.keys) {
        const Point p = project(v, k);
        keys.push_back(p);
        c.mark({p.x - 6, p.y - 6, p.x + 6, p.y + 6}, true);
        c.s += "<circle class=\"key\" cx=\"" + num(p.x) + "\" cy=\"" + num(p.y) + "\" r=\"5\" fill=\"" +
            (dot(k, v.f) >= 0 ? "#a61e1e" : "white") + "\" stroke=\"#a61e1e\" stroke-width=\"1.5\"/>\n";
    }
    for (std::size_t i = 0; i < keys.size(); ++i)
        c.place(around(keys[i]), std::to_string(i), 13, "class=\"key-label\" fill=\"#a61e1e\"");
    // The world axes' names at their ends, where the keys leave room.
    const char* names[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        Vec3<double> e{};
        e[i] = 1;
        const Point l = project(v, 1.06 * e);
        auto spots = around(l);
        spots.insert(spots.begin(), {{l.x - 4, l.y + 4}, Anchor::start});
        c.place(spots, names[i], 13, "fill=\"#889\"");
    }

    // The legend: what is drawn, each curve's colour, the notes.
    y = cy + radius + 22;
    y = legend(c, 20, y,
               "path of the body x axis on the unit sphere (solid: near side, dashed: far side); dark red dots: keys",
               "fill=\"#555\"");
    for (std::size_t k = 0; k < fig.curves.size(); ++k) {
        c.s += "<line x1=\"20\" y1=\"" + num(y - 4) + "\" x2=\"44\" y2=\"" + num(y - 4) + "\" stroke=\"" + color(k) +
            "\" stroke-width=\"2.4\"/>\n";
        y = legend(c, 52, y, fig.curves[k].label, std::string("fill=\"") + color(k) + "\"", width - 72);
    }
    for (const std::string& note : fig.notes) y = legend(c, 20, y, note, "fill=\"#555\"");
    if (!con.points.empty())
        y = legend(c, 20, y, "orange: " + con.label + ", its controls and intermediate slerps", "fill=\"#b36b00\"");

    // Angular speed over time, the key times marked.
    double t0 = 0, t1 = 0;
    bool any = false;
    for (const auto& cv : fig.curves)
        if (!cv.times.empty()) {
            t0 = any ? std::min(t0, cv.times.front()) : cv.times.front();
            t1 = any ? std::max(t1, cv.times.back()) : cv.times.back();
            any = true;
        }
    const Axis ax{t0, t1, 60, 510};
    const double speed_top = y + 40, speed_height = 190;
    plot_frame(c, ax, speed_top, speed_height, fig.key_times, 3);
    double top = 0;
    for (const auto& cv : fig.curves)
        for (double w : cv.speeds)
            if (std::isfinite(w)) top = std::max(top, w);
    if (!(top > 0)) top = 1;
    for (std::size_t k = 0; k < fig.curves.size(); ++k) {
        const auto& cv = fig.curves[k];
        std::string pts;
        for (std::size_t i = 0; i < cv.times.size(); ++i)
            pts += num(ax.at(cv.times[i])) + "," +
                num(speed_top + speed_height -
                    (std::isfinite(cv.speeds[i]) ? cv.speeds[i] / top : 0) * speed_height * 0.92) +
                " ";
        c.s += "<polyline class=\"speed\" points=\"" + pts + "\" fill=\"none\" stroke=\"" + color(k) +
            "\" stroke-width=\"1.8\"/>\n";
    }
    c.text(ax.x - 6, speed_top + speed_height * 0.08 + 4, format_number(top, 3), 13, Anchor::end);
    c.text(ax.x - 6, speed_top + speed_height, "0", 13, Anchor::end);
    y = speed_top + speed_height + 36;
    y = legend(c, 20, y, "angular speed |ω| (" + fig.speed_unit + ") over time; dashed: the key times, numbered above",
               "fill=\"#555\"");

    // The Euler angles in the chosen convention, near-lock stretches shaded and wraps marked.
    if (!fig.euler_name.empty()) {
        const double etop = y + 40, eh = 220;
        const auto ypos = [&](double a) { return etop + eh / 2 - a / 180 * (eh / 2) * 0.96; };
        for (std::size_t k = 0; k < fig.curves.size(); ++k) {  // shading first, beneath the lines
            const auto& cv = fig.curves[k];
            for (std::size_t i = 0; i + 1 < cv.times.size() && i < cv.near_lock.size(); ++i)
                if (cv.near_lock[i] || cv.near_lock[i + 1])
                    c.s += "<rect class=\"lock\" x=\"" + num(ax.at(cv.times[i])) + "\" y=\"" + num(etop) +
                        "\" width=\"" + num(std::max(0.5, ax.at(cv.times[i + 1]) - ax.at(cv.times[i]))) +
                        "\" height=\"" + num(eh) + "\" fill=\"" + color(k) + "\" fill-opacity=\"0.14\"/>\n";
        }
        plot_frame(c, ax, etop, eh, fig.key_times, 3);
        for (double a : {-180.0, -90.0, 0.0, 90.0, 180.0}) {
            c.s += "<line x1=\"" + num(ax.x) + "\" y1=\"" + num(ypos(a)) + "\" x2=\"" + num(ax.x + ax.w) + "\" y2=\"" +
                num(ypos(a)) + "\" stroke=\"#e3e5ea\"/>\n";
            c.text(ax.x - 6, ypos(a) + 4, format_number(a) + "°", 12, Anchor::end);
        }
        const char* dashes[] = {"", " stroke-dasharray=\"7,3\"", " stroke-dasharray=\"1.5,2.5\""};
        for (std::size_t k = 0; k < fig.curves.size(); ++k) {
            const auto& cv = fig.curves[k];
            for (std::size_t a = 0; a < 3; ++a) {
                std::string run;
                const auto flush = [&] {
                    if (run.find(' ') != run.rfind(' '))  // at least two points
                        c.s += std::string("<polyline class=\"euler\" points=\"") + run + "\" fill=\"none\" stroke=\"" +
                            color(k) + "\" stroke-width=\"1.5\"" + dashes[a] + "/>\n";
                    run.clear();
                };
                for (std::size_t i = 0; i < cv.euler.size() && i < cv.times.size(); ++i) {
                    if (i > 0 && std::abs(cv.euler[i][a] - cv.euler[i - 1][a]) > 180) {
                        flush();  // a wrap past ±180°: break the line, mark the time at the top
                        const double x = ax.at(cv.times[i]);
                        c.s += "<path class=\"wrap\" d=\"M" + num(x - 4) + "," + num(etop + 1) + " L" + num(x + 4) +
                            "," + num(etop + 1) + " L" + num(x) + "," + num(etop + 8) + " Z\" fill=\"" + color(k) +
                            "\"/>\n";
                    }
                    run += num(ax.at(cv.times[i])) + "," + num(ypos(cv.euler[i][a])) + " ";
                }
                flush();
            }
        }
        y = etop + eh + 36;
        y = legend(c, 20, y,
                   fig.euler_name + " angles in degrees: " + fig.euler_axes[0] + " solid, " + fig.euler_axes[1] +
                       " dashed, " + fig.euler_axes[2] + " dotted; shaded: within " + format_number(fig.lock_degrees) +
                       "° of gimbal lock; triangles: an angle wraps past ±180° (its line breaks there)",
                   "fill=\"#555\"");
    }
    const double height = y + 10;
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"" + num(height) + "\" viewBox=\"0 0 600 " +
        num(height) + "\" font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"600\" height=\"" + num(height) +
        "\" fill=\"white\"/>\n" + c.s + "</svg>\n";
}

std::optional<std::string> write_svg_atomically(const std::string& path, const SvgFigure& fig) {
    return write_file_atomically(path, render_svg(fig));
}

}  // namespace orient::cli
