#!/usr/bin/env bash
# Installs the Python package `orient` from this clone for Debian's /usr/bin/python3, so that
# `python3 -c "import orient"` works from any directory: installs what is missing (Debian
# packages), builds the release preset's extension, and installs it with CMake into
# /usr/bin/python3's directory for locally installed packages (Debian:
# /usr/local/lib/python3.11/dist-packages), which neither apt nor pip manages. pip is not used
# on the system interpreter: PEP 668 marks it externally managed, and this script does not
# override that (docs/python.md, "Install"). `--uninstall` removes what it installed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
site="$(/usr/bin/python3 -c "import sysconfig; print(sysconfig.get_path('platlib'))" 2>/dev/null || true)"
if [ "${1:-}" = --uninstall ]; then
  [ -n "$site" ] || { echo "orient: no /usr/bin/python3" >&2; exit 1; }
  rm -rf "$site/orient" "$site"/orient-*.dist-info
  echo "orient: removed the Python package from $site"
  exit 0
fi
ORIENT_PRESET=release source "$root/scripts/setup.sh"
cmake --build --preset release --target orient_python
echo "orient: installing the Python package into $(grep -m1 '^ORIENT_PYTHON_INSTALL_DIR' "$ORIENT_BUILD/CMakeCache.txt" | cut -d= -f2)"
rm -rf "$site"/orient-*.dist-info  # an older version's metadata
cmake --install "$ORIENT_BUILD" --component python >/dev/null
(cd / && /usr/bin/python3 -c "import orient, sys; print('orient: import orient works:', orient.__version__, orient.__file__)")
