#!/usr/bin/env bash
# README's GNU parallel one-liner (*Robustness studies*, "Scale-out"), run for
# 4 shards of a 400-sample study and merged: summary.json must equal one
# uninterrupted run's byte for byte. The study is the paper's robustness task
# on its 1 kHz variant over 4 s (README's runs the continuous law too, 30x
# slower per sample; sharding does not depend on the variants).
# Usage: parallel_test.sh TSM_TUNE_EXE. Exit 77 (CTest: skipped) without GNU parallel.
set -euo pipefail
exe="$1"
if ! command -v parallel > /dev/null; then
  echo "SKIPPED: GNU parallel is not installed (tools/install_deps.sh installs it)"
  exit 77
fi
root="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
source "$root/tests/scaleout/study.sh"
scaleout_study "$work" "$exe" "$root"

# README's one-liner with this spec (--will-cite: no citation notice in a test log).
parallel --will-cite -j4 tsm-tune robust spec.json --threads 1 --shard {}/4 -o shard{} ::: 1 2 3 4 \
  > /dev/null && tsm-tune merge shard1 shard2 shard3 shard4 -o study --spec spec.json > /dev/null

tsm-tune robust spec.json --threads 2 -o whole > /dev/null
cmp study/summary.json whole/summary.json
# The same records (a run appends them in completion order, merge by index).
cmp <(sort study/samples.jsonl) <(sort whole/samples.jsonl)
samples=$(python3 -c 'import json; print(json.load(open("study/summary.json"))["samples"])')
[[ "$samples" == 400 ]] || { echo "expected 400 samples, found $samples"; exit 1; }
echo "4 shards by GNU parallel, merged: summary.json and samples.jsonl equal one run's (400 samples)"
