// FBX, Collada and the other formats assimp reads, for Python (python/orient/fbx.py): a take as
// an `Animation` with what the reader found (take, units, rest, key times), and a file's report
// as a dict like `orient fbx info --json`.

#include "mocap.hpp"

#include <orient/io/assimp.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>


namespace orient::python {
namespace {

using namespace mocap;

py::object vec_or_none(const std::optional<Vec3<double>>& v) {
    if (!v) return py::none();
    return py::make_tuple(v->x, v->y, v->z);
}

py::dict take_dict(const io::SceneTakeInfo& t) {
    py::dict d;
    d["name"] = text_of(t.name);
    d["start"] = t.start;
    d["duration"] = t.duration;
    d["ticks_per_second"] = t.ticks_per_second;
    d["channels"] = t.channels;
    d["rotation_keys"] = t.rotation_keys;
    d["position_keys"] = t.position_keys;
    d["scaling_keys"] = t.scaling_keys;
    d["key_rate"] = t.key_rate ? py::object(py::float_(*t.key_rate)) : py::none();
    return d;
}

py::tuple read_scene(const std::string& path, const std::string& take_name, std::optional<double> metres_per_unit,
                     const std::string& up, bool zero_rest) {
    io::SceneReadOptions o;
    o.take = take_name;
    o.metres_per_unit = metres_per_unit;
    if (up == "y")
        o.up = io::SceneUp::y;
    else if (up == "z")
        o.up = io::SceneUp::z;
    else if (up == "file")
        o.up = io::SceneUp::file;
    else
        throw py::value_error("up must be 'y', 'z' or 'file', not '" + up + "'");
    o.zero_rest = zero_rest;
    auto r = [&] {
        py::gil_scoped_release release;
        return io::read_scene<double>(path, o);
    }();
    // A take that is not there, a unit the file cannot be converted to: the caller's mistake.
    if (!r && r.error().code == ErrorCode::invalid_argument) throw py::value_error(r.error().message);
    io::SceneAnimation<double> g = take(std::move(r), path);
    const double rate = g.take_info.key_rate.value_or(0);
    py::dict meta;
    meta["take"] = g.take ? py::object(py::int_(*g.take)) : py::none();
    meta["take_info"] = take_dict(g.take_info);
    meta["metres_per_unit"] = g.metres_per_unit ? py::object(py::float_(*g.metres_per_unit)) : py::none();
    meta["rest"] = g.rest;
    meta["key_times"] = py::array_t<double>(py::ssize_t(g.key_times.size()), g.key_times.data());
    // An Animation keyed at the file's rate where its keys are evenly spaced (frame_time), else 0.
    Animation a{std::move(g.skeleton), std::move(g.clip), rate > 0 ? 1 / rate : 0, g.duration_slack};
    return py::make_tuple(std::move(a), texts_of(g.warnings), meta);
}

py::dict describe_scene(const std::string& path) {
    auto r = [&] {
        py::gil_scoped_release release;
        return io::describe_scene(path);
    }();
    const io::SceneInfo info = take(std::move(r), path);
    py::dict d;
    d["format"] = text_of(info.format);
    d["format_version"] = text_of(info.format_version);
    d["generator"] = text_of(info.generator);
    d["metres_per_unit"] = info.metres_per_unit ? py::object(py::float_(*info.metres_per_unit)) : py::none();
    d["unit_source"] = text_of(info.unit_source);
    d["up"] = vec_or_none(info.up);
    d["front"] = vec_or_none(info.front);
    d["meshes"] = info.meshes;
    d["bones"] = info.bones;
    d["joints"] = info.joints;
    py::list nodes;
    for (const auto& n : info.nodes) {
        py::dict x;
        x["name"] = text_of(n.name);
        x["parent"] = n.parent >= 0 ? py::object(py::int_(n.parent)) : py::none();
        x["joint"] = n.joint >= 0 ? py::object(py::int_(n.joint)) : py::none();
        x["folded_into"] = n.folded_into >= 0 ? py::object(py::int_(n.folded_into)) : py::none();
        x["bone"] = n.bone;
        x["mesh"] = n.mesh;
        nodes.append(x);
    }
    d["nodes"] = nodes;
    py::list takes;
    for (const auto& t : info.takes) takes.append(take_dict(t));
    d["takes"] = takes;
    d["warnings"] = texts_of(info.warnings);
    return d;
}

}  // namespace

void bind_fbx(py::module_& m) {
    m.def("read_scene", &read_scene, py::arg("path"), py::arg("take"), py::arg("metres_per_unit"), py::arg("up"),
          py::arg("zero_rest"));
    m.def("describe_scene", &describe_scene, py::arg("path"));
}

}  // namespace orient::python
