#!/bin/bash
# A sweep on a Slurm cluster: one shard per array task, then a merge job that starts only after
# every task succeeded. Run it once from a login node, in the folder the parts should go to:
#
#   SCENARIO=paper-step RUNS=400 SHARDS=16 bash examples/slurm/sweep.sbatch
#
# Without SLURM_ARRAY_TASK_ID (a login shell) it submits itself as the array (one task per
# shard) and the merge (--dependency=afterok:ARRAY_JOB); as an array task it runs its shard.
# Settings (environment): SCENARIO (a file or an embedded case, default paper-step), RUNS
# (default 100), SHARDS (default 8), SEED (default 1), SPREAD (default 0.2), OUT (the merged
# sweep's folder, default sweep), SPACEARM (the program, default spacearm on PATH).
#SBATCH --job-name=spacearm-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

SCENARIO=${SCENARIO:-paper-step}
RUNS=${RUNS:-100}
SHARDS=${SHARDS:-8}
SEED=${SEED:-1}
SPREAD=${SPREAD:-0.2}
OUT=${OUT:-sweep}
SPACEARM=${SPACEARM:-spacearm}
export SCENARIO RUNS SHARDS SEED SPREAD OUT SPACEARM

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  # The submission: the array, then the merge after all of it (afterok: only if every task
  # exited 0; a sweep exits 0 with failed runs, which are rows, not errors).
  array=$(sbatch --parsable --array=1-"$SHARDS" "$0")
  array=${array%%;*}  # "JOBID;CLUSTER" on federated clusters
  sbatch --parsable --job-name=spacearm-merge --dependency=afterok:"$array" \
    --output=slurm-merge-%j.out \
    --wrap "'$SPACEARM' merge parts/*/sweep.sqlite --out '$OUT' --format csv"
  exit 0
fi

# An array task: shard K of N, K from 1 (--array=1-N), on the task's one CPU.
"$SPACEARM" sweep "$SCENARIO" --runs "$RUNS" --seed "$SEED" --spread "$SPREAD" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --out "parts/$SLURM_ARRAY_TASK_ID" \
  --jobs 1 --quiet
