#!/usr/bin/env bash
# A real one-node SLURM on this machine: munged, slurmctld and slurmd started from a temporary
# folder (generated slurm.conf; state, spool, logs and pid files there), the chain of
# scripts/slurm/submit.sh run on a small dataset and a benchmark, and its results compared with
# a single-process run: the merged dataset byte-identical, the leaderboard the same. Every
# daemon it started is stopped by pid, also when it fails. Then a running generation task is
# requeued (killed and queued again, as a preemption does) and the chain still ends with the
# identical dataset; and a task cancelled with scancel, whose chain SLURM then cancels, is
# submitted again and the second chain resumes to the identical dataset.
#   slurm_test.sh BIN_DIR SOURCE_DIR      (exit 77: skipped, SLURM or root not available)
set -euo pipefail
bin=$1
src=$2
for p in slurmctld slurmd munged sbatch; do
  command -v "$p" >/dev/null || { echo "skipped: $p not installed (scripts/setup.sh)"; exit 77; }
done
[ "$(id -u)" = 0 ] || { echo "skipped: needs root to start the daemons"; exit 77; }

work=$(mktemp -d /tmp/ft_slurm.XXXXXX)
started_munge=0
cleanup() {
  for f in "$work/slurmd.pid" "$work/slurmctld.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  pkill -f -- "-f $work/slurm.conf" 2>/dev/null || true  # one that died before its pid file
  if [ "$started_munge" = 1 ] && [ -f "$work/munged.pid" ]; then
    kill "$(cat "$work/munged.pid")" 2>/dev/null || true
  fi
  sleep 1
  rm -rf "$work"
}
trap cleanup EXIT

# munge, as its own user, where Debian puts its key and socket
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  install -d -o munge -g munge -m 0755 /run/munge
  runuser -u munge -- /usr/sbin/munged
  started_munge=1
  for _ in $(seq 20); do [ -s /run/munge/munged.pid ] && break; sleep 0.2; done
  cp /run/munge/munged.pid "$work/munged.pid" || { echo "munged did not start"; exit 1; }
  munge -n | unmunge >/dev/null || { echo "munge does not answer"; exit 1; }
fi

host=$(hostname -s)
mkdir -p "$work/state" "$work/spool"
cat >"$work/slurm.conf" <<CONF
ClusterName=futuretracks-test
SlurmctldHost=$host
SlurmUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=600
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T | grep -q idle || { echo "node did not come up"; tail "$work"/*.log; exit 1; }

# the chain: 4 generation shards, merge, 4 prediction shards, scoring
flags=(--split eval-id --scenes 8 --futures 4 --seed 3 --frames first)
methods=static,oracle-resim:bullet
cd "$work"
timeout 600 "$src/scripts/slurm/submit.sh" --out "$work/cluster" --shards 4 --wait \
  --benchmark "$methods" --samples 8 --bin "$bin" -- "${flags[@]}" ||
  { echo "the chain failed"; tail -n 5 "$work"/cluster/slurm-logs/*; exit 1; }

# the same in one process
"$bin/generate-dataset" --out "$work/single" "${flags[@]}" >/dev/null
"$bin/run-benchmark" --data "$work/single" --methods "$methods" --samples 8 \
  --out "$work/single-lb" >/dev/null
diff -r -x slurm-logs -x leaderboard "$work/single" "$work/cluster"
cmp "$work/single-lb/leaderboard.csv" "$work/cluster/leaderboard/leaderboard.csv"
echo "slurm test: the sharded chain equals the single-process run"

# the first running task of a generation array (waits for it)
running_task() {
  local task=
  for _ in $(seq 300); do
    task=$(squeue -h -t R -j "$1" -o %i 2>/dev/null | head -1)
    [ -n "$task" ] && break
    sleep 0.1
  done
  [ -n "$task" ] || { echo "no task of $1 started" >&2; return 1; }
  echo "$task"
}
# waits until job $1 has left the queue; prints its final state
final_state() {
  for _ in $(seq 600); do
    squeue -h -j "$1" 2>/dev/null | grep -q . || break
    sleep 1
  done
  scontrol show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'
}

# preemption: a running generation task is killed and put back in the queue (scontrol
# requeue); it runs again, resumes, and the chain ends with the same dataset. The tasks run for
# several seconds: SLURM judges the merge's afterok dependency failed (and cancels the merge)
# when the other task of the array finishes while the requeued one is still being killed and
# re-queued, which takes up to a few seconds
flags=(--split eval-id --scenes 16 --futures 6 --seed 4 --frames all)
"$bin/generate-dataset" --out "$work/single2" "${flags[@]}" >/dev/null
ids=$("$src/scripts/slurm/submit.sh" --out "$work/requeued" --shards 2 --bin "$bin" -- "${flags[@]}")
gen=$(echo "$ids" | sed -n 's/^generate: //p')
merge=$(echo "$ids" | sed -n 's/^merge: //p')
task=$(running_task "$gen")
sleep 1  # into its first scenes
scontrol requeue "$task"
# SLURM holds a requeued job back for a while (BeginTime); let it start at once
for _ in $(seq 100); do [ "$(squeue -h -j "$task" -o %T)" = PENDING ] && break; sleep 0.1; done
scontrol update JobId="$task" StartTime=now
[ "$(final_state "$merge")" = COMPLETED ] ||
  { echo "merge did not complete"; scontrol show job "$merge"; tail -n 20 "$work"/requeued/slurm-logs/*; exit 1; }
scontrol show job "$task" | grep -q "Restarts=1" ||
  { echo "task $task was not requeued"; scontrol show job "$task"; exit 1; }
diff -r -x slurm-logs "$work/single2" "$work/requeued"
echo "slurm test: a requeued task resumed and the dataset is identical"

# cancellation: scancel of a running task breaks the afterok chain (SLURM cancels the merge
# waiting on it); the same submit.sh command run again keeps what the first chain finished and
# ends with the same dataset
ids=$("$src/scripts/slurm/submit.sh" --out "$work/cancelled" --shards 2 --bin "$bin" -- "${flags[@]}")
gen=$(echo "$ids" | sed -n 's/^generate: //p')
merge=$(echo "$ids" | sed -n 's/^merge: //p')
task=$(running_task "$gen")
sleep 1
scancel "$task"
state=$(final_state "$merge")
[ "$state" = CANCELLED ] || { echo "merge of a broken chain: $state"; exit 1; }
timeout 600 "$src/scripts/slurm/submit.sh" --out "$work/cancelled" --shards 2 --wait \
  --bin "$bin" -- "${flags[@]}" >/dev/null ||
  { echo "the resubmitted chain failed"; tail -n 5 "$work"/cancelled/slurm-logs/*; exit 1; }
cat "$work"/cancelled/slurm-logs/generate-* | grep -Eq "kept [0-9]+ complete scene|already complete" ||
  { echo "the resubmitted tasks kept nothing"; tail -n 5 "$work"/cancelled/slurm-logs/*; exit 1; }
diff -r -x slurm-logs "$work/single2" "$work/cancelled"
echo "slurm test: a cancelled task, submitted again, resumed and the dataset is identical"
