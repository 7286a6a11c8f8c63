#!/usr/bin/env bash
# The two Quick-start commands of README.md:
#   bash tools/quickstart.sh        install what is missing, build (Release), run the main job
#                                   (tuning of the paper's design task) and analyze/simulate
#   bash tools/quickstart.sh test   install what is missing, build, run the whole test suite
#                                   (Release, then AddressSanitizer + UndefinedBehaviorSanitizer,
#                                   with clang also the fuzz harnesses for 60 s each)
# Environment: JOBS (parallel build jobs, default: nproc), TSM_SKIP_SANITIZERS=1 to skip the
# sanitizer pass.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-run}"
JOBS="${JOBS:-$(nproc)}"

# phase NAME COMMAND...: runs COMMAND and records its wall time under NAME.
phases=()
phase() {
  local name="$1" start=$SECONDS
  shift
  "$@"
  phases+=("$name $((SECONDS - start)) s")
  echo "== $name: $((SECONDS - start)) s"
}
report_phases() { local IFS=','; echo "== phases:${phases[*]/#/ }"; }

phase install bash tools/install_deps.sh

build() {  # build DIR [cmake options...]
  local dir="$1" generator=()
  shift
  # Ninja when there (it keeps both cores busy across targets); an existing
  # build folder keeps the generator it was made with.
  [[ ! -f "$dir/CMakeCache.txt" ]] && command -v ninja > /dev/null && generator=(-G Ninja)
  cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" > "$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; exit 1; }
  cmake --build "$dir" -j "$JOBS"
}

case "$mode" in
  run)
    mkdir -p build
    phase build build build -DBUILD_TESTING=OFF -DTSM_BENCHMARKS=OFF
    echo "== tsm-tune problems/yu2005_fig4_tune.json -o build/yu2005_fig4_tune.gains.json"
    build/tools/tsm-tune problems/yu2005_fig4_tune.json -o build/yu2005_fig4_tune.gains.json
    echo "== tsm-tune analyze problems/yu2005_fig4.json"
    build/tools/tsm-tune analyze problems/yu2005_fig4.json
    echo "== tsm-tune simulate problems/yu2005_fig4.json --csv build/yu2005_fig4.csv"
    build/tools/tsm-tune simulate problems/yu2005_fig4.json --csv build/yu2005_fig4.csv
    echo "trajectory written to build/yu2005_fig4.csv"
    report_phases
    ;;
  test)
    mkdir -p build
    # Explicit ON: the first command caches BUILD_TESTING=OFF in the same build/.
    phase "build (Release)" build build -DTSM_WERROR=ON -DBUILD_TESTING=ON -DTSM_BENCHMARKS=ON
    phase "tests (Release)" ctest --test-dir build --output-on-failure --no-tests=error -j "$JOBS"
    if [[ "${TSM_SKIP_SANITIZERS:-0}" != 1 ]]; then
      mkdir -p build-asan
      # With clang the same sanitized build also holds the fuzz harnesses
      # (TSM_FUZZ), run for 60 s each after the suite; without it, gcc.
      fuzz=()
      if command -v clang++-14 > /dev/null; then
        export CC=clang-14 CXX=clang++-14
        fuzz=(-DTSM_FUZZ=ON)
      fi
      phase "build (sanitizers)" build build-asan -DTSM_SANITIZERS=ON "${fuzz[@]}" \
        -DTSM_BENCHMARKS=OFF -DTSM_WERROR=ON
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        phase "tests (sanitizers)" ctest --test-dir build-asan --output-on-failure --no-tests=error -j "$JOBS"
      if ((${#fuzz[@]})); then
        FUZZ_BUILD=build-asan FUZZ_PARALLEL=5 phase "fuzz (5 harnesses, 60 s each, at once)" \
          bash tools/fuzz.sh 60
      fi
    fi
    report_phases
    ;;
  *)
    echo "usage: bash tools/quickstart.sh [run|test]" >&2
    exit 2
    ;;
esac
