#!/usr/bin/env python3
"""Runs the benchmark binary (or reads its JSON) and writes docs/performance.md: elements per
second for orient's batch kernels, orient's scalar path, Eigen and GLM on the same data, and
the ratio of the batch kernel to the faster peer.

    python3 scripts/performance.py [--bench build/release/bench/orient_bench] [--json FILE] [--out docs/performance.md]
"""
import argparse
import json
import platform
import subprocess
import sys
from collections import defaultdict


def run(bench):
    out = subprocess.run([bench, "--benchmark_filter=^(multiply|rotate|quat_to_matrix|normalize|nlerp)",
                          "--benchmark_format=json", "--benchmark_min_time=0.3",
                          "--benchmark_repetitions=3", "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def fmt(v):
    if v >= 1e9:
        return f"{v / 1e9:.2f} G/s"
    return f"{v / 1e6:.0f} M/s"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bench", default="build/release/bench/orient_bench")
    p.add_argument("--json")
    p.add_argument("--out", default="docs/performance.md")
    a = p.parse_args()
    doc = json.load(open(a.json)) if a.json else run(a.bench)
    rates = defaultdict(dict)  # (op, type, n) -> impl -> items/s
    target = "?"
    for b in doc["benchmarks"]:
        if b.get("aggregate_name") not in (None, "median"):
            continue
        name = b["run_name"] if "run_name" in b else b["name"]
        op, typ, impl, n = name.split("/")[:4]
        rates[(op, typ, int(n))][impl] = b["items_per_second"]
        if impl == "orient_batch" and b.get("label"):
            target = b["label"]
    ctx = doc.get("context", {})
    lines = [
        "# Performance",
        "",
        "Written by `scripts/performance.py` from `build/release/bench/orient_bench` (Google Benchmark;",
        "median of 3 repetitions), which runs orient's batch kernels, orient's scalar functions in a",
        "loop, Eigen 3.4 and GLM on the same random unit quaternions in one binary. Elements per",
        "second; N = 1024 stays in cache, N = 4·10⁶ streams from memory. The last column is the batch",
        "kernel's speed over the faster of Eigen and GLM.",
        "",
        f"Machine: {ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz, {platform.machine()};",
        f"batch target chosen at run time: {target}.",
        "",
        "| operation | type | N | orient batch | orient scalar | Eigen | GLM | batch / faster peer | scalar / faster peer |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for (op, typ, n), r in sorted(rates.items()):
        peer = max(r.get("eigen", 0), r.get("glm", 0))
        cells = [fmt(r[k]) if k in r else "—" for k in ("orient_batch", "orient_scalar", "eigen", "glm")]
        ratio = f"{r['orient_batch'] / peer:.1f}×" if peer and "orient_batch" in r else "—"
        sratio = f"{r['orient_scalar'] / peer:.2f}×" if peer and "orient_scalar" in r else "—"
        lines.append(f"| {op} | {typ} | {n:,} | " + " | ".join(cells) + f" | {ratio} | {sratio} |")
    lines += [
        "",
        "## The kernels",
        "",
        "`src/batch/kernels.cpp` is compiled once per SIMD target by Google Highway (`foreach_target`),",
        "and each call dispatches once to the best target this CPU supports; whole vectors go through",
        "the SIMD body with unaligned loads and stores, and the last n mod lanes elements through",
        "orient's scalar functions, so any length and alignment works. The arithmetic is the scalar",
        "functions' own (the same formulas, with fused multiply-adds where the target has them), which",
        "keeps each kernel within a few ε of them — the bounds are in `orient/batch.hpp` and tested on",
        "every target (`tests/batch/`).",
        "",
        "These are the first kernels of the batch API; the remaining conversions, slerp and the",
        "animation kernels, and the memory-bound comparison against a non-temporal copy, are still to",
        "come.",
        "",
    ]
    open(a.out, "w").write("\n".join(lines))
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
