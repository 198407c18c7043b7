#!/usr/bin/env bash
# Builds the Debian package motion-explorer_VERSION_ARCH.deb in build-package/
# (a Release build of its own). Prints the package's path.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/packaging/install-deps.sh"
export MEX_BUILD_DIR="${MEX_BUILD_DIR:-$root/build-package}"
export MEX_BUILD_TYPE=Release
"$root/packaging/build.sh" -DMEX_BUILD_TESTS=OFF
cd "$MEX_BUILD_DIR"
cpack -G DEB >/dev/null
ls -1 "$MEX_BUILD_DIR"/motion-explorer_*.deb
