#!/usr/bin/env bash
# The integrator a file without [integrator] gets, against RK-Merson at 1e-12: each scenario run
# both ways (`spacearm run`), the CPU of each, and the largest relative metric difference by kind.
# Usage: bench/integrator-defaults.sh [SCENARIO.toml ...]   (default: the six paper files and the
# trial arms of tests/arms/; SPACEARM=path/to/spacearm). Prints Markdown tables on stdout.
set -euo pipefail
BENCH_NAME=integrator-defaults
# shellcheck source=bench/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
command -v python3 >/dev/null || fail "needs python3 (to read summary.json)"

if [[ $# -eq 0 ]]; then
  set -- "$REPO"/assets/scenarios/paper-{step,pulse,disturbance}{,-uncertain}.toml \
    "$REPO"/tests/arms/*.toml
fi

# The file with its [integrator] table (and the comment line above it) taken out, or replaced;
# written to the work folder, its relative urdf paths made absolute (a copy beside the original
# could be embedded by a build in the meantime: assets/scenarios/ is).
variant() {  # file, out, replacement table (empty: none)
  python3 - "$1" "$2" "$3" <<'EOF'
import os, re, sys
text = open(sys.argv[1]).read()
here = os.path.dirname(os.path.realpath(sys.argv[1]))
text = re.sub(r'^(urdf\s*=\s*")([^"/][^"]*)"', lambda m: m.group(1) +
              os.path.normpath(os.path.join(here, m.group(2))) + '"', text, flags=re.M)
text = re.sub(r'(#[^\n]*\n)?\[integrator\]\n([^\[\n][^\n]*\n)*\n?', '', text)
if sys.argv[3]:
    text = re.sub(r'(\n\[)', '\n' + sys.argv[3] + '\n' + r'\1', text, count=1)
open(sys.argv[2], 'w').write(text)
EOF
}

cpu() {  # the user + sys seconds of a run of a scenario into a folder
  /usr/bin/time -f "%U %S" -o "$WORK/time" "$SPACEARM" run "$1" --out "$2" --force --quiet \
    2>"$WORK/stderr" || { cat "$WORK/stderr" >&2; return 1; }
  awk '{ printf "%.2f", $1 + $2 }' "$WORK/time"
}

echo "| scenario | default (\`spacearm show\`) | its CPU | rk-merson 1e-12 CPU |"
echo "|---|---|---|---|"
pairs=()
for f in "$@"; do
  stem="$(basename "$f" .toml)"
  user="$WORK/$stem-default.toml"
  ref="$WORK/$stem-rk12.toml"
  variant "$f" "$user" ""
  variant "$f" "$ref" $'[integrator]\nmethod = "rk-merson"\naccuracy = 1e-12\ninterpolate_output = false\n'
  # (awk reads to the end: show is not cut off by a closed pipe)
  chosen="$("$SPACEARM" show "$user" 2>/dev/null | awk '/^\[integrator\]/ { on = 1; next }
    on && /^method/ { m = $3 } on && /^accuracy/ { a = $3 } on && /^$/ { on = 0 }
    END { printf "%s %s", m, a }')"
  a="$(cpu "$user" "$WORK/out/$stem-default")"
  b="$(cpu "$ref" "$WORK/out/$stem-rk12")"
  echo "| $stem | $chosen | $a s | $b s |"
  pairs+=("$WORK/out/$stem-rk12" "$WORK/out/$stem-default")
done
echo
python3 "$REPO/bench/metric-differences.py" "${pairs[@]}"
