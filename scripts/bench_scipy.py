#!/usr/bin/env python3
"""scipy's Rotation (Debian's python3-scipy) on the operations of bench/bench_batch.cpp, for the
same table: N = 1024 and 4·10⁶ random unit quaternions, float64 (scipy computes in double).
Each operation is timed as the vectorised call a scipy user writes (one call over all N),
best of several runs. Writes Google-Benchmark-like JSON (name op/double/scipy/N,
items_per_second) for scripts/performance.py.

    python3 scripts/bench_scipy.py [--out build/scipy.json] [--sizes 1024 4000000]
"""
import argparse
import json
import sys
import time

import numpy as np
from scipy.spatial.transform import Rotation


def unit_quats(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def operations(n):
    rng = np.random.default_rng(11)
    qa, qb = unit_quats(rng, n), unit_quats(rng, n)  # scipy order: x, y, z, w (scalar last)
    a, b = Rotation.from_quat(qa), Rotation.from_quat(qb)
    v = rng.normal(size=(n, 3))
    m = a.as_matrix()
    e = a.as_euler("ZYX")  # intrinsic z–y–x, as orient's benchmark
    r = a.as_rotvec()
    t = rng.uniform(size=n)

    def slerp(tt):
        # Per-element slerp in scipy's terms: a · exp(t · log(a⁻¹ b)) (scipy's Slerp class
        # interpolates one key sequence, not pairs).
        rel = (a.inv() * b).as_rotvec()
        scale = tt[:, None] if np.ndim(tt) else tt
        return (a * Rotation.from_rotvec(rel * scale)).as_quat()

    return {
        "multiply": lambda: (a * b).as_quat(),
        "rotate": lambda: a.apply(v),
        "normalize": lambda: Rotation.from_quat(qa * 3.0).as_quat(),
        "quat_to_matrix": lambda: a.as_matrix(),
        "matrix_to_quat": lambda: Rotation.from_matrix(m).as_quat(),
        "euler_to_quat": lambda: Rotation.from_euler("ZYX", e).as_quat(),
        "quat_to_euler": lambda: a.as_euler("ZYX"),
        "rotvec_to_quat": lambda: Rotation.from_rotvec(r).as_quat(),
        "quat_to_rotvec": lambda: a.as_rotvec(),
        "slerp": lambda: slerp(t),
        "slerp_shared_t": lambda: slerp(0.3),
        "angular_distance": lambda: (a.inv() * b).magnitude(),
    }


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--out", default="build/scipy.json")
    p.add_argument("--sizes", type=int, nargs="+", default=[1024, 4000000])
    p.add_argument("--min-time", type=float, default=0.3, help="seconds of runs per operation and size")
    a = p.parse_args()
    import scipy
    results = []
    for n in a.sizes:
        for name, fn in operations(n).items():
            fn()  # warm up
            best, spent = float("inf"), 0.0
            while spent < a.min_time or best == float("inf"):
                t0 = time.perf_counter()
                fn()
                dt = time.perf_counter() - t0
                best, spent = min(best, dt), spent + dt
            results.append({"name": f"{name}/double/scipy/{n}", "run_name": f"{name}/double/scipy/{n}",
                            "items_per_second": n / best, "real_time": best * 1e9, "time_unit": "ns"})
            print(f"{name:18s} N={n:>8d}  {n / best / 1e6:9.2f} M/s", file=sys.stderr)
    json.dump({"context": {"library": f"scipy {scipy.__version__}, numpy {np.__version__}"}, "benchmarks": results},
              open(a.out, "w"), indent=1)
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
