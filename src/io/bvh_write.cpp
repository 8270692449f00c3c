// BVH writer, and conversion between BVH data and a skeleton with a clip.
#include <orient/euler_filter.hpp>
#include <orient/io/bvh.hpp>

#include <charconv>
#include <cmath>
#include <numbers>

namespace orient::io {

namespace {

void put_number(std::string& out, double v, int precision) {
    char buf[64];
    const auto r = precision > 0 ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision)
                                 : std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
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

Quat<double> axis_rotation(BvhChannel c, double degrees) {
    const double h = degrees * (std::numbers::pi / 360.0), s = std::sin(h), w = std::cos(h);
    switch (c) {
        case BvhChannel::x_rotation: return Quat<double>::from_xyzw(s, 0, 0, w);
        case BvhChannel::y_rotation: return Quat<double>::from_xyzw(0, s, 0, w);
        default: return Quat<double>::from_xyzw(0, 0, s, w);
    }
}

bool is_rotation(BvhChannel c) { return c >= BvhChannel::x_rotation; }

}  // namespace

std::string write_bvh(const Bvh& bvh, const BvhWriteOptions& options) {
    Writer w{bvh, options, std::vector<std::vector<std::size_t>>(bvh.joints.size()), {}, {}};
    for (std::size_t j = 0; j < bvh.joints.size(); ++j)
        if (bvh.joints[j].parent >= 0) w.children[static_cast<std::size_t>(bvh.joints[j].parent)].push_back(j);
    w.out = "HIERARCHY\n";
    for (std::size_t j = 0; j < bvh.joints.size(); ++j)
        if (bvh.joints[j].parent < 0) w.joint(j, 0);
    w.out += "MOTION\nFrames: " + std::to_string(bvh.frames) + "\nFrame Time: ";
    put_number(w.out, bvh.frame_time, 0);
    w.out += '\n';
    const std::size_t c = bvh.channel_count();
    for (std::size_t f = 0; f < bvh.frames; ++f) {
        bool first = true;
        for (std::size_t j : w.order) {
            const BvhJoint& b = bvh.joints[j];
            for (std::size_t k = 0; k < b.channels.size(); ++k) {
                if (!first) w.out += ' ';
                first = false;
                put_number(w.out, bvh.motion[f * c + b.first_channel + k], options.precision);
            }
        }
        w.out += '\n';
    }
    return std::move(w.out);
}

std::optional<EulerOrder> rotation_order(const BvhJoint& joint) noexcept {
    Axis axes[3];
    std::size_t n = 0;
    for (BvhChannel c : joint.channels) {
        if (!is_rotation(c)) continue;
        if (n == 3) return std::nullopt;
        axes[n++] = static_cast<Axis>(static_cast<int>(c) - static_cast<int>(BvhChannel::x_rotation));
    }
    if (n != 3) return std::nullopt;
    const EulerOrder o{axes[0], axes[1], axes[2], Frame::intrinsic};
    return o.is_valid() ? std::optional<EulerOrder>(o) : std::nullopt;
}

template <std::floating_point T>
Result<Animation<T>> to_animation(const Bvh& bvh, Interpolation mode) {
    std::vector<anim::RawJoint<T>> raw;
    for (const BvhJoint& j : bvh.joints)
        raw.push_back({j.name, j.parent, Vec3<T>{T(j.offset.x), T(j.offset.y), T(j.offset.z)}, Quat<T>::identity()});
    auto skeleton = anim::Skeleton<T>::create(raw);
    if (!skeleton) return skeleton.error();
    const std::size_t frames = bvh.frames, c = bvh.channel_count();
    if (frames > 1 && !(bvh.frame_time > 0))
        return Error{ErrorCode::invalid_argument, "the frame time is 0 with " + std::to_string(frames) + " frames", 0, 0};
    if (bvh.motion.size() != frames * c)
        return Error{ErrorCode::invalid_argument, "the motion data does not have frames × channels values", 0, 0};
    if (frames < 2 && mode != Interpolation::step) mode = Interpolation::linear;  // one key: nothing to smooth
    std::vector<T> times(frames);
    for (std::size_t f = 0; f < frames; ++f) times[f] = T(double(f) * bvh.frame_time);
    std::vector<anim::JointTracks<T>> tracks(bvh.joints.size());
    std::vector<Quat<T>> q(frames);
    std::vector<Vec3<T>> p(frames);
    for (std::size_t j = 0; j < bvh.joints.size() && frames > 0; ++j) {
        const BvhJoint& b = bvh.joints[j];
        bool rotates = false, moves = false;
        for (BvhChannel ch : b.channels) (is_rotation(ch) ? rotates : moves) = true;
        const auto joint_error = [&](const Error& e) {
            return Error{e.code, "joint '" + b.name + "': " + e.message, 0, 0};
        };
        for (std::size_t f = 0; f < frames; ++f) {
            Quat<double> r = Quat<double>::identity();
            Vec3<double> t = b.offset;
            for (std::size_t k = 0; k < b.channels.size(); ++k) {
                const double v = bvh.motion[f * c + b.first_channel + k];
                switch (b.channels[k]) {
                    case BvhChannel::x_position: t.x = v; break;
                    case BvhChannel::y_position: t.y = v; break;
                    case BvhChannel::z_position: t.z = v; break;
                    default: r = r * axis_rotation(b.channels[k], v); break;
                }
            }
            q[f] = Quat<T>::from_xyzw(T(r.x), T(r.y), T(r.z), T(r.w));
            p[f] = Vec3<T>{T(t.x), T(t.y), T(t.z)};
        }
        if (rotates) {
            auto track = RotationTrack<T>::create(times, q, mode);
            if (!track) return joint_error(track.error());
            tracks[j].rotation = std::move(track).value();
        }
        if (moves) {
            auto track = anim::TranslationTrack<T>::create(times, p, anim::value_interpolation(mode));
            if (!track) return joint_error(track.error());
            tracks[j].translation = std::move(track).value();
        }
    }
    const T duration = frames > 0 ? times.back() : T(0);
    auto clip = anim::Clip<T>::create(*skeleton, duration, std::move(tracks));
    if (!clip) return clip.error();
    return Animation<T>{std::move(skeleton).value(), std::move(clip).value(), bvh.frame_time};
}

template <std::floating_point T>
Result<Bvh> to_bvh(const Bvh& like, const anim::Clip<T>& clip, const BvhFromClipOptions& options) {
    if (clip.joint_count() != like.joints.size())
        return Error{ErrorCode::invalid_argument,
                     "the clip has " + std::to_string(clip.joint_count()) + " joints, the hierarchy " +
                         std::to_string(like.joints.size()),
                     0, 0};
    const auto count = anim::frame_count(clip.duration(), options.fps);
    if (!count)
        return Error{ErrorCode::invalid_argument, "the frame rate must be positive and finite, for at most 10⁸ frames", 0, 0};
    if (!options.joint_orders.empty() && options.joint_orders.size() != like.joints.size())
        return Error{ErrorCode::invalid_argument,
                     std::to_string(options.joint_orders.size()) + " joint orders for " +
                         std::to_string(like.joints.size()) + " joints",
                     0, 0};
    const auto order_of = [&](std::size_t j) -> std::optional<EulerOrder> {
        if (!options.joint_orders.empty() && options.joint_orders[j]) return options.joint_orders[j];
        return options.order;
    };
    for (std::size_t j = 0; j < like.joints.size(); ++j) {
        const auto o = order_of(j);
        if (o && (!o->is_valid() || o->is_proper() || o->frame != Frame::intrinsic))
            return Error{ErrorCode::invalid_argument,
                         "joint '" + like.joints[j].name + "': BVH channels take an intrinsic Tait–Bryan order (such as ZXY), not " +
                             to_string(*o) + (o->is_proper() ? " (BVH names each axis's channel once)" : ""),
                         0, 0};
    }
    Bvh out;
    out.frame_time = 1.0 / options.fps;
    bool animated = false;
    for (std::size_t j = 0; j < clip.joint_count(); ++j)
        animated = animated || clip.joint(j).rotation || clip.joint(j).translation;
    // A clip with nothing animated and no duration (a hierarchy-only file) has no frames.
    out.frames = !animated && clip.duration() == T(0) ? 0 : *count;
    std::size_t channel = 0;
    std::vector<EulerOrder> orders(like.joints.size());
    for (std::size_t j = 0; j < like.joints.size(); ++j) {
        const BvhJoint& b = like.joints[j];
        BvhJoint n{b.name, b.parent, b.offset, {}, b.end_sites, channel};
        bool rotates = clip.joint(j).rotation.has_value(), moves = clip.joint(j).translation.has_value();
        for (BvhChannel ch : b.channels) (is_rotation(ch) ? rotates : moves) = true;
        if (moves) n.channels = {BvhChannel::x_position, BvhChannel::y_position, BvhChannel::z_position};
        if (rotates) {
            const EulerOrder o = order_of(j).value_or(rotation_order(b).value_or(euler_order::ZXY));
            orders[j] = o;
            for (int k = 0; k < 3; ++k)
                n.channels.push_back(static_cast<BvhChannel>(int(BvhChannel::x_rotation) + int(o.axis(k))));
        }
        channel += n.channels.size();
        out.joints.push_back(std::move(n));
    }
    const std::size_t c = channel;
    out.motion.assign(out.frames * c, 0.0);
    anim::ClipSampler<T> sampler(clip);
    anim::Pose<T> pose;
    pose.rotations.resize(clip.joint_count());
    pose.translations.resize(clip.joint_count());
    pose.scalars.resize(clip.scalars().size());
    std::vector<std::vector<EulerAngles<double>>> angles(like.joints.size());
    for (std::size_t f = 0; f < out.frames; ++f) {
        sampler.sample(T(double(f) / options.fps), pose);
        for (std::size_t j = 0; j < out.joints.size(); ++j) {
            const BvhJoint& n = out.joints[j];
            std::size_t k = n.first_channel;
            if (!n.channels.empty() && !is_rotation(n.channels.front())) {
                const Vec3<T>& t = pose.translations[j];
                out.motion[f * c + k++] = double(t.x), out.motion[f * c + k++] = double(t.y),
                                   out.motion[f * c + k++] = double(t.z);
            }
            if (k < n.first_channel + n.channels.size()) {
                const Quat<T>& r = pose.rotations[j];
                const Quat<double> rd = Quat<double>::from_xyzw(double(r.x), double(r.y), double(r.z), double(r.w));
                angles[j].push_back(to_euler(rd, orders[j]).euler);
            }
        }
        if (options.progress) options.progress(double(f + 1) / double(out.frames));
    }
    for (std::size_t j = 0; j < out.joints.size(); ++j) {
        if (angles[j].empty()) continue;
        if (options.filter_euler) {
            std::vector<EulerAngles<double>> filtered(angles[j].size());
            euler_filter<double>(angles[j], filtered);
            angles[j] = std::move(filtered);
        }
        const std::size_t k = out.joints[j].first_channel + out.joints[j].channels.size() - 3;
        constexpr double deg = 180.0 / std::numbers::pi;
        for (std::size_t f = 0; f < out.frames; ++f) {
            const EulerAngles<double>& e = angles[j][f];
            out.motion[f * c + k] = e.angles[0] * deg, out.motion[f * c + k + 1] = e.angles[1] * deg,
                               out.motion[f * c + k + 2] = e.angles[2] * deg;
        }
    }
    return out;
}

template Result<Animation<float>> to_animation(const Bvh&, Interpolation);
template Result<Animation<double>> to_animation(const Bvh&, Interpolation);
template Result<Bvh> to_bvh(const Bvh&, const anim::Clip<float>&, const BvhFromClipOptions&);
template Result<Bvh> to_bvh(const Bvh&, const anim::Clip<double>&, const BvhFromClipOptions&);

}  // namespace orient::io
