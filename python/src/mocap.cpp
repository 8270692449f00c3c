// Motion capture for Python: a BVH file as data (`BvhFile`: hierarchy and channels), and an
// animation (`Animation`: skeleton and clip, from BVH or glTF) sampled into NumPy arrays, with
// forward kinematics, blending and export. python/orient/bvh.py, gltf.py and anim.py wrap
// these; their errors become exceptions that carry the file, line and column.

#include "mocap.hpp"

#include <pybind11/stl.h>

namespace orient::python {
namespace {

using namespace mocap;

py::tuple read_bvh(const std::string& path, bool lenient) {
    io::BvhReadOptions o;
    o.lenient_frame_count = lenient;
    auto r = take(io::read_bvh_file(path, o), path);
    return py::make_tuple(BvhFile{std::move(r.bvh), path}, texts_of(r.warnings));
}

py::tuple parse_bvh(const std::string& text, const std::string& source, bool lenient) {
    io::BvhReadOptions o;
    o.lenient_frame_count = lenient;
    auto r = take(io::read_bvh(text, source, o), source);
    return py::make_tuple(BvhFile{std::move(r.bvh), source}, texts_of(r.warnings));
}

py::tuple read_gltf(const std::string& path, std::size_t index) {
    auto g = take(io::read_gltf<double>(path, index), path);
    return py::make_tuple(Animation{std::move(g.skeleton), std::move(g.clip), 0, g.duration_slack},
                          texts_of(g.warnings));
}

}  // namespace

void bind_mocap(py::module_& m) {
    py::class_<Animation>(m, "Animation")
        .def_property_readonly("names", &Animation::names)
        .def_property_readonly("parents", &Animation::parents)
        .def_property_readonly("duration", [](const Animation& a) { return a.clip.duration(); })
        .def_property_readonly("frame_time", [](const Animation& a) { return a.frame_time; })
        .def("rest", &Animation::rest)
        .def("sample", &Animation::sample, py::arg("times"))
        .def("positions", &Animation::positions, py::arg("times"))
        .def("scales", &Animation::scales, py::arg("times"))
        .def("bake", &Animation::bake, py::arg("seconds_per_frame"))
        .def("blend", &Animation::blend, py::arg("other"), py::arg("weight"), py::arg("seconds_per_frame"),
             py::arg("mask"))
        .def("to_gltf", &Animation::to_gltf, py::arg("path"), py::arg("seconds_per_frame"), py::arg("scale"),
             py::arg("up"), py::arg("overwrite"));

    py::class_<BvhFile>(m, "BvhFile")
        .def_property_readonly("path", [](const BvhFile& b) { return text_of(b.path); })
        .def_property_readonly("names",
                               [](const BvhFile& b) {
                                   py::list n;
                                   for (const auto& j : b.bvh.joints) n.append(text_of(j.name));
                                   return n;
                               })
        .def_property_readonly("parents",
                               [](const BvhFile& b) {
                                   std::vector<int> p;
                                   for (const auto& j : b.bvh.joints) p.push_back(j.parent);
                                   return p;
                               })
        .def_property_readonly("frame_time", [](const BvhFile& b) { return b.bvh.frame_time; })
        .def_property_readonly("frames", [](const BvhFile& b) { return b.bvh.frames; })
        .def("offsets", &BvhFile::offsets)
        .def("orders", &BvhFile::orders)
        .def("channels", &BvhFile::channels)
        .def("channel_labels", &BvhFile::channel_labels)
        .def("animation", &BvhFile::animation, py::arg("method"))
        .def("report", &BvhFile::report, py::arg("lock_degrees"))
        .def("convert", &BvhFile::convert, py::arg("order"), py::arg("joint_orders"), py::arg("fps"),
             py::arg("nominal"), py::arg("method"), py::arg("filter_euler"))
        .def("blend", &BvhFile::blend, py::arg("other"), py::arg("weight"), py::arg("method"), py::arg("filter_euler"),
             py::arg("mask"))
        .def("text", &BvhFile::text, py::arg("precision"));

    m.def(
        "similar_names",
        [](const std::vector<std::string>& names, const std::string& name) { return anim::similar_names(names, name); },
        py::arg("names"), py::arg("name"));
    m.def("read_bvh", &read_bvh, py::arg("path"), py::arg("lenient"));
    m.def("parse_bvh", &parse_bvh, py::arg("text"), py::arg("source"), py::arg("lenient"));
    m.def("read_gltf", &read_gltf, py::arg("path"), py::arg("animation"));
}

}  // namespace orient::python
