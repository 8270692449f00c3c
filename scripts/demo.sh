#!/usr/bin/env bash
# The main job: install what is missing, build the orient tool, run `orient demo`.
# The binary ends up at build/release/bin/orient.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cmake --build --preset "$ORIENT_PRESET" --target orient_cli
"$ORIENT_BUILD/bin/orient" demo "$@"
