#!/usr/bin/env bash
# A real single-node SLURM on this machine (Debian's slurm-wlm and munge): starts munged,
# slurmctld and slurmd as root on localhost with a generated slurm.conf and every state,
# spool, socket and log file under WORK; runs the tiny suite (2 cases x 2 controllers x 2
# repetitions, 20 s runs) once unsharded, then as a 4-shard array job with a dependent merge
# job through `usvsim bench --slurm --shards 4 --submit`; waits (bounded) and compares the
# merged results.csv, summary.csv and stats.csv with the unsharded ones byte for byte.
# Every daemon it started is stopped by pid on exit, and checked gone.
#
# usage: tests/cluster/slurm_single_node.sh USVSIM_BINARY WORK_DIR
# Exit 0 pass, 1 fail, 77 skipped (not root, or slurm-wlm/munge not installed: the reason is
# printed; CTest reports it as skipped through SKIP_RETURN_CODE 77).
set -uo pipefail

USVSIM=${1:?usage: slurm_single_node.sh USVSIM_BINARY WORK_DIR}
W=${2:?usage: slurm_single_node.sh USVSIM_BINARY WORK_DIR}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
WAIT_S=${USVSIM_CLUSTER_WAIT_S:-180}  # bound on the array + merge

skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; for f in "$W"/log/*.log "$W"/sl/slurm/*.err "$W"/sl/slurm/*.out; do
           [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }; done; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "needs root (munged, slurmctld and slurmd run as root here)"
for b in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$b" > /dev/null || PATH=$PATH:/usr/sbin command -v "$b" > /dev/null ||
    skip "$b not found: install Debian's slurm-wlm and munge (tools/setup does)"
done
export PATH=$PATH:/usr/sbin
[ -x "$USVSIM" ] || fail "no usvsim binary at $USVSIM"

PIDS=()
JOB="" MJOB=""
# The daemons and the submitting usvsim get MARK in their environment (this shell does not
# export it), so slurmstepd and the job scripts under it carry it too: the processes this
# test started indirectly are found by it and stopped by pid.
MARK="USVSIM_CLUSTER_TEST=$W"
our_job_pids() {
  local e
  for e in /proc/[0-9]*/environ; do
    tr '\0' '\n' < "$e" 2> /dev/null | grep -qxF "$MARK" && basename "$(dirname "$e")"
  done
}
cleanup() {
  local p
  if [ -n "$JOB" ] && [ -n "${SLURM_CONF:-}" ]; then
    scancel "$JOB" "$MJOB" 2> /dev/null
    for _ in $(seq 20); do [ -z "$(squeue -h 2> /dev/null)" ] && break; sleep 0.5; done
  fi
  for p in "${PIDS[@]}"; do kill "$p" 2> /dev/null; done
  for p in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done
    kill -0 "$p" 2> /dev/null && { kill -9 "$p" 2> /dev/null; echo "cleanup: killed $p"; }
    wait "$p" 2> /dev/null
  done
  # Job steps run under slurmstepd, not under slurmd: none may outlive the test.
  for p in $(our_job_pids); do
    kill "$p" 2> /dev/null && echo "cleanup: stopped leftover job process $p"
  done
  for p in "${PIDS[@]}"; do kill -0 "$p" 2> /dev/null && echo "cleanup: $p still running"; done
}
trap cleanup EXIT
trap 'exit 1' INT TERM

rm -rf "$W"
mkdir -p "$W"/{munge,state,spool,log}
chmod 700 "$W/munge"

# Two free TCP ports for slurmctld and slurmd (not the default 6817/6818, which a real
# installation may use).
free_port() {
  local p
  for p in $(seq "$1" $(($1 + 200))); do
    [ -z "$(ss -Hltn "sport = :$p" 2> /dev/null)" ] && { echo "$p"; return; }
  done
  return 1
}
CTLD_PORT=$(free_port 17817) || fail "no free port"
SLURMD_PORT=$(free_port $((CTLD_PORT + 1))) || fail "no free port"
NODE=$(hostname -s)
CPUS=$(nproc)

# munged with its own key and socket, so that a system munged (if any) is left alone.
dd if=/dev/urandom of="$W/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$W/munge/munge.key"
SOCK="$W/munge/munge.socket"
env "$MARK" munged --foreground --force --socket="$SOCK" --key-file="$W/munge/munge.key" \
  --pid-file="$W/munge/munged.pid" --log-file="$W/log/munged.log" \
  --seed-file="$W/munge/munged.seed" > "$W/log/munged.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$SOCK" ] && break; sleep 0.1; done
[ -S "$SOCK" ] || fail "munged did not create $SOCK"

export SLURM_CONF="$W/slurm.conf"
cat > "$SLURM_CONF" << CONF
ClusterName=usvsimtest
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCK
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/slurmctld.pid
SlurmdPidFile=$W/slurmd.pid
SlurmctldLogFile=$W/log/slurmctld.log
SlurmdLogFile=$W/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=test Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
CONF

env "$MARK" slurmctld -D -c -f "$SLURM_CONF" > "$W/log/slurmctld.out" 2>&1 &
PIDS+=($!)
env "$MARK" slurmd -D -f "$SLURM_CONF" > "$W/log/slurmd.out" 2>&1 &
PIDS+=($!)
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -n "$NODE" -o %T 2> /dev/null | head -1)
  [ "$state" = "idle" ] && break
  sleep 1
done
[ "$state" = "idle" ] || fail "node $NODE not idle after 60 s (state '$state')"
echo "slurm: node $NODE idle ($CPUS cpus), slurmctld :$CTLD_PORT, slurmd :$SLURMD_PORT"

S="$SRC/scenarios/paper"
cat > "$W/tiny.yaml" << YAML
name: tiny
repetitions: 2
seed: 1
cases:
  - {name: calm, scenario: $S/calm.yaml}
  - {name: current, scenario: $S/current.yaml}
controllers:
  - {name: adrc, file: $S/controllers/adrc.yaml}
  - {name: pid, file: $S/controllers/pid.yaml}
YAML

"$USVSIM" bench "$W/tiny.yaml" --duration 20 --jobs 1 --no-figures --quiet --out "$W/full" \
  > "$W/log/full.log" 2>&1 || fail "unsharded bench failed: $(tail -3 "$W/log/full.log")"

t0=$(date +%s)
env "$MARK" "$USVSIM" bench "$W/tiny.yaml" --duration 20 --jobs 1 --slurm --shards 4 --submit \
  --out "$W/sl" > "$W/log/submit.log" 2>&1 || fail "submit failed: $(cat "$W/log/submit.log")"
cat "$W/log/submit.log"
JOB=$(sed -n 's/^job: //p' "$W/log/submit.log")
MJOB=$(sed -n 's/^merge_job: //p' "$W/log/submit.log")
[ -n "$JOB" ] && [ -n "$MJOB" ] || fail "no job ids printed"

while [ -n "$(squeue -h -j "$JOB,$MJOB" 2> /dev/null)" ]; do
  [ $(($(date +%s) - t0)) -lt "$WAIT_S" ] || fail "jobs $JOB,$MJOB not done after $WAIT_S s"
  sleep 1
done
echo "slurm: array and merge done in $(($(date +%s) - t0)) s"
for j in "$JOB" "$MJOB"; do
  st=$(scontrol -o show job "$j" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' ')
  echo "slurm: job $j: $st"
  [ "$st" = "JobState=COMPLETED " ] || fail "job $j ended $st"
done
for f in results.csv summary.csv stats.csv; do
  cmp "$W/full/$f" "$W/sl/$f" || fail "$f of the SLURM merge differs from the unsharded run"
done
[ -f "$W/sl/figures/xte.png" ] || fail "the merge job drew no figures"
grep -q "Merged from 4 shards" "$W/sl/report.md" || fail "report.md does not say it was merged"
echo "PASS: 4-shard SLURM array + afterok merge == unsharded run ($(($(wc -l < "$W/full/results.csv") - 1)) runs)"
exit 0
