#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build Release, then run the
# workstation GUI on the built-in simulated rig. With no display (or --headless) it runs one
# complete Capture & Grade on the simulated rig instead and prints where the results are.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-BUILD}

headless=0
for a in "$@"; do
  [ "$a" = "--headless" ] && headless=1
done
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then headless=1; fi

scripts/install-deps.sh
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j"$(nproc)"

if [ "$headless" -eq 0 ]; then
  exec "$BUILD_DIR/bin/fabricqa"
fi
exec scripts/headless-demo.sh "$BUILD_DIR"
