#!/usr/bin/env bash
# A sweep's throughput: RUNS drawn plants of one case, in one process (--jobs 1 and --jobs on all
# cores) and as GNU parallel shards with their merge; SLURM=1 adds the Slurm example's array.
# Usage: bench/sweep-throughput.sh   (SPACEARM=path/to/spacearm; RUNS, default 1000; CASE, default
# paper-step; CONTROLLER, default fsmpid; SHARDS, default 8; SLURM=1, as root: the example's job
# array on a single-node Slurm started here, tests/cli/SlurmCluster.sh). Prints a Markdown table:
# wall and CPU, runs per second, and runs per CPU second (per core: what a core gives whatever
# else the machine does).
set -euo pipefail
BENCH_NAME=sweep-throughput
# shellcheck source=bench/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
RUNS="${RUNS:-1000}"
CASE="${CASE:-paper-step}"
CONTROLLER="${CONTROLLER:-fsmpid}"
SHARDS="${SHARDS:-8}"
CORES="$(nproc)"

# The case with its one controller: a file the Slurm example can be given.
"$SPACEARM" show --case "$CASE" -q |
  sed -E "s/^controllers = .*/controllers = [\"$CONTROLLER\"]/" >"$WORK/case.toml"

# "wall cpu" of a command (GNU time; CPU = user + sys of it and its children).
timed() {
  /usr/bin/time -f "%e %U %S" -o "$WORK/time" "$@" >/dev/null 2>"$WORK/stderr" || {
    cat "$WORK/stderr" >&2
    return 1
  }
  awk '{ printf "%s %.2f\n", $1, $2 + $3 }' "$WORK/time"
}

row() {  # what, "wall cpu"
  local wall cpu
  read -r wall cpu <<<"$2"
  awk -v what="$1" -v w="$wall" -v c="$cpu" -v n="$RUNS" 'BEGIN {
    printf "| %s | %.1f s | %.1f s | %.2f | %.2f |\n", what, w, c, n / w, n / c }'
}

echo "machine: $CORES cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')," \
  "load $(cut -d' ' -f1-3 /proc/loadavg); $RUNS runs of $CASE / $CONTROLLER"
echo
echo "| how | wall | CPU | runs/s | runs per CPU s |"
echo "|---|---|---|---|---|"
row "one process, --jobs 1" "$(timed "$SPACEARM" sweep "$WORK/case.toml" --runs "$RUNS" \
  --jobs 1 --out "$WORK/one" -q)"
row "one process, --jobs $CORES" "$(timed "$SPACEARM" sweep "$WORK/case.toml" --runs "$RUNS" \
  --jobs "$CORES" --out "$WORK/all" -q)"
if command -v parallel >/dev/null; then
  row "$SHARDS shards (GNU parallel -j $CORES, --jobs 1 each) and the merge" "$(timed bash -c '
    parallel -j "$1" "$2" sweep "$3" --runs "$4" --shard {}/"$5" --out "$6"/parts/{} --jobs 1 -q \
      ::: $(seq "$5") && "$2" merge "$6"/parts/* --out "$6"/merged -q' _ "$CORES" "$SPACEARM" \
    "$WORK/case.toml" "$RUNS" "$SHARDS" "$WORK")"
fi

if [[ "${SLURM:-0}" == 1 ]]; then
  # Each spacearm the cluster script starts (the array tasks, the merge, its unsharded check)
  # timed into one file through a wrapper given as the program.
  cat >"$WORK/timed-spacearm" <<EOF
#!/bin/bash
exec /usr/bin/time -a -o "$WORK/slurm-times" -f "%e %U %S \$1 \${SLURM_ARRAY_TASK_ID:-}" "$SPACEARM" "\$@"
EOF
  chmod +x "$WORK/timed-spacearm"
  SLURM_TEST_SCENARIO="$WORK/case.toml" SLURM_TEST_RUNS="$RUNS" SLURM_TEST_SHARDS="$SHARDS" \
    SLURM_TEST_CONTROLLERS=1 bash "$REPO/tests/cli/SlurmCluster.sh" "$WORK/timed-spacearm" \
    "$REPO" "$WORK/slurm" >"$WORK/slurm.log" 2>&1 || {
    cat "$WORK/slurm.log" >&2
    fail "the Slurm run failed"
  }
  array_s="$(sed -n 's/.*the array and the merge ended in \([0-9]*\) s.*/\1/p' "$WORK/slurm.log")"
  # The array tasks' own wall and CPU, summed; the array's wall from submission to the merge.
  read -r task_wall task_cpu <<<"$(awk '$5 != "" { w += $1; c += $2 + $3 } END {
    printf "%.1f %.1f", w, c }' "$WORK/slurm-times")"
  awk -v w="$array_s" -v c="$task_cpu" -v n="$RUNS" -v k="$SHARDS" -v tw="$task_wall" 'BEGIN {
    printf "| Slurm example, %d array tasks on one node, submission to merged | %d s | %.1f s | %.2f | %.2f |\n", k, w, c, n / w, n / c
    printf "| (the array tasks alone: their walls summed) | %.1f s | | | %.2f per task-second |\n", tw, n / tw }'
fi
