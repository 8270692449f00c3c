#!/usr/bin/env bash
# Shared by scripts/demo.sh and scripts/test.sh: installs the Debian packages orient needs
# (only those missing), then configures and builds the CMake preset $ORIENT_PRESET
# (default: release). Source it; it leaves $ORIENT_BUILD set to the build directory.
set -euo pipefail

ORIENT_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ORIENT_PRESET="${ORIENT_PRESET:-release}"
ORIENT_BUILD="$ORIENT_ROOT/build/$ORIENT_PRESET"

# Build tools; the libraries of the CLI, of glTF (tinygltf), of FBX and Collada (assimp) and of the
# batch kernels (Highway);
# the test and benchmark dependencies (GoogleTest, RapidCheck, Eigen 3.4 as the accuracy and
# speed peer, GLM for the interop test and as a peer, Google Benchmark). Clang (with libFuzzer)
# only for the clang preset.
packages=(cmake make g++ libcli11-dev nlohmann-json3-dev libtinygltf-dev libassimp-dev libgtest-dev libgmock-dev librapidcheck-dev libeigen3-dev libglm-dev libbenchmark-dev libhwy-dev)
[ "$ORIENT_PRESET" = clang ] && packages+=(clang libclang-rt-14-dev)  # libFuzzer for the fuzz test
# The Python package (release preset): pybind11 and NumPy; its tests run pytest, hypothesis,
# scipy's own rotation tests (from the installed scipy) and a Dask run, on the installed wheel.
case "$ORIENT_PRESET" in release)
  packages+=(python3-dev pybind11-dev python3-numpy python3-pytest python3-hypothesis python3-scipy python3-dask python3-distributed python3-pandas)
  # The wheel (pyproject.toml: setuptools, wheel, python -m build), the throwaway virtual
  # environments the tests install it into, and the installer scripts/python.sh uses.
  packages+=(python3-setuptools python3-wheel python3-build python3-venv python3-pip python3-installer) ;;
esac
# The tests also run the Khronos glTF-Validator, an npm package, under Node.js.
[ "${ORIENT_WITH_NODE:-0}" = 1 ] && ! command -v npm >/dev/null && packages+=(nodejs npm)
# Whatever else a script needs (scripts/performance.sh: scipy, valgrind).
# shellcheck disable=SC2206
[ -n "${ORIENT_EXTRA_PACKAGES:-}" ] && packages+=($ORIENT_EXTRA_PACKAGES)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "orient: installing Debian packages: ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "orient: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cd "$ORIENT_ROOT"
cmake --preset "$ORIENT_PRESET" >/dev/null

# The glTF-Validator (npm, pinned by tests/gltf/package-lock.json), into the build directory:
# the tests (and the page's) validate every glTF orient writes with it.
if [ "${ORIENT_WITH_NODE:-0}" = 1 ] && [ ! -d "$ORIENT_BUILD/gltf-validator/node_modules/gltf-validator" ]; then
  mkdir -p "$ORIENT_BUILD/gltf-validator"
  cp "$ORIENT_ROOT/tests/gltf/package.json" "$ORIENT_ROOT/tests/gltf/package-lock.json" "$ORIENT_BUILD/gltf-validator/"
  (cd "$ORIENT_BUILD/gltf-validator" && npm ci --no-audit --no-fund --loglevel=error)
fi
