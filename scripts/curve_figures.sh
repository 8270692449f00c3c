#!/usr/bin/env bash
# The pictures of docs/interpolation.md, drawn by `orient interpolate --svg` from data/keys.txt:
# one per method, and all four together with their Euler angles. Writes docs/figures/*.svg
# (tracked files: run it by hand when the picture changes; the tests never do).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cmake --build --preset "$ORIENT_PRESET" --target orient_cli
orient="$ORIENT_BUILD/bin/orient"
figures="$ORIENT_ROOT/docs/figures"
for m in slerp squad spline bspline; do
  "$orient" interpolate --method "$m" --keys "$ORIENT_ROOT/data/keys.txt" --svg "$figures/$m.svg" >/dev/null 2>&1
done
"$orient" interpolate --method slerp,squad,spline,bspline --keys "$ORIENT_ROOT/data/keys.txt" \
  --svg "$figures/methods.svg" --svg-euler euler:ZYX --lock-degrees 5 >/dev/null 2>&1
echo "wrote $figures/{slerp,squad,spline,bspline,methods}.svg"
