#!/usr/bin/env python3
"""Instruction counts per element, by callgrind, identical from run to run (timings vary,
instruction counts do not):

- the batch operations (bench/instructions.cpp): each runs a fixed 200 × 1024 elements and only
  instructions inside orient::batch functions are counted (--toggle-collect; the whole program's
  count varied by ~10 % here). Valgrind does not emulate AVX-512, so the kernels run on the best
  target it does emulate (AVX2 here); the figures are for catching regressions, not for speed.
  Valgrind 3.19 cannot run libhwy's start-up on some machines (RDTSCP): the reason is then
  recorded and the batch counts left out.
- the scalar fast tier beside Eigen and GLM (bench/scalar_instructions.cpp, no libhwy): the same
  200 × 1024 elements one at a time, counting inside scalar_loops:: (libm's calls included), the
  measurement behind docs/performance.md's reasons for the cases where the fast tier is slower.

    python3 scripts/instructions.py [--bin build/release/bench/orient_instructions]
        [--scalar-bin build/release/bench/orient_scalar_instructions] [--json FILE]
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
SCALAR_OPS = ["multiply", "quat_to_matrix", "matrix_to_quat", "euler_to_quat", "quat_to_euler", "rotvec_to_quat",
              "quat_to_rotvec", "nlerp", "nlerp_shared_t", "slerp", "slerp_shared_t"]
IMPLS = ["fast", "eigen", "glm"]
ELEMENTS = 200 * 1024


def count(binary, op, typ, toggle):
    """(instructions, the program's output line), or (None, valgrind's complaint)."""
    with tempfile.NamedTemporaryFile(suffix=".out") as f:
        r = subprocess.run(["valgrind", "--tool=callgrind", f"--toggle-collect={toggle}",
                            f"--callgrind-out-file={f.name}", binary, op, typ],
                           capture_output=True, text=True)
        if r.returncode != 0:
            why = [l for l in r.stderr.splitlines() if "Unrecognised instruction" in l or " at 0x" in l]
            return None, " ".join(l.split("== ", 1)[-1].strip() for l in why[:2]) or r.stderr.strip()[-300:]
        m = re.search(r"Collected : (\d+)", r.stderr)
        if not m:
            sys.exit(f"instructions: no instruction count in callgrind's output for {op} {typ}")
        return int(m.group(1)), r.stdout.strip()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", default="build/release/bench/orient_instructions")
    p.add_argument("--scalar-bin", default="build/release/bench/orient_scalar_instructions")
    p.add_argument("--json", default="build/instructions.json")
    a = p.parse_args()
    out = {"elements": ELEMENTS, "ops": {}, "scalar": {}}
    for typ in ("float", "double"):
        for op in OPS:
            n, said = count(a.bin, op, typ, "orient::batch::*")
            if n is None:
                out["batch_error"] = said
                print(f"instructions: batch counts left out: valgrind stopped: {said}", file=sys.stderr)
                break
            out["ops"][f"{op}/{typ}"] = n / ELEMENTS
            out["target"] = said.rsplit(" ", 1)[-1]
            print(f"{op:22s} {typ:6s} {n / ELEMENTS:8.2f} instructions/element ({out['target']})", file=sys.stderr)
        if "batch_error" in out:
            break
    for typ in ("float", "double"):
        for op in SCALAR_OPS:
            row = out["scalar"][f"{op}/{typ}"] = {}
            for impl in IMPLS:
                n, said = count(a.scalar_bin, f"scalar_{impl}/{op}", typ, "*scalar_loops::*")
                if n is None:
                    sys.exit(f"instructions: scalar_{impl}/{op} {typ} failed: {said}")
                row[impl] = n / ELEMENTS
            print(f"scalar {op:16s} {typ:6s} " + " ".join(f"{k} {v:7.1f}" for k, v in row.items()), file=sys.stderr)
    json.dump(out, open(a.json, "w"), indent=1)
    print(f"wrote {a.json}", file=sys.stderr)


if __name__ == "__main__":
    main()
