#include "svg.hpp"

#include "files.hpp"

#include "numbers.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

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

constexpr double cx = 300, cy = 290, radius = 240;

std::string num(double v) { return format_number(std::round(v * 100) / 100); }

std::string xy(const View& v, const Vec3<double>& p) {
    return num(cx + radius * dot(p, v.r)) + "," + num(cy - radius * dot(p, v.u));
}

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&')
            o += "&amp;";
        else if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else
            o += c;
    }
    return o;
}

}  // namespace

std::string render_svg(const SvgFigure& fig) {
    const View v;
    std::string s;
    s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"820\" viewBox=\"0 0 600 820\" "
         "font-family=\"sans-serif\" font-size=\"13\">\n";
    s += "<rect width=\"600\" height=\"820\" fill=\"white\"/>\n";
    s += "<text x=\"300\" y=\"28\" text-anchor=\"middle\" font-size=\"15\">" + escape(fig.title) + "</text>\n";
    // The sphere, its equator and two meridians, and the world axes.
    s += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(radius) +
        "\" fill=\"#f4f6fa\" stroke=\"#99a\" stroke-width=\"1.2\"/>\n";
    // The half of a great circle facing the viewer (the back half is hidden by the sphere).
    const auto great_circle = [&](const Vec3<double>& a, const Vec3<double>& b) {
        std::string front;
        for (int i = 0; i <= 120; ++i) {
            const double t = 2 * 3.141592653589793 * i / 120;
            const Vec3<double> p = std::cos(t) * a + std::sin(t) * b;
            if (dot(p, v.f) >= 0) front += xy(v, p) + " ";
        }
        return front;
    };
    for (const auto& [a, b] : {std::pair{Vec3<double>{1, 0, 0}, Vec3<double>{0, 1, 0}},
                               std::pair{Vec3<double>{1, 0, 0}, Vec3<double>{0, 0, 1}},
                               std::pair{Vec3<double>{0, 1, 0}, Vec3<double>{0, 0, 1}}})
        s += "<polyline points=\"" + great_circle(a, b) + "\" fill=\"none\" stroke=\"#ccd\" stroke-width=\"0.8\"/>\n";
    const char* names[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        Vec3<double> e{};
        e[i] = 1;
        s += "<line x1=\"" + num(cx) + "\" y1=\"" + num(cy) + "\" x2=\"" + xy(v, e).substr(0, xy(v, e).find(',')) +
            "\" y2=\"" + xy(v, e).substr(xy(v, e).find(',') + 1) + "\" stroke=\"#bbc\" stroke-dasharray=\"3,3\"/>\n";
        const Vec3<double> l = 1.06 * e;
        s += "<text x=\"" + xy(v, l).substr(0, xy(v, l).find(',')) + "\" y=\"" +
            xy(v, l).substr(xy(v, l).find(',') + 1) + "\" fill=\"#889\">" + names[i] + "</text>\n";
    }
    // The path of the body x axis: front half solid, back half dashed.
    std::string run;
    bool run_front = true;
    const auto flush = [&] {
        if (!run.empty())
            s += std::string("<polyline points=\"") + run + "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"" +
                (run_front ? "2.4\"" : "1.4\" stroke-dasharray=\"5,4\" stroke-opacity=\"0.6\"") + "/>\n";
        run.clear();
    };
    for (std::size_t i = 0; i < fig.path.size(); ++i) {
        const bool front = dot(fig.path[i], v.f) >= 0;
        if (front != run_front) {
            if (!run.empty()) run += xy(v, fig.path[i]) + " ";
            flush();
            run_front = front;
            if (i > 0) run += xy(v, fig.path[i - 1]) + " ";
        }
        run += xy(v, fig.path[i]) + " ";
    }
    flush();
    for (std::size_t i = 0; i < fig.keys.size(); ++i) {
        const bool front = dot(fig.keys[i], v.f) >= 0;
        const std::string p = xy(v, fig.keys[i]);
        const std::string x = p.substr(0, p.find(',')), y = p.substr(p.find(',') + 1);
        s += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"5\" fill=\"" + (front ? "#d33" : "white") +
            "\" stroke=\"#d33\" stroke-width=\"1.5\"/>\n";
        s +=
            "<text x=\"" + x + "\" y=\"" + y + "\" dx=\"7\" dy=\"-6\" fill=\"#a22\">" + std::to_string(i) + "</text>\n";
    }
    const SvgConstruction& c = fig.construction;
    for (const auto& arc : c.arcs) {
        std::string pts;
        for (const auto& p : arc) pts += xy(v, p) + " ";
        s += "<polyline class=\"construction\" points=\"" + pts +
            "\" fill=\"none\" stroke=\"#e38a00\" stroke-width=\"1.1\"/>\n";
    }
    for (std::size_t i = 0; i < c.points.size(); ++i) {
        const std::string p = xy(v, c.points[i]);
        const bool last = i + 1 == c.points.size();
        s += "<circle class=\"construction\" cx=\"" + p.substr(0, p.find(',')) + "\" cy=\"" +
            p.substr(p.find(',') + 1) + "\" r=\"" + (last ? "5" : "3") + "\" fill=\"" + (last ? "#e38a00" : "white") +
            "\" stroke=\"#e38a00\"/>\n";
    }
    s += "<text x=\"20\" y=\"555\" fill=\"#555\">path of the body x axis on the unit sphere (solid: near side, "
         "dashed: far side); red: keys</text>\n";
    if (!c.points.empty())
        s += "<text x=\"20\" y=\"572\" fill=\"#b36b00\">orange: " + escape(c.label) +
            ", its controls and intermediate slerps</text>\n";

    // Angular speed over time.
    const double px = 60, py = 590, pw = 510, ph = 190;
    s += "<rect x=\"" + num(px) + "\" y=\"" + num(py) + "\" width=\"" + num(pw) + "\" height=\"" + num(ph) +
        "\" fill=\"none\" stroke=\"#99a\"/>\n";
    if (!fig.times.empty()) {
        const double t0 = fig.times.front(), t1 = fig.times.back();
        double top = 0;
        for (double w : fig.speeds)
            if (std::isfinite(w)) top = std::max(top, w);
        if (!(top > 0)) top = 1;
        std::string pts;
        for (std::size_t i = 0; i < fig.times.size(); ++i) {
            const double x = px + (t1 > t0 ? (fig.times[i] - t0) / (t1 - t0) : 0) * pw;
            const double y = py + ph - (std::isfinite(fig.speeds[i]) ? fig.speeds[i] / top : 0) * ph * 0.92;
            pts += num(x) + "," + num(y) + " ";
        }
        s += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"1.8\"/>\n";
        s += "<text x=\"" + num(px - 6) + "\" y=\"" + num(py + ph * 0.08 + 4) + "\" text-anchor=\"end\">" +
            format_number(top, 3) + "</text>\n";
        s += "<text x=\"" + num(px - 6) + "\" y=\"" + num(py + ph) + "\" text-anchor=\"end\">0</text>\n";
        s += "<text x=\"" + num(px) + "\" y=\"" + num(py + ph + 16) + "\">" + format_number(t0, 4) + "</text>\n";
        s += "<text x=\"" + num(px + pw) + "\" y=\"" + num(py + ph + 16) + "\" text-anchor=\"end\">" +
            format_number(t1, 4) + "</text>\n";
        s +=
            "<text x=\"" + num(px + pw / 2) + "\" y=\"" + num(py + ph + 16) + "\" text-anchor=\"middle\">time</text>\n";
        s += "<text x=\"" + num(px + 8) + "\" y=\"" + num(py + 16) + "\" fill=\"#555\">angular speed |ω| (" +
            escape(fig.speed_unit) + ")</text>\n";
    }
    s += "</svg>\n";
    return s;
}

std::optional<std::string> write_svg_atomically(const std::string& path, const SvgFigure& fig) {
    return write_file_atomically(path, render_svg(fig));
}

}  // namespace orient::cli
