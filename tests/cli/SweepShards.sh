# A sweep in 4 shards run through GNU parallel, then merged, against the same sweep unsharded:
# the same meta (but the shard) and rows (but the wall times), the page and figures byte for byte.
# Arguments: the spacearm executable, the source tree, a work dir.
set -u
exe=$1 src=$2 work=$3
fail() { echo "SweepShards: $*" >&2; exit 1; }
command -v parallel > /dev/null || fail "GNU parallel is not installed (.ci/packages/test)"
command -v sqlite3 > /dev/null || fail "sqlite3 is not installed (.ci/packages/test)"
case=$src/tests/cli/sweep-case.toml
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"

"$exe" sweep "$case" --out whole --jobs 2 --format csv -q || fail "unsharded sweep: exit $?"
# --will-cite: no notice on a terminal; HOME: parallel keeps its ~/.parallel in the work dir.
HOME=$work parallel --will-cite -j2 --halt now,fail=1 "$exe" sweep "$case" --shard {}/4 --out parts/{} --jobs 1 -q \
  ::: 1 2 3 4 || fail "a shard failed"
for k in 1 2 3 4; do
  [ -f parts/$k/sweep.sqlite ] || fail "shard $k wrote no sweep.sqlite"
  [ ! -e parts/$k/index.html ] || fail "shard $k wrote a page"
  [ "$(sqlite3 parts/$k/sweep.sqlite "select value from meta where key = 'shard'")" = "$k/4" ] ||
    fail "shard $k: meta shard is not $k/4"
done
# Shard 2 of 4 holds runs 1 and 5 of each controller (k % 4 == 1).
[ "$(sqlite3 parts/2/sweep.sqlite "select group_concat(run) from (select distinct run from runs order by run)")" = "1,5" ] ||
  fail "shard 2 does not hold runs 1 and 5"
"$exe" merge parts/1 parts/2 parts/3 parts/4/sweep.sqlite --out merged --format csv -q ||
  fail "merge: exit $?"

# Every column but wall_s (the last), every row; the meta table but the shard.
rows() { sqlite3 -csv "$1/sweep.sqlite" "select * from runs order by controller, run" | sed 's/,[^,]*$//'; }
rows whole > whole.rows && rows merged > merged.rows || fail "cannot read the rows"
[ "$(wc -l < whole.rows)" -eq 16 ] || fail "the unsharded sweep has $(wc -l < whole.rows) rows, not 16"
cmp -s whole.rows merged.rows || { diff whole.rows merged.rows | head; fail "rows differ"; }
meta() { sqlite3 "$1/sweep.sqlite" "select key, value from meta where key != 'shard' order by rowid"; }
[ "$(meta whole)" = "$(meta merged)" ] || fail "meta tables differ"
sed 's/,[^,]*$//' whole/runs.csv > whole.csv && sed 's/,[^,]*$//' merged/runs.csv > merged.csv
cmp -s whole.csv merged.csv || fail "runs.csv differs"
for f in whole/index.html whole/*.png whole/*.svg; do
  cmp -s "$f" "merged/${f#whole/}" || fail "${f#whole/} differs"
done
[ -f merged/iae.png ] || fail "no iae.png"
echo "SweepShards: ok"
