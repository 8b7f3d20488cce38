#!/usr/bin/env bash
# Report timings: the default report, the paper cases, the paper-only job beside the Python peer.
# Usage: bench/peer-compare.sh [PEER_DIR]   (or PEER_DIR=...; default ../shared/peers/python
# from the repository). SPACEARM=path/to/spacearm (default build/spacearm); NO_PEER=1 skips
# the peer. Prints wall, CPU and peak resident memory of each job, and the peer / spacearm ratio.
set -euo pipefail
BENCH_NAME=bench
# shellcheck source=bench/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
PEER_DIR="${1:-${PEER_DIR:-$REPO/../shared/peers/python}}"

# One timed command: prints "wall user sys peak_kib" (GNU time's own figures). A failed
# command prints its errors and stops the script (set -e, through the assignment).
timed() {
  /usr/bin/time -f "%e %U %S %M" -o "$WORK/time" "$@" >/dev/null 2>"$WORK/stderr" || {
    cat "$WORK/stderr" >&2
    return 1
  }
  cat "$WORK/time"
}

# A label, then the four figures of timed.
report_line() {
  local wall user sys kib
  read -r wall user sys kib <<<"$2"
  printf '%-44s wall %6.2f s  CPU %6.2f s  peak %4d MiB\n' "$1" "$wall" \
    "$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')" "$((kib / 1024))"
}

cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "machine: $(nproc) cores, $cpu, load $(cut -d' ' -f1-3 /proc/loadavg)"

# The default report: the paper's six cases x 5 controllers, the model section, the spatial arm.
t="$(timed "$SPACEARM" report --out "$WORK/default" --quiet --no-cache)"
report_line "default report" "$t"

# The six paper cases alone (exact and uncertain, every controller, the model section).
t="$(timed "$SPACEARM" report --out "$WORK/paper6" --quiet --no-cache \
  "$REPO"/assets/scenarios/paper-{pulse,step,disturbance}{,-uncertain}.toml)"
report_line "the six paper cases" "$t"

# The peer's job: fsmpid on the pulse, step and disturbance cases, figures, frames, filmstrips,
# a page; no model section (the peer has none).
t="$(timed "$SPACEARM" report --out "$WORK/paper3" --quiet --no-cache --no-model-section \
  "$REPO"/bench/paper-fsmpid/paper-{pulse,step,disturbance}.toml)"
report_line "paper-only (3 cases, fsmpid), spacearm" "$t"
s_wall="${t%% *}"

if [[ -n "${NO_PEER:-}" ]]; then
  echo "peer: skipped (NO_PEER set)"
  exit 0
fi
if [[ ! -x "$PEER_DIR/run.sh" ]]; then
  echo "peer: not found at $PEER_DIR (its folder as the argument or PEER_DIR; NO_PEER=1 skips)"
  exit 0
fi
t="$(timed "$PEER_DIR/run.sh" "$WORK/peer")"
report_line "paper-only (3 cases, fsmpid), Python peer" "$t"
p_wall="${t%% *}"
awk -v p="$p_wall" -v s="$s_wall" 'BEGIN { printf "peer / spacearm wall: %.1fx\n", p / s }'
