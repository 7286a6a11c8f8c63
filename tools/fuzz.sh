#!/usr/bin/env bash
# Runs every libFuzzer harness of tests/fuzz/ for SECONDS each (README "Fuzzing").
#   bash tools/fuzz.sh [SECONDS [HARNESS...]]   default 60 s, every harness
#   (spec gains checkpoint cli options)
# Environment: FUZZ_BUILD (build folder, default build-fuzz), FUZZ_PARALLEL (harnesses at a
# time, default 2), JOBS (parallel build jobs, default nproc).
#
# Configures FUZZ_BUILD with clang-14 when it has no CMake cache (TSM_FUZZ=ON, TSM_SANITIZERS=ON,
# so that the same build also runs the test suite sanitized) and brings the harnesses up to
# date. Seeds (tests/fuzz/seeds.list) are copied into FUZZ_BUILD/fuzz/seeds/; the corpus that
# libFuzzer grows is FUZZ_BUILD/fuzz/corpus/<harness>/ (kept between runs), logs are in
# FUZZ_BUILD/fuzz/logs/. Nothing in the source tree is written, except that an input that
# crashes, hangs (> 1 s), leaks or runs out of memory is copied (minimized when that is quick)
# into tests/fuzz/regressions/<harness>/, which CTest's fuzz_<harness>_replay replays; then the
# script exits 1.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
usage="usage: bash tools/fuzz.sh [SECONDS [HARNESS...]]"
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -ge 1 ]] || { echo "$usage" >&2; exit 2; }
build="${FUZZ_BUILD:-build-fuzz}"
parallel="${FUZZ_PARALLEL:-2}"
jobs="${JOBS:-$(nproc)}"
harnesses=(spec gains checkpoint cli options front)
if (($# > 1)); then
  for h in "${@:2}"; do
    [[ " ${harnesses[*]} " == *" $h "* ]] || { echo "fuzz: no harness $h; $usage" >&2; exit 2; }
  done
  harnesses=("${@:2}")
fi

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  mkdir -p "$build"
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTSM_FUZZ=ON -DTSM_SANITIZERS=ON -DTSM_PYTHON=OFF -DTSM_BENCHMARKS=OFF -DBUILD_TESTING=ON \
    > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
fi
grep -q '^TSM_FUZZ:BOOL=ON' "$build/CMakeCache.txt" ||
  { echo "fuzz: $build is not a TSM_FUZZ=ON build" >&2; exit 1; }
targets=()
for h in "${harnesses[@]}"; do targets+=(--target "fuzz_$h"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"

work="$build/fuzz"
input_timeout=5  # [s] per input
rm -rf "$work/seeds" "$work/artifacts"
mkdir -p "$work/logs"
for h in "${harnesses[@]}"; do mkdir -p "$work/seeds/$h" "$work/corpus/$h" "$work/artifacts/$h"; done
while read -r h pattern; do
  [[ -z "$h" || "$h" == \#* || ! -d "$work/seeds/$h" ]] && continue  # a comment, or not run
  for f in $pattern; do
    # Folder and name: problems/x.json and tests/.../x.json stay apart.
    [[ -f "$f" ]] && cp "$f" "$work/seeds/$h/$(echo "${f%/*}" | tr / _)_${f##*/}"
  done
done < tests/fuzz/seeds.list

dict_of() {
  case "$1" in
    checkpoint) echo tests/fuzz/checkpoint.dict ;;
    cli) echo tests/fuzz/cli.dict ;;
    front) echo tests/fuzz/front.dict ;;
    *) echo tests/fuzz/spec.dict ;;
  esac
}
max_len_of() {  # the largest seed decides, within a bound that keeps an input cheap
  case "$1" in
    checkpoint) echo 65536 ;;
    cli | options) echo 2048 ;;
    *) echo 16384 ;;
  esac
}

run_one() {
  local h="$1" exe="$build/tests/fuzz/fuzz_$1"
  local regressions="tests/fuzz/regressions/$h"
  local corpora=("$work/corpus/$h" "$work/seeds/$h")
  [[ -d "$regressions" ]] && corpora+=("$regressions")
  # The harness runs from the project root (relative URDF paths of the spec seeds);
  # timeout(1) bounds a run libFuzzer itself cannot stop. An input is a hang
  # after $input_timeout s: a 7-joint seed's disturbance bound takes about 1 s
  # under the sanitizers with six harnesses sharing two cores.
  timeout --kill-after=30 $((2 * seconds + 120)) "$exe" -max_total_time="$seconds" -timeout="$input_timeout" \
    -rss_limit_mb=2048 -max_len="$(max_len_of "$h")" -dict="$(dict_of "$h")" \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$h/" "${corpora[@]}" \
    > "$work/logs/$h.log" 2>&1 || true
}

running=0
for h in "${harnesses[@]}"; do
  if ((running >= parallel)); then
    wait -n
    running=$((running - 1))
  fi
  echo "fuzz: $h for ${seconds} s" >&2
  run_one "$h" &
  running=$((running + 1))
done
wait

failed=0
printf '%-12s %14s %8s  %s\n' harness executions corpus result | tee "$work/logs/summary.txt"
for h in "${harnesses[@]}"; do
  log="$work/logs/$h.log"
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  corpus=$(find "$work/corpus/$h" -type f | wc -l)
  result=ok
  found=()
  for a in "$work/artifacts/$h"/{crash,timeout,leak,oom}-*; do [[ -f "$a" ]] && found+=("$a"); done
  if ((${#found[@]})); then
    failed=1
    result="FOUND ${#found[@]} input(s), copied to tests/fuzz/regressions/$h/"
    mkdir -p "tests/fuzz/regressions/$h"
    for a in "${found[@]}"; do
      dest="tests/fuzz/regressions/$h/${a##*/}"
      # A crash input is minimized for at most 30 s; a hang or leak is kept as found.
      if [[ "${a##*/}" == crash-* ]] && timeout 60 "$build/tests/fuzz/fuzz_$h" -minimize_crash=1 \
          -max_total_time=30 -timeout="$input_timeout" -exact_artifact_path="$dest" "$a" \
          >> "$work/logs/$h.minimize.log" 2>&1 && [[ -s "$dest" ]]; then
        continue
      fi
      cp "$a" "$dest"
    done
  elif [[ -z "$execs" ]]; then
    failed=1
    result="FAILED to run (see $log)"
  fi
  printf '%-12s %14s %8s  %s\n' "$h" "${execs:-?}" "$corpus" "$result" | tee -a "$work/logs/summary.txt"
done
exit "$failed"
