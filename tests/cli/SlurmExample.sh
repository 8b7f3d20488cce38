# examples/slurm/sweep.sbatch without Slurm: a stand-in sbatch records the submissions (the array
# and the merge after it), the array's tasks are run here with the variables Slurm would set,
# then the merge's command; the merged page is the unsharded sweep's, byte for byte.
# Arguments: the spacearm executable, the source tree, a work dir.
set -u
exe=$1 src=$2 work=$3
fail() { echo "SlurmExample: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work/bin" && cd "$work" || fail "cannot make $work"
cat > bin/sbatch <<'STUB'
#!/bin/sh
# Records its arguments one a line, a blank line after each call; answers a job id.
for a in "$@"; do printf '%s\n' "$a"; done >> "$SBATCH_LOG"
echo >> "$SBATCH_LOG"
n=$(grep -c '^$' "$SBATCH_LOG")
echo "$((1000 + n))"
STUB
chmod +x bin/sbatch
export SBATCH_LOG=$work/sbatch.log SPACEARM=$exe SCENARIO=$src/tests/cli/sweep-case.toml
export RUNS=6 SHARDS=3 SEED=5 SPREAD=0.25 OUT=merged
PATH=$work/bin:$PATH bash "$src/examples/slurm/sweep.sbatch" > submit.log 2>&1 ||
  { cat submit.log; fail "the submission failed"; }
grep -qx -- "--array=1-3" sbatch.log || fail "no --array=1-3 submission"
grep -qx -- "--dependency=afterok:1001" sbatch.log || fail "the merge does not wait for job 1001"
wrap=$(grep -A1 -x -- "--wrap" sbatch.log | tail -1)
[ -n "$wrap" ] || fail "no merge command"
for k in 1 2 3; do
  SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 bash "$src/examples/slurm/sweep.sbatch" ||
    fail "array task $k failed"
done
sh -c "$wrap" > merge.log 2>&1 || { cat merge.log; fail "the merge failed"; }
"$exe" sweep "$SCENARIO" --runs 6 --seed 5 --spread 0.25 --out whole -q || fail "unsharded sweep"
cmp -s whole/index.html merged/index.html || fail "the merged page is not the unsharded one"
[ -f merged/runs.csv ] || fail "no runs.csv"
echo "SlurmExample: ok"
