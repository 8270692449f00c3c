#!/usr/bin/env python3
"""Instruction counts per element of the batch operations, by callgrind: each operation runs a
fixed 200 × 1024 elements (bench/instructions.cpp), and only instructions inside orient::batch
functions are counted (--toggle-collect), which makes the count identical from run to run (the
whole program's count is not: it varied by ~10 % here). Valgrind does not emulate AVX-512, so the kernels run on the best target
it does emulate (AVX2 here); the figures are for catching regressions, not for speed.

    python3 scripts/instructions.py [--bin build/release/bench/orient_instructions] [--json FILE]
"""
import argparse
import json
import re
import subprocess
import sys
import tempfile

OPS = ["multiply", "rotate", "normalize", "quat_to_matrix", "quat_to_matrix_fast", "matrix_to_quat",
       "matrix_to_quat_fast", "euler_to_quat", "euler_to_quat_fast", "quat_to_euler", "quat_to_euler_fast",
       "rotvec_to_quat", "quat_to_rotvec", "nlerp", "slerp", "slerp_fast", "slerp_shared_t", "slerp_shared_t_fast",
       "angular_distance"]
ELEMENTS = 200 * 1024


def count(binary, op, typ):
    with tempfile.NamedTemporaryFile(suffix=".out") as f:
        r = subprocess.run(["valgrind", "--tool=callgrind", "--toggle-collect=orient::batch::*",
                            f"--callgrind-out-file={f.name}", binary, op, typ],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"instructions: {op} {typ} failed:\n{r.stderr}")
        target = r.stdout.strip().rsplit(" ", 1)[-1]
        m = re.search(r"Collected : (\d+)", r.stderr)
        if not m:
            sys.exit(f"instructions: no instruction count in callgrind's output for {op} {typ}")
        return int(m.group(1)), target


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", default="build/release/bench/orient_instructions")
    p.add_argument("--json", default="build/instructions.json")
    a = p.parse_args()
    out = {"elements": ELEMENTS, "ops": {}}
    for typ in ("float", "double"):
        for op in OPS:
            n, target = count(a.bin, op, typ)
            per = n / ELEMENTS
            out["ops"][f"{op}/{typ}"] = per
            out["target"] = target
            print(f"{op:22s} {typ:6s} {per:8.2f} instructions/element ({target})", file=sys.stderr)
    json.dump(out, open(a.json, "w"), indent=1)
    print(f"wrote {a.json}", file=sys.stderr)


if __name__ == "__main__":
    main()
