#!/usr/bin/env bash
# Configures (once) and builds Motion Explorer in build/ (or $MEX_BUILD_DIR).
# Incremental: a second run rebuilds only what changed. Used by run.sh and test.sh.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${MEX_BUILD_DIR:-$root/build}"
type="${MEX_BUILD_TYPE:-RelWithDebInfo}"
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE="$type" "$@"
fi
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --build "$build" --parallel "$jobs"
