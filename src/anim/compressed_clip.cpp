// Error-bounded clip compression (anim/compressed_clip.hpp, docs/animation.md "Compression").
// The frames (the clip baked at a fixed rate) are cut into segments of L frames that share
// their boundary frame. In each segment every animated channel (a joint's rotation, as the
// x, y, z of its w ≥ 0 quaternion with w rebuilt, or its translation) is range-reduced — its
// per-component minimum and extent in the segment — and quantised at b bits per component,
// b = 0 … 16, or kept as float32 where no b is enough. The bits are chosen greedily, leaves
// first, each channel at the fewest bits that keep every virtual vertex of every joint within
// the bound at every frame and every midpoint of the segment (the range reduction of
// Frechette's ACL and Unreal's per-track bit rates; object-space vertex error as in ACL).
// Whatever the search does, the bound is verified on the final choice before it is kept, so
// the guarantee is a measurement, not an estimate.
#include <orient/anim/compressed_clip.hpp>
#include <orient/interpolate.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace orient::anim {

namespace {

using V3 = Vec3<double>;

// The error of one sample: the largest distance between a joint's virtual vertices (at
// `distance` along its x, y and z axes) under the reference and the decoded transforms.
double vertex_error(const Transform<double>& a, const Transform<double>& b, double distance) {
    double e = norm(a.translation - b.translation);
    for (int axis = 0; axis < 3; ++axis) {
        V3 p{0, 0, 0};
        (axis == 0 ? p.x : axis == 1 ? p.y : p.z) = distance;
        e = std::max(e, norm((a.translation + rotate(a.rotation, p)) - (b.translation + rotate(b.rotation, p))));
    }
    return e;
}

std::uint32_t read_bits(const std::vector<std::uint8_t>& data, std::size_t offset, unsigned bits) noexcept {
    std::uint32_t v = 0;
    for (unsigned i = 0; i < bits; ++i, ++offset)
        v |= ((unsigned(data[offset >> 3]) >> (offset & 7u)) & 1u) << i;
    return v;
}

void write_bits(std::vector<std::uint8_t>& data, std::size_t offset, unsigned bits, std::uint32_t v) {
    for (unsigned i = 0; i < bits; ++i, ++offset) {
        if ((offset >> 3) >= data.size()) data.push_back(0);
        if ((v >> i) & 1u) data[offset >> 3] = std::uint8_t(unsigned(data[offset >> 3]) | (1u << (offset & 7u)));
    }
}

// One component quantised at `bits` within [lo, lo + extent], and back.
std::uint32_t quantise(float x, float lo, float extent, unsigned bits) noexcept {
    if (bits == 0 || !(extent > 0)) return 0;
    const double levels = double((1u << bits) - 1u);
    const double q = std::nearbyint((double(x) - lo) / extent * levels);
    return std::uint32_t(std::clamp(q, 0.0, levels));
}
float dequantise(std::uint32_t q, float lo, float extent, unsigned bits) noexcept {
    if (bits == 0) return lo + 0.5f * extent;
    return float(double(lo) + double(q) / double((1u << bits) - 1u) * extent);
}

// A segment's range of one component, from its 255ths of the clip's range.
inline void segment_range(const float* clip_range, const std::uint8_t lo_q[3], const std::uint8_t extent_q[3], int a,
                          float& lo, float& extent) noexcept {
    const float step = clip_range[3 + a] / 255.0f;
    lo = clip_range[a] + float(lo_q[a]) * step;
    extent = float(extent_q[a]) * step;
}

template <std::floating_point T>
Quat<T> raw_rotation(const float c[4]) noexcept {  // x, y, z, w as float32
    return normalize(Quat<T>::from_wxyz(T(c[3]), T(c[0]), T(c[1]), T(c[2])));
}

template <std::floating_point T>
Quat<T> rotation_of(const float c[3]) noexcept {  // x, y, z of a w ≥ 0 quaternion, w rebuilt
    const double x = c[0], y = c[1], z = c[2];
    const double w = std::sqrt(std::max(0.0, 1 - (x * x + y * y + z * z)));
    return normalize(Quat<T>::from_wxyz(T(w), T(x), T(y), T(z)));
}

}  // namespace

// The compressor's working state for one clip.
struct CompressedClipBuilder {
    template <std::floating_point T>
    static Result<CompressedClip<T>> run(const Skeleton<T>& skeleton, const Clip<T>& clip,
                                         const CompressionOptions& o);
};

template <std::floating_point T>
Result<CompressedClip<T>> CompressedClipBuilder::run(const Skeleton<T>& skeleton, const Clip<T>& clip,
                                                     const CompressionOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    if (!(o.error > 0) || !std::isfinite(o.error))
        return Error{ErrorCode::invalid_argument, "the error bound must be positive, not " + std::to_string(o.error), 0,
                     0};
    if (!(o.distance >= 0) || !std::isfinite(o.distance))
        return Error{ErrorCode::invalid_argument,
                     "the virtual vertices' distance must be 0 or more, not " + std::to_string(o.distance), 0, 0};
    if (o.segment_frames < 2 || o.segment_frames > 256)
        return Error{ErrorCode::invalid_argument,
                     "a segment holds 2 to 256 frames, not " + std::to_string(o.segment_frames), 0, 0};
    if (clip.scaled()) return Error{ErrorCode::invalid_argument, "a clip with scales is not compressed (yet)", 0, 0};
    if (!clip.scalars().empty())
        return Error{ErrorCode::invalid_argument, "a clip with scalar channels is not compressed (yet)", 0, 0};
    auto baked = bake(clip, o.bake);
    if (!baked) return baked.error();
    const BakedClip<T>& f = *baked;
    const std::size_t J = skeleton.size(), K = f.frames, L = o.segment_frames;

    CompressedClip<T> c;
    c.frames_ = K, c.segment_frames_ = L, c.frame_time_ = f.frame_time, c.end_time_ = f.end_time;
    c.segments_ = K <= 1 ? 1 : (K - 1 + L - 1) / L;
    c.rest_rotation_.resize(J), c.rest_translation_.resize(J);
    c.rotation_kind_.assign(J, CompressedClip<T>::rest_value);
    c.translation_kind_.assign(J, CompressedClip<T>::rest_value);
    std::size_t bytes = 32 + 2 * J;  // the header and each channel's kind
    for (std::size_t j = 0; j < J; ++j) {
        const Quat<T>& q0 = f.rotation(0, j);
        const Vec3<T>& t0 = f.translation(0, j);
        bool rot_same = true, trans_same = true;
        for (std::size_t k = 1; k < K; ++k) {
            rot_same = rot_same && f.rotation(k, j) == q0;
            trans_same = trans_same && f.translation(k, j) == t0;
        }
        c.rest_rotation_[j] = q0, c.rest_translation_[j] = t0;
        const Transform<T>& rest = skeleton.rest(j);
        if (!rot_same)
            c.rotation_kind_[j] = CompressedClip<T>::animated;
        else if (!(q0 == rest.rotation))
            c.rotation_kind_[j] = CompressedClip<T>::constant, bytes += 16;
        if (!trans_same)
            c.translation_kind_[j] = CompressedClip<T>::animated;
        else if (!(t0 == rest.translation))
            c.translation_kind_[j] = CompressedClip<T>::constant, bytes += 12;
    }

    // Each animated channel's range over the whole clip (rotations as w ≥ 0 quaternions); the
    // segments' ranges are stored in 255ths of it (Frechette's ACL quantises them likewise).
    c.range_.assign(J * 2 * 6, 0.0f);
    const auto value = [&](std::size_t k, std::size_t j, int kind, std::size_t a) -> float {
        if (kind == 0) {
            Quat<T> q = f.rotation(k, j);
            if (q.w < 0) q = -q;
            return float(a == 0 ? q.x : a == 1 ? q.y : a == 2 ? q.z : q.w);
        }
        const Vec3<T>& t = f.translation(k, j);
        return float(a == 0 ? t.x : a == 1 ? t.y : t.z);
    };
    for (std::size_t j = 0; j < J; ++j)
        for (int kind = 0; kind < 2; ++kind) {
            if ((kind == 0 ? c.rotation_kind_[j] : c.translation_kind_[j]) != CompressedClip<T>::animated) continue;
            float* r = &c.range_[(2 * j + std::size_t(kind)) * 6];
            for (std::size_t a = 0; a < 3; ++a) {
                float lo = value(0, j, kind, a), hi = lo;
                for (std::size_t k = 1; k < K; ++k) lo = std::min(lo, value(k, j, kind, a)), hi = std::max(hi, value(k, j, kind, a));
                r[a] = lo, r[3 + a] = hi - lo;
            }
            bytes += 24;
        }

    // Per segment: the reference object-space transforms at its frames and midpoints, then the
    // bits of each animated channel.
    c.tracks_.resize(c.segments_ * J * 2);
    std::size_t bit_offset = 0;
    double worst = 0;
    std::size_t checked = 0;
    const auto local_at = [&](auto&& rotation, auto&& translation, std::size_t n, std::size_t i, std::size_t j,
                              Transform<double>& out) {
        // sample i of a segment of n frames: frame i/2, or the midpoint after it
        const std::size_t k = i / 2;
        Quat<T> q = rotation(k, j);
        Vec3<T> t = translation(k, j);
        if (i % 2 == 1 && k + 1 < n) {
            q = slerp(q, rotation(k + 1, j), T(0.5));
            t = t + (translation(k + 1, j) - t) * T(0.5);
        }
        out.rotation = Quat<double>::from_wxyz(double(q.w), double(q.x), double(q.y), double(q.z));
        out.translation = {double(t.x), double(t.y), double(t.z)};
    };
    std::vector<Transform<double>> ref, dec, local(J);
    std::vector<float> values;  // the segment's channel values: frames × 3 per channel
    std::vector<std::vector<float>> channel(J * 2);
    for (std::size_t s = 0; s < c.segments_; ++s) {
        const std::size_t first = s * L, last = std::min(first + L, K - 1), n = last - first + 1;
        const std::size_t samples = n == 1 ? 1 : 2 * n - 1;
        const auto frame_rot = [&](std::size_t k, std::size_t j) { return f.rotation(first + k, j); };
        const auto frame_trans = [&](std::size_t k, std::size_t j) { return f.translation(first + k, j); };
        ref.assign(samples * J, {});
        for (std::size_t i = 0; i < samples; ++i) {
            for (std::size_t j = 0; j < J; ++j) local_at(frame_rot, frame_trans, n, i, j, local[j]);
            for (std::size_t j = 0; j < J; ++j) {
                const int p = skeleton.parent(j);
                ref[i * J + j] = p < 0 ? local[j] : compose(ref[i * J + std::size_t(p)], local[j]);
            }
        }
        // Each animated channel's values (rotations in one hemisphere: w ≥ 0) and range.
        std::vector<unsigned> bits(J * 2, 32);
        for (std::size_t j = 0; j < J; ++j)
            for (int kind = 0; kind < 2; ++kind) {
                const bool rot = kind == 0;
                if ((rot ? c.rotation_kind_[j] : c.translation_kind_[j]) != CompressedClip<T>::animated) continue;
                auto& v = channel[2 * j + std::size_t(kind)];  // 4 floats a frame (w: rotations' only)
                v.assign(4 * n, 0.0f);
                for (std::size_t k = 0; k < n; ++k) {
                    if (rot) {
                        Quat<T> q = frame_rot(k, j);
                        if (q.w < 0) q = -q;
                        v[4 * k] = float(q.x), v[4 * k + 1] = float(q.y), v[4 * k + 2] = float(q.z);
                        v[4 * k + 3] = float(q.w);
                    } else {
                        const Vec3<T> t = frame_trans(k, j);
                        v[4 * k] = float(t.x), v[4 * k + 1] = float(t.y), v[4 * k + 2] = float(t.z);
                    }
                }
                auto& track = c.tracks_[(s * J + j) * 2 + std::size_t(kind)];
                const float* r = &c.range_[(2 * j + std::size_t(kind)) * 6];
                for (std::size_t a = 0; a < 3; ++a) {
                    float lo = v[a], hi = lo;
                    for (std::size_t k = 0; k < n; ++k) lo = std::min(lo, v[4 * k + a]), hi = std::max(hi, v[4 * k + a]);
                    // Widened outward to whole 255ths of the clip's range.
                    const double unit = double(r[3 + a]) / 255;
                    const double lq = unit > 0 ? std::floor((double(lo) - r[a]) / unit) : 0;
                    const double hq = unit > 0 ? std::ceil((double(hi) - r[a]) / unit) : 0;
                    track.lo[a] = std::uint8_t(std::clamp(lq, 0.0, 255.0));
                    track.extent[a] = std::uint8_t(std::clamp(hq - lq, 0.0, 255.0 - track.lo[a]));
                }
            }
        // The decoded channels at `bits`, exactly as `decode` rebuilds them.
        const auto component = [&](std::size_t j, int kind, std::size_t k, std::size_t a) {
            const auto& track = c.tracks_[(s * J + j) * 2 + std::size_t(kind)];
            const unsigned b = bits[2 * j + std::size_t(kind)];
            const float x = channel[2 * j + std::size_t(kind)][4 * k + a];
            if (b == 32) return x;
            float lo, extent;
            segment_range(&c.range_[(2 * j + std::size_t(kind)) * 6], track.lo, track.extent, int(a), lo, extent);
            return dequantise(quantise(x, lo, extent, b), lo, extent, b);
        };
        const auto dec_rot = [&](std::size_t k, std::size_t j) {
            if (c.rotation_kind_[j] != CompressedClip<T>::animated) return c.rest_rotation_[j];
            if (bits[2 * j] == 32) {
                const auto& v = channel[2 * j];
                return raw_rotation<T>(&v[4 * k]);
            }
            const float x[3] = {component(j, 0, k, 0), component(j, 0, k, 1), component(j, 0, k, 2)};
            return rotation_of<T>(x);
        };
        const auto dec_trans = [&](std::size_t k, std::size_t j) {
            if (c.translation_kind_[j] != CompressedClip<T>::animated) return c.rest_translation_[j];
            return Vec3<T>{T(component(j, 1, k, 0)), T(component(j, 1, k, 1)), T(component(j, 1, k, 2))};
        };
        const auto error = [&] {
            double e = 0;
            dec.assign(samples * J, {});
            for (std::size_t i = 0; i < samples; ++i) {
                for (std::size_t j = 0; j < J; ++j) local_at(dec_rot, dec_trans, n, i, j, local[j]);
                for (std::size_t j = 0; j < J; ++j) {
                    const int p = skeleton.parent(j);
                    dec[i * J + j] = p < 0 ? local[j] : compose(dec[i * J + std::size_t(p)], local[j]);
                    e = std::max(e, vertex_error(ref[i * J + j], dec[i * J + j], o.distance));
                }
            }
            return e;
        };
        // Leaves first: each channel at the fewest bits that keep the bound.
        for (std::size_t j = J; j-- > 0;)
            for (int kind = 1; kind >= 0; --kind) {
                if ((kind == 0 ? c.rotation_kind_[j] : c.translation_kind_[j]) != CompressedClip<T>::animated)
                    continue;
                unsigned& b = bits[2 * j + std::size_t(kind)];
                unsigned lo = 0, hi = 17;  // 17 stands for "none is enough": raw floats
                while (lo < hi) {
                    const unsigned mid = (lo + hi) / 2;
                    b = mid;
                    if (error() <= o.error)
                        hi = mid;
                    else
                        lo = mid + 1;
                }
                b = lo == 17 ? 32 : lo;
                if (b != 32 && !(error() <= o.error)) b = 32;
            }
        const double e = error();  // the final choice, verified
        if (!(e <= o.error))
            return Error{ErrorCode::invalid_argument,
                         "the bound " + std::to_string(o.error) + " is below what float frames allow (" +
                             std::to_string(e) + ")",
                         0, 0};
        worst = std::max(worst, e);
        checked += samples * J * 3;
        for (std::size_t j = 0; j < J; ++j)
            for (int kind = 0; kind < 2; ++kind) {
                if ((kind == 0 ? c.rotation_kind_[j] : c.translation_kind_[j]) != CompressedClip<T>::animated)
                    continue;
                auto& track = c.tracks_[(s * J + j) * 2 + std::size_t(kind)];
                const unsigned b = bits[2 * j + std::size_t(kind)];
                track.bits = std::uint8_t(b);
                track.offset = std::uint32_t(bit_offset);
                const auto& v = channel[2 * j + std::size_t(kind)];
                const std::size_t comps = b == 32 && kind == 0 ? 4 : 3;  // a raw rotation keeps its w
                for (std::size_t k = 0; k < n; ++k)
                    for (std::size_t a = 0; a < comps; ++a) {
                        const float x = v[4 * k + a];
                        std::uint32_t q;
                        if (b == 32) {
                            std::memcpy(&q, &x, 4);
                        } else {
                            float lo, extent;
                            segment_range(&c.range_[(2 * j + std::size_t(kind)) * 6], track.lo, track.extent, int(a),
                                          lo, extent);
                            q = quantise(x, lo, extent, b);
                        }
                        write_bits(c.data_, bit_offset, b, q);
                        bit_offset += b;
                    }
                bytes += 7;  // the segment's range (six 255ths) and the bit count
            }
    }
    bytes += (bit_offset + 7) / 8;
    c.report_.raw_bytes = 40 * J * K;
    c.report_.compressed_bytes = bytes;
    c.report_.ratio = double(c.report_.raw_bytes) / double(bytes);
    c.report_.max_error = worst;
    c.report_.samples_checked = checked;
    c.report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return c;
}

template <std::floating_point T>
Result<CompressedClip<T>> CompressedClip<T>::compress(const Skeleton<T>& skeleton, const Clip<T>& clip,
                                                      const CompressionOptions& options) {
    return CompressedClipBuilder::run(skeleton, clip, options);
}

template <std::floating_point T>
void CompressedClip<T>::decode(std::size_t segment, std::size_t local_frame, std::size_t joint, Quat<T>& r,
                               Vec3<T>& t) const noexcept {
    const std::size_t base = (segment * rest_rotation_.size() + joint) * 2;
    const auto component = [&](const Track& track, std::size_t channel, std::size_t comps, int a) {
        const std::size_t at = track.offset + (comps * local_frame + std::size_t(a)) * track.bits;
        const std::uint32_t q = read_bits(data_, at, track.bits);
        if (track.bits == 32) {
            float x;
            std::memcpy(&x, &q, 4);
            return x;
        }
        float lo, extent;
        segment_range(&range_[channel * 6], track.lo, track.extent, a, lo, extent);
        return dequantise(q, lo, extent, track.bits);
    };
    r = rest_rotation_[joint], t = rest_translation_[joint];
    if (rotation_kind_[joint] == animated) {
        const Track& track = tracks_[base];
        if (track.bits == 32) {
            const float x[4] = {component(track, 2 * joint, 4, 0), component(track, 2 * joint, 4, 1),
                                component(track, 2 * joint, 4, 2), component(track, 2 * joint, 4, 3)};
            r = raw_rotation<T>(x);
        } else {
            const float x[3] = {component(track, 2 * joint, 3, 0), component(track, 2 * joint, 3, 1),
                                component(track, 2 * joint, 3, 2)};
            r = rotation_of<T>(x);
        }
    }
    if (translation_kind_[joint] == animated) {
        const Track& track = tracks_[base + 1];
        t = {T(component(track, 2 * joint + 1, 3, 0)), T(component(track, 2 * joint + 1, 3, 1)),
             T(component(track, 2 * joint + 1, 3, 2))};
    }
}

template <std::floating_point T>
void CompressedClip<T>::sample(T time, Pose<T>& out) const noexcept {
    const std::size_t J = rest_rotation_.size();
    const double t = std::clamp(double(time), 0.0, end_time_);
    std::size_t k = 0;
    double u = 0;
    if (frames_ > 1) {
        k = std::min(frames_ - 2, std::size_t(std::max(0.0, std::floor(t / frame_time_))));
        const double t0 = double(k) * frame_time_, t1 = k + 2 == frames_ ? end_time_ : double(k + 1) * frame_time_;
        u = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
    }
    const std::size_t segment = std::min(k / segment_frames_, segments_ - 1), local = k - segment * segment_frames_;
    for (std::size_t j = 0; j < J; ++j) {
        Quat<T> r0;
        Vec3<T> t0;
        decode(segment, local, j, r0, t0);
        if (u > 0) {
            Quat<T> r1;
            Vec3<T> t1;
            decode(segment, local + 1, j, r1, t1);
            r0 = slerp(r0, r1, T(u));
            t0 = t0 + (t1 - t0) * T(u);
        }
        out.rotations[j] = r0, out.translations[j] = t0;
        if (!out.scales.empty()) out.scales[j] = {T(1), T(1), T(1)};
    }
}

template class CompressedClip<float>;
template class CompressedClip<double>;

}  // namespace orient::anim
