#!/usr/bin/env bash
# Report timings: the paper-only report beside the scripted Python peer's job, and the default report.
# Usage: bench/peer-compare.sh [PEER_DIR]   (or PEER_DIR=...; default ../shared/peers/python from
# the repository). SPACEARM=path/to/spacearm (default build/spacearm). NO_PEER=1 skips the peer.
# Prints wall times, the ratio, and the default report's wall, CPU and peak resident memory.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SPACEARM="${SPACEARM:-$REPO/build/spacearm}"
PEER_DIR="${1:-${PEER_DIR:-$REPO/../shared/peers/python}}"
WORK="$(mktemp -d /tmp/spacearm-bench.XXXXXX)"
trap 'rm -rf "$WORK"' EXIT

[[ -x "$SPACEARM" ]] || { echo "no program at $SPACEARM (build it first: make program)" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "needs GNU time at /usr/bin/time (Debian package time)" >&2; exit 1; }

# One timed command: prints "wall user sys peak_kib" (GNU time's own figures).
timed() {
  /usr/bin/time -f "%e %U %S %M" -o "$WORK/time" "$@" >/dev/null 2>"$WORK/stderr" || {
    cat "$WORK/stderr" >&2
    return 1
  }
  cat "$WORK/time"
}

report_line() {  # label, then the four figures of timed
  local label="$1" wall="$2" user="$3" sys="$4" kib="$5"
  printf '%-44s wall %6.2f s  CPU %6.2f s  peak %4d MiB\n' "$label" "$wall" \
    "$(awk "BEGIN{print $user + $sys}")" "$((kib / 1024))"
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')," \
  "load $(cut -d' ' -f1-3 /proc/loadavg)"

# The default report: the paper's six cases x 5 controllers, the model section, the spatial arm.
read -r wall user sys kib < <(timed "$SPACEARM" report --out "$WORK/default" --quiet)
report_line "default report" "$wall" "$user" "$sys" "$kib"

# The six paper cases alone (exact and uncertain, every controller, the model section).
read -r wall user sys kib < <(timed "$SPACEARM" report --out "$WORK/paper6" --quiet \
  "$REPO"/assets/scenarios/paper-{pulse,step,disturbance}{,-uncertain}.toml)
report_line "the six paper cases" "$wall" "$user" "$sys" "$kib"

# The peer's job: fsmpid on the pulse, step and disturbance cases, figures, frames, filmstrips,
# a page; no model section (the peer has none).
read -r s_wall user sys kib < <(timed "$SPACEARM" report --out "$WORK/paper3" --quiet \
  --no-model-section "$REPO"/bench/paper-fsmpid/paper-{pulse,step,disturbance}.toml)
report_line "paper-only (3 cases, fsmpid), spacearm" "$s_wall" "$user" "$sys" "$kib"

if [[ -n "${NO_PEER:-}" ]]; then
  echo "peer: skipped (NO_PEER set)"
  exit 0
fi
if [[ ! -x "$PEER_DIR/run.sh" ]]; then
  echo "peer: not found at $PEER_DIR (give its folder as the argument or PEER_DIR, or set NO_PEER=1)"
  exit 0
fi
read -r p_wall user sys kib < <(timed "$PEER_DIR/run.sh" "$WORK/peer")
report_line "paper-only (3 cases, fsmpid), Python peer" "$p_wall" "$user" "$sys" "$kib"
awk -v p="$p_wall" -v s="$s_wall" 'BEGIN { printf "peer / spacearm wall: %.1fx\n", p / s }'
