#!/usr/bin/env bash
# Scaling table: a run's cost vs simulated duration and joints, the report's vs cases and --jobs.
# Usage: bench/scaling.sh   (SPACEARM=path/to/spacearm, default build/spacearm; REPEAT=n,
# default 2: each figure is the fastest of n runs). Prints a Markdown table on stdout.
set -euo pipefail
BENCH_NAME=scaling
# shellcheck source=bench/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
REPEAT="${REPEAT:-2}"

# The fastest wall time of REPEAT runs of a command, and its CPU time (user + sys).
best() {
  local best_wall="" best_cpu=""
  for _ in $(seq "$REPEAT"); do
    /usr/bin/time -f "%e %U %S" -o "$WORK/time" "$@" >/dev/null 2>"$WORK/stderr" || {
      cat "$WORK/stderr" >&2
      return 1
    }
    read -r wall user sys <"$WORK/time"
    if [[ -z "$best_wall" ]] || awk -v a="$wall" -v b="$best_wall" 'BEGIN { exit !(a < b) }'; then
      best_wall="$wall"
      best_cpu="$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')"
    fi
  done
  echo "$best_wall $best_cpu"
}

row() {  # what, value, then the figures of best
  printf '| %s | %s | %s s | %s s |\n' "$1" "$2" "$3" "$4"
}

# A planar chain of n links on a free-floating base, a step on every joint, fsmpid, with the
# paper files' integrator settings.
chain() {
  local n="$1" f="$WORK/chain-$1.toml"
  {
    echo "name = \"chain-$n\""
    echo "description = \"A planar $n-link chain, a step on every joint.\""
    echo "duration = 10.0"
    echo "output_interval = 0.02"
    echo 'controllers = ["fsmpid"]'
    echo '[integrator]'
    echo 'method = "cpodes"'
    echo 'accuracy = 1e-10'
    echo 'interpolate_output = true'
    echo '[[system.body]]'
    echo 'mass = 40.0'
    echo 'inertia = [6.0, 6.0, 6.0, 0.0, 0.0, 0.0]'
    echo 'R = [0.5, 0.0, 0.0]'
    for k in $(seq "$n"); do
      echo '[[system.body]]'
      echo 'mass = 2.0'
      echo 'inertia = [0.05, 0.05, 0.05, 0.0, 0.0, 0.0]'
      echo 'L = [0.25, 0.0, 0.0]'
      echo 'R = [0.25, 0.0, 0.0]'
      echo 'axis = [0.0, 0.0, 1.0]'
    done
    for k in $(seq "$n"); do
      echo '[[reference]]'
      echo "joint = $((k + 1))"
      echo 'kind = "step"'
      echo "value = $(awk -v k="$k" 'BEGIN { printf "%.1f", (k % 2 ? 0.3 : -0.2) }')"
    done
  } >"$f"
  echo "$f"
}

load="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "$("$SPACEARM" --version | head -1); $(nproc) cores; load $load; fastest of $REPEAT"
echo
echo "| what | size | wall | CPU |"
echo "|---|---|---|---|"

# One closed-loop run (paper-step, fsmpid) against the simulated duration.
for T in 10 40 100 400; do
  sed "s/^duration = .*/duration = $T.0/" "$REPO/bench/paper-fsmpid/paper-step.toml" \
    >"$WORK/step-$T.toml"
  row "one run, paper-step / fsmpid, simulated s" "$T" \
    $(best "$SPACEARM" run "$WORK/step-$T.toml" --out "$WORK/out" --force --quiet)
done

# One closed-loop run (10 s, fsmpid) against the number of joints.
for n in 2 3 6 12; do
  row "one run, planar chain / fsmpid, 10 s, joints" "$n" \
    $(best "$SPACEARM" run "$(chain "$n")" --out "$WORK/out" --force --quiet)
done

# The report against its cases (each the six paper cases' files, renamed, x 5 controllers) and
# the threads it runs on.
mkdir -p "$WORK/cases"
files=()  # copy 1 of the six cases first, so that the first 6 are the six paper cases
paper=("$REPO"/assets/scenarios/paper-{pulse,step,disturbance}{,-uncertain}.toml)
for copy in 1 2 3 4; do
  for f in "${paper[@]}"; do
    b="$(basename "$f" .toml)"
    sed "s/^name = \"\(.*\)\"/name = \"\1-$copy\"/" "$f" >"$WORK/cases/$b-$copy.toml"
    files+=("$WORK/cases/$b-$copy.toml")
  done
done
for jobs in 1 2; do
  for count in 1 6 24; do
    row "report, paper cases x 5 controllers, --jobs $jobs, cases" "$count" \
      $(best "$SPACEARM" report "${files[@]:0:$count}" --out "$WORK/report" --force --quiet --no-cache \
        --jobs "$jobs")
  done
done
