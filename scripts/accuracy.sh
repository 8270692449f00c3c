#!/usr/bin/env bash
# Writes docs/accuracy.md: builds the accuracy suite (release preset), runs it against the long
# double reference and writes its table into the page. The test suite runs the same program
# but writes its table into the build directory only; this is the one command that changes
# the page. ORIENT_SEED and ORIENT_ACCURACY_SAMPLES as for the test.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cmake --build --preset "$ORIENT_PRESET" --target orient_accuracy
"$ORIENT_BUILD/tests/accuracy/orient_accuracy" "$ORIENT_ROOT/docs/accuracy.md"
