#pragma once
// What the motion-capture bindings share (mocap.cpp binds them, edit.cpp adds retargeting, IK
// and arrays-to-files on top): text and errors as Python sees them, and the two objects,
// `BvhFile` (a file as data) and `Animation` (a skeleton with a clip).

#include "arrays.hpp"
#include "bindings.hpp"
#include <orient/anim/blend.hpp>
#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/construct.hpp>
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/bvh_report.hpp>
#include <orient/io/gltf.hpp>
#include <pybind11/stl.h>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace orient::python::mocap {

// Text from a file (a joint name, a message quoting one) as a Python str: UTF-8, with any
// byte that is not UTF-8 (a Latin-1 name) kept as a lone surrogate (Python's
// "surrogateescape", as os.fsdecode does), so that nothing raises UnicodeDecodeError and the
// bytes come back unchanged when the text is written with the same error handler.
inline py::str text_of(const std::string& s, const char* errors = "surrogateescape") {
    PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), errors);
    if (!o) throw py::error_already_set();
    return py::reinterpret_steal<py::str>(o);
}

// A message (an error, a warning) that quotes a file's bytes: those that are not UTF-8 shown as
// \xNN, so that the message prints and writes anywhere (a log, a CSV).
inline py::str message_of(const std::string& s) { return text_of(s, "backslashreplace"); }

inline py::list texts_of(const std::vector<std::string>& v) {
    py::list out;
    for (const auto& s : v) out.append(message_of(s));
    return out;
}

[[noreturn]] inline void fail(const Error& e, const std::string& path) {
    py::object cls = py::module_::import("orient._errors").attr("FileFormatError");
    PyErr_SetObject(cls.ptr(), cls(message_of(e.message), message_of(path), e.line, e.column).ptr());
    throw py::error_already_set();
}

// Raises the OSError subclass `type` (FileExistsError, FileNotFoundError…) naming `path`.
[[noreturn]] inline void raise_os_error(PyObject* type, int error, const std::string& message,
                                        const std::string& path) {
    PyErr_SetObject(type, py::make_tuple(error, message_of(message), text_of(path)).ptr());
    throw py::error_already_set();
}

template <class R>
inline auto take(R&& r, const std::string& path) {
    if (!r) fail(r.error(), path);
    return std::move(r).value();
}

inline Interpolation method_of(const std::string& m) {
    static const std::pair<const char*, Interpolation> names[] = {
        {"step", Interpolation::step},   {"slerp", Interpolation::slerp},   {"nlerp", Interpolation::nlerp},
        {"squad", Interpolation::squad}, {"bezier", Interpolation::bezier}, {"spline", Interpolation::spline}};
    for (const auto& [n, i] : names)
        if (m == n) return i;
    throw py::value_error("unknown method '" + m + "': use step, slerp, nlerp, squad, bezier or spline");
}

// A rotation order for BVH channels: intrinsic Tait–Bryan, or extrinsic (the same rotations
// with the channels reversed, as the command line takes it); anything else is a ValueError.
inline std::optional<EulerOrder> order_of(const std::optional<std::string>& s) {
    if (!s) return std::nullopt;
    auto o = parse_euler_order(*s);
    if (!o) throw py::value_error("order '" + *s + "': " + o.error().message);
    if (o->is_proper())
        throw py::value_error("order '" + *s +
                              "': BVH channels take a Tait–Bryan order (such as 'ZXY'): a file names each axis's "
                              "channel once");
    return o->frame == Frame::intrinsic ? *o : reversed(*o);
}

inline anim::BakeOptions bake_at(double seconds_per_frame, double slack) {
    if (!(seconds_per_frame > 0) || !std::isfinite(seconds_per_frame))
        throw py::value_error("the frame time must be positive and finite, got " + std::to_string(seconds_per_frame));
    anim::BakeOptions b;
    b.frame_time = seconds_per_frame;
    b.duration_slack = slack;
    return b;
}

// Writes files that must not exist yet (unless `overwrite`), each whole or not at all: as
// BvhFile.write does, FileExistsError for an existing file, FileNotFoundError for a missing
// folder, both naming the file asked for; a symbolic link is written through (its target
// replaced, the link kept).
inline void write_files(const std::vector<io::GltfFile>& files, bool overwrite) {
    namespace fs = std::filesystem;
    std::vector<std::string> targets;
    for (const auto& f : files) {
        std::error_code ec;
        const fs::path p(f.path);
        if (fs::exists(p, ec) && !overwrite)
            raise_os_error(PyExc_FileExistsError, EEXIST, "exists; pass overwrite=True to replace it", f.path);
        const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
        if (!fs::is_directory(folder, ec))
            raise_os_error(PyExc_FileNotFoundError, ENOENT, "no such folder: " + folder.string(), f.path);
        targets.push_back(fs::is_symlink(p, ec) ? fs::weakly_canonical(p, ec).string() : f.path);
    }
    for (std::size_t k = 0; k < files.size(); ++k) {
        const auto& f = files[k];
        const std::string tmp = targets[k] + ".orient-tmp";
        {
            std::ofstream out(tmp, std::ios::binary);
            out.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
            if (!out) {
                std::remove(tmp.c_str());
                raise_os_error(PyExc_OSError, EIO, "cannot write", f.path);
            }
        }
        if (std::rename(tmp.c_str(), targets[k].c_str()) != 0) {
            std::remove(tmp.c_str());
            raise_os_error(PyExc_OSError, errno, "cannot write", f.path);
        }
    }
}

// Baked frames as arrays: rotations (F, J, 4) and translations (F, J, 3).
inline py::tuple frame_arrays(const anim::BakedClip<double>& b) {
    const auto F = static_cast<py::ssize_t>(b.frames), J = static_cast<py::ssize_t>(b.joints);
    auto rot = empty<double>({F, J, 4});
    auto tr = empty<double>({F, J, 3});
    for (std::size_t i = 0; i < b.rotations.size(); ++i) {
        const auto& q = b.rotations[i];
        const auto& v = b.translations[i];
        double* r = rot.mutable_data() + 4 * i;
        double* p = tr.mutable_data() + 3 * i;
        r[0] = q.x, r[1] = q.y, r[2] = q.z, r[3] = q.w, p[0] = v.x, p[1] = v.y, p[2] = v.z;
    }
    return py::make_tuple(rot, tr);
}

// The rotation that takes the axis named `up` ("y", "z", "-x"…) onto +Y, glTF's up.
inline Quat<double> up_to_y(const std::string& up) {
    static const std::pair<const char*, Vec3<double>> axes[] = {
        {"x", {1, 0, 0}},   {"y", {0, 1, 0}},  {"z", {0, 0, 1}},  {"-x", {-1, 0, 0}}, {"-y", {0, -1, 0}},
        {"-z", {0, 0, -1}}, {"+x", {1, 0, 0}}, {"+y", {0, 1, 0}}, {"+z", {0, 0, 1}}};
    for (const auto& [n, v] : axes)
        if (up == n || (up.size() == std::strlen(n) && std::equal(up.begin(), up.end(), n, [](char a, char b) {
                            return std::tolower(static_cast<unsigned char>(a)) == b;
                        })))
            return from_two_vectors(v, Vec3<double>{0, 1, 0});
    throw py::value_error("up must name an axis (x, y, z, -x, -y, -z), got '" + up + "'");
}

// A skeleton and a clip (double), sampled into arrays.
struct Animation {
    anim::Skeleton<double> skeleton;
    anim::Clip<double> clip;
    double frame_time = 0;  // of the file it came from, 0 if none (glTF)
    double duration_slack = 0;

    // The pose at each of `times`, handed to f(k, pose, model) in parallel blocks without the
    // GIL; each block has its sampler, its pose and `model`, scratch for J model transforms.
    template <class F>
    void each_pose(const Array<double>& times, F&& f) const {
        const double* t = times.data();
        py::gil_scoped_release release;
        parallel_for(
            static_cast<std::size_t>(times.size()),
            [&](std::size_t b, std::size_t e) {
                anim::ClipSampler<double> sampler(clip);
                auto pose = anim::Pose<double>::rest(skeleton, clip.scalars().size());
                std::vector<anim::Transform<double>> model(skeleton.size());
                for (std::size_t k = b; k < e; ++k) {
                    sampler.sample(t[k], pose);
                    f(k, pose, model);
                }
            },
            64);
    }

    // An (n, J, 3) array for `times`, and where vector (k, j) goes in it.
    Array<double> per_joint_vectors(const Array<double>& times) const {
        return empty<double>({static_cast<py::ssize_t>(times.size()), static_cast<py::ssize_t>(skeleton.size()), 3});
    }
    void put(double* o, std::size_t k, std::size_t j, const Vec3<double>& v) const {
        double* q = o + 3 * (k * skeleton.size() + j);
        q[0] = v.x, q[1] = v.y, q[2] = v.z;
    }

    // Local rotations (n, J, 4) and translations (n, J, 3) at the times given.
    py::tuple sample(const Array<double>& times) const {
        const auto n = static_cast<py::ssize_t>(times.size()), J = static_cast<py::ssize_t>(skeleton.size());
        auto rot = empty<double>({n, J, 4});
        auto tr = empty<double>({n, J, 3});
        double *r = rot.mutable_data(), *p = tr.mutable_data();
        each_pose(times, [&](std::size_t k, const anim::Pose<double>& pose, auto&) { store(pose, k, r, p); });
        return py::make_tuple(rot, tr);
    }

    // Local scales (n, J, 3) at the times given: glTF's scale channels and node scales; 1 for BVH.
    Array<double> scales(const Array<double>& times) const {
        auto out = per_joint_vectors(times);
        double* o = out.mutable_data();
        each_pose(times, [&](std::size_t k, const anim::Pose<double>& pose, auto&) {
            for (std::size_t j = 0; j < skeleton.size(); ++j) put(o, k, j, pose.scales[j]);
        });
        return out;
    }

    // Model-space (world) joint positions (n, J, 3) at the times given: forward kinematics.
    Array<double> positions(const Array<double>& times) const {
        auto out = per_joint_vectors(times);
        double* o = out.mutable_data();
        each_pose(times,
                  [&](std::size_t k, const anim::Pose<double>& pose, std::vector<anim::Transform<double>>& model) {
                      anim::local_to_model(skeleton, pose, model);
                      for (std::size_t j = 0; j < skeleton.size(); ++j) put(o, k, j, model[j].translation);
                  });
        return out;
    }

    // Frames at `seconds_per_frame` over the whole duration (anim::bake): (times, rotations,
    // translations).
    py::tuple bake(double seconds_per_frame) const {
        const auto b = take(anim::bake(clip, bake_at(seconds_per_frame, duration_slack)), "");
        auto times = empty<double>({static_cast<py::ssize_t>(b.frames)});
        for (std::size_t k = 0; k < b.frames; ++k) times.mutable_data()[k] = b.time(k);
        const py::tuple arrays = frame_arrays(b);
        return py::make_tuple(times, arrays[0], arrays[1]);
    }

    // This animation's frames at `seconds_per_frame` with `other` (same joints, same order)
    // blended in by `weight` (0: this, 1: other; times `mask` per joint when given):
    // anim::blend_into, as `orient bvh blend`.
    [[nodiscard]] anim::BakedClip<double> blended(const Animation& other, double weight, double seconds_per_frame,
                                                  const std::vector<double>& mask) const {
        if (other.skeleton.size() != skeleton.size())
            throw py::value_error("blend: the skeletons differ (" + std::to_string(skeleton.size()) + " and " +
                                  std::to_string(other.skeleton.size()) + " joints)");
        for (std::size_t j = 0; j < skeleton.size(); ++j)
            if (skeleton.name(j) != other.skeleton.name(j) || skeleton.parent(j) != other.skeleton.parent(j))
                throw py::value_error("blend: joint " + std::to_string(j) + " is '" + skeleton.name(j) +
                                      "' in one and '" + other.skeleton.name(j) +
                                      "' in the other (or its parent differs): the skeletons must match");
        if (!(weight >= 0 && weight <= 1)) throw py::value_error("blend: weight must be in [0, 1]");
        if (!mask.empty() && mask.size() != skeleton.size())
            throw py::value_error("blend: the mask has " + std::to_string(mask.size()) + " values for " +
                                  std::to_string(skeleton.size()) + " joints");
        auto b = take(anim::bake(clip, bake_at(seconds_per_frame, duration_slack)), "");
        anim::blend_into(b, skeleton, other.clip, weight, std::span<const double>(mask));
        return b;
    }

    // The blend as a new animation: one linear key per frame (anim::clip_from_frames).
    [[nodiscard]] Animation blend(const Animation& other, double weight, double seconds_per_frame,
                                  const std::vector<double>& mask) const {
        const auto frames = blended(other, weight, seconds_per_frame, mask);
        return Animation{skeleton, take(anim::clip_from_frames(skeleton, frames), ""), seconds_per_frame, 0};
    }

    // glTF keyed at `seconds_per_frame`, lengths × `scale`, the axis named `up` turned onto +Y:
    // each root's rest and motion turned (its children follow).
    void to_gltf(const std::string& path, double seconds_per_frame, double scale, const std::string& up,
                 bool overwrite) const {
        io::GltfExportOptions o;
        o.bake = bake_at(seconds_per_frame, duration_slack);
        o.scale = scale;
        const Quat<double> r = up_to_y(up);
        if (r == Quat<double>::identity()) {
            write_files(take(io::to_gltf(skeleton, clip, path, o), path), overwrite);
            return;
        }
        auto frames = take(anim::bake(clip, o.bake), path);
        std::vector<anim::RawJoint<double>> raw;
        for (std::size_t j = 0; j < skeleton.size(); ++j) {
            const auto& rest = skeleton.rest(j);
            const bool root = skeleton.parent(j) < 0;
            raw.push_back({skeleton.name(j), skeleton.parent(j), root ? rotate(r, rest.translation) : rest.translation,
                           root ? r * rest.rotation : rest.rotation, rest.scale});
            if (!root) continue;
            for (std::size_t f = 0; f < frames.frames; ++f) {
                frames.rotation(f, j) = normalize(r * frames.rotation(f, j));
                frames.translation(f, j) = rotate(r, frames.translation(f, j));
            }
        }
        const auto turned = take(anim::Skeleton<double>::create(raw), path);
        write_files(take(io::to_gltf(turned, frames, path, o), path), overwrite);
    }

    [[nodiscard]] py::list names() const {
        py::list n;
        for (std::size_t j = 0; j < skeleton.size(); ++j) n.append(text_of(skeleton.name(j)));
        return n;
    }
    [[nodiscard]] std::vector<int> parents() const { return {skeleton.parents().begin(), skeleton.parents().end()}; }
    [[nodiscard]] py::tuple rest() const {
        const auto J = static_cast<py::ssize_t>(skeleton.size());
        auto rot = empty<double>({J, 4});
        auto tr = empty<double>({J, 3});
        for (std::size_t j = 0; j < skeleton.size(); ++j) {
            const auto& x = skeleton.rest(j);
            double* r = rot.mutable_data() + 4 * j;
            double* p = tr.mutable_data() + 3 * j;
            r[0] = x.rotation.x, r[1] = x.rotation.y, r[2] = x.rotation.z, r[3] = x.rotation.w;
            p[0] = x.translation.x, p[1] = x.translation.y, p[2] = x.translation.z;
        }
        return py::make_tuple(rot, tr);
    }

private:
    void store(const anim::Pose<double>& pose, std::size_t k, double* r, double* p) const {
        const std::size_t J = skeleton.size();
        for (std::size_t j = 0; j < J; ++j) {
            const auto& q = pose.rotations[j];
            const auto& v = pose.translations[j];
            double* rr = r + 4 * (k * J + j);
            double* pp = p + 3 * (k * J + j);
            rr[0] = q.x, rr[1] = q.y, rr[2] = q.z, rr[3] = q.w, pp[0] = v.x, pp[1] = v.y, pp[2] = v.z;
        }
    }
};

// A BVH file as data.
struct BvhFile {
    io::Bvh bvh;
    std::string path;

    [[nodiscard]] Animation animation(const std::string& method) const {
        auto a = take(io::to_animation<double>(bvh, method_of(method)), path);
        return Animation{std::move(a.skeleton), std::move(a.clip), a.frame_time, a.duration_slack};
    }
    [[nodiscard]] Array<double> channels() const {
        const auto F = static_cast<py::ssize_t>(bvh.frames), C = static_cast<py::ssize_t>(bvh.channel_count());
        auto out = empty<double>({F, C});
        std::copy(bvh.motion.begin(), bvh.motion.end(), out.mutable_data());
        return out;
    }
    [[nodiscard]] py::list channel_labels() const {
        py::list l;
        for (const auto& j : bvh.joints)
            for (auto c : j.channels) l.append(text_of(j.name + "." + std::string(io::to_string(c))));
        return l;
    }
    [[nodiscard]] std::vector<std::optional<std::string>> orders() const {
        std::vector<std::optional<std::string>> o;
        for (const auto& j : bvh.joints) {
            const auto r = io::rotation_order(j);
            o.push_back(r ? std::optional<std::string>(to_string(*r)) : std::nullopt);
        }
        return o;
    }
    [[nodiscard]] Array<double> offsets() const {
        auto out = empty<double>({static_cast<py::ssize_t>(bvh.joints.size()), 3});
        for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
            const auto& v = bvh.joints[j].offset;
            double* p = out.mutable_data() + 3 * j;
            p[0] = v.x, p[1] = v.y, p[2] = v.z;
        }
        return out;
    }

    // The info report: per joint, its order, the frames near gimbal lock and the jumps.
    [[nodiscard]] py::list report(double lock_degrees) const {
        py::list out;
        const auto reports = io::analyze(bvh, lock_degrees);
        for (std::size_t j = 0; j < reports.size(); ++j) {
            const auto& r = reports[j];
            py::dict d;
            d["joint"] = text_of(bvh.joints[j].name);
            d["order"] = r.order ? py::object(py::str(to_string(*r.order))) : py::object(py::none());
            const auto first = [](const std::vector<std::size_t>& frames) {
                return frames.empty() ? py::object(py::none()) : py::object(py::int_(frames.front()));
            };
            d["frames_near_lock"] = r.near_lock.size();
            d["closest_to_lock_degrees"] = r.closest_to_lock_degrees;
            d["first_near_lock"] = first(r.near_lock);
            d["discontinuities"] = r.discontinuities.size();
            d["first_discontinuity"] = first(r.discontinuities);
            d["frames_filter_changes"] = r.filter_changes.size();
            // The frame lists, as `orient bvh info --json` has them.
            d["near_lock_at"] = r.near_lock;
            d["discontinuities_at"] = r.discontinuities;
            d["filter_changes_at"] = r.filter_changes;
            out.append(d);
        }
        return out;
    }

    // Resampled (fps: frames per second; None keeps the file's frame time; `nominal`: the file's
    // frames kept, written at the whole or NTSC rate its rounded frame time stands for), in
    // another rotation order (None keeps each joint's; `joint_orders` by joint, None where the
    // default applies), interpolated by `method`, Euler angles filtered or not.
    [[nodiscard]] BvhFile convert(const std::optional<std::string>& order,
                                  const std::vector<std::optional<std::string>>& joint_orders,
                                  const std::optional<double>& fps, bool nominal, const std::string& method,
                                  bool filter_euler) const {
        const Animation a = animation(method);
        io::BvhFromClipOptions o;
        o.bake = bake_at(fps ? 1.0 / *fps : bvh.frame_time, a.duration_slack);
        o.order = order_of(order);
        if (!joint_orders.empty()) {
            if (joint_orders.size() != bvh.joints.size())
                throw py::value_error("one order per joint (" + std::to_string(bvh.joints.size()) + "), or none");
            for (const auto& jo : joint_orders) o.joint_orders.push_back(order_of(jo));
        }
        o.filter_euler = filter_euler;
        io::Bvh out = take(io::to_bvh(bvh, a.clip, o), path);
        if (nominal)
            if (const auto rate = io::nominal_frame_rate(bvh.frame_time, bvh.frame_time_resolution))
                out.frame_time = 1 / *rate;
        return BvhFile{std::move(out), path};
    }

    // `other` blended into this file's frames (Animation::blended), written in this file's
    // channels: what `orient bvh blend` writes.
    [[nodiscard]] BvhFile blend(const BvhFile& other, double weight, const std::string& method, bool filter_euler,
                                const std::vector<double>& mask) const {
        const Animation a = animation(method), b = other.animation(method);
        const auto frames = a.blended(b, weight, bvh.frame_time, mask);
        io::BvhFromClipOptions o;
        o.filter_euler = filter_euler;
        return BvhFile{take(io::to_bvh(bvh, frames, o), path), path};
    }

    [[nodiscard]] py::str text(int precision) const {
        io::BvhWriteOptions o;
        o.precision = precision;
        return text_of(io::write_bvh(bvh, o));
    }
};

}  // namespace orient::python::mocap
