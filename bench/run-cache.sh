#!/usr/bin/env bash
# The default report with a cold run cache, then warm, then warm with --no-robustness: wall, CPU,
# peak resident memory (/usr/bin/time) and the report's stage timings; the outputs compared.
# Usage: bench/run-cache.sh   (SPACEARM=path/to/spacearm, default build/spacearm). Prints one line
# per report on stdout.
set -euo pipefail
BENCH_NAME=run-cache
# shellcheck source=bench/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

# One report into $WORK/$1 with the cache in $WORK/cache; the rest of the arguments are options.
measure() {
  local name="$1"
  shift
  /usr/bin/time -f "%e %U %S %M" -o "$WORK/time" "$SPACEARM" report --out "$WORK/$name" --force \
    --timings --cache "$WORK/cache" "$@" >/dev/null 2>"$WORK/stderr" || {
    cat "$WORK/stderr" >&2
    return 1
  }
  read -r wall user sys rss <"$WORK/time"
  echo "$name: ${wall} s wall, $(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }') s CPU," \
    "$((rss / 1024)) MiB peak; $(grep -o 'run cache.*' "$WORK/stderr");" \
    "$(grep -o 'timings.*' "$WORK/stderr")"
}

measure cold
measure warm
measure warm-no-robustness --no-robustness
diff -r "$WORK/cold" "$WORK/warm" >/dev/null || fail "the warm report differs from the cold one"
echo "cache: $(du -sh "$WORK/cache" | cut -f1) in $(find "$WORK/cache" -name '*.run' | wc -l) run and $(find "$WORK/cache" -name '*.drawn' | wc -l) drawing entries"
