#!/usr/bin/env bash
# Installs what is missing, builds, and opens Motion Explorer on SCENE
# (default: scenes/default.yaml). Without a display it runs the headless
# explorer on the scene and prints the local-minima tree instead.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/packaging/install-deps.sh"
"$root/packaging/build.sh"
build="${MEX_BUILD_DIR:-$root/build}"
scene="${1:-$root/scenes/default.yaml}"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$build/gui/motion-explorer" "$scene"
fi
echo "run.sh: no display; running the headless explorer on $scene" >&2
cli="$build/cli/motion-explorer-cli"
"$cli" check "$scene"
if "$cli" --help | grep -q '^  explore'; then
  exec "$cli" explore "$scene" --auto
fi
