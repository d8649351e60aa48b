#!/usr/bin/env bash
# Installs what is missing, builds (Release, tests on) and runs the whole test suite; GUI tests
# run under xvfb-run. Then builds the core tests with AddressSanitizer + UBSan and runs them.
# `.ci/run` calls exactly this script.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-BUILD}
ASAN_DIR=${ASAN_DIR:-BUILD-asan}
JOBS=$(nproc)

scripts/install-deps.sh
# Paths relative to the checkout, so a fresh clone elsewhere still hits ccache's cache.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
start=$(date +%s)
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DFABRICQA_BUILD_TESTS=ON
cmake --build "$BUILD_DIR" -j"$JOBS"
echo "test.sh: Release build took $(( $(date +%s) - start )) s"

export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen}
(cd "$BUILD_DIR" && xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure -j"$JOBS")

if [ "${FABRICQA_SKIP_ASAN:-0}" != "1" ]; then
  start=$(date +%s)
  cmake -S . -B "$ASAN_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFABRICQA_SANITIZE=ON \
        -DFABRICQA_BUILD_GUI=OFF -DFABRICQA_BUILD_BENCHMARKS=OFF
  cmake --build "$ASAN_DIR" -j"$JOBS"
  echo "test.sh: ASan/UBSan build took $(( $(date +%s) - start )) s"
  (cd "$ASAN_DIR" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j"$JOBS" -L core)
fi
