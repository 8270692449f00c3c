#!/usr/bin/env bash
# The performance table: installs what is missing (as scripts/setup.sh, plus Debian's scipy and
# valgrind), builds the release preset with the benchmarks, runs orient_bench (orient batch,
# orient scalar, Eigen, GLM, non-temporal copy), scipy's Rotation on the same operations and,
# with --callgrind, the instruction counts (the batch kernels', and the scalar fast tier's beside
# the peers'); writes docs/performance.md.
#
#     bash scripts/performance.sh [--callgrind] [--quick]
#
# --quick: shorter runs (for trying the pipeline; the committed table comes from a full run).
set -euo pipefail
callgrind=0 quick=0
for arg in "$@"; do
  case "$arg" in
    --callgrind) callgrind=1 ;;
    --quick) quick=1 ;;
    *) echo "performance.sh: unknown option '$arg' (--callgrind, --quick)" >&2; exit 2 ;;
  esac
done
extra_packages="python3 python3-scipy"
[ "$callgrind" = 1 ] && extra_packages+=" valgrind"
export ORIENT_EXTRA_PACKAGES="$extra_packages"
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cmake --build --preset "$ORIENT_PRESET" --target orient_bench orient_instructions orient_scalar_instructions
py=/usr/bin/python3  # Debian's, which has the scipy installed above
# Repetitions interleaved at random across all benchmarks (a slow spell of this shared machine
# then spreads over orient and its peers alike); performance.py reports each one's fastest.
min_time=0.1 reps=9
[ "$quick" = 1 ] && min_time=0.05 reps=1
"$ORIENT_BUILD/bench/orient_bench" --benchmark_format=json --benchmark_min_time="$min_time" \
  --benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true >"$ORIENT_BUILD/bench.json"
"$py" scripts/bench_scipy.py --out "$ORIENT_BUILD/scipy.json" --min-time "$min_time"
extra=()
if [ "$callgrind" = 1 ]; then
  "$py" scripts/instructions.py --bin "$ORIENT_BUILD/bench/orient_instructions" \
    --scalar-bin "$ORIENT_BUILD/bench/orient_scalar_instructions" --json "$ORIENT_BUILD/instructions.json"
  extra=(--instructions "$ORIENT_BUILD/instructions.json")
fi
"$py" scripts/performance.py --json "$ORIENT_BUILD/bench.json" --scipy "$ORIENT_BUILD/scipy.json" "${extra[@]}" --out docs/performance.md
# The Python package against scipy (python/bench/), its own section of the same page (and the
# table of docs/python.md); scripts/python_bench.sh runs this part alone.
if grep -q '^ORIENT_WITH_PYTHON:BOOL=ON' "$ORIENT_BUILD/CMakeCache.txt"; then
  cmake --build --preset "$ORIENT_PRESET" --target orient_python
  PYTHONPATH="$ORIENT_BUILD/python" "$py" python/bench/bench_vs_scipy.py --write docs/performance.md --write docs/python.md
fi
