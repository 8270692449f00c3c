// A BVH as a skeleton with a clip, and a clip written back as BVH motion (io/bvh_animation.hpp).
#include <orient/euler_filter.hpp>
#include <orient/io/bvh_animation.hpp>

#include <algorithm>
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
    if (frames < 2 && mode != Interpolation::step) mode = Interpolation::slerp;  // one key: nothing to smooth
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

namespace {

template <std::floating_point T>
Bvh bvh_hierarchy_with(const anim::Skeleton<T>& skeleton, const anim::Clip<T>* clip) {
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
        if (n.parent < 0 || (clip && j < clip->joint_count() && clip->joint(j).translation))
            n.channels = {BvhChannel::x_position, BvhChannel::y_position, BvhChannel::z_position};
        for (BvhChannel c : {BvhChannel::z_rotation, BvhChannel::x_rotation, BvhChannel::y_rotation})
            n.channels.push_back(c);
        n.first_channel = channel;
        channel += n.channels.size();
        out.joints.push_back(std::move(n));
    }
    return out;
}

}  // namespace

template <std::floating_point T>
Bvh bvh_hierarchy(const anim::Skeleton<T>& skeleton) {
    return bvh_hierarchy_with<T>(skeleton, nullptr);
}

template <std::floating_point T>
Bvh bvh_hierarchy(const anim::Skeleton<T>& skeleton, const anim::Clip<T>& clip) {
    return bvh_hierarchy_with(skeleton, &clip);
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

// A joint's rotation channels as a Tait–Bryan order to compute their angles in: its own three,
// or its one or two extended by the axes it lacks (YX: YXZ, whose third angle must then be 0 for
// the rotation to fit the two channels). None for no rotation channels, or an axis repeated.
std::optional<EulerOrder> channel_order(const BvhJoint& b) {
    Axis axes[3];
    int n = 0;
    for (BvhChannel ch : b.channels) {
        if (!is_rotation(ch)) continue;
        if (n == 3) return std::nullopt;
        axes[n++] = static_cast<Axis>(int(ch) - int(BvhChannel::x_rotation));
    }
    if (n == 0) return std::nullopt;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < i; ++k)
            if (axes[i] == axes[k]) return std::nullopt;
    for (int a = 0; n < 3 && a < 3; ++a)
        if (std::find(axes, axes + n, static_cast<Axis>(a)) == axes + n) axes[n++] = static_cast<Axis>(a);
    return EulerOrder{axes[0], axes[1], axes[2], Frame::intrinsic};
}

// The BVH of the first `written` of `frames` (orders and joint count checked). A joint for which
// no order is asked keeps `like`'s channels, in their order (one or two rotation channels,
// positions among the rotations), where they can carry its motion; otherwise, and where an order
// is asked, it has position channels x, y, z (where `like` has any or `moves[j]`) and three
// rotation channels in the order (where `like` has any or `rotates[j]`). When the frames are
// `like`'s own (its frame time and count), each frame's angles are, of the triples that denote
// its rotation (2π shifts, the alternate solution, the split at gimbal lock), the one nearest to
// `like`'s at that frame: a conversion that changes nothing writes the file's own values back.
template <std::floating_point T>
Bvh write_frames(const Bvh& like, const anim::BakedClip<T>& frames, std::size_t written,
                 const std::vector<bool>& rotates, const std::vector<bool>& moves, const BvhFromClipOptions& options) {
    Bvh out;
    out.frame_time = frames.frame_time;
    // At the frame time of `like`, its precision too (the Frame Time is written as it was read).
    if (frames.frame_time == like.frame_time) out.frame_time_resolution = like.frame_time_resolution;
    out.frames = written;
    const bool aligned =
        frames.frame_time == like.frame_time && written == like.frames && like.motion.size() == like.frames * like.channel_count();
    constexpr double deg = 180.0 / std::numbers::pi;

    // Per joint: its order, its Euler angles per frame, and whether like's channels can carry them.
    const std::size_t J = like.joints.size();
    std::vector<EulerOrder> orders(J);
    std::vector<std::vector<EulerAngles<double>>> angles(J);
    std::vector<bool> own_layout(J, false), rotation(J, false), position(J, false);
    std::vector<EulerAngles<double>> filtered(written);
    for (std::size_t j = 0; j < J; ++j) {
        const BvhJoint& b = like.joints[j];
        rotation[j] = rotates[j], position[j] = moves[j];
        for (BvhChannel ch : b.channels) (is_rotation(ch) ? rotation[j] : position[j]) = true;
        const auto asked = order_of(options, j);
        const auto own = channel_order(b);
        own_layout[j] = !asked && (own || !rotation[j]);
        orders[j] = asked ? *asked : own.value_or(rotation_order(b).value_or(intrinsic::ZXY));
        if (!rotation[j]) continue;
        // The reference angles of like's frame f, in `orders[j]` (0 for an axis like lacks).
        std::size_t refs[3] = {0, 0, 0};
        int have = 0;
        for (std::size_t k = 0; k < b.channels.size(); ++k)
            if (is_rotation(b.channels[k])) refs[have++] = b.first_channel + k;
        const bool reference = aligned && own && orders[j] == *own;
        auto& a = angles[j];
        a.resize(written);
        for (std::size_t f = 0; f < written; ++f) {
            const Quat<T>& r = frames.rotation(f, j);
            a[f] = to_euler(Quat<double>::from_xyzw(double(r.x), double(r.y), double(r.z), double(r.w)), orders[j]).euler;
            if (reference) {
                EulerAngles<double> ref{{0, 0, 0}, orders[j]};
                for (int i = 0; i < have; ++i) ref.angles[std::size_t(i)] = like.value(f, refs[i]) / deg;
                const EulerAngles<double> pair[2] = {ref, a[f]};
                EulerAngles<double> nearest[2];
                euler_filter<double>(pair, nearest);
                a[f] = nearest[1];
            }
        }
        if (options.filter_euler) {
            euler_filter<double>(a, filtered);
            a.swap(filtered);
        }
        // One or two channels carry the rotation only where the angles they lack are 0.
        if (own_layout[j] && have < 3)
            for (std::size_t f = 0; f < written && own_layout[j]; ++f)
                for (int i = have; i < 3; ++i) own_layout[j] = own_layout[j] && std::fabs(a[f].angles[std::size_t(i)]) <= 1e-12;
    }
    // Where like lacks a position channel, the translation must stay at the offset.
    for (std::size_t j = 0; j < J; ++j) {
        if (!own_layout[j] || !position[j]) continue;
        const BvhJoint& b = like.joints[j];
        bool has[3] = {false, false, false};
        for (BvhChannel ch : b.channels)
            if (!is_rotation(ch)) has[int(ch)] = true;
        const double offset[3] = {b.offset.x, b.offset.y, b.offset.z};
        for (std::size_t f = 0; f < written && own_layout[j]; ++f) {
            const Vec3<T>& t = frames.translation(f, j);
            const double v[3] = {double(t.x), double(t.y), double(t.z)};
            for (int i = 0; i < 3; ++i) own_layout[j] = own_layout[j] && (has[i] || v[i] == offset[i]);
        }
    }

    std::size_t channel = 0;
    for (std::size_t j = 0; j < J; ++j) {
        const BvhJoint& b = like.joints[j];
        BvhJoint n{b.name, b.parent, b.offset, {}, b.end_sites, channel};
        if (own_layout[j]) {
            n.channels = b.channels;
        } else {
            if (position[j]) n.channels = {BvhChannel::x_position, BvhChannel::y_position, BvhChannel::z_position};
            if (rotation[j])
                for (int k = 0; k < 3; ++k)
                    n.channels.push_back(static_cast<BvhChannel>(int(BvhChannel::x_rotation) + int(orders[j].axis(k))));
        }
        channel += n.channels.size();
        out.joints.push_back(std::move(n));
    }
    out.motion.assign(out.frames * channel, 0.0);
    for (std::size_t j = 0; j < J; ++j) {
        const BvhJoint& n = out.joints[j];
        int next_angle = 0;
        for (std::size_t k = 0; k < n.channels.size(); ++k) {
            const BvhChannel ch = n.channels[k];
            const int angle = is_rotation(ch) ? next_angle++ : -1;
            for (std::size_t f = 0; f < out.frames; ++f) {
                const Vec3<T>& t = frames.translation(f, j);
                double v = 0;
                switch (ch) {
                    case BvhChannel::x_position: v = double(t.x); break;
                    case BvhChannel::y_position: v = double(t.y); break;
                    case BvhChannel::z_position: v = double(t.z); break;
                    default: v = angles[j][f].angles[std::size_t(angle)] * deg; break;
                }
                out.value(f, n.first_channel + k) = v;
            }
        }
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
template Bvh bvh_hierarchy(const anim::Skeleton<float>&, const anim::Clip<float>&);
template Bvh bvh_hierarchy(const anim::Skeleton<double>&, const anim::Clip<double>&);
template Result<Animation<float>> to_animation(const Bvh&, Interpolation);
template Result<Animation<double>> to_animation(const Bvh&, Interpolation);
template Result<Bvh> to_bvh(const Bvh&, const anim::Clip<float>&, const BvhFromClipOptions&);
template Result<Bvh> to_bvh(const Bvh&, const anim::Clip<double>&, const BvhFromClipOptions&);
template Result<Bvh> to_bvh(const Bvh&, const anim::BakedClip<float>&, const BvhFromClipOptions&);
template Result<Bvh> to_bvh(const Bvh&, const anim::BakedClip<double>&, const BvhFromClipOptions&);

}  // namespace orient::io
