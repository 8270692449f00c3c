// Editing motion from Python (python/orient/anim.py, bvh.py and ik.py wrap these): retargeting,
// BVH files built from arrays, sliced, and read for end sites and world transforms, animations
// written back as BVH or as glTF with another up axis and unit, the Euler filter over arrays,
// and the IK solvers over arrays of chains.
#include "mocap.hpp"

#include <orient/anim/ik.hpp>
#include <orient/anim/retarget.hpp>
#include <orient/batch/ik.hpp>
#include <orient/construct.hpp>
#include <orient/euler_filter.hpp>

#include <pybind11/stl.h>

#include <numbers>

namespace orient::python {
namespace {

using namespace mocap;

Quat<double> quat_at(const double* p) { return Quat<double>::from_xyzw(p[0], p[1], p[2], p[3]); }
Vec3<double> vec_at(const double* p) { return {p[0], p[1], p[2]}; }
void put_quat(double* p, const Quat<double>& q) { p[0] = q.x, p[1] = q.y, p[2] = q.z, p[3] = q.w; }
void put_vec(double* p, const Vec3<double>& v) { p[0] = v.x, p[1] = v.y, p[2] = v.z; }

// A (n, k) C-contiguous double array, checked.
std::size_t rows_of(const Array<double>& a, py::ssize_t k, const char* what) {
    if (a.ndim() != 2 || a.shape(1) != k)
        throw py::value_error(std::string(what) + " must have shape (N, " + std::to_string(k) + "), got " +
                              std::to_string(a.ndim()) + " dimensions");
    return static_cast<std::size_t>(a.shape(0));
}

// ---- Retargeting -----------------------------------------------------------------------------

anim::RestPose<double> rest_of(const py::object& spec, const anim::Skeleton<double>& s) {
    anim::RestPose<double> r;
    if (spec.is_none()) return r;
    if (py::isinstance<py::int_>(spec)) {
        r.kind = anim::RestPose<double>::Kind::frame;
        const auto f = spec.cast<long long>();
        if (f < 0) throw py::value_error("rest: a frame number is not negative, got " + std::to_string(f));
        r.frame = static_cast<std::size_t>(f);
        return r;
    }
    const auto t = spec.cast<py::tuple>();
    const auto rot = t[0].cast<Array<double>>(), tr = t[1].cast<Array<double>>();
    if (rows_of(rot, 4, "rest rotations") != s.size() || rows_of(tr, 3, "rest translations") != s.size())
        throw py::value_error("rest: the pose has " + std::to_string(rot.shape(0)) + " joints, the skeleton " +
                              std::to_string(s.size()));
    r.kind = anim::RestPose<double>::Kind::pose;
    r.pose = anim::Pose<double>::rest(s);
    for (std::size_t j = 0; j < s.size(); ++j) {
        r.pose.rotations[j] = normalize(quat_at(rot.data() + 4 * j));
        r.pose.translations[j] = vec_at(tr.data() + 3 * j);
    }
    return r;
}

py::list joint_names_of(const anim::Skeleton<double>& s, const std::vector<std::size_t>& joints) {
    py::list l;
    for (std::size_t j : joints) l.append(text_of(s.name(j)));
    return l;
}

Array<double> vec_array(const Vec3<double>& v) {
    auto a = empty<double>({3});
    put_vec(a.mutable_data(), v);
    return a;
}

// The result is an Animation, or with `like` (the target's BVH) a BvhFile in its channels, as
// `orient bvh retarget` writes it.
py::tuple retarget(const Animation& source, double seconds_per_frame, const Animation& target,
                   const std::optional<std::string>& map_text, const py::object& rest, const py::object& target_rest,
                   bool feet, double height, double speed, double min_duration, double blend, const BvhFile* like) {
    const auto frames = take(anim::bake(source.clip, bake_at(seconds_per_frame, source.duration_slack)), "");
    anim::RetargetOptions<double> o;
    o.feet = feet;
    o.contacts.height = height;
    o.contacts.speed = speed;
    o.contacts.min_duration = min_duration;
    o.contacts.blend = blend;
    if (!(height > 0 && speed > 0 && min_duration >= 0 && blend >= 0))
        throw py::value_error("retarget: the contact thresholds must be positive");
    o.source_rest = rest_of(rest, source.skeleton);
    o.target_rest = rest_of(target_rest, target.skeleton);
    if (map_text) o.map = take(anim::read_joint_map(*map_text, source.skeleton, target.skeleton), "<map>");
    auto r = take(anim::retarget(source.skeleton, frames, target.skeleton, o), "");
    const auto& rep = r.report;
    py::dict d;
    py::list pairs;
    for (const auto& [j, k] : rep.map.pairs)
        pairs.append(py::make_tuple(text_of(source.skeleton.name(j)), text_of(target.skeleton.name(k))));
    d["map"] = pairs;
    d["unmapped_source"] = joint_names_of(source.skeleton, rep.map.unmapped_source);
    d["unmapped_target"] = joint_names_of(target.skeleton, rep.map.unmapped_target);
    d["scale"] = rep.scale;
    d["source_hip_height"] = rep.source_hip_height;
    d["target_hip_height"] = rep.target_hip_height;
    d["source_up"] = vec_array(rep.source_up);
    d["target_up"] = vec_array(rep.target_up);
    auto axes = empty<double>({4});
    put_quat(axes.mutable_data(), rep.axes);
    d["axes"] = axes;
    d["lowest_hips"] = rep.lowest_hips;
    py::list fl;
    for (const auto& f : rep.feet) {
        py::dict e;
        e["source_joint"] = text_of(f.source_joint);
        e["target_joint"] = text_of(f.target_joint);
        e["contacts"] = f.contacts;
        e["contact_frames"] = f.contact_frames;
        e["skate_before_mean"] = f.skate_before_mean;
        e["skate_before_max"] = f.skate_before_max;
        e["skate_after_mean"] = f.skate_after_mean;
        e["skate_after_max"] = f.skate_after_max;
        auto c = py::array_t<bool>(static_cast<py::ssize_t>(f.contact.size()));
        for (std::size_t k = 0; k < f.contact.size(); ++k) c.mutable_data()[k] = f.contact[k] != 0;
        e["contact"] = c;
        fl.append(e);
    }
    d["feet"] = fl;
    if (like) {
        io::BvhFromClipOptions co;
        co.filter_euler = true;
        return py::make_tuple(BvhFile{take(io::to_bvh(like->bvh, r.frames, co), like->path), like->path}, d);
    }
    Animation out{target.skeleton, take(anim::clip_from_frames(target.skeleton, r.frames), ""), seconds_per_frame, 0};
    return py::make_tuple(std::move(out), d);
}

// ---- BVH files from arrays, sliced, end sites, world transforms ------------------------------

// A hierarchy checked the way the reader checks a file: written, then read back.
BvhFile checked(const io::Bvh& b, const std::string& what) {
    auto r = io::read_bvh(io::write_bvh(b), what);
    if (!r) throw py::value_error(what + ": " + r.error().message);
    return BvhFile{std::move(r->bvh), what};
}

io::Bvh hierarchy(const std::vector<std::string>& names, const std::vector<int>& parents, const Array<double>& offsets,
                  double frame_time, const std::vector<std::pair<int, std::array<double, 3>>>& end_sites) {
    const std::size_t J = names.size();
    if (J == 0) throw py::value_error("a BVH needs at least one joint");
    if (parents.size() != J || rows_of(offsets, 3, "offsets") != J)
        throw py::value_error("names, parents and offsets must have one entry per joint (" + std::to_string(J) + ")");
    if (!(frame_time > 0) || !std::isfinite(frame_time))
        throw py::value_error("frame_time must be positive and finite, got " + std::to_string(frame_time));
    io::Bvh b;
    b.frame_time = frame_time;
    for (std::size_t j = 0; j < J; ++j) {
        // BVH lists joints depth first: a parent before its children, and a joint's subtree
        // together. Joints in any topological order are accepted when they are depth first.
        if (parents[j] >= int(j) || parents[j] < -1)
            throw py::value_error("joint " + std::to_string(j) + " ('" + names[j] + "'): its parent " +
                                  std::to_string(parents[j]) + " must come before it (or be -1 for a root)");
        io::BvhJoint bj;
        bj.name = names[j];
        bj.parent = parents[j];
        bj.offset = vec_at(offsets.data() + 3 * j);
        b.joints.push_back(bj);
    }
    for (const auto& [j, o] : end_sites) {
        if (j < 0 || std::size_t(j) >= J)
            throw py::value_error("an end site's joint " + std::to_string(j) + " is out of range");
        b.joints[std::size_t(j)].end_sites.push_back({o[0], o[1], o[2]});
    }
    return b;
}

void number_channels(io::Bvh& b) {
    std::size_t c = 0;
    for (auto& j : b.joints) j.first_channel = c, c += j.channels.size();
}

BvhFile bvh_from_channels(const std::vector<std::string>& names, const std::vector<int>& parents,
                          const Array<double>& offsets, double frame_time,
                          const std::vector<std::vector<std::string>>& channels, const Array<double>& motion,
                          const std::vector<std::pair<int, std::array<double, 3>>>& end_sites) {
    io::Bvh b = hierarchy(names, parents, offsets, frame_time, end_sites);
    if (channels.size() != b.joints.size())
        throw py::value_error("channels must list each joint's channels (" + std::to_string(b.joints.size()) +
                              " lists)");
    static const std::pair<const char*, io::BvhChannel> kinds[] = {
        {"Xposition", io::BvhChannel::x_position}, {"Yposition", io::BvhChannel::y_position},
        {"Zposition", io::BvhChannel::z_position}, {"Xrotation", io::BvhChannel::x_rotation},
        {"Yrotation", io::BvhChannel::y_rotation}, {"Zrotation", io::BvhChannel::z_rotation}};
    for (std::size_t j = 0; j < channels.size(); ++j)
        for (const auto& c : channels[j]) {
            const auto it =
                std::find_if(std::begin(kinds), std::end(kinds), [&](const auto& k) { return c == k.first; });
            if (it == std::end(kinds))
                throw py::value_error("joint '" + names[j] + "': unknown channel '" + c + "' (Xposition … Zrotation)");
            b.joints[j].channels.push_back(it->second);
        }
    number_channels(b);
    if (motion.ndim() != 2 || std::size_t(motion.shape(1)) != b.channel_count())
        throw py::value_error("motion must have shape (frames, " + std::to_string(b.channel_count()) + ")");
    b.frames = std::size_t(motion.shape(0));
    b.motion.assign(motion.data(), motion.data() + motion.size());
    for (double v : b.motion)
        if (!std::isfinite(v)) throw py::value_error("motion holds a value that is not finite");
    return checked(b, "<arrays>");
}

BvhFile bvh_from_rotations(const std::vector<std::string>& names, const std::vector<int>& parents,
                           const Array<double>& offsets, double frame_time, const Array<double>& rotations,
                           const std::optional<Array<double>>& translations, const std::vector<std::string>& orders,
                           const std::vector<bool>& positions,
                           const std::vector<std::pair<int, std::array<double, 3>>>& end_sites) {
    io::Bvh b = hierarchy(names, parents, offsets, frame_time, end_sites);
    const std::size_t J = b.joints.size();
    if (rotations.ndim() != 3 || std::size_t(rotations.shape(1)) != J || rotations.shape(2) != 4)
        throw py::value_error("rotations must have shape (frames, " + std::to_string(J) +
                              ", 4), quaternions x, y, z, w");
    const std::size_t F = std::size_t(rotations.shape(0));
    if (translations &&
        (translations->ndim() != 3 || std::size_t(translations->shape(0)) != F ||
         std::size_t(translations->shape(1)) != J || translations->shape(2) != 3))
        throw py::value_error("translations must have shape (" + std::to_string(F) + ", " + std::to_string(J) + ", 3)");
    if (orders.size() != J || positions.size() != J)
        throw py::value_error("orders and positions must have one entry per joint");
    io::BvhFromClipOptions co;
    co.joint_orders.resize(J);
    for (std::size_t j = 0; j < J; ++j) {
        auto o = parse_euler_order(orders[j]);
        if (!o || o->is_proper() || o->frame != Frame::intrinsic)
            throw py::value_error("joint '" + names[j] + "': order '" + orders[j] +
                                  "' is not an intrinsic Tait–Bryan sequence such as 'ZXY'");
        co.joint_orders[j] = *o;
        if (positions[j])
            b.joints[j].channels = {io::BvhChannel::x_position, io::BvhChannel::y_position, io::BvhChannel::z_position};
        for (int k = 0; k < 3; ++k) b.joints[j].channels.push_back(io::BvhChannel::z_rotation);  // set by to_bvh
    }
    number_channels(b);
    anim::BakedClip<double> frames;
    frames.frame_time = frame_time;
    frames.frames = F;
    frames.joints = J;
    frames.end_time = F ? double(F - 1) * frame_time : 0;
    for (std::size_t f = 0; f < F; ++f)
        for (std::size_t j = 0; j < J; ++j) {
            const auto q = try_normalize(quat_at(rotations.data() + 4 * (f * J + j)));
            if (!q)
                throw py::value_error("rotations[" + std::to_string(f) + ", " + std::to_string(j) +
                                      "] is not a rotation");
            frames.rotations.push_back(*q);
            frames.translations.push_back(translations ? vec_at(translations->data() + 3 * (f * J + j))
                                                       : b.joints[j].offset);
        }
    auto written = io::to_bvh(b, frames, co);
    if (!written) throw py::value_error(written.error().message);
    return checked(*written, "<arrays>");
}

BvhFile slice(const BvhFile& in, std::size_t first, std::size_t last, std::size_t step) {
    if (step == 0) throw py::value_error("slice step cannot be zero");
    io::Bvh b = in.bvh;
    const std::size_t C = b.channel_count();
    b.motion.clear();
    b.frames = 0;
    for (std::size_t f = first; f < std::min(last, in.bvh.frames); f += step, ++b.frames)
        b.motion.insert(b.motion.end(), in.bvh.motion.begin() + std::ptrdiff_t(f * C),
                        in.bvh.motion.begin() + std::ptrdiff_t((f + 1) * C));
    b.frame_time = in.bvh.frame_time * double(step);
    b.frame_time_resolution = in.bvh.frame_time_resolution * double(step);
    return BvhFile{std::move(b), in.path};
}

py::tuple end_sites(const BvhFile& in) {
    std::vector<std::pair<std::size_t, Vec3<double>>> e;
    for (std::size_t j = 0; j < in.bvh.joints.size(); ++j)
        for (const auto& o : in.bvh.joints[j].end_sites) e.emplace_back(j, o);
    auto joints = py::array_t<std::int64_t>(static_cast<py::ssize_t>(e.size()));
    auto offsets = empty<double>({static_cast<py::ssize_t>(e.size()), 3});
    for (std::size_t i = 0; i < e.size(); ++i) {
        joints.mutable_data()[i] = std::int64_t(e[i].first);
        put_vec(offsets.mutable_data() + 3 * i, e[i].second);
    }
    return py::make_tuple(joints, offsets);
}

// World rotations (n, J, 4) and positions (n, J, 3) at the times, and the end sites' positions
// (n, E, 3) when `sites` lists them as (joint, offset).
py::tuple world(const Animation& a, const Array<double>& times, const std::optional<py::tuple>& sites) {
    const std::size_t n = std::size_t(times.size()), J = a.skeleton.size();
    auto rot = empty<double>({py::ssize_t(n), py::ssize_t(J), 4});
    auto pos = empty<double>({py::ssize_t(n), py::ssize_t(J), 3});
    std::vector<std::pair<std::size_t, Vec3<double>>> e;
    if (sites) {
        const auto js = (*sites)[0].cast<py::array_t<std::int64_t>>();
        const auto os = (*sites)[1].cast<Array<double>>();
        for (py::ssize_t i = 0; i < js.size(); ++i)
            e.emplace_back(std::size_t(js.data()[i]), vec_at(os.data() + 3 * i));
    }
    auto ends = empty<double>({py::ssize_t(n), py::ssize_t(e.size()), 3});
    double *r = rot.mutable_data(), *p = pos.mutable_data(), *x = ends.mutable_data();
    a.each_pose(times, [&](std::size_t k, const anim::Pose<double>& pose, std::vector<anim::Transform<double>>& model) {
        anim::local_to_model(a.skeleton, pose, model);
        for (std::size_t j = 0; j < J; ++j) {
            put_quat(r + 4 * (k * J + j), model[j].rotation);
            put_vec(p + 3 * (k * J + j), model[j].translation);
        }
        for (std::size_t i = 0; i < e.size(); ++i) {
            const auto& m = model[e[i].first];
            put_vec(x + 3 * (k * e.size() + i), m.translation + rotate(m.rotation, anim::times(m.scale, e[i].second)));
        }
    });
    return py::make_tuple(rot, pos, ends);
}

// ---- Animations out: BVH, and glTF with another up axis ---------------------------------------

BvhFile animation_to_bvh(const Animation& a, double seconds_per_frame, const std::optional<std::string>& order,
                         double scale, bool filter_euler) {
    if (!(scale > 0) || !std::isfinite(scale)) throw py::value_error("scale must be positive");
    io::Bvh like = io::bvh_hierarchy(a.skeleton, a.clip);
    io::BvhFromClipOptions o;
    o.bake = bake_at(seconds_per_frame, a.duration_slack);
    o.order = order_of(order);
    o.filter_euler = filter_euler;
    io::Bvh b = take(io::to_bvh(like, a.clip, o), "");
    if (scale != 1) {
        for (auto& j : b.joints) {
            j.offset = scale * j.offset;
            for (auto& s : j.end_sites) s = scale * s;
        }
        for (std::size_t f = 0; f < b.frames; ++f)
            for (const auto& j : b.joints)
                for (std::size_t c = 0; c < j.channels.size(); ++c)
                    if (j.channels[c] <= io::BvhChannel::z_position) b.value(f, j.first_channel + c) *= scale;
    }
    b.frame_time = seconds_per_frame;
    return checked(b, "<animation>");
}

// The Euler filter over an (N, 3) array of one convention (radians).
Array<double> euler_filter(const Array<double>& angles, const std::string& seq) {
    const std::size_t n = rows_of(angles, 3, "angles");
    auto order = parse_euler_order(seq);
    if (!order) throw py::value_error("Expected a valid Euler sequence: " + order.error().message);
    std::vector<EulerAngles<double>> e(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double* p = angles.data() + 3 * i;
        e[i] = EulerAngles<double>{{p[0], p[1], p[2]}, *order};
    }
    orient::euler_filter(std::span<const EulerAngles<double>>(e), std::span<EulerAngles<double>>(e));
    auto out = empty<double>({py::ssize_t(n), 3});
    for (std::size_t i = 0; i < n; ++i) put_vec(out.mutable_data() + 3 * i, {e[i][0], e[i][1], e[i][2]});
    return out;
}

// ---- IK over arrays ------------------------------------------------------------------------

py::dict two_bone(const Array<double>& root, const Array<double>& mid, const Array<double>& end,
                  const Array<double>& target, const std::optional<Array<double>>& pole,
                  const std::optional<Array<double>>& hinge, double soften, double weight) {
    const std::size_t n = rows_of(root, 3, "root");
    for (const auto* a : {&mid, &end, &target})
        if (rows_of(*a, 3, "mid, end and target") != n)
            throw py::value_error("mid, end and target must have N rows like root");
    if ((pole && rows_of(*pole, 3, "pole") != n) || (hinge && rows_of(*hinge, 3, "hinge") != n))
        throw py::value_error("pole and hinge must have N rows like root");
    auto rr = empty<double>({py::ssize_t(n), 4}), mr = empty<double>({py::ssize_t(n), 4});
    auto mp = empty<double>({py::ssize_t(n), 3}), ep = empty<double>({py::ssize_t(n), 3});
    auto err = empty<double>({py::ssize_t(n)});
    auto reach = py::array_t<bool>(py::ssize_t(n)), ill = py::array_t<bool>(py::ssize_t(n));
    {
        py::gil_scoped_release release;
        for (std::size_t i = 0; i < n; ++i) {
            anim::TwoBoneGoal<double> g;
            g.target = vec_at(target.data() + 3 * i);
            if (pole) g.pole = vec_at(pole->data() + 3 * i);
            if (hinge) g.hinge = vec_at(hinge->data() + 3 * i);
            g.soften = soften;
            g.weight = weight;
            const auto s = anim::solve_two_bone(vec_at(root.data() + 3 * i), vec_at(mid.data() + 3 * i),
                                                vec_at(end.data() + 3 * i), g);
            put_quat(rr.mutable_data() + 4 * i, s.root_rotation);
            put_quat(mr.mutable_data() + 4 * i, s.mid_rotation);
            put_vec(mp.mutable_data() + 3 * i, s.mid);
            put_vec(ep.mutable_data() + 3 * i, s.end);
            err.mutable_data()[i] = s.error;
            reach.mutable_data()[i] = s.reachable;
            ill.mutable_data()[i] = s.ill_conditioned;
        }
    }
    py::dict d;
    d["root_rotation"] = rr, d["mid_rotation"] = mr, d["mid"] = mp, d["end"] = ep, d["error"] = err;
    d["reachable"] = reach, d["ill_conditioned"] = ill;
    return d;
}

// Two-bone IK over float32 arrays on the SIMD kernels (orient/batch/ik.hpp): the same answers as
// `two_bone` in float, many times faster.
py::dict two_bone_float(const Array<float>& root, const Array<float>& mid, const Array<float>& end,
                        const Array<float>& target, const std::optional<Array<float>>& pole, float soften,
                        float weight) {
    const auto rows3 = [](const Array<float>& a, const char* what) {
        if (a.ndim() != 2 || a.shape(1) != 3) throw py::value_error(std::string(what) + " must have shape (N, 3)");
        return std::size_t(a.shape(0));
    };
    const std::size_t n = rows3(root, "root");
    if (rows3(mid, "mid") != n || rows3(end, "end") != n || rows3(target, "target") != n ||
        (pole && rows3(*pole, "pole") != n))
        throw py::value_error("mid, end, target and pole must have N rows like root");
    // Structure of arrays: the batch reads x, y and z each from its own array.
    std::vector<float> in(15 * n);
    const Array<float>* sources[] = {&root, &mid, &end, &target, pole ? &*pole : nullptr};
    for (std::size_t p = 0; p < 5; ++p)
        if (sources[p])
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t k = 0; k < 3; ++k) in[(3 * p + k) * n + i] = sources[p]->data()[3 * i + k];
    std::vector<float> outs(15 * n);
    std::vector<std::uint8_t> flags(n);
    anim::TwoBoneBatch b;
    b.count = n;
    for (int k = 0; k < 3; ++k) {
        const auto K = std::size_t(k);
        b.root[k] = in.data() + (0 + K) * n, b.mid[k] = in.data() + (3 + K) * n, b.end[k] = in.data() + (6 + K) * n;
        b.target[k] = in.data() + (9 + K) * n;
        if (pole) b.pole[k] = in.data() + (12 + K) * n;
        b.mid_out[k] = outs.data() + (8 + K) * n, b.end_out[k] = outs.data() + (11 + K) * n;
    }
    for (int k = 0; k < 4; ++k) {
        b.root_rotation[k] = outs.data() + std::size_t(k) * n;
        b.mid_rotation[k] = outs.data() + (4 + std::size_t(k)) * n;
    }
    b.error = outs.data() + 14 * n;
    b.flags = flags.data();
    b.soften = soften;
    b.weight = weight;
    {
        py::gil_scoped_release release;
        anim::solve_two_bone(b);
    }
    const auto gather = [&](std::size_t first, py::ssize_t width) {
        auto a = empty<float>({py::ssize_t(n), width});
        for (std::size_t i = 0; i < n; ++i)
            for (py::ssize_t k = 0; k < width; ++k)
                a.mutable_data()[i * std::size_t(width) + std::size_t(k)] = outs[(first + std::size_t(k)) * n + i];
        return a;
    };
    auto reach = py::array_t<bool>(py::ssize_t(n)), ill = py::array_t<bool>(py::ssize_t(n));
    for (std::size_t i = 0; i < n; ++i) {
        reach.mutable_data()[i] = (flags[i] & anim::two_bone_reachable) != 0;
        ill.mutable_data()[i] = (flags[i] & anim::two_bone_ill_conditioned) != 0;
    }
    auto err = empty<float>({py::ssize_t(n)});
    std::copy(outs.begin() + std::ptrdiff_t(14 * n), outs.end(), err.mutable_data());
    py::dict d;
    d["root_rotation"] = gather(0, 4), d["mid_rotation"] = gather(4, 4), d["mid"] = gather(8, 3),
    d["end"] = gather(11, 3);
    d["error"] = err, d["reachable"] = reach, d["ill_conditioned"] = ill;
    return d;
}

py::dict aim(const Array<double>& rotation, const Array<double>& position, const Array<double>& target,
             const std::array<double, 3>& forward, const std::array<double, 3>& up, const std::array<double, 3>& pole,
             const std::array<double, 3>& offset, double weight) {
    const std::size_t n = rows_of(rotation, 4, "rotation");
    if (rows_of(position, 3, "position") != n || rows_of(target, 3, "target") != n)
        throw py::value_error("position and target must have N rows like rotation");
    auto c = empty<double>({py::ssize_t(n), 4});
    auto reached = py::array_t<bool>(py::ssize_t(n)), ill = py::array_t<bool>(py::ssize_t(n));
    for (std::size_t i = 0; i < n; ++i) {
        anim::AimGoal<double> g;
        g.target = vec_at(target.data() + 3 * i);
        g.forward = {forward[0], forward[1], forward[2]};
        g.up = {up[0], up[1], up[2]};
        g.pole = {pole[0], pole[1], pole[2]};
        g.offset = {offset[0], offset[1], offset[2]};
        g.weight = weight;
        const auto s = anim::solve_aim(
            anim::Transform<double>{normalize(quat_at(rotation.data() + 4 * i)), vec_at(position.data() + 3 * i)}, g);
        put_quat(c.mutable_data() + 4 * i, s.correction);
        reached.mutable_data()[i] = s.reached;
        ill.mutable_data()[i] = s.ill_conditioned;
    }
    py::dict d;
    d["correction"] = c, d["reached"] = reached, d["ill_conditioned"] = ill;
    return d;
}

// A limit from Python: (reference xyzw, twist_axis, swing_axis, swing_1, swing_2, twist_min, twist_max).
using LimitTuple =
    std::tuple<std::array<double, 4>, std::array<double, 3>, std::array<double, 3>, double, double, double, double>;

anim::SwingTwistLimit<double> limit_of(const LimitTuple& t) {
    const auto& [q, ta, sa, s1, s2, lo, hi] = t;
    anim::SwingTwistLimit<double> l;
    l.reference = normalize(Quat<double>::from_xyzw(q[0], q[1], q[2], q[3]));
    l.twist_axis = {ta[0], ta[1], ta[2]};
    l.swing_axis = {sa[0], sa[1], sa[2]};
    if (!(norm(l.twist_axis) > 0)) throw py::value_error("a limit's twist axis must not be zero");
    l.twist_axis = l.twist_axis / norm(l.twist_axis);
    l.swing_1 = s1, l.swing_2 = s2, l.twist_min = lo, l.twist_max = hi;
    if (!(s1 >= 0 && s2 >= 0 && lo <= hi))
        throw py::value_error("a limit needs swing angles ≥ 0 and twist_min ≤ twist_max");
    return l;
}

py::dict chain(const std::string& solver, const std::array<double, 4>& base_rotation,
               const std::array<double, 3>& base_position, const Array<double>& offsets, const Array<double>& rotations,
               const std::array<double, 3>& target, const std::vector<std::optional<LimitTuple>>& limits,
               std::size_t iterations, double tolerance) {
    anim::IkChain<double> c;
    c.base.rotation =
        normalize(Quat<double>::from_xyzw(base_rotation[0], base_rotation[1], base_rotation[2], base_rotation[3]));
    c.base.translation = {base_position[0], base_position[1], base_position[2]};
    const std::size_t n = rows_of(rotations, 4, "rotations");
    if (rows_of(offsets, 3, "offsets") != n + 1)
        throw py::value_error("offsets must have one row more than rotations (the effector's), got " +
                              std::to_string(offsets.shape(0)) + " for " + std::to_string(n));
    if (n == 0) throw py::value_error("a chain needs at least one joint");
    for (std::size_t i = 0; i <= n; ++i) c.offsets.push_back(vec_at(offsets.data() + 3 * i));
    for (std::size_t i = 0; i < n; ++i) c.rotations.push_back(normalize(quat_at(rotations.data() + 4 * i)));
    if (!limits.empty()) {
        if (limits.size() != n) throw py::value_error("limits must be empty or one per joint (None where free)");
        for (const auto& l : limits) c.limits.push_back(l ? std::optional(limit_of(*l)) : std::nullopt);
    }
    anim::ChainOptions<double> o;
    o.max_iterations = iterations;
    o.tolerance = tolerance;
    const Vec3<double> t{target[0], target[1], target[2]};
    anim::ChainSolution<double> s;
    if (solver == "ccd")
        s = anim::solve_ccd(c, t, o);
    else if (solver == "fabrik")
        s = anim::solve_fabrik(c, t, o);
    else
        throw py::value_error("solver must be 'ccd' or 'fabrik', got '" + solver + "'");
    auto out = empty<double>({py::ssize_t(n), 4});
    for (std::size_t i = 0; i < n; ++i) put_quat(out.mutable_data() + 4 * i, c.rotations[i]);
    auto positions = empty<double>({py::ssize_t(n + 1), 3});
    std::vector<Vec3<double>> x(n + 1);
    anim::chain_positions(c, std::span<Vec3<double>>(x));
    for (std::size_t i = 0; i <= n; ++i) put_vec(positions.mutable_data() + 3 * i, x[i]);
    py::dict d;
    d["rotations"] = out, d["positions"] = positions, d["error"] = s.error, d["iterations"] = s.iterations,
    d["converged"] = s.converged;
    return d;
}

// FABRIK for a crowd in float32 on the SIMD kernels (orient/batch/ik.hpp): one chain's offsets
// and limits, each character's rotations (C, n, 4), target (C, 3) and optional base.
py::tuple fabrik_crowd(const Array<double>& offsets, const Array<float>& rotations, const Array<float>& targets,
                       const std::optional<Array<float>>& base_rotation,
                       const std::optional<Array<float>>& base_position,
                       const std::vector<std::optional<LimitTuple>>& limits, std::size_t iterations, float tolerance) {
    const std::size_t n1 = rows_of(offsets, 3, "offsets");
    if (n1 < 2) throw py::value_error("a chain needs at least one joint and its effector (two offsets)");
    const std::size_t n = n1 - 1;
    if (rotations.ndim() != 3 || std::size_t(rotations.shape(1)) != n || rotations.shape(2) != 4)
        throw py::value_error("rotations must have shape (characters, " + std::to_string(n) + ", 4)");
    const std::size_t count = std::size_t(rotations.shape(0));
    const auto rows = [&](const Array<float>& a, py::ssize_t k, const char* what) {
        if (a.ndim() != 2 || std::size_t(a.shape(0)) != count || a.shape(1) != k)
            throw py::value_error(std::string(what) + " must have shape (characters, " + std::to_string(k) + ")");
    };
    rows(targets, 3, "targets");
    if (base_rotation) rows(*base_rotation, 4, "base_rotation");
    if (base_position) rows(*base_position, 3, "base_position");
    if (!limits.empty() && limits.size() != n)
        throw py::value_error("limits must be empty or one per joint (None where free)");
    std::vector<float> o(offsets.data(), offsets.data() + offsets.size());
    std::vector<std::optional<anim::SwingTwistLimit<float>>> lim(limits.size());
    for (std::size_t j = 0; j < limits.size(); ++j)
        if (limits[j]) {
            const auto l = limit_of(*limits[j]);
            anim::SwingTwistLimit<float> f;
            f.reference = Quat<float>::from_xyzw(float(l.reference.x), float(l.reference.y), float(l.reference.z),
                                                 float(l.reference.w));
            f.twist_axis = {float(l.twist_axis.x), float(l.twist_axis.y), float(l.twist_axis.z)};
            f.swing_axis = {float(l.swing_axis.x), float(l.swing_axis.y), float(l.swing_axis.z)};
            f.swing_1 = float(l.swing_1), f.swing_2 = float(l.swing_2), f.twist_min = float(l.twist_min),
            f.twist_max = float(l.twist_max);
            lim[j] = f;
        }
    // Per component, per joint, per character.
    const auto split = [&](const float* p, std::size_t per, std::size_t width) {
        std::vector<float> v(per * width * count);
        for (std::size_t i = 0; i < count; ++i)
            for (std::size_t j = 0; j < per; ++j)
                for (std::size_t k = 0; k < width; ++k) v[(k * per + j) * count + i] = p[(i * per + j) * width + k];
        return v;
    };
    std::vector<float> q = split(rotations.data(), n, 4), t = split(targets.data(), 1, 3);
    std::vector<float> br = base_rotation ? split(base_rotation->data(), 1, 4) : std::vector<float>{};
    std::vector<float> bp = base_position ? split(base_position->data(), 1, 3) : std::vector<float>{};
    auto error = empty<float>({py::ssize_t(count)});
    anim::ChainBatch b;
    b.count = count, b.joints = n, b.offsets = o.data(), b.limits = lim.empty() ? nullptr : lim.data();
    for (std::size_t k = 0; k < 4; ++k) {
        b.rotations[k] = q.data() + k * n * count;
        if (base_rotation) b.base_rotation[k] = br.data() + k * count;
    }
    for (std::size_t k = 0; k < 3; ++k) {
        b.target[k] = t.data() + k * count;
        if (base_position) b.base_position[k] = bp.data() + k * count;
    }
    b.max_iterations = iterations;
    b.tolerance = tolerance;
    b.error = error.mutable_data();
    {
        py::gil_scoped_release release;
        anim::solve_fabrik(b);
    }
    auto out = empty<float>({py::ssize_t(count), py::ssize_t(n), 4});
    for (std::size_t i = 0; i < count; ++i)
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t k = 0; k < 4; ++k) out.mutable_data()[(i * n + j) * 4 + k] = q[(k * n + j) * count + i];
    return py::make_tuple(out, error);
}

py::tuple limit_apply(const LimitTuple& limit, const Array<double>& q) {
    const auto l = limit_of(limit);
    const std::size_t n = rows_of(q, 4, "quaternions");
    auto out = empty<double>({py::ssize_t(n), 4});
    auto v = empty<double>({py::ssize_t(n)});
    for (std::size_t i = 0; i < n; ++i) {
        const auto r = normalize(quat_at(q.data() + 4 * i));
        v.mutable_data()[i] = anim::violation(l, r);
        put_quat(out.mutable_data() + 4 * i, anim::clamp(l, r));
    }
    return py::make_tuple(out, v);
}

std::vector<std::string> roles(const std::vector<std::string>& names) { return anim::joint_roles(names); }

// anim::ik_frames on a BVH's frames, written back in its channels.
py::tuple bvh_ik(const BvhFile& in, const std::string& solver, const std::vector<std::size_t>& joints,
                 std::size_t first, std::size_t last, const Array<double>& targets,
                 const std::optional<std::array<double, 3>>& pole, double soften, double weight,
                 const std::array<double, 3>& forward, const std::array<double, 3>& up,
                 const std::array<double, 3>& world_up, std::size_t iterations, double tolerance) {
    using S = anim::FramesIk<double>::Solver;
    anim::FramesIk<double> g;
    if (solver == "two-bone")
        g.solver = S::two_bone;
    else if (solver == "ccd")
        g.solver = S::ccd;
    else if (solver == "fabrik")
        g.solver = S::fabrik;
    else if (solver == "aim")
        g.solver = S::aim;
    else
        throw py::value_error("solver must be 'two-bone', 'ccd', 'fabrik' or 'aim', got '" + solver + "'");
    g.joints = joints;
    g.first = first;
    g.last = last;
    for (std::size_t i = 0, n = rows_of(targets, 3, "targets"); i < n; ++i)
        g.targets.push_back(vec_at(targets.data() + 3 * i));
    if (pole) g.pole = Vec3<double>{(*pole)[0], (*pole)[1], (*pole)[2]};
    g.soften = soften;
    g.weight = weight;
    g.forward = {forward[0], forward[1], forward[2]};
    g.up = {up[0], up[1], up[2]};
    g.world_up = {world_up[0], world_up[1], world_up[2]};
    g.chain.max_iterations = iterations;
    g.chain.tolerance = tolerance;
    const Animation a = in.animation("slerp");
    auto frames = take(
        anim::bake(a.clip, bake_at(in.bvh.frame_time > 0 ? in.bvh.frame_time : 1.0 / 30, a.duration_slack)), in.path);
    const auto r = take(anim::ik_frames(a.skeleton, frames, g), in.path);
    io::BvhFromClipOptions o;
    o.filter_euler = true;
    py::dict d;
    d["worst"] = r.worst, d["missed"] = r.missed, d["ill_conditioned"] = r.ill_conditioned;
    return py::make_tuple(BvhFile{take(io::to_bvh(in.bvh, frames, o), in.path), in.path}, d);
}

}  // namespace

void bind_edit(py::module_& m) {
    m.def("retarget", &retarget, py::arg("source"), py::arg("seconds_per_frame"), py::arg("target"), py::arg("map"),
          py::arg("rest"), py::arg("target_rest"), py::arg("feet"), py::arg("height"), py::arg("speed"),
          py::arg("min_duration"), py::arg("blend"), py::arg("like"));
    m.def("joint_roles", &roles, py::arg("names"));
    m.def("bvh_ik", &bvh_ik, py::arg("bvh"), py::arg("solver"), py::arg("joints"), py::arg("first"), py::arg("last"),
          py::arg("targets"), py::arg("pole"), py::arg("soften"), py::arg("weight"), py::arg("forward"), py::arg("up"),
          py::arg("world_up"), py::arg("iterations"), py::arg("tolerance"));
    m.def("bvh_from_channels", &bvh_from_channels, py::arg("names"), py::arg("parents"), py::arg("offsets"),
          py::arg("frame_time"), py::arg("channels"), py::arg("motion"), py::arg("end_sites"));
    m.def("bvh_from_rotations", &bvh_from_rotations, py::arg("names"), py::arg("parents"), py::arg("offsets"),
          py::arg("frame_time"), py::arg("rotations"), py::arg("translations"), py::arg("orders"), py::arg("positions"),
          py::arg("end_sites"));
    m.def("bvh_slice", &slice, py::arg("bvh"), py::arg("first"), py::arg("last"), py::arg("step"));
    m.def("bvh_end_sites", &end_sites, py::arg("bvh"));
    m.def("world", &world, py::arg("animation"), py::arg("times"), py::arg("sites"));
    m.def("animation_to_bvh", &animation_to_bvh, py::arg("animation"), py::arg("seconds_per_frame"), py::arg("order"),
          py::arg("scale"), py::arg("filter_euler"));
    m.def("euler_filter", &euler_filter, py::arg("angles"), py::arg("seq"));
    m.def("two_bone", &two_bone, py::arg("root"), py::arg("mid"), py::arg("end"), py::arg("target"), py::arg("pole"),
          py::arg("hinge"), py::arg("soften"), py::arg("weight"));
    m.def("two_bone_float", &two_bone_float, py::arg("root"), py::arg("mid"), py::arg("end"), py::arg("target"),
          py::arg("pole"), py::arg("soften"), py::arg("weight"));
    m.def("aim", &aim, py::arg("rotation"), py::arg("position"), py::arg("target"), py::arg("forward"), py::arg("up"),
          py::arg("pole"), py::arg("offset"), py::arg("weight"));
    m.def("chain", &chain, py::arg("solver"), py::arg("base_rotation"), py::arg("base_position"), py::arg("offsets"),
          py::arg("rotations"), py::arg("target"), py::arg("limits"), py::arg("iterations"), py::arg("tolerance"));
    m.def("fabrik_crowd", &fabrik_crowd, py::arg("offsets"), py::arg("rotations"), py::arg("targets"),
          py::arg("base_rotation"), py::arg("base_position"), py::arg("limits"), py::arg("iterations"),
          py::arg("tolerance"));
    m.def("limit_apply", &limit_apply, py::arg("limit"), py::arg("quaternions"));
}

}  // namespace orient::python
