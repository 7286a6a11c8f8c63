#!/usr/bin/env bash
# The two Quick-start commands of README.md:
#   bash tools/quickstart.sh        install what is missing, build (Release), run the main job
#                                   (tuning of the paper's design task) and analyze/simulate
#   bash tools/quickstart.sh test   install what is missing, build (build-test/: AddressSanitizer
#                                   + UndefinedBehaviorSanitizer, with clang also the fuzz
#                                   harnesses), run the whole test suite, then each harness 60 s
# Environment: JOBS (parallel build jobs, default: nproc), TSM_SKIP_SANITIZERS=1 to build and
# test without the sanitizers (Release, in build/).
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
    # One build (compiling twice was most of this command's time): the whole
    # suite sanitized, with ASan + UBSan. With clang the same build also holds
    # the fuzz harnesses (TSM_FUZZ), run for 60 s each after the suite;
    # without it, gcc and no fuzzing.
    # The benchmarks measure the Release build (docs/development.md): not built sanitized.
    dir=build-test
    options=(-DTSM_SANITIZERS=ON -DTSM_BENCHMARKS=OFF)
    fuzz=0
    if [[ "${TSM_SKIP_SANITIZERS:-0}" == 1 ]]; then
      dir=build
      options=(-DTSM_BENCHMARKS=ON)
    elif command -v clang++-14 > /dev/null; then
      export CC=clang-14 CXX=clang++-14
      options+=(-DTSM_FUZZ=ON)
      fuzz=1
    fi
    mkdir -p "$dir"
    # Explicit ON: the first command caches BUILD_TESTING=OFF in build/. The
    # tests run one more at a time than there are cores: several wait on
    # processes (the Slurm daemons, interrupted runs), and their cores idle.
    phase build build "$dir" "${options[@]}" -DTSM_WERROR=ON -DBUILD_TESTING=ON
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      phase tests ctest --test-dir "$dir" --output-on-failure --no-tests=error -j "$((JOBS + 1))"
    if ((fuzz)); then
      FUZZ_BUILD="$dir" FUZZ_PARALLEL=6 phase "fuzz (6 harnesses, 15 s each, at once)" \
        bash tools/fuzz.sh 15
    fi
    report_phases
    ;;
  *)
    echo "usage: bash tools/quickstart.sh [run|test]" >&2
    exit 2
    ;;
esac
