// A BVH as a skeleton with a clip, and a clip written back as BVH motion (io/bvh_animation.hpp).
#include <orient/euler_filter.hpp>
#include <orient/io/bvh_animation.hpp>

#include <cmath>
#include <numbers>

namespace orient::io {

namespace {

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

template <std::floating_point T>
Result<Animation<T>> to_animation(const Bvh& bvh, Interpolation mode) {
    std::vector<anim::RawJoint<T>> raw;
    for (const BvhJoint& j : bvh.joints)
        raw.push_back({j.name, j.parent, Vec3<T>{T(j.offset.x), T(j.offset.y), T(j.offset.z)}, Quat<T>::identity()});
    auto skeleton = anim::Skeleton<T>::create(raw);
    if (!skeleton) return skeleton.error();
    const std::size_t frames = bvh.frames, c = bvh.channel_count();
    if (frames > 1 && !(bvh.frame_time > 0))
        return Error{ErrorCode::invalid_argument, "the frame time is 0 with " + std::to_string(frames) + " frames", 0,
                     0};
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
                const double v = bvh.value(f, b.first_channel + k);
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
    return Animation<T>{std::move(skeleton).value(), std::move(clip).value(), bvh.frame_time,
                        frames > 1 ? double(frames - 1) * bvh.frame_time_resolution : 0.0};
}

template <std::floating_point T>
Bvh bvh_hierarchy(const anim::Skeleton<T>& skeleton) {
    Bvh out;
    out.frames = 0;
    std::size_t channel = 0;
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        BvhJoint n;
        n.name = skeleton.name(j);
        for (char& c : n.name)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '_';
        n.parent = skeleton.parent(j);
        const Vec3<T>& t = skeleton.rest(j).translation;
        n.offset = {double(t.x), double(t.y), double(t.z)};
        if (n.parent < 0) n.channels = {BvhChannel::x_position, BvhChannel::y_position, BvhChannel::z_position};
        for (BvhChannel c : {BvhChannel::z_rotation, BvhChannel::x_rotation, BvhChannel::y_rotation})
            n.channels.push_back(c);
        n.first_channel = channel;
        channel += n.channels.size();
        out.joints.push_back(std::move(n));
    }
    return out;
}

namespace {

std::optional<EulerOrder> order_of(const BvhFromClipOptions& options, std::size_t j) {
    if (!options.joint_orders.empty() && options.joint_orders[j]) return options.joint_orders[j];
    return options.order;
}

// The orders `options` asks for, checked against `like` before any work is done.
std::optional<Error> check_orders(const Bvh& like, const BvhFromClipOptions& options) {
    if (!options.joint_orders.empty() && options.joint_orders.size() != like.joints.size())
        return Error{ErrorCode::invalid_argument,
                     std::to_string(options.joint_orders.size()) + " joint orders for " +
                         std::to_string(like.joints.size()) + " joints",
                     0, 0};
    for (std::size_t j = 0; j < like.joints.size(); ++j) {
        const auto o = order_of(options, j);
        if (o && (!o->is_valid() || o->is_proper() || o->frame != Frame::intrinsic))
            return Error{ErrorCode::invalid_argument,
                         "joint '" + like.joints[j].name +
                             "': BVH channels take an intrinsic Tait–Bryan order (such as ZXY), not " + to_string(*o) +
                             (o->is_proper() ? " (BVH names each axis's channel once)" : ""),
                         0, 0};
    }
    return std::nullopt;
}

std::optional<Error> check_joints(const Bvh& like, std::size_t joints) {
    if (joints == like.joints.size()) return std::nullopt;
    return Error{
        ErrorCode::invalid_argument,
        "the motion has " + std::to_string(joints) + " joints, the hierarchy " + std::to_string(like.joints.size()), 0,
        0};
}

// The BVH of the first `written` of `frames` (orders and joint count checked): a joint has
// position channels where `like` has them or `moves[j]`, rotation channels where `like` has
// them or `rotates[j]`.
template <std::floating_point T>
Bvh write_frames(const Bvh& like, const anim::BakedClip<T>& frames, std::size_t written,
                 const std::vector<bool>& rotates, const std::vector<bool>& moves, const BvhFromClipOptions& options) {
    Bvh out;
    out.frame_time = frames.frame_time;
    // At the frame time of `like`, its precision too (the Frame Time is written as it was read).
    if (frames.frame_time == like.frame_time) out.frame_time_resolution = like.frame_time_resolution;
    out.frames = written;
    std::size_t channel = 0;
    std::vector<EulerOrder> orders(like.joints.size());
    for (std::size_t j = 0; j < like.joints.size(); ++j) {
        const BvhJoint& b = like.joints[j];
        BvhJoint n{b.name, b.parent, b.offset, {}, b.end_sites, channel};
        bool rotation = rotates[j], position = moves[j];
        for (BvhChannel ch : b.channels) (is_rotation(ch) ? rotation : position) = true;
        if (position) n.channels = {BvhChannel::x_position, BvhChannel::y_position, BvhChannel::z_position};
        if (rotation) {
            orders[j] = order_of(options, j).value_or(rotation_order(b).value_or(euler_order::ZXY));
            for (int k = 0; k < 3; ++k)
                n.channels.push_back(static_cast<BvhChannel>(int(BvhChannel::x_rotation) + int(orders[j].axis(k))));
        }
        channel += n.channels.size();
        out.joints.push_back(std::move(n));
    }
    out.motion.assign(out.frames * channel, 0.0);
    std::vector<EulerAngles<double>> angles(out.frames), filtered(out.frames);
    constexpr double deg = 180.0 / std::numbers::pi;
    for (std::size_t j = 0; j < out.joints.size(); ++j) {
        const BvhJoint& n = out.joints[j];
        std::size_t k = n.first_channel;
        if (!n.channels.empty() && !is_rotation(n.channels.front())) {
            for (std::size_t f = 0; f < out.frames; ++f) {
                const Vec3<T>& t = frames.translation(f, j);
                out.value(f, k) = double(t.x), out.value(f, k + 1) = double(t.y), out.value(f, k + 2) = double(t.z);
            }
            k += 3;
        }
        if (k == n.first_channel + n.channels.size()) continue;
        for (std::size_t f = 0; f < out.frames; ++f) {
            const Quat<T>& r = frames.rotation(f, j);
            angles[f] =
                to_euler(Quat<double>::from_xyzw(double(r.x), double(r.y), double(r.z), double(r.w)), orders[j]).euler;
        }
        if (options.filter_euler) {
            euler_filter<double>(angles, filtered);
            angles.swap(filtered);
        }
        for (std::size_t f = 0; f < out.frames; ++f)
            for (std::size_t a = 0; a < 3; ++a) out.value(f, k + a) = angles[f].angles[a] * deg;
    }
    return out;
}

}  // namespace

template <std::floating_point T>
Result<Bvh> to_bvh(const Bvh& like, const anim::Clip<T>& clip, const BvhFromClipOptions& options) {
    if (auto e = check_joints(like, clip.joint_count())) return *e;
    if (auto e = check_orders(like, options)) return *e;
    auto baked = anim::bake(clip, options.bake);
    if (!baked) return baked.error();
    std::vector<bool> rotates(clip.joint_count()), moves(clip.joint_count());
    bool animated = false;
    for (std::size_t j = 0; j < clip.joint_count(); ++j) {
        rotates[j] = clip.joint(j).rotation.has_value(), moves[j] = clip.joint(j).translation.has_value();
        animated = animated || rotates[j] || moves[j];
    }
    // A clip with nothing animated and no duration (a hierarchy-only file) has no frames.
    const std::size_t written = !animated && clip.duration() == T(0) ? 0 : baked->frames;
    return write_frames(like, *baked, written, rotates, moves, options);
}

template <std::floating_point T>
Result<Bvh> to_bvh(const Bvh& like, const anim::BakedClip<T>& frames, const BvhFromClipOptions& options) {
    if (auto e = check_joints(like, frames.joints)) return *e;
    if (auto e = check_orders(like, options)) return *e;
    const std::vector<bool> none(frames.joints, false);
    return write_frames(like, frames, frames.frames, none, none, options);
}

template Bvh bvh_hierarchy(const anim::Skeleton<float>&);
template Bvh bvh_hierarchy(const anim::Skeleton<double>&);
template Result<Animation<float>> to_animation(const Bvh&, Interpolation);
template Result<Animation<double>> to_animation(const Bvh&, Interpolation);
template Result<Bvh> to_bvh(const Bvh&, const anim::Clip<float>&, const BvhFromClipOptions&);
template Result<Bvh> to_bvh(const Bvh&, const anim::Clip<double>&, const BvhFromClipOptions&);
template Result<Bvh> to_bvh(const Bvh&, const anim::BakedClip<float>&, const BvhFromClipOptions&);
template Result<Bvh> to_bvh(const Bvh&, const anim::BakedClip<double>&, const BvhFromClipOptions&);

}  // namespace orient::io
