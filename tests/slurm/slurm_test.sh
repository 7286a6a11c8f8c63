#!/usr/bin/env bash
# README's Slurm job array (tools/slurm/robust_array.sbatch, *Robustness studies*, "Scale-out")
# on a single-node Slurm cluster this script starts itself: munged, slurmctld and slurmd with
# every file in a temporary folder, stopped again whatever the outcome.
#  1. The array runs 4 shards of parallel_test.sh's 400-sample study; merged, summary.json equals
#     one uninterrupted run's byte for byte and samples.jsonl holds the same records.
#  2. In a 2-shard array of a 1000-sample study, shard 1 is cancelled by scancel mid-run (SIGTERM:
#     tsm-tune stops after the samples in flight, exit 130), then resubmitted: it resumes from
#     its checkpoint and the merge equals one uninterrupted run again.
# README must show the job script as it is in the repository.
# Usage: slurm_test.sh TSM_TUNE_EXE. Exit 77 (CTest: skipped) when not root, without Slurm or
# MUNGE (Debian slurm-wlm, munge: tools/install_deps.sh), or when the daemons do not come up.
set -euo pipefail
exe="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
job_script="$root/tools/slurm/robust_array.sbatch"

# README shows the job script verbatim.
python3 - "$root/README.md" "$job_script" <<'PY'
import sys
readme, script = (open(p).read() for p in sys.argv[1:])
if "```sh\n" + script + "```\n" not in readme:
    sys.exit("README.md does not show " + sys.argv[2] + " as it is (a ```sh block)")
PY

skip() {
  echo "SKIPPED: $*"
  exit 77
}
[[ $(id -u) -eq 0 ]] || skip "starting a Slurm cluster (slurmd) needs root"
program() { PATH="$PATH:/usr/sbin:/sbin" command -v "$1"; }
for prog in munged slurmctld slurmd sbatch scancel squeue scontrol sinfo; do
  program "$prog" > /dev/null ||
    skip "$prog is missing (Debian slurm-wlm and munge; tools/install_deps.sh installs them)"
done
# A Slurm allocation around this test must not leak into its commands.
while read -r var; do
  unset "$var"
done < <(compgen -e | grep -E '^(SLURM|SBATCH|SQUEUE|SCANCEL|SINFO|SCONTROL)_' || true)

work="$(mktemp -d)"
chmod 755 "$work" # munged wants its socket reachable by everyone
daemons=()        # pids, in start order
declare -A name   # of each daemon, by pid
client=""         # pid of an sbatch --wait in the background

# Every process of this test but this shell: the daemons and whatever runs in, or names, the
# temporary folder (slurmstepd and the jobs run in the submit folder). Call it from outside it.
our_processes() {
  local p args
  for p in /proc/[0-9]*; do
    [[ ${p#/proc/} == "$$" ]] && continue
    mapfile -d '' args 2> /dev/null < "$p/cmdline" || continue
    if [[ "$(readlink "$p/cwd" 2> /dev/null)" == "$work"* || "${args[*]}" == *"$work"* ]]; then
      echo "${p#/proc/}"
    fi
  done
}
alive() { # alive PID: running (a zombie is not)
  local state
  state="$(ps -o stat= -p "$1" 2> /dev/null)" && [[ $state != Z* ]]
}
stop() { # stop PID: SIGTERM, SIGKILL after 10 s
  local i
  kill -TERM "$1" 2> /dev/null
  for ((i = 0; i < 100; i++)); do
    alive "$1" || break
    sleep 0.1
  done
  kill -KILL "$1" 2> /dev/null
  wait "$1" 2> /dev/null
}

cleanup() {
  local rc=$? i left
  trap - EXIT INT TERM HUP
  set +e
  cd /
  [[ -n $client ]] && stop "$client"
  # The jobs first: slurmstepd outlives slurmd. Only on this test's own cluster.
  if [[ ${SLURM_CONF:-} == "$work/slurm.conf" ]] && scontrol ping > /dev/null 2>&1; then
    scancel --quiet --user="$(id -un)" 2> /dev/null
    for ((i = 0; i < 100; i++)); do
      [[ -z "$(squeue -h -o %i 2> /dev/null)" ]] && break
      sleep 0.1
    done
  fi
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do stop "${daemons[i]}"; done
  mapfile -t left < <(our_processes)
  if ((${#left[@]})); then
    echo "error: processes of the test were still running, killed: ${left[*]}" >&2
    kill -KILL "${left[@]}" 2> /dev/null
    sleep 0.5
    ((rc)) || rc=1
  fi
  if pgrep -f "$work" > /dev/null || [[ -n "$(our_processes)" ]]; then
    echo "error: processes of the test remain:" >&2
    pgrep -af "$work" >&2
    ((rc)) || rc=1
  fi
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
trap 'exit 129' HUP

# --- A single-node cluster: MUNGE on its own key and socket, Slurm on two free ports.
mkdir -p "$work/munge" "$work/log" "$work/state" "$work/spool"
chmod 755 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
"$(program munged)" --foreground --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/log/munged.log" > "$work/log/munged.out" 2>&1 &
daemons+=($!)
name[$!]=munged

read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
# SelectTypeParameters=CR_CPU: CPUs only, no memory; config_overrides: the node is what this file
# says whatever the hardware reports; proctrack/linuxproc, task/none and no job accounting: no
# cgroups, no systemd; MinJobAge=5: sbatch --wait polls every 2 s (more seldom when MinJobAge/2
# exceeds 2 s).
cat > "$work/slurm.conf" <<EOF
ClusterName=tsmtest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MinJobAge=5
KillWait=10
MailProg=/bin/true
NodeName=localhost CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"

up_within() { # up_within SECONDS CONDITION...: poll CONDITION every 0.2 s
  local i
  for ((i = 0; i < $1 * 5; i++)); do
    "${@:2}" && return 0
    sleep 0.2
  done
  return 1
}
cannot_start() {
  local f
  echo "$1; the daemons' logs:"
  for f in "$work"/log/*; do
    echo "--- $(basename "$f") (last lines)"
    tail -n 15 "$f"
  done
  skip "Slurm could not be started here ($1)"
}
daemons_alive() {
  local pid
  for pid in "${daemons[@]}"; do
    alive "$pid" || cannot_start "${name[$pid]} exited"
  done
}
munge_up() { daemons_alive && [[ -S $socket ]]; }
node_idle() { daemons_alive && [[ "$(sinfo -h -n localhost -o %T 2> /dev/null)" == idle ]]; }

up_within 10 munge_up || cannot_start "munged did not come up within 10 s"
"$(program slurmctld)" -D -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
daemons+=($!)
name[$!]=slurmctld
"$(program slurmd)" -D -N localhost -f "$SLURM_CONF" > "$work/log/slurmd.out" 2>&1 &
daemons+=($!)
name[$!]=slurmd
up_within 30 node_idle || cannot_start "slurmctld and slurmd did not come up within 30 s"
echo "single-node Slurm cluster up (slurmctld port $ctld_port, slurmd port $slurmd_port)"

# --- The study: parallel_test.sh's (the 1 kHz variant of the robustness spec over 4 s).
source "$root/tests/scaleout/study.sh"
scaleout_study "$work" "$exe" "$root" # the job script's default TSM_TUNE is on PATH, in the jobs too

fail() {
  local f
  echo "error: $*" >&2
  for f in slurm-*.out; do
    [[ -e $f ]] && { echo "--- $f" >&2; cat "$f" >&2; }
  done
  exit 1
}
# The one merge of this test: merge_shards SPEC SAMPLES OUT DIR... (SPEC and SAMPLES name the
# study the shards ran, as the job script's TSM_SPEC and TSM_SAMPLES).
merge_shards() { tsm-tune merge "${@:4}" -o "$3" --spec "$1" --samples "$2" > /dev/null; }
# sbatch --wait in the background: a signal to this script is handled while it waits.
sbatch_wait() {
  local rc=0
  sbatch --wait "$@" &
  client=$!
  wait "$client" || rc=$?
  client=""
  return "$rc"
}
records() { # records DIR: complete sample lines in DIR's checkpoint (after its header)
  local n=0
  [[ -f $1/samples.jsonl ]] && n=$(wc -l < "$1/samples.jsonl")
  echo $((n > 1 ? n - 1 : 0))
}
same_as_one_run() { # same_as_one_run MERGED WHOLE SAMPLES
  cmp "$1/summary.json" "$2/summary.json" || fail "$1/summary.json differs from one run's"
  # The same records (a run appends them in completion order, merge by index).
  cmp <(sort "$1/samples.jsonl") <(sort "$2/samples.jsonl") || fail "$1/samples.jsonl differs"
  local n
  n=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["samples"])' \
    "$1/summary.json")
  [[ $n == "$3" ]] || fail "expected $3 samples in $1, found $n"
}

# --- 1. The job array, 4 shards, merged.
sbatch_wait --quiet --array=1-4 --cpus-per-task=1 \
  --export=ALL,TSM_SPEC=spec.json,TSM_SAMPLES=400,TSM_SHARDS=4,TSM_OUT=study "$job_script" ||
  fail "the job array failed"
merge_shards spec.json 400 study study.shard1 study.shard2 study.shard3 study.shard4 ||
  fail "tsm-tune merge of the 4 shards failed"
tsm-tune robust spec.json --threads 2 -o whole > /dev/null || fail "the uninterrupted run failed"
same_as_one_run study whole 400
echo "4 shards as a Slurm job array, merged: summary.json and samples.jsonl equal one run's"

# --- 2. A shard cancelled mid-run by scancel and resubmitted. Shard 1 of a 1000-sample study
# (500 samples on one thread, about 1.5 s; several times that sanitized) is cancelled once it
# has written 20 records.
rm -f slurm-*.out
cut_env=ALL,TSM_SPEC=spec.json,TSM_SAMPLES=1000,TSM_SHARDS=2,TSM_OUT=cut
job=$(sbatch --parsable --array=1-2 --cpus-per-task=1 --export="$cut_env" "$job_script")
job="${job%%;*}"
job_field() { # job_field TASK FIELD: FIELD of array task TASK of $job as slurmctld reports it
  scontrol -o show job "${job}_$1" 2> /dev/null | tr ' ' '\n' | sed -n "s/^$2=//p"
}
ended() { [[ "$(job_field "$1" JobState)" =~ ^(CANCELLED|COMPLETED|FAILED|TIMEOUT|NODE_FAIL)$ ]]; }
started() { (($(records cut.shard1) >= 20)) || ended 1; }
up_within 60 started || fail "shard 1 wrote no 20 records within 60 s"
scancel "${job}_1"
up_within 30 ended 1 || fail "shard 1 did not stop within 30 s of scancel"
state="$(job_field 1 JobState)"
[[ $state != COMPLETED ]] ||
  fail "shard 1 finished before it could be cancelled (the test needs more samples there)"
[[ $state == CANCELLED ]] || fail "shard 1 ended $state, not CANCELLED"
# tsm-tune's exit on SIGTERM (a SIGKILL would read 0:9).
[[ "$(job_field 1 ExitCode)" == 130:0 ]] ||
  fail "shard 1 ended with ExitCode=$(job_field 1 ExitCode), not 130:0 (tsm-tune's on SIGTERM)"
done_at_cancel=$(records cut.shard1)
((done_at_cancel > 0 && done_at_cancel < 500)) ||
  fail "shard 1 cancelled with $done_at_cancel of 500 records (expected some, not all)"
echo "shard 1 cancelled by scancel: CANCELLED, exit 130, $done_at_cancel of 500 samples done"
array_done() { [[ -z "$(squeue -h -j "$job" -o %i 2> /dev/null)" ]]; }
up_within 60 array_done || fail "shard 2 did not finish within 60 s"
[[ "$(job_field 2 JobState)" == COMPLETED ]] || fail "shard 2 ended $(job_field 2 JobState)"

sbatch_wait --parsable --array=1 --cpus-per-task=1 --export="$cut_env" "$job_script" > again ||
  fail "the resubmitted shard 1 failed"
again="$(cut -d';' -f1 again)"
grep -q "resumed after $done_at_cancel\b" "slurm-${again}_1.out" ||
  fail "the resubmitted shard 1 did not resume after its $done_at_cancel samples"
merge_shards spec.json 1000 cut cut.shard1 cut.shard2 ||
  fail "tsm-tune merge of the 2 shards failed"
tsm-tune robust spec.json --samples 1000 --threads 2 -o cut.whole > /dev/null ||
  fail "the uninterrupted run failed"
same_as_one_run cut cut.whole 1000
echo "shard 1 resubmitted: resumed; merged, summary.json and samples.jsonl equal one run's"
