# Runs docs/ci-example.sh as written, with the built spacearm injected: against a baseline of
# the same case (exit 0) and one made with another gain (exit 1), the compare page each time;
# and docs/ci.md shows the script as it is.
# Arguments: the spacearm executable, the source tree, the compare fixture's reports, a work dir.
set -u
exe=$1 src=$2 reports=$3 work=$4
fail() { echo "CiExample: $*" >&2; exit 1; }

# The page shows the script as it is.
sed -n '/^```sh$/,/^```$/p' "$src/docs/ci.md" | sed '1d;$d' | cmp -s - "$src/docs/ci-example.sh" ||
  fail "docs/ci.md does not show docs/ci-example.sh as it is"

rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
cp "$src/tests/cli/compare-base.toml" my-case.toml

SPACEARM=$exe BASELINE=$reports/base sh "$src/docs/ci-example.sh" > same.log 2>&1
status=$?
[ $status -eq 0 ] || { cat same.log; fail "same case: exit $status, expected 0"; }
grep -q "nothing moved beyond tolerance" same.log || fail "same case: no 'nothing moved' line"
[ -f compare/index.html ] && [ -f compare/compare.json ] || fail "same case: no compare page"

SPACEARM=$exe BASELINE=$reports/gain sh "$src/docs/ci-example.sh" > moved.log 2>&1
status=$?
[ $status -eq 1 ] || { cat moved.log; fail "another gain: exit $status, expected 1"; }
grep -q "metric        gain-case/pid: joints.2.iae" moved.log || fail "another gain: iae not listed"
grep -q '"moved": true' compare/compare.json || fail "another gain: compare.json says not moved"
ls compare/images/*-difference.png > /dev/null 2>&1 || fail "another gain: no difference images"
echo "CiExample: ok"
