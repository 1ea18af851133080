#!/usr/bin/env bash
# On a real one-node SLURM started on this machine (one_node_cluster.sh), the chain of
# scripts/slurm/submit.sh run on a small dataset and a benchmark, and its results compared with
# a single-process run: the merged dataset byte-identical, the leaderboard the same. Then a running generation task is
# requeued (killed and queued again, as a preemption does) and the chain still ends with the
# identical dataset; and a task cancelled with scancel, whose chain SLURM then cancels, is
# submitted again and the second chain resumes to the identical dataset.
#   slurm_test.sh BIN_DIR SOURCE_DIR      (exit 77: skipped, SLURM or root not available)
set -euo pipefail
bin=$1
src=$2
. "$(dirname "$0")/one_node_cluster.sh"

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
# SLURM holds a requeued job back for a while (BeginTime); let it start soon. Not at once: the
# node revokes the credentials of the task's ended run, by the second, and a run launched within
# that second is refused ("Job credential revoked") and fails
for _ in $(seq 100); do [ "$(squeue -h -j "$task" -o %T)" = PENDING ] && break; sleep 0.1; done
scontrol update JobId="$task" StartTime=now+3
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
