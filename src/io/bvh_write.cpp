// BVH writer: the hierarchy depth first, tab-indented, and the motion in the shortest text
// that reads back exactly (or to a given precision).
#include <orient/io/bvh.hpp>

#include <orient/detail/charconv.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace orient::io {

namespace {

void put_number(std::string& out, double v, int precision) {
    char buf[64];
    const auto r = precision > 0 ? detail::to_chars_general(buf, buf + sizeof buf, v, precision)
                                 : detail::to_chars_shortest(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

// The Frame Time as text that reads back as the same double with the same resolution
// (`Bvh::frame_time_resolution`, half a unit in its last digit): a time read as "0.010000"
// is written with its six decimals, not as "0.01" (whose resolution, 0.005 s, would be another
// file's). Without a resolution, or where the decimals do not give the same double back, the
// shortest exact text.
void put_frame_time(std::string& out, double t, double resolution) {
    if (resolution > 0 && std::isfinite(t)) {
        const double d = std::round(-std::log10(2 * resolution));
        if (d >= 0 && d <= 20 && std::fabs(0.5 * std::pow(10.0, -d) / resolution - 1) < 1e-6) {
            char buf[64];
            const int n = std::snprintf(buf, sizeof buf, "%.*f", int(d), t);
            double back = 0;
            if (n > 0 && n < int(sizeof buf) && detail::from_chars_double(buf, buf + n, back).ec == std::errc{} &&
                back == t) {
                out.append(buf, std::size_t(n));
                return;
            }
        }
    }
    put_number(out, t, 0);
}

struct Writer {
    const Bvh& bvh;
    const BvhWriteOptions& options;
    std::vector<std::vector<std::size_t>> children;
    std::vector<std::size_t> order;  // joints in the order written (depth first)
    std::string out;

    void indent(std::size_t depth) { out.append(depth, '\t'); }
    void offset(const Vec3<double>& o) {
        out += "OFFSET";
        for (double c : {o.x, o.y, o.z}) out += ' ', put_number(out, c, 0);
        out += '\n';
    }
    void joint(std::size_t j, std::size_t depth) {
        order.push_back(j);
        const BvhJoint& b = bvh.joints[j];
        indent(depth);
        out += depth == 0 ? "ROOT " : "JOINT ";
        out += b.name;
        out += '\n';
        indent(depth);
        out += "{\n";
        indent(depth + 1);
        offset(b.offset);
        indent(depth + 1);
        out += "CHANNELS " + std::to_string(b.channels.size());
        for (BvhChannel c : b.channels) out += ' ', out += to_string(c);
        out += '\n';
        for (std::size_t c : children[j]) joint(c, depth + 1);
        for (const Vec3<double>& e : b.end_sites) {
            indent(depth + 1);
            out += "End Site\n";
            indent(depth + 1);
            out += "{\n";
            indent(depth + 2);
            offset(e);
            indent(depth + 1);
            out += "}\n";
        }
        indent(depth);
        out += "}\n";
    }
};

}  // namespace

std::string write_bvh(const Bvh& bvh, const BvhWriteOptions& options) {
    Writer w{bvh, options, std::vector<std::vector<std::size_t>>(bvh.joints.size()), {}, {}};
    for (std::size_t j = 0; j < bvh.joints.size(); ++j)
        if (bvh.joints[j].parent >= 0) w.children[static_cast<std::size_t>(bvh.joints[j].parent)].push_back(j);
    w.out = "HIERARCHY\n";
    for (std::size_t j = 0; j < bvh.joints.size(); ++j)
        if (bvh.joints[j].parent < 0) w.joint(j, 0);
    w.out += "MOTION\nFrames: " + std::to_string(bvh.frames) + "\nFrame Time: ";
    put_frame_time(w.out, bvh.frame_time, bvh.frame_time_resolution);
    w.out += '\n';
    for (std::size_t f = 0; f < bvh.frames; ++f) {
        bool first = true;
        for (std::size_t j : w.order) {
            const BvhJoint& b = bvh.joints[j];
            for (std::size_t k = 0; k < b.channels.size(); ++k) {
                if (!first) w.out += ' ';
                first = false;
                put_number(w.out, bvh.value(f, b.first_channel + k), options.precision);
            }
        }
        w.out += '\n';
    }
    return std::move(w.out);
}

}  // namespace orient::io
