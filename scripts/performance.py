#!/usr/bin/env python3
"""Writes docs/performance.md from the JSON of build/release/bench/orient_bench (Google
Benchmark), of scripts/bench_scipy.py and, optionally, of scripts/instructions.py: elements per
second of every batch operation for orient batch (accurate and fast), orient scalar, Eigen,
GLM and scipy, the ratios against the faster peer, the memory-bound runs against a
non-temporal copy of the same bytes, the crowd benchmark, and the issue's targets with what
was measured. Run through scripts/performance.sh, which also runs the benchmarks.

    python3 scripts/performance.py --json bench.json [--scipy scipy.json] [--instructions i.json] [--out docs/performance.md]
"""
import argparse
import json
import platform
import re
import sys
from collections import defaultdict

OPS = ["multiply", "rotate", "normalize", "quat_to_matrix", "matrix_to_quat", "euler_to_quat", "quat_to_euler",
       "rotvec_to_quat", "quat_to_rotvec", "nlerp", "nlerp_shared_t", "slerp", "slerp_shared_t", "angular_distance"]
PEERS = ("eigen", "glm", "scipy")
CACHE, MEMORY, SMALL = 1024, 4000000, 256
# The scalar and peer loops at N = CACHE also visit their elements in a random order: the
# implementations' names then end in this (bench/bench_batch.cpp, `Visit::shuffled`).
SHUFFLED = "_shuffled"
# How closely the fastest repetition of a benchmark reproduces from one full run to the next here
# (measured: the scalar and peer loops at N = 1024 agree to within 1–2 % between runs). Ratios
# within it of 1 are reported as level, not as slower or faster.
LEVEL = 0.02
MARKER = "<!-- Written by hand from here on; scripts/performance.py keeps it. -->"

# The targets: batch float in cache against the faster peer (using the variant named).
RATIO_TARGETS = [("quat_to_matrix", 4), ("matrix_to_quat", 5), ("euler_to_quat", 8), ("quat_to_euler", 20),
                 ("multiply", 2), ("rotate", 2), ("slerp", 10), ("slerp_shared_t", 30)]
MEMORY_TARGETS = ["multiply", "quat_to_matrix", "matrix_to_quat", "rotate", "nlerp_shared_t", "slerp_shared_t"]


def load(path):
    """The fastest repetition of each benchmark. Interference on this shared machine only ever
    slows a run down, so the fastest of several interleaved repetitions is the most repeatable
    estimate of a kernel's own speed (Chen & Revels, "Robust benchmarking in noisy
    environments", 2016); scripts/bench_scipy.py takes scipy's best run likewise."""
    rates, crowd, labels, best = defaultdict(dict), {}, {}, {}
    doc = json.load(open(path))
    for b in doc["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        name = b.get("run_name", b["name"])
        labels["repetitions"] = max(labels.get("repetitions", 1), b.get("repetition_index", 0) + 1)
        speed = b.get("items_per_second", b.get("joints/s", 0))  # the crowd counts joints
        if name not in best or speed > best[name][0]:
            best[name] = (speed, b)
    for name, (_, b) in best.items():
        parts = name.split("/")
        if parts[0] in ("crowd", "playback"):
            crowd[name.replace("/real_time", "")] = b
            continue
        if parts[0].startswith(("BM_Skin", "BM_TwoBone", "BM_Fabrik")):  # per vertex or per chain, beside a peer
            crowd["edit/" + parts[0][3:]] = b
            continue
        if parts[0].startswith("import_"):  # keys per second of a file read (bench_import.cpp)
            crowd["import/" + parts[0][len("import_"):]] = b
            continue
        if parts[0] == "fk" or len(parts) < 4:
            continue
        op, typ, impl, n = parts[:4]
        rates[(op, typ, int(n))][impl] = b["items_per_second"]
        if "bytes_per_element" in b:
            labels[("bytes", op, typ)] = b["bytes_per_element"]
        if b.get("label"):
            labels["target"] = b["label"]
    return rates, crowd, labels, doc.get("context", {})


def fmt(v):
    if v is None:
        return "—"
    if v >= 1e9:
        return f"{v / 1e9:.2f} G/s"
    if v >= 1e7:
        return f"{v / 1e6:.0f} M/s"
    return f"{v / 1e6:.2f} M/s"


def ratio(a, b, digits=1):
    return f"{a / b:.{digits}f}×" if a and b else "—"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--json", required=True)
    p.add_argument("--scipy")
    p.add_argument("--instructions")
    p.add_argument("--out", default="docs/performance.md")
    a = p.parse_args()
    rates, crowd, labels, ctx = load(a.json)
    scipy_lib = "not run"
    if a.scipy:
        sdoc = json.load(open(a.scipy))
        scipy_lib = sdoc.get("context", {}).get("library", "scipy")
        for b in sdoc["benchmarks"]:
            op, typ, impl, n = b["name"].split("/")
            rates[(op, typ, int(n))][impl] = b["items_per_second"]

    def best_scalar(r):
        """The default scalar tier (the fast tier has columns of its own)."""
        return r.get("orient_scalar")

    def peer(r):
        vals = [(r[k], k) for k in PEERS if r.get(k)]
        return max(vals) if vals else (None, None)

    L = ["# Performance", "",
         "Written by `bash scripts/performance.sh` (which installs what is missing, builds the release",
         "preset and runs everything below; `--callgrind` adds the instruction counts). One Google",
         "Benchmark binary, `build/release/bench/orient_bench`, runs orient's batch kernels, orient's",
         "scalar functions in a loop, Eigen 3.4 and GLM on the same random unit quaternions (and the",
         "matrices, Euler angles and rotation vectors made from them) in one run; `scripts/bench_scipy.py`",
         f"runs scipy's `Rotation` ({scipy_lib}) on the same operations, in double. The fastest of {labels.get('repetitions', 1)}",
         "repetitions, interleaved at random with every other benchmark's, in elements per second; N = 1024 stays in cache, N = 4·10⁶ streams from memory.",
         "",
         f"Machine: {ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz, {platform.machine()}; "
         f"batch target chosen at run time: {labels.get('target', '?')}. The machine is a shared virtual",
         "machine: repeated runs differ by up to ±30 % (more for the memory-bound ones), so ratios near a",
         "threshold are within noise.", "",
         "Columns: *batch* is the default (accurate) variant — for float computed in double lanes and",
         "rounded once, as the scalar functions do; *fast* computes float in float lanes (bounds in",
         "`orient/batch.hpp`); for double only matrix → quaternion has a fast variant (Shepperd's method).",
         "*scalar* is orient's default scalar function in a loop, *scalar fast* its fast tier",
         "(`orient/fast.hpp`, `Accuracy::fast`: float in float, the peers' algorithms, inline) where it has one.",
         "*rows* is the accurate variant on arrays of structures (`Quat`, `Vec3`, `Mat3` arrays, the layout",
         "the scalar and peer columns read), through batch.hpp's row functions.",
         "The ratios are against the fastest of Eigen, GLM and scipy.", ""]
    for typ in ("float", "double"):
        L += [f"## {typ}", "",
              "| operation | N | batch | rows | fast | scalar | scalar fast | Eigen | GLM | scipy | batch / peer | rows / peer | fast / peer | scalar / peer | scalar fast / peer | batch / copy |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for op in OPS:
            for n in (CACHE, MEMORY):
                r = rates.get((op, typ, n))
                if not r:
                    continue
                best, _ = peer(r)
                fast = r.get("orient_batch_fast")  # double: matrix → quaternion only (the rest equal accurate)
                copy = r.get("nt_copy")
                sf = r.get("orient_scalar_fast")
                rows = r.get("orient_batch_rows")
                L.append(f"| {op} | {n:,} | {fmt(r.get('orient_batch'))} | {fmt(rows)} | {fmt(fast)} | "
                         f"{fmt(r.get('orient_scalar'))} | {fmt(sf)} | "
                         f"{fmt(r.get('eigen'))} | {fmt(r.get('glm'))} | {fmt(r.get('scipy'))} | "
                         f"{ratio(r.get('orient_batch'), best)} | {ratio(rows, best)} | {ratio(fast, best)} | "
                         f"{ratio(best_scalar(r), best, 2)} | {ratio(sf, best, 2)} | "
                         f"{ratio(max(r.get('orient_batch') or 0, fast or 0), copy, 2) if copy else '—'} |")
        L.append("")

    # The scalar tiers against Eigen and GLM: in cache in order (1024 elements, the same every
    # pass: a branchy loop learns its branches, and a loop of plain inline code may be vectorised
    # across elements), in cache in a random order (neither can happen) and from memory.
    L += ["## The scalar tiers", "",
          "orient's default scalar functions and its fast tier against the faster of Eigen and GLM, three",
          "ways: *in order*, N = 1,024 in cache visited 0 … N − 1 (every pass the same inputs in the same",
          "order, so a branchy loop such as GLM's matrix → quaternion learns its branches, and the compiler",
          "may vectorise a loop of inline plain code across elements); *shuffled*, the same 1,024 elements",
          "in cache visited in the order of a stream of 2²⁰ random indices that each pass continues (no",
          "pattern of branch outcomes repeats, no vectorising across elements: the cost of one call on",
          "random inputs in cache; every implementation pays the same one index load); and *from memory*,",
          f"N = {MEMORY:,} in order. The fast tier has no branch on data that random inputs make",
          "unpredictable: its speed does not depend on the order of the inputs.",
          f"Ratios within {100 * LEVEL:.0f} % of 1 are level (the reproducibility of the fastest repetition).", "",
          "| operation | type | inputs | default | fast | Eigen | GLM | default / peer | fast / peer |",
          "|---|---|---|---|---|---|---|---|---|"]
    fast_slower, fast_level = [], []
    views = [("in order", CACHE, ""), ("shuffled", CACHE, SHUFFLED), ("from memory", MEMORY, "")]
    for op in OPS:
        for typ in ("float", "double"):
            for label, n, suffix in views:
                r = rates.get((op, typ, n), {})
                r = {k[: len(k) - len(suffix)]: v for k, v in r.items() if k.endswith(suffix)} if suffix else r
                if not r.get("orient_scalar_fast"):
                    continue
                best, who = peer({k: v for k, v in r.items() if k in ("eigen", "glm")})
                sf = r["orient_scalar_fast"]
                L.append(f"| {op} | {typ} | {label} | {fmt(r.get('orient_scalar'))} | {fmt(sf)} | {fmt(r.get('eigen'))} | "
                         f"{fmt(r.get('glm'))} | {ratio(r.get('orient_scalar'), best, 2)} | {ratio(sf, best, 2)} |")
                if best and sf < best:
                    (fast_level if sf >= (1 - LEVEL) * best else fast_slower).append(
                        f"{op} {typ} {label} ({sf / best:.3f}× {who})")
    L += ["", f"Fast tier slower than the faster peer by more than {100 * LEVEL:.0f} %: "
          + ("; ".join(fast_slower) if fast_slower else "none") + ".",
          f"Level (within {100 * LEVEL:.0f} %): " + ("; ".join(fast_level) if fast_level else "none") + ".", ""]

    # The call's cost: the Hamilton product inline (fast tier) against the same product out of
    # line, plain or with SSE2 intrinsics (bench/call_overhead.cpp), and Eigen's inline SSE.
    L += ["## What a call costs", "",
          "The Hamilton product, where Eigen's header computes one quaternion in one SSE register:",
          "orient's inline product, the same product through a call (`noinline`, in its own source file),",
          "and through a call to a body written with SSE2 intrinsics (`bench/call_overhead.cpp`), the",
          "form the design allows (intrinsics only inside sources):", "",
          "| type | inputs | inline (fast tier) | call, plain | call, SSE2 | Eigen | GLM |", "|---|---|---|---|---|---|---|"]
    for typ in ("float", "double"):
        for label, n, suffix in views:
            r = rates.get(("multiply", typ, n), {})
            r = {k[: len(k) - len(suffix)]: v for k, v in r.items() if k.endswith(suffix)} if suffix else r
            if r.get("call_plain"):
                L.append(f"| {typ} | {label} | {fmt(r.get('orient_scalar_fast'))} | {fmt(r.get('call_plain'))} | "
                         f"{fmt(r.get('call_sse')) if r.get('call_sse') else '—'} | {fmt(r.get('eigen'))} | "
                         f"{fmt(r.get('glm'))} |")
    L.append("")

    L += ["## Where the arrays live", "",
          "The batch columns above use component arrays each aligned to 64 bytes with a gap of 7 cache",
          "lines between consecutive arrays (`Placement::arena` in `bench/bench_batch.cpp`). Separate",
          "`std::vector`s of 1024 floats are placed by malloc 16 bytes past a line and 4 KiB + 16 bytes",
          "apart: every 64-byte vector access then straddles two lines, the arrays of one call share their",
          "offset modulo 4 KiB (so a load can wait on an earlier store to a different address, and 13",
          "arrays compete for the same 12-way L1 sets). The fast variant in both placements:", "",
          "| operation | arena | std::vector | ratio |", "|---|---|---|---|"]
    for op in OPS:
        r = rates.get((op, "float", CACHE), {})
        if r.get("orient_batch_fast") and r.get("orient_batch_fast_vectors"):
            L.append(f"| {op} | {fmt(r['orient_batch_fast'])} | {fmt(r['orient_batch_fast_vectors'])} | "
                     f"{ratio(r['orient_batch_fast'], r['orient_batch_fast_vectors'], 2)} |")
    L.append("")

    L += ["## The targets, as measured in this run", "",
          "| target | measured | met |", "|---|---|---|"]
    for op, want in RATIO_TARGETS:
        r = rates.get((op, "float", CACHE), {})
        best, who = peer(r)
        got = max(r.get("orient_batch") or 0, r.get("orient_batch_fast") or 0)
        if best:
            L.append(f"| {op}, float, in cache: ≥ {want}× the faster peer | {got / best:.1f}× ({who}) | "
                     f"{'yes' if got / best >= want else 'no'} |")
    for op in MEMORY_TARGETS:
        r = rates.get((op, "float", MEMORY), {})
        got = max(r.get("orient_batch") or 0, r.get("orient_batch_fast") or 0)
        if r.get("nt_copy"):
            L.append(f"| {op}, float, N = 4·10⁶: ≥ 85 % of the copy | {100 * got / r['nt_copy']:.0f} % | "
                     f"{'yes' if got >= 0.85 * r['nt_copy'] else 'no'} |")
    def shares(op, n):
        """double's faster variant over float's faster one, and accurate over accurate."""
        f, d = rates.get((op, "float", n), {}), rates.get((op, "double", n), {})
        if not (f.get("orient_batch_fast") and f.get("orient_batch") and d.get("orient_batch")):
            return None, None
        best = lambda r: max(r["orient_batch"], r.get("orient_batch_fast", 0))
        return best(d) / best(f), d["orient_batch"] / f["orient_batch"]
    for op in OPS:
        best_share, acc_share = shares(op, CACHE)
        if best_share:
            L.append(f"| {op}, double ≥ ½ float (in cache) | {best_share:.2f} (accurate ÷ accurate: {acc_share:.2f}) | "
                     f"{'yes' if best_share >= 0.5 else 'no'} |")
    slower, level = [], []
    for (op, typ, n), r in sorted(rates.items()):
        best, who = peer({k: v for k, v in r.items() if k in ("eigen", "glm")})
        if n == CACHE and best and best_scalar(r) and best_scalar(r) < best:
            (level if best_scalar(r) >= (1 - LEVEL) * best else slower).append(
                f"{op} {typ} ({best_scalar(r) / best:.3f}× {who})")
    L.append(f"| scalar never slower than the faster of Eigen and GLM (in cache) | slower in {len(slower)} cases, "
             f"level (within {100 * LEVEL:.0f} %) in {len(level)} | {'yes' if not slower else 'no'} |")
    if level:
        L += ["", f"Scalar cases level with a peer (slower by less than {100 * LEVEL:.0f} %, the run-to-run "
              "reproducibility of the fastest repetition): " + "; ".join(level) + "."]
    if slower:
        L += ["", "Scalar cases slower than a peer: " + "; ".join(slower) + "."]
    L.append("")

    if any(shares(op, SMALL)[0] for op in OPS):
        L += ["## double against float", "",
              f"The batch kernels at N = {SMALL} as well, where every operation's arrays fit this core's 48 KiB L1d",
              "in both types, beside N = 1024. *accurate* is the default float variant (computed in double lanes",
              "where float lanes would lose accuracy, and rounded once), *faster* the better of it and the *fast* one",
              "(for double, fast differs only in matrix → quaternion). Each cell is double's rate over float's.", "",
              "| operation | working set at 1024, float / double | accurate ÷ accurate, 1024 | faster ÷ faster, 1024 "
              f"| accurate ÷ accurate, {SMALL} | faster ÷ faster, {SMALL} |", "|---|---|---|---|---|---|"]
        for op in OPS:
            b1, a1 = shares(op, CACHE)
            b0, a0 = shares(op, SMALL)
            if not b1 or not b0:
                continue
            kib = [labels.get(("bytes", op, t), 0) * CACHE / 1024 for t in ("float", "double")]
            L.append(f"| {op} | {kib[0]:.0f} / {kib[1]:.0f} KiB | {a1:.2f} | {b1:.2f} | {a0:.2f} | {b0:.2f} |")
        L.append("")

    if crowd:
        L += ["## Animation at scale", "",
              "1000 characters of a 31-joint skeleton, each at its own time in a clip of 61 keys per track",
              "(`bench/bench_crowd.cpp`, float): the crowd kernels of `orient/batch/crowd.hpp` and, for",
              "reference, orient's scalar `ClipSampler` + `local_to_model` per character.", "",
              "| step | threads | joints/s | ns per joint per frame |", "|---|---|---|---|"]
        for name, b in sorted(crowd.items()):
            parts = name.split("/")
            if parts[0] != "crowd":
                continue
            threads = parts[2] if len(parts) > 2 else "1"
            L.append(f"| {parts[1]} | {threads} | {b['joints/s'] / 1e6:.0f} M | {b['ns/joint'] * 1e9:.2f} |")
        L += ["", "Targets: sampling + local → model ≥ 115 M joints/s on one core (2× ozz-animation 0.16's",
              "58 M measured on this machine) and ≥ 200 M on both.", ""]
        modes = {"0": "step", "1": "slerp", "2": "nlerp"}
        one = [(n, b) for n, b in sorted(crowd.items()) if n.startswith("playback/")]
        if one:
            L += ["One character, as a game with a handful of them plays it: the CMU walk (31 joints, 120 Hz",
                  "keys, float) sampled by a `ClipSampler` at 60 Hz and taken to model space by `local_to_model`",
                  "(`bench/bench_playback.cpp`).", "",
                  "| step | rotations | ns per joint per frame |", "|---|---|---|"]
            for name, b in one:
                parts = name.split("/")
                rotations = "—" if parts[2] == "local_to_model" else modes.get(parts[3], parts[3])
                L.append(f"| {parts[2]} | {rotations} | {b['ns/joint'] * 1e9:.2f} |")
            L += ["", "Target (issue 28): sampling + local → model ≤ 17 ns per joint with slerp, ozz-animation's",
                  "sampling plus local-to-model measured on this machine.", ""]
        edit = [(n.split("/", 1)[1], b) for n, b in sorted(crowd.items()) if n.startswith("edit/")]
        if edit:
            L += ["Skinning (`bench/bench_skinning.cpp`: 10⁵ vertices, four influences each, float) and two-bone",
                  "IK (`bench/bench_ik.cpp`: 10⁵ reachable chains with poles, float; FABRIK: 10⁴ characters of a",
                  "4-joint chain with two limited joints, 8 sweeps each), one core, beside the same written with GLM.",
                  "", "| benchmark | per second |", "|---|---|"]
            for name, b in edit:
                L.append(f"| {name} | {b['items_per_second'] / 1e6:.1f} M |")
            L += ["", "Target (issue 30): two-bone solves ≥ 20 M/s in float on one core.", ""]
        imports = [(n.split("/", 1)[1], b) for n, b in sorted(crowd.items()) if n.startswith("import/")]
        if imports:
            L += ["Reading files (`bench/bench_import.cpp`): the largest FBX fixture (`data/fbx/cmu_walk.fbx`, 33,024",
                  "keys) through orient::assimp, assimp's reader alone on it, and the BVH it was made from",
                  "(`data/bvh/cmu_walk.bvh`, 11,008 keys) through orient's reader and its conversion to a clip.", "",
                  "| read | ms | keys per second |", "|---|---|---|"]
            for name, b in imports:
                ms = b["real_time"] if b.get("time_unit") == "ms" else b["real_time"] / 1e6
                L.append(f"| {name} | {ms:.1f} | {b['keys/s'] / 1e6:.2f} M |")
            L.append("")

    ins = json.load(open(a.instructions)) if a.instructions else {}
    L += ["## Instruction counts", ""]
    if ins.get("ops"):
        L += [f"Instructions per element under callgrind (`bash scripts/performance.sh --callgrind`), "
              f"{ins['elements']:,} elements per operation, counting only inside `orient::batch`, on the",
              f"{ins.get('target', '?')} target (valgrind does not run AVX-512). Identical from run to run: a change",
              "in these is a change in the code.", "", "| operation | float | double |", "|---|---|---|"]
        names = sorted({k.split("/")[0] for k in ins["ops"]}, key=lambda s: (s.replace("_fast", ""), s))
        for op in names:
            L.append(f"| {op} | {ins['ops'].get(op + '/float', 0):.1f} | {ins['ops'].get(op + '/double', 0):.1f} |")
        L.append("")
    elif ins:
        where = re.search(r"at 0x[0-9A-Fa-f]+: (\S+)", ins.get("batch_error", ""))
        L += ["The batch kernels' counts are not in this run: valgrind stopped at an instruction it does not",
              f"know in libhwy's start-up ({where.group(1) if where else ins.get('batch_error', '?')}).", ""]
    else:
        L += ["Not measured in this run: `bash scripts/performance.sh --callgrind` adds them.", ""]
    if ins.get("scalar"):
        L += ["The scalar fast tier beside Eigen and GLM (`bench/scalar_instructions.cpp`): instructions per",
              f"element, {ins['elements']:,} elements one at a time in order, the bodies the tables above time,",
              "libm's calls included. Where neither a mispredicted branch nor memory holds a loop up, its",
              "speed in cache follows this count.", "",
              "| operation | float: fast | float: Eigen | float: GLM | double: fast | double: Eigen | double: GLM |",
              "|---|---|---|---|---|---|---|"]
        for op in OPS:
            f, d = ins["scalar"].get(op + "/float"), ins["scalar"].get(op + "/double")
            if f and d:
                L.append(f"| {op} | " + " | ".join(f"{row[k]:.1f}" for row in (f, d) for k in ("fast", "eigen", "glm")) + " |")
        L.append("")

    # The hand-written part (the kernels' design and limits) follows the marker and is kept.
    kept = ""
    try:
        old = open(a.out).read()
        if MARKER in old:
            kept = old[old.index(MARKER):]
    except FileNotFoundError:
        pass
    open(a.out, "w").write("\n".join(L) + "\n" + (kept or MARKER + "\n"))
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
