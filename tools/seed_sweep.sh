#!/usr/bin/env bash
# Tunes SPEC once per seed and prints one Markdown table row: the median,
# worst and best objective over the seeds, the median wall time and, with
# --best-known V, how many seeds are within 2 % of V (README, "How much the
# answer depends on the seed").
#   tools/seed_sweep.sh [--tsm-tune PATH] [--seeds "0 1 ..."] [--keep DIR]
#                       [--best-known V] [--tuning KEY=VALUE]... SPEC [LABEL]
set -euo pipefail
tsm_tune=build/tools/tsm-tune
seeds="0 1 2 3 4 5 6 7 8 9"
keep=""
best_known=""
extra=()
while [[ $# -gt 0 && "$1" == --* ]]; do
  case "$1" in
    --tsm-tune) tsm_tune="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    --tuning) extra+=(--tuning "$2"); shift 2 ;;
    --best-known) best_known="$2"; shift 2 ;;
    *) echo "seed_sweep.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ $# -ge 1 ]] || { echo "usage: tools/seed_sweep.sh [options] SPEC [LABEL]" >&2; exit 2; }
spec="$1"
label="${2:-$(basename "$spec" .json)}"
out="${keep:-$(mktemp -d)}"
mkdir -p "$out"
results="$out/seeds.tsv"
: > "$results"
for s in $seeds; do
  t0=$(date +%s.%N)
  log=$("$tsm_tune" "$spec" --seed "$s" "${extra[@]}" -o "$out/seed$s.gains.json") || {
    echo "seed_sweep.sh: $spec --seed $s failed" >&2; exit 1; }
  t1=$(date +%s.%N)
  objective=$(printf '%s\n' "$log" | awk '/^  objective /{print $3; exit}')
  printf '%s\t%s\t%s\n' "$s" "$objective" "$(awk -v a="$t0" -v b="$t1" 'BEGIN{print b-a}')" |
    tee -a "$results" >&2
done
# Median of a column (the mean of the two middle values for an even count).
median() { cut -f"$1" "$results" | sort -g | awk '{v[NR]=$1} END{print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }
worst=$(cut -f2 "$results" | sort -g | tail -1)
best=$(cut -f2 "$results" | sort -g | head -1)
within=""
if [[ -n "$best_known" ]]; then
  within=" $(awk -v b="$best_known" '$2 <= 1.02 * b {k++} END{print k+0 "/" NR}' "$results") |"
fi
printf '| %s | %.4g | %.4g | %.4g | %.1f s |%s\n' "$label" "$(median 2)" "$worst" "$best" \
  "$(median 3)" "$within"
