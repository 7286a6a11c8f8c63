#!/usr/bin/env bash
# The two Quick-start commands of README.md:
#   bash tools/quickstart.sh        install what is missing, build (Release), run the main job
#                                   (tuning of the paper's design task) and analyze/simulate
#   bash tools/quickstart.sh test   install what is missing, build, run the whole test suite
#                                   (Release, then AddressSanitizer + UndefinedBehaviorSanitizer)
# Environment: JOBS (parallel build jobs, default: nproc), TSM_SKIP_SANITIZERS=1 to skip the
# sanitizer pass.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-run}"
JOBS="${JOBS:-$(nproc)}"

bash tools/install_deps.sh

build() {  # build DIR [cmake options...]
  local dir="$1"
  shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" > "$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; exit 1; }
  cmake --build "$dir" -j "$JOBS"
}

case "$mode" in
  run)
    mkdir -p build
    build build -DBUILD_TESTING=OFF -DTSM_BENCHMARKS=OFF
    echo "== tsm-tune problems/yu2005_fig4_tune.json -o build/yu2005_fig4_tune.gains.json"
    build/tools/tsm-tune problems/yu2005_fig4_tune.json -o build/yu2005_fig4_tune.gains.json
    echo "== tsm-tune analyze problems/yu2005_fig4.json"
    build/tools/tsm-tune analyze problems/yu2005_fig4.json
    echo "== tsm-tune simulate problems/yu2005_fig4.json --csv build/yu2005_fig4.csv"
    build/tools/tsm-tune simulate problems/yu2005_fig4.json --csv build/yu2005_fig4.csv
    echo "trajectory written to build/yu2005_fig4.csv"
    ;;
  test)
    mkdir -p build
    # Explicit ON: the first command caches BUILD_TESTING=OFF in the same build/.
    build build -DTSM_WERROR=ON -DBUILD_TESTING=ON -DTSM_BENCHMARKS=ON
    ctest --test-dir build --output-on-failure --no-tests=error -j "$JOBS"
    if [[ "${TSM_SKIP_SANITIZERS:-0}" != 1 ]]; then
      mkdir -p build-asan
      build build-asan -DTSM_SANITIZERS=ON -DTSM_BENCHMARKS=OFF -DTSM_WERROR=ON
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        ctest --test-dir build-asan --output-on-failure --no-tests=error -j "$JOBS"
    fi
    ;;
  *)
    echo "usage: bash tools/quickstart.sh [run|test]" >&2
    exit 2
    ;;
esac
