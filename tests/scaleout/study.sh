# Sourced by the scale-out tests (tests/scaleout, tests/slurm).
# scaleout_study WORK EXE ROOT: tsm-tune (EXE) on PATH from WORK/bin, the
# current folder WORK, and in it spec.json, the 400-sample study they shard:
# the paper's robustness task on its 1 kHz variant over 4 s (README's also
# runs the continuous law, 30x slower per sample; sharding does not depend on
# the variants).
scaleout_study() {
  local work="$1" exe="$2" root="$3"
  mkdir -p "$work/bin"
  ln -s "$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")" "$work/bin/tsm-tune"
  export PATH="$work/bin:$PATH"
  cd "$work"
  python3 - "$root/problems/yu2005_fig4_robust.json" > spec.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["robustness"]["implementations"] = [1000]
d["robustness"]["samples"] = 400
d["simulation"]["horizon"] = 4.0
print(json.dumps(d))
PY
}
