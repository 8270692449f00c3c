// Other tools' conventions (orient/conventions.hpp) on arrays, for orient.conventions: the
// tool's three Euler numbers per row to quaternions (x, y, z, w) and back, in float64.

#include "arrays.hpp"
#include "bindings.hpp"

#include <orient/conventions.hpp>

#include <cmath>
#include <string>

namespace orient::python {
namespace {

conventions::ToolConvention euler_convention(const std::string& name) {
    auto t = conventions::tool_convention(name);
    if (!t) throw py::value_error(t.error().message);
    if (t->kind != conventions::ToolKind::euler)
        throw py::value_error("'" + name + "' is a quaternion's memory order (x, y, z, w), not Euler angles");
    return *t;
}

// (n, 3) angles in radians, in the tool's order → (n, 4) quaternions in orient's frame.
Array<double> from_tool(const std::string& name, const Array<double>& angles) {
    const auto t = euler_convention(name);
    const auto n = static_cast<std::size_t>(angles.shape(0));
    Array<double> out({py::ssize_t(n), py::ssize_t(4)});
    const double* a = angles.data();
    double* q = out.mutable_data();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < 3; ++k)
            if (!std::isfinite(a[3 * i + k]))
                throw py::value_error("Found non-finite angles: row " + std::to_string(i) + " of `angles`");
        conventions::from_tool(t, std::array<double, 3>{a[3 * i], a[3 * i + 1], a[3 * i + 2]}).to_xyzw(q + 4 * i);
    }
    return out;
}

// (n, 4) unit quaternions → the tool's (n, 3) angles in radians and each row's gimbal lock.
py::tuple to_tool(const std::string& name, const Array<double>& quats) {
    const auto t = euler_convention(name);
    const auto n = static_cast<std::size_t>(quats.shape(0));
    Array<double> out({py::ssize_t(n), py::ssize_t(3)});
    py::array_t<bool> lock{py::ssize_t(n)};
    const double* q = quats.data();
    double* a = out.mutable_data();
    bool* l = lock.mutable_data();
    for (std::size_t i = 0; i < n; ++i) {
        const auto e = conventions::to_tool(t, Quat<double>::from_xyzw(q + 4 * i));
        for (std::size_t k = 0; k < 3; ++k) a[3 * i + k] = e.angles[k];
        l[i] = e.gimbal_lock;
    }
    return py::make_tuple(out, lock);
}

py::tuple tool_info(const std::string& name) {
    auto t = conventions::tool_convention(name);
    if (!t) throw py::value_error(t.error().message);
    py::list names;
    for (const auto& s : t->names) names.append(std::string(s));
    return py::make_tuple(t->name, t->kind == conventions::ToolKind::euler ? "euler" : "xyzw", names);
}

}  // namespace

void bind_conventions(py::module_& m) {
    m.def("tool_from", &from_tool, py::arg("name"), py::arg("angles"));
    m.def("tool_to", &to_tool, py::arg("name"), py::arg("quats"));
    m.def("tool_info", &tool_info, py::arg("name"));
    py::list examples;
    for (const std::string_view e : conventions::tool_convention_examples()) examples.append(std::string(e));
    m.attr("tool_examples") = examples;
}

}  // namespace orient::python
