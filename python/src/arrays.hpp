#pragma once
// NumPy arrays in, orient::batch out: the glue every binding shares. Arrays arrive as NumPy
// lays them out — rows of quaternions (x, y, z, w), of vectors, of 3×3 matrices (array of
// structures) — and the batch kernels take one span per component (structure of arrays). Each
// call therefore runs in blocks of `block` elements: the block is transposed into small SoA
// buffers that stay in the first-level cache, the kernel runs on them, and the result is
// transposed back into the output array. Memory traffic is that of reading the input and
// writing the output once; the transposes cost about a copy that never leaves the cache
// (docs/python.md, "Arrays and dtypes"). Large calls are split over the machine's cores, with
// the GIL released.

#include <orient/batch.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <thread>
#include <vector>

namespace orient::python {

namespace py = pybind11;

template <class T>
using Array = py::array_t<T, py::array::c_style>;

inline constexpr std::size_t block = 512;

// A block's length rounded up to whole SIMD vectors (16 lanes covers every target), so that
// every element goes through the vector code: the batch kernels send a partial last vector
// through the scalar reference, whose last bit may differ, and then equal inputs at different
// positions (the last few of an array) could give different outputs. `load` fills the padding
// with copies of the last row.
inline std::size_t padded(std::size_t n) { return std::min(block, (n + 15) / 16 * 16); }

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

// SoA buffers of one block: `k` components, each `block` long.
template <class T, unsigned K>
struct Soa {
    std::array<std::array<T, block>, K> c;  // not zeroed: every use loads first

    std::span<T> part(unsigned k, std::size_t n) { return {c[k].data(), n}; }
    batch::Quats<T> quats(std::size_t n) requires(K >= 4) { return {part(0, n), part(1, n), part(2, n), part(3, n)}; }
    batch::Vecs<T> vecs(std::size_t n) requires(K >= 3) { return {part(0, n), part(1, n), part(2, n)}; }
    batch::Mats<T> mats(std::size_t n) requires(K >= 9) {
        batch::Mats<T> m;
        for (unsigned k = 0; k < 9; ++k) m.m[k] = part(k, n);
        return m;
    }

    // Rows `first … first + n` of a (rows × K) array (or row 0 repeated, when `broadcast`),
    // and copies of the last up to `padded(n)`.
    void load(const T* rows, std::size_t first, std::size_t n, bool broadcast = false) {
        const std::size_t np = padded(n);
        if (broadcast) {
            for (unsigned k = 0; k < K; ++k) std::fill_n(c[k].begin(), np, rows[k]);
            return;
        }
        const T* p = rows + first * K;
        for (std::size_t i = 0; i < n; ++i, p += K)
            for (unsigned k = 0; k < K; ++k) c[k][i] = p[k];
        if (n > 0)
            for (unsigned k = 0; k < K; ++k)
                std::fill(c[k].begin() + static_cast<std::ptrdiff_t>(n), c[k].begin() + static_cast<std::ptrdiff_t>(np),
                          c[k][n - 1]);
    }
    void store(T* rows, std::size_t first, std::size_t n) const {
        T* p = rows + first * K;
        for (std::size_t i = 0; i < n; ++i, p += K)
            for (unsigned k = 0; k < K; ++k) p[k] = c[k][i];
    }
};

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

// The common shape of a conversion: rows of KI values in, rows of KO values out (the output
// shaped (n, tail...)), block by block through `kernel(in, out, m)` on SoA buffers of m =
// padded(count) elements, with the GIL released.
template <class T, unsigned KI, unsigned KO, class F>
Array<T> map_blocks(const Array<T>& input, std::vector<py::ssize_t> tail, F kernel) {
    const std::size_t n = rows(input, KI);
    tail.insert(tail.begin(), static_cast<py::ssize_t>(n));
    auto out = empty<T>(std::move(tail));
    const T* in = input.data();
    T* o = out.mutable_data();
    py::gil_scoped_release release;
    for_blocks(n, [&](std::size_t first, std::size_t k) {
        Soa<T, KI> a;
        Soa<T, KO> b;
        a.load(in, first, k);
        kernel(a, b, padded(k));
        b.store(o, first, k);
    });
    return out;
}

// The same one row at a time through `f(in_row, out_row)` (scalar functions), in parallel.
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
