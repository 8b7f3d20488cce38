# The bench scripts' shared start: the repository, the program, a work folder removed on exit.
# Sourced by bench/peer-compare.sh and bench/scaling.sh, with BENCH_NAME set to name the folder.
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SPACEARM="${SPACEARM:-$REPO/build/spacearm}"
WORK="$(mktemp -d "/tmp/spacearm-${BENCH_NAME:-bench}.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT

fail() {
  echo "$1" >&2
  exit 1
}
[[ -x "$SPACEARM" ]] || fail "no program at $SPACEARM (build it first: make program)"
[[ -x /usr/bin/time ]] || fail "needs GNU time at /usr/bin/time (Debian package time)"
