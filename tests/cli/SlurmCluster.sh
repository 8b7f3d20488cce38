#!/usr/bin/env bash
# examples/slurm/sweep.sbatch on a real single-node Slurm started here (munged, slurmctld, slurmd
# on localhost), compared with the same sweep unsharded: rows but wall_s, meta but the shard,
# runs.csv, the page and every figure byte for byte. Run as root (it installs slurm-wlm and munge
# when missing); CI calls it from .ci/run. Arguments: the spacearm executable, the source tree, a
# work dir. Exit 0: the same sweep; 1: a job failed or a result differs; 77: Slurm could not be
# started here (the reason printed, the daemons' logs with it).
set -euo pipefail
exe=$(realpath "$1") src=$(realpath "$2") work=$3
# Small enough for CI: 8 runs of the 1 s test case (2 controllers), 4 array tasks.
# bench/sweep-throughput.sh gives its own case, size and controller count through SLURM_TEST_*.
export SCENARIO=${SLURM_TEST_SCENARIO:-$src/tests/cli/sweep-case.toml}
export RUNS=${SLURM_TEST_RUNS:-8} SHARDS=${SLURM_TEST_SHARDS:-4} SEED=5 SPREAD=0.25 OUT=merged
controllers=${SLURM_TEST_CONTROLLERS:-2}
export SPACEARM=$exe
start_time=$SECONDS

say() { echo "SlurmCluster: $*"; }
fail() { echo "SlurmCluster: FAIL: $*" >&2; exit 1; }
logs() {
  local f
  for f in "$work"/log/*.log; do
    [ -f "$f" ] && { echo "----- $f"; tail -n 40 "$f"; } >&2
  done
  return 0
}
# Slurm itself did not come up: not a failure of the sweep, but said loudly (.ci/run prints it).
cannot_start() {
  echo "SlurmCluster: CANNOT START SLURM: $*" >&2
  logs
  exit 77
}
# Polls "$@" once a second until it succeeds, for at most $1 seconds.
wait_for() {
  local limit=$1 t=0
  shift
  until "$@" > /dev/null 2>&1; do
    t=$((t + 1))
    [ "$t" -le "$limit" ] || return 1
    sleep 1
  done
}

[ "$(id -u)" -eq 0 ] || cannot_start "must run as root (it starts munged and the Slurm daemons)"
[ -x "$exe" ] || fail "no executable $exe"
command -v sqlite3 > /dev/null || fail "sqlite3 is not installed (.ci/packages/test)"

# The packages: Debian 12's slurm-wlm (22.05) and munge, installed only when missing.
missing=()
for p in slurm-wlm munge; do
  [ "$(dpkg-query -W -f='${Status}' "$p" 2> /dev/null || true)" = "install ok installed" ] ||
    missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  { timeout 300 apt-get update -qq &&
    timeout 600 apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null; } ||
    cannot_start "apt-get install ${missing[*]} failed"
fi

up_time=$SECONDS  # the daemons' start, without the packages' installation
rm -rf "$work" && mkdir -p "$work"/{state,spool,log,run,jobs} && work=$(realpath "$work")
ours=()  # the daemons this script started, stopped by the trap
cleanup() {
  local pid t
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    scancel --quiet --full --user=root > /dev/null 2>&1 || true
  fi
  for pid in "${ours[@]}"; do kill -TERM "$pid" 2> /dev/null || true; done
  for pid in "${ours[@]}"; do
    for t in $(seq 20); do kill -0 "$pid" 2> /dev/null || break; sleep 0.5; done
    kill -KILL "$pid" 2> /dev/null || true
    wait "$pid" 2> /dev/null || true
  done
  return 0
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# munge: a key if there is none (0400, owner munge), and munged unless one already answers.
# /run/munge is made by systemd's tmpfiles at boot, so a container may not have it.
munge_ok() { munge -n | unmunge; }
if ! munge_ok > /dev/null 2>&1; then
  install -d -o munge -g munge -m 0755 /run/munge
  install -d -o munge -g munge -m 0700 /etc/munge /var/lib/munge /var/log/munge
  if [ ! -s /etc/munge/munge.key ]; then
    say "creating /etc/munge/munge.key"
    (umask 0277 && dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none)
    chown munge:munge /etc/munge/munge.key && chmod 0400 /etc/munge/munge.key
  fi
  # In the foreground as user munge, so that $! is munged itself and the trap stops it.
  setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged --foreground \
    > "$work/log/munged.log" 2>&1 &
  ours+=("$!")
  wait_for 20 munge_ok || cannot_start "munged does not answer (munge -n | unmunge)"
fi
say "munge: $(munge -n | unmunge | grep '^STATUS')"

# A minimal slurm.conf in the work dir (SLURM_CONF: nothing written to /etc/slurm): this host
# as controller and only node at 127.0.0.1, its real CPUs and memory from slurmd -C; daemons as
# root; no cgroups (proctrack/linuxproc, task/none: a container may have no cgroup v2
# delegation), no accounting; kill_invalid_depend: a failed task cancels the merge waiting on it
# instead of leaving it pending; MinJobAge: finished jobs stay visible to scontrol.
host=$(hostname -s)
node=$(slurmd -C | head -n 1) || cannot_start "slurmd -C failed"
case $node in NodeName=*) ;; *) cannot_start "slurmd -C printed: $node" ;; esac
node=$(printf '%s\n' "$node" | sed -E "s/^NodeName=[^ ]+/NodeName=$host/")
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" << EOF
ClusterName=spacearm-ci
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
DependencyParameters=kill_invalid_depend
ReturnToService=2
MinJobAge=3600
MpiDefault=none
MailProg=/bin/true
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF

# A controller already answering on the port (say, left by a killed run) would take the jobs.
! scontrol ping > /dev/null 2>&1 ||
  cannot_start "a slurmctld already answers on this machine: $(scontrol ping 2>&1)"
# -D: in the foreground, so that $! is the daemon; their own logs go to log/*.log.
slurmctld -D -f "$SLURM_CONF" > "$work/log/slurmctld.stderr.log" 2>&1 &
ctld=$!
ours+=("$ctld")
wait_for 30 scontrol ping || cannot_start "slurmctld does not answer (scontrol ping)"
slurmd -D -f "$SLURM_CONF" > "$work/log/slurmd.stderr.log" 2>&1 &
slurmd=$!
ours+=("$slurmd")
node_idle() { [ "$(sinfo --noheader --nodes="$host" --format=%T)" = idle ]; }
wait_for 60 node_idle ||
  cannot_start "node $host is not idle after 60 s: $(sinfo --noheader --format='%T %E' 2>&1)"
kill -0 "$ctld" 2> /dev/null && kill -0 "$slurmd" 2> /dev/null ||
  cannot_start "slurmctld or slurmd exited (another cluster's daemons on the ports?)"
say "Slurm up in $((SECONDS - up_time)) s: $(sinfo --noheader --format='%P %a %D %T %N %c CPUs')"

# The example as written, from the folder the parts go to (its submission mode); it prints the
# merge's job id.
cd "$work/jobs"
bash "$src/examples/slurm/sweep.sbatch" > submit.log 2>&1 || { cat submit.log; fail "the submission failed"; }
merge=$(tail -n 1 submit.log)
case $merge in '' | *[!0-9]*) cat submit.log; fail "no merge job id from the submission" ;; esac
say "submitted: the array and the merge (job $merge)"

# The script does not wait (sbatch without --wait): poll the merge until it has ended, for at
# most 5 minutes (and a second more per run beyond CI's few).
submitted=$SECONDS
state() { scontrol show job --oneliner "$1" | grep -o 'JobState=[A-Z_]*' | cut -d= -f2; }
merge_ended() {
  case $(state "$merge") in '' | PENDING | CONFIGURING | RUNNING | COMPLETING | SUSPENDED | REQUEUED) return 1 ;; esac
}
if ! wait_for $((300 + RUNS)) merge_ended; then
  squeue >&2 || true
  logs
  fail "the merge (job $merge) has not ended after $((300 + RUNS)) s: $(state "$merge")"
fi
say "the array and the merge ended in $((SECONDS - submitted)) s"
# Every job of this fresh cluster: the SHARDS array tasks and the merge, each COMPLETED, exit 0.
scontrol show job --oneliner > jobs.txt
n_jobs=$(grep -c '^JobId=' jobs.txt || true)
n_done=$(grep 'JobState=COMPLETED ' jobs.txt | grep -c ' ExitCode=0:0 ' || true)
n_tasks=$(grep -c ' ArrayTaskId=[0-9]* ' jobs.txt || true)
if [ "$n_jobs" -ne $((SHARDS + 1)) ] || [ "$n_done" -ne "$n_jobs" ] || [ "$n_tasks" -ne "$SHARDS" ]; then
  awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^(JobId|ArrayTaskId|JobName|JobState|Reason|ExitCode)=/)
          printf "%s ", $i; print "" }' jobs.txt >&2
  for f in slurm-*.out; do [ -f "$f" ] && { echo "----- $f"; cat "$f"; } >&2; done
  logs
  fail "expected $SHARDS array tasks and a merge, all COMPLETED with exit 0: $n_tasks tasks, $n_done of $n_jobs jobs"
fi
say "$n_tasks array tasks and the merge COMPLETED ($(cat slurm-merge-"$merge".out))"

# The parts: one per task, each its own shard, no page.
for k in $(seq "$SHARDS"); do
  [ -f parts/$k/sweep.sqlite ] || fail "task $k wrote no parts/$k/sweep.sqlite"
  [ ! -e parts/$k/index.html ] || fail "task $k wrote a page"
  [ "$(sqlite3 parts/$k/sweep.sqlite "select value from meta where key = 'shard'")" = "$k/$SHARDS" ] ||
    fail "parts/$k: meta shard is not $k/$SHARDS"
done

# The same sweep unsharded, then the comparison of tests/cli/SweepShards.sh.
"$exe" sweep "$SCENARIO" --runs "$RUNS" --seed "$SEED" --spread "$SPREAD" --out whole --jobs 2 \
  --format csv -q || fail "unsharded sweep: exit $?"
# Every column but wall_s (the last), every row; the meta table but the shard.
rows() { sqlite3 -csv "$1/sweep.sqlite" "select * from runs order by controller, run" | sed 's/,[^,]*$//'; }
rows whole > whole.rows && rows "$OUT" > merged.rows || fail "cannot read the rows"
[ "$(wc -l < whole.rows)" -eq $((RUNS * controllers)) ] ||
  fail "the unsharded sweep has $(wc -l < whole.rows) rows, not $((RUNS * controllers))"
cmp -s whole.rows merged.rows || { diff whole.rows merged.rows | head >&2; fail "rows differ"; }
meta() { sqlite3 "$1/sweep.sqlite" "select key, value from meta where key != 'shard' order by rowid"; }
[ "$(meta whole)" = "$(meta "$OUT")" ] || fail "meta tables differ"
[ "$(sqlite3 "$OUT/sweep.sqlite" "select value from meta where key = 'shard'")" = all ] ||
  fail "the merged meta shard is not 'all'"
sed 's/,[^,]*$//' whole/runs.csv > whole.csv && sed 's/,[^,]*$//' "$OUT/runs.csv" > merged.csv
cmp -s whole.csv merged.csv || fail "runs.csv differs"
n_files=0
for f in whole/index.html whole/*.png whole/*.svg whole/*.pdf; do
  cmp -s "$f" "$OUT/${f#whole/}" || fail "${f#whole/} differs"
  n_files=$((n_files + 1))
done
[ -f "$OUT/iae.png" ] || fail "no iae.png"
say "ok: $((RUNS * controllers)) rows, the meta, runs.csv and $n_files page files as the unsharded sweep's" \
  "($((SECONDS - start_time)) s)"
