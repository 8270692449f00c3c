#!/usr/bin/env bash
# The whole test suite: install what is missing, build everything, run every test
# (unit, property, accuracy — which rewrites docs/accuracy.md in the release preset — CLI,
# packaging consumer, examples). ORIENT_PRESET=asan runs it under ASan + UBSan.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cmake --build --preset "$ORIENT_PRESET"
ctest --preset "$ORIENT_PRESET"
