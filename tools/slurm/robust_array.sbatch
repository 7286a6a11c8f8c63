#!/bin/sh
# One robustness study as a Slurm job array: array task K runs shard K/N into OUT.shardK.
# Settings (sbatch passes the environment on): TSM_SPEC, TSM_SAMPLES, TSM_SHARDS (N, as in
# --array=1-N), TSM_OUT, TSM_TUNE (the executable); arguments are further robust options.
#SBATCH --array=1-16 --cpus-per-task=2 --job-name=tsm-robust
: "${SLURM_ARRAY_TASK_ID:?submit this script as a job array with sbatch}"
exec "${TSM_TUNE:-tsm-tune}" robust "${TSM_SPEC:-problems/yu2005_fig4_robust.json}" \
    --samples "${TSM_SAMPLES:-100000}" --shard "$SLURM_ARRAY_TASK_ID/${TSM_SHARDS:-16}" \
    --threads "${SLURM_CPUS_PER_TASK:-2}" -o "${TSM_OUT:-study}.shard$SLURM_ARRAY_TASK_ID" "$@"
# afterwards: tsm-tune merge study.shard* -o study --spec SPEC --samples N (as above)
