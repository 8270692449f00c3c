#!/usr/bin/env bash
# The API reference: doxygen over the public headers (include/orient, and the generated
# orient/config.hpp and version.hpp), written to build/reference/html (open index.html). Every
# public name must have its /// comment: doxygen's warnings are errors here, and the script
# fails naming the undocumented ones. Not part of the test command; docs/reference.md says why.
#     bash scripts/reference.sh
set -euo pipefail
export ORIENT_EXTRA_PACKAGES="${ORIENT_EXTRA_PACKAGES:-} doxygen"
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
out="$ORIENT_ROOT/build/reference"
rm -rf "$out"
mkdir -p "$out"
cd "$ORIENT_ROOT"
{
  echo "@INCLUDE = docs/Doxyfile"
  echo "INPUT = include/orient $ORIENT_BUILD/include/orient"
  echo "STRIP_FROM_PATH = include $ORIENT_BUILD/include"
  echo "OUTPUT_DIRECTORY = $out"
  echo "HAVE_DOT = NO"
  echo "WARN_LOGFILE = $out/warnings.txt"
} | doxygen - || true
if [ -s "$out/warnings.txt" ]; then
  echo "reference: doxygen warned (each public name needs its /// comment):" >&2
  cat "$out/warnings.txt" >&2
  exit 1
fi
[ -f "$out/html/index.html" ] || { echo "reference: doxygen wrote no html" >&2; exit 1; }
echo "reference: $(find "$out/html" -name '*.html' | wc -l) pages in $out/html (no warnings)"
