#pragma once
// NumPy arrays in, orient::batch out: the glue every binding shares. Arrays arrive as NumPy
// lays them out — rows of quaternions (x, y, z, w), of vectors, of 3×3 matrices — which are
// the bytes of orient's Quat, Vec3 and Mat3, so the batch kernels read and write them in place
// (their array-of-structures form: interleaved loads and stores inside the kernel's one pass,
// no transposition and no temporary arrays; docs/python.md, "Arrays and dtypes"). Large calls
// are split over the machine's cores, with the GIL released.

#include <orient/batch.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>
#include <span>
#include <thread>
#include <vector>

namespace orient::python {

namespace py = pybind11;

template <class T>
using Array = py::array_t<T, py::array::c_style>;

// Rows per batch call: enough to make the call's fixed cost negligible, few enough that the
// per-block scratch arrays (flags, errors) stay in the first-level cache.
inline constexpr std::size_t block = 2048;

// Runs f(begin, end) over [0, n): in this thread below `serial_limit`, otherwise split into one
// contiguous range per hardware thread. The caller releases the GIL.
template <class F>
void parallel_for(std::size_t n, F&& f, std::size_t serial_limit = std::size_t{1} << 15) {
    if (n < serial_limit) {
        f(std::size_t{0}, n);
        return;
    }
    static const std::size_t hw = std::max(1u, std::thread::hardware_concurrency());  // a system call
    const std::size_t parts = std::min<std::size_t>(hw, n / (serial_limit / 2));
    if (parts <= 1) {
        f(std::size_t{0}, n);
        return;
    }
    std::vector<std::jthread> workers;
    workers.reserve(parts - 1);
    const std::size_t step = (n + parts - 1) / parts;
    for (std::size_t p = 1; p < parts; ++p) {
        const std::size_t b = std::min(n, p * step), e = std::min(n, b + step);
        workers.emplace_back([&f, b, e] { f(b, e); });
    }
    f(std::size_t{0}, std::min(n, step));
}

// Runs f(begin, count) over [0, n) in blocks of at most `block`, in parallel for large n.
template <class F>
void for_blocks(std::size_t n, F&& f) {
    parallel_for(n, [&f](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; i += block) f(i, std::min(block, e - i));
    });
}

// The rows of a NumPy array (C-contiguous, of T, trailing shape 4, 3 or (3, 3)) as orient's
// types: the same bytes (batch.hpp's row functions assume packed members, as asserted here).
template <class R, class T>
const R* as_rows(const Array<T>& a) {
    static_assert(sizeof(R) % sizeof(T) == 0 && alignof(R) == alignof(T), "rows of packed T");
    return reinterpret_cast<const R*>(a.data());
}
template <class R, class T>
R* as_rows(Array<T>& a) {
    return reinterpret_cast<R*>(a.mutable_data());
}

// A new C-contiguous array of shape `shape`.
template <class T>
Array<T> empty(std::vector<py::ssize_t> shape) {
    return Array<T>(std::move(shape));
}

// Rows of an array whose trailing dimensions are fixed (checked by the Python layer, asserted
// here): its first dimension, or 1 for a single row.
template <class T>
std::size_t rows(const Array<T>& a, py::ssize_t row_size) {
    if (a.size() % row_size != 0) throw py::value_error("internal: array size is not a multiple of its row size");
    return static_cast<std::size_t>(a.size() / row_size);
}

// The common shape of a conversion: rows of RI in, rows of RO out (the output shaped
// (n, tail...)), block by block through `kernel(in_rows, out_rows)` (spans of one block), with
// the GIL released.
template <class RI, class RO, class T, class F>
Array<T> map_batch(const Array<T>& input, std::vector<py::ssize_t> tail, F kernel) {
    const std::size_t n = rows(input, sizeof(RI) / sizeof(T));
    tail.insert(tail.begin(), static_cast<py::ssize_t>(n));
    auto out = empty<T>(std::move(tail));
    const RI* in = as_rows<RI>(input);
    RO* o = as_rows<RO>(out);
    py::gil_scoped_release release;
    for_blocks(n, [&](std::size_t first, std::size_t k) {
        kernel(std::span<const RI>(in + first, k), std::span<RO>(o + first, k));
    });
    return out;
}

// One row at a time through `f(in_row, out_row)` (scalar functions), in parallel.
template <class TI, class TO, unsigned KI, unsigned KO, class F>
Array<TO> map_rows(const Array<TI>& input, std::vector<py::ssize_t> tail, F f) {
    const std::size_t n = rows(input, KI);
    tail.insert(tail.begin(), static_cast<py::ssize_t>(n));
    auto out = empty<TO>(std::move(tail));
    const TI* in = input.data();
    TO* o = out.mutable_data();
    py::gil_scoped_release release;
    parallel_for(n, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) f(in + KI * i, o + KO * i);
    });
    return out;
}

}  // namespace orient::python
