"""orient's Python package against scipy's Rotation, side by side in one process, float64.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/bench_vs_scipy.py [--write docs/performance.md]

Each operation runs on the same inputs in both libraries; the time is the best of two rounds of
--reps repetitions per library (a block of one library's calls, then the other's). Blocks, not
interleaved single calls: on this virtual machine memory freshly returned by the other
library's large temporaries costs orient's next call up to 35 ms of page faults (scipy's
from_euler frees about 1 GB of temporaries per call), which measures the machine rather than
either library. With --write, the table replaces the
section between the markers in docs/performance.md and docs/python.md (scripts/python_bench.sh).
"""

import argparse
import os
import platform
import re
import sys
import time

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SRS
from scipy.spatial.transform import Slerp as SS

import orient
from orient import Rotation as OR
from orient import RotationSpline as ORS
from orient import Slerp as OS

N = 10 ** 6
# Targets from issue 14 (ratios scipy time / orient time).
TARGETS = {"from_euler": 50, "as_euler": 50, "from_matrix": 5, "as_matrix": 5, "from_rotvec": 5, "as_rotvec": 5,
           "apply": 5, "multiply": 5, "inv": 5, "magnitude": 5, "Slerp": 20, "mean": 5, "single": 1}
# One rotation per call (issue 27: no single call slower than scipy's): target 1×.
SINGLE = ["from_quat", "from_quat (array)", "from_matrix", "from_rotvec", "from_rotvec (degrees)", "from_mrp",
          "from_euler", "from_euler (one axis)", "from_euler (degrees)", "identity", "random", "magnitude", "as_quat",
          "as_matrix", "as_rotvec", "as_mrp", "as_euler", "as_euler (degrees)", "apply", "multiply", "inv",
          "Slerp (one time)", "RotationSpline (one time)"]
TARGETS.update({"single " + name: 1 for name in SINGLE})


def best(f, reps):
    t = float("inf")
    for _ in range(reps):
        s = time.perf_counter()
        f()
        t = min(t, time.perf_counter() - s)
    return t


def cases():
    rng = np.random.default_rng(1)
    q = rng.normal(size=(N, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    so, ss = OR.from_quat(q), SR.from_quat(q)
    e, m, v = ss.as_euler("xyz"), ss.as_matrix(), ss.as_rotvec()
    vec = rng.normal(size=(N, 3))
    keys = SR.random(11, random_state=2)
    times = np.arange(11.0)
    t = rng.uniform(0, 10, size=N)
    slo, sls = OS(times, OR.from_quat(keys.as_quat())), SS(times, keys)
    return [
        ("from_euler", lambda: OR.from_euler("xyz", e), lambda: SR.from_euler("xyz", e)),
        ("as_euler", lambda: so.as_euler("xyz"), lambda: ss.as_euler("xyz")),
        ("from_matrix", lambda: OR.from_matrix(m), lambda: SR.from_matrix(m)),
        ("as_matrix", so.as_matrix, ss.as_matrix),
        ("from_rotvec", lambda: OR.from_rotvec(v), lambda: SR.from_rotvec(v)),
        ("as_rotvec", so.as_rotvec, ss.as_rotvec),
        ("apply", lambda: so.apply(vec), lambda: ss.apply(vec)),
        ("multiply", lambda: so * so, lambda: ss * ss),
        ("inv", so.inv, ss.inv),
        ("magnitude", so.magnitude, ss.magnitude),
        ("Slerp", lambda: slo(t), lambda: sls(t)),
        ("mean", so.mean, ss.mean),
        ("single", lambda: OR.from_quat([0, 0, 0, 1]).as_euler("ZYX"), lambda: SR.from_quat([0, 0, 0, 1]).as_euler("ZYX")),
    ] + single_cases()


def single_cases():
    """One rotation per call, each method alone."""
    q = [0.1, 0.2, 0.3, 0.9]
    qa = np.array(q)
    o, s = OR.from_quat(q), SR.from_quat(q)
    m, v = s.as_matrix(), [0.1, 0.2, 0.3]
    go, gs = np.random.default_rng(3), np.random.default_rng(3)
    keys, times = SR.random(5, random_state=4), np.arange(5.0)
    slo, sls = OS(times, OR.from_quat(keys.as_quat())), SS(times, keys)
    spo, sps = ORS(times, OR.from_quat(keys.as_quat())), SRS(times, keys)
    return [("single " + name, fo, fs) for name, fo, fs in [
        ("from_quat", lambda: OR.from_quat(q), lambda: SR.from_quat(q)),
        ("from_quat (array)", lambda: OR.from_quat(qa), lambda: SR.from_quat(qa)),
        ("from_matrix", lambda: OR.from_matrix(m), lambda: SR.from_matrix(m)),
        ("from_rotvec", lambda: OR.from_rotvec(v), lambda: SR.from_rotvec(v)),
        ("from_rotvec (degrees)", lambda: OR.from_rotvec(v, degrees=True), lambda: SR.from_rotvec(v, degrees=True)),
        ("from_mrp", lambda: OR.from_mrp(v), lambda: SR.from_mrp(v)),
        ("from_euler", lambda: OR.from_euler("xyz", v), lambda: SR.from_euler("xyz", v)),
        ("from_euler (one axis)", lambda: OR.from_euler("z", 0.3), lambda: SR.from_euler("z", 0.3)),
        ("from_euler (degrees)", lambda: OR.from_euler("ZYX", v, degrees=True),
         lambda: SR.from_euler("ZYX", v, degrees=True)),
        ("identity", OR.identity, SR.identity),
        ("random", lambda: OR.random(random_state=go), lambda: SR.random(random_state=gs)),
        ("magnitude", o.magnitude, s.magnitude),
        ("as_quat", o.as_quat, s.as_quat),
        ("as_matrix", o.as_matrix, s.as_matrix),
        ("as_rotvec", o.as_rotvec, s.as_rotvec),
        ("as_mrp", o.as_mrp, s.as_mrp),
        ("as_euler", lambda: o.as_euler("xyz"), lambda: s.as_euler("xyz")),
        ("as_euler (degrees)", lambda: o.as_euler("xyz", degrees=True), lambda: s.as_euler("xyz", degrees=True)),
        ("apply", lambda: o.apply([1.0, 2.0, 3.0]), lambda: s.apply([1.0, 2.0, 3.0])),
        ("multiply", lambda: o * o, lambda: s * s),
        ("inv", o.inv, s.inv),
        ("Slerp (one time)", lambda: slo(1.5), lambda: sls(1.5)),
        ("RotationSpline (one time)", lambda: spo(1.5), lambda: sps(1.5)),
    ]]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--write", action="append", default=[],
                   help="replace the table between the markers in this file (repeatable)")
    p.add_argument("--reps", type=int, default=4)
    a = p.parse_args()
    rows = []
    for name, fo, fs in cases():
        n = 2000 if name.startswith("single") else 1
        to = ts = float("inf")
        for _ in range(2):  # two rounds of a block of repetitions each
            to = min(to, best(lambda: [fo() for _ in range(n)], a.reps) / n)
            ts = min(ts, best(lambda: [fs() for _ in range(n)], a.reps) / n)
        rows.append((name, to, ts))
        print(f"{name:12s} orient {to * 1e3:9.3f} ms  scipy {ts * 1e3:9.3f} ms  {ts / to:7.1f}x", flush=True)
    unit = lambda s: f"{s * 1e6:.1f} µs" if s < 1e-3 else f"{s * 1e3:.2f} ms"
    lines = [f"N = 10⁶ rotations, float64 (the single row: one rotation, `Rotation.from_quat([0, 0, 0, 1]).as_euler(\"ZYX\")`); "
             f"orient {orient.__version__}, scipy {scipy.__version__}, numpy {np.__version__}, Python "
             f"{platform.python_version()}, {os.cpu_count()} CPUs. Best of 2 × {a.reps} runs per library, in blocks "
             "(python/bench/bench_vs_scipy.py says why).", "",
             "| operation | orient | scipy | scipy / orient | target |", "|---|---|---|---|---|"]
    for name, to, ts in rows:
        ratio = ts / to
        mark = "" if ratio >= TARGETS[name] else " (below)"
        lines.append(f"| {name} | {unit(to)} | {unit(ts)} | {ratio:.1f}× | ≥ {TARGETS[name]}×{mark} |")
    table = "\n".join(lines)
    for path in a.write:
        text = open(path, encoding="utf-8").read()
        begin, end = "<!-- python-benchmark:begin -->", "<!-- python-benchmark:end -->"
        new = f"{begin}\n{table}\n{end}"
        if begin in text:
            text = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: new, text, flags=re.S)
        else:
            text += ("\n## Python: orient against scipy\n\nWritten by `bash scripts/python_bench.sh` (and by "
                     "scripts/performance.sh): python/bench/bench_vs_scipy.py, the two libraries on the same inputs "
                     "in one process. docs/python.md discusses the figures.\n\n" + new + "\n")
        open(path, "w", encoding="utf-8").write(text)
    if not a.write:
        print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
