#!/usr/bin/env bash
# A real single-node Slurm cluster on 127.0.0.1 in a temporary folder (munged, slurmctld and slurmd in
# the foreground, started and stopped here), scripts/study-slurm submitting a 2-shard job array and the
# dependent merge, and the merged outputs compared byte for byte with a single `emonav study` run.
#
#   study_slurm_test.sh EMONAV_EXECUTABLE SOURCE_DIR
#
# Exits 77 (skipped) when not root or when Slurm / munge are not installed, unless EMONAV_REQUIRE_SLURM=1
# (scripts/test sets it: there the packages are installed, so a skip would hide a failure). Also skipped,
# whatever EMONAV_REQUIRE_SLURM says, on a system without a cgroup filesystem under /sys/fs/cgroup (a bare
# chroot): Debian 12's slurmd (22.05) always initialises its cgroup plugin and cannot start there. Every
# wait is bounded; the daemons are stopped on every exit path.
set -euo pipefail
emonav="$1"
source_dir="$2"
limit_s="${EMONAV_SLURM_TEST_LIMIT_S:-240}"

skip() {
  if [ "${EMONAV_REQUIRE_SLURM:-0}" = 1 ]; then echo "slurm test: FAILED: $*" >&2; exit 1; fi
  echo "slurm test: skipped: $*"; exit 77
}
[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs the jobs)"
for tool in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || skip "$tool is not installed (Debian: slurm-wlm munge)"
done
export PATH="$PATH:/usr/sbin"
if ! awk '$2 ~ "^/sys/fs/cgroup" && ($3 == "cgroup" || $3 == "cgroup2") { found = 1 } END { exit !found }' /proc/mounts; then
  echo "slurm test: skipped: no cgroup filesystem under /sys/fs/cgroup (slurmd 22.05 cannot start without one)"
  exit 77
fi

# A short path: the munge socket's path must fit a sockaddr_un (108 bytes).
work="$(mktemp -d /tmp/emonav-slurm.XXXXXX)"
pids=()
cleanup() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "slurm test: FAILED: $*" >&2
  for f in "$work"/log/*.log "$work"/out/logs/*.out; do
    [ -f "$f" ] && { echo "--- $f" >&2; tail -n 20 "$f" >&2; }
  done
  exit 1
}
deadline=$((SECONDS + limit_s))
left() { echo $((deadline - SECONDS)); }

mkdir -p "$work/state" "$work/spool" "$work/log"
chmod 700 "$work"

# Two free TCP ports on the loopback interface for slurmctld and slurmd.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
pick_port() {
  local p
  for _ in $(seq 200); do
    p=$((20000 + RANDOM % 30000))
    if port_free "$p" && [ "$p" != "${1:-}" ]; then echo "$p"; return; fi
  done
  fail "no free port"
}
ctld_port="$(pick_port)"
slurmd_port="$(pick_port "$ctld_port")"
node="$(hostname -s)"

head -c 1024 /dev/urandom >"$work/munge.key"
chmod 600 "$work/munge.key"
munged --foreground --force --key-file="$work/munge.key" --socket="$work/munge.sock" \
  --pid-file="$work/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/munge.seed" \
  >>"$work/log/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$work/munge.sock" ] && break; sleep 0.1; done
[ -S "$work/munge.sock" ] || fail "munged did not create its socket"

cat >"$work/slurm.conf" <<EOF
ClusterName=emonav-test
SlurmctldHost=${node}(127.0.0.1)
SlurmctldPort=${ctld_port}
SlurmdPort=${slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=${work}/munge.sock
CredType=cred/munge
StateSaveLocation=${work}/state
SlurmdSpoolDir=${work}/spool
SlurmctldPidFile=${work}/slurmctld.pid
SlurmdPidFile=${work}/slurmd.pid
SlurmctldLogFile=${work}/log/slurmctld.log
SlurmdLogFile=${work}/log/slurmd.log
PlugStackConfig=${work}/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=${node} NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=emonav Nodes=${node} Default=YES MaxTime=INFINITE State=UP
EOF
: >"$work/plugstack.conf"
export SLURM_CONF="$work/slurm.conf"

slurmctld -D -f "$SLURM_CONF" >>"$work/log/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >>"$work/log/slurmd.log" 2>&1 &
slurmd_pid=$!
pids+=($slurmd_pid)
state=""
while [ "$(left)" -gt 0 ]; do
  kill -0 "$slurmd_pid" 2>/dev/null || fail "slurmd stopped while starting"
  state="$(timeout 10 sinfo -h -n "$node" -o %t 2>/dev/null || true)"
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "the node did not become idle (state '${state}')"
echo "slurm test: single-node cluster up on 127.0.0.1 (ports ${ctld_port}, ${slurmd_port})"

# The study: the built-in study written out as a file (so the config travels with the shards), 4 episodes.
config="$source_dir/examples/study/default.yaml"
study=(--config "$config" --episodes 4 --seed 5)
timeout "$(left)" bash "$source_dir/scripts/study-slurm" --shards 2 --out "$work/out" --emonav "$emonav" --wait \
  -- "${study[@]}" || fail "study-slurm or the merge job failed"
for k in 0 1; do [ -f "$work/out/shards/$k/study_shard.json" ] || fail "shard $k wrote no study_shard.json"; done

timeout "$(left)" "$emonav" study "${study[@]}" --jobs 2 --out "$work/single" >/dev/null 2>&1 ||
  fail "the single-machine study failed"
for f in episodes.csv summary.json summary.md violation_rate.svg path_length.svg; do
  cmp -s "$work/single/$f" "$work/out/merged/$f" || fail "merged $f differs from the single run's"
done
rows=$(($(wc -l <"$work/out/merged/episodes.csv") - 1))
[ "$rows" -eq 16 ] || fail "expected 16 episode-conditions, found $rows"
echo "slurm test: 2 shards + merge on Slurm equal the single run (16 episode-conditions, 5 files identical) in ${SECONDS} s"
