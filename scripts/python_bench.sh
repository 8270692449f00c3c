#!/usr/bin/env bash
# The Python benchmark: orient's package against scipy's Rotation (python/bench/), written into
# docs/performance.md and docs/python.md. Installs what is missing and builds the release preset.
set -euo pipefail
ORIENT_PRESET=release source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cmake --build --preset release --target orient_python
PYTHONPATH="$ORIENT_BUILD/python" /usr/bin/python3 "$ORIENT_ROOT/python/bench/bench_vs_scipy.py" \
  --write "$ORIENT_ROOT/docs/performance.md" --write "$ORIENT_ROOT/docs/python.md"
