#!/usr/bin/env bash
# The page (docs/web.md): orient compiled to WebAssembly with Debian's emscripten, three.js from
# npm (pinned by web/package-lock.json), staged in build/web/site and served on localhost.
#
#     bash scripts/web.sh           # build, then serve on http://127.0.0.1:8000 (ORIENT_WEB_PORT)
#     bash scripts/web.sh --build   # build only
#     bash scripts/web.sh --test    # build, then test it in Debian's chromium (headless) against
#                                   # the native command line (the README's test command runs this)
#     bash scripts/web.sh --figures # the tests, then their screenshots into docs/figures/
set -euo pipefail
mode=serve
for arg in "$@"; do
  case "$arg" in
    --build) mode=build ;;
    --test) mode=test ;;
    --figures) mode=figures ;;
    *) echo "web.sh: unknown option '$arg' (--build, --test, --figures)" >&2; exit 2 ;;
  esac
done
export ORIENT_WITH_NODE=1
export ORIENT_EXTRA_PACKAGES="emscripten${ORIENT_EXTRA_PACKAGES:+ $ORIENT_EXTRA_PACKAGES}"
[ "$mode" = test ] || [ "$mode" = figures ] && ORIENT_EXTRA_PACKAGES+=" chromium"
ORIENT_PRESET=release source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
web="$ORIENT_ROOT/build/web"

# three and playwright-core, as the lockfile says, into the build tree.
npm_dir="$web/npm"
if ! cmp -s "$ORIENT_ROOT/web/package-lock.json" "$npm_dir/package-lock.json" || [ ! -d "$npm_dir/node_modules/three" ]; then
  mkdir -p "$npm_dir"
  cp "$ORIENT_ROOT/web/package.json" "$ORIENT_ROOT/web/package-lock.json" "$npm_dir/"
  (cd "$npm_dir" && npm ci --no-audit --no-fund --loglevel=error)
fi

# The WebAssembly module. Debian's emscripten runs its JavaScript optimiser under the machine's
# node, which must find Debian's node modules (acorn) to do it.
export NODE_PATH="/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}"
if [ ! -f "$web/wasm/CMakeCache.txt" ]; then
  emcmake cmake -S "$ORIENT_ROOT/web" -B "$web/wasm" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$web/wasm" -j2

# The site: the page, orient's module, three.js, the bundled clips (the CMU walk; walk01 and the
# Mixamo rig for the retargeting preview).
site="$web/site"
rm -rf "$site"
mkdir -p "$site/vendor" "$site/data"
cp "$ORIENT_ROOT"/web/site/* "$site/"
cp "$ORIENT_ROOT/data/bvh/cmu_walk.bvh" "$ORIENT_ROOT/data/bvh/walk01.bvh" "$ORIENT_ROOT/data/bvh/mixamo_tpose.bvh" "$site/data/"
cp "$web/wasm/orient.mjs" "$web/wasm/orient.wasm" "$site/"
cp "$npm_dir"/node_modules/three/build/three.module.js "$npm_dir"/node_modules/three/build/three.core.js "$site/vendor/"

case "$mode" in
  build) echo "orient: the page is in $site" ;;
  test | figures)
    cmake --build --preset release --target orient_cli
    mkdir -p "$npm_dir/tests"
    cp "$ORIENT_ROOT"/web/tests/*.mjs "$npm_dir/tests/"  # beside node_modules, where node finds playwright-core
    node "$npm_dir/tests/browser.test.mjs" --site "$site" --orient "$ORIENT_BUILD/bin/orient" --out "$web/artefacts" --data "$ORIENT_ROOT/data/bvh" \
      --validator "$ORIENT_ROOT/tools/orient/validate_gltf.cjs" --validator-modules "$ORIENT_BUILD/gltf-validator"
    if [ "$mode" = figures ]; then
      mkdir -p "$ORIENT_ROOT/docs/figures"
      for f in euler_lock_1280x720 euler_390x844 curves_1280x720 mocap_1280x720 edit_1280x720; do cp "$web/artefacts/$f.png" "$ORIENT_ROOT/docs/figures/web_$f.png"; done
      echo "orient: wrote docs/figures/web_*.png"
    fi
    ;;
  serve)
    port="${ORIENT_WEB_PORT:-8000}"
    echo "orient: open http://127.0.0.1:$port (Ctrl-C stops the server)"
    exec /usr/bin/python3 -m http.server "$port" --bind 127.0.0.1 --directory "$site"
    ;;
esac
