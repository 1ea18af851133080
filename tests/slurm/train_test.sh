#!/usr/bin/env bash
# scripts/slurm/train.sbatch on a real one-node SLURM started on this machine
# (one_node_cluster.sh), with a tiny model on a tiny generated split:
# 1. warned mid-stage with SIGUSR1 (scancel --batch, what --signal=B:USR1@300 sends before the
#    time limit), the job saves its state, requeues itself (Restarts=1), resumes in its second
#    run and completes; its checkpoint gives the same samples as an uninterrupted run's, bit
#    for bit (1 thread; weights.pt holds its temporary name, so its bytes differ).
# 2. cancelled (scancel: SIGTERM to every process of the job), the trainer saves its state and
#    the job stays cancelled: the script does not requeue it.
#   train_test.sh BIN_DIR SOURCE_DIR      (exit 77: skipped, SLURM or root not available)
set -euo pipefail
bin=$1
src=$2
. "$(dirname "$0")/one_node_cluster.sh"
cd "$work"

# 16 scenes of T = 4 frames, an 8 x 8 grid, 32 px; the tiny architecture of the model tests
"$bin/generate-dataset" --out "$work/data" --split train --scenes 16 --seed 3 --resolution 32 \
  --grid 8 --frames-per-future 4 >/dev/null
cat >"$work/recipe.json" <<'JSON'
{
  "model": {
    "frames": 4, "grid": 8, "resolution": 32, "grid_offset": 2.0, "grid_stride": 4.0,
    "image_size": 16, "image_tokens": 4, "cnn_width": 8, "motion_mask_width": 8,
    "point_decoder_width": 8, "patch": 4, "latent_channels": 4, "fourier_features": 4,
    "sampling_steps": 3,
    "vae_encoder": {"width": 16, "heads": 2, "blocks": 2, "mlp_ratio": 2},
    "vae_decoder": {"width": 16, "heads": 2, "blocks": 2, "mlp_ratio": 2},
    "denoiser": {"width": 16, "heads": 2, "blocks": 2, "mlp_ratio": 2}
  },
  "vae": {"steps": 200, "batch_size": 4, "warmup_steps": 4},
  "forecaster": {"steps": 100, "batch_size": 4, "warmup_steps": 4},
  "checkpoint_every": 50,
  "log_every": 10
}
JSON
train=(--data "$work/data" --config "$work/recipe.json" --threads 1 --seed 3
  --stages vae,forecaster)
export FT_BIN=$bin

# waits (up to 60 s) until file $1 holds a line matching $2
await_line() {
  for _ in $(seq 600); do
    grep -q -- "$2" "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  echo "no line '$2' in $1"
  cat "$1" 2>/dev/null || true
  return 1
}
# the samples a checkpoint gives: every weight of the VAE's decoder, the denoiser and the
# motion mask takes part
samples() {
  "$bin/train-forecaster" sample --checkpoint "$1/forecaster" --data "$work/data" --split train \
    --k 2 --max-scenes 2 --threads 1 --pred "$2" >/dev/null
}

# the uninterrupted run, on the other core meanwhile
"$bin/train-forecaster" "${train[@]}" --out "$work/reference" >"$work/reference.log" 2>&1 &
reference=$!
# stopped with the test if it fails first (then the daemons, as one_node_cluster.sh does)
trap '[ -n "$reference" ] && kill "$reference" 2>/dev/null && wait "$reference"; cleanup' EXIT

# 1. the warning mid-stage: stop, requeue, resume
job=$(sbatch --parsable --export=ALL -o "$work/train-%j.out" "$src/scripts/slurm/train.sbatch" \
  "${train[@]}" --out "$work/warned")
log=$work/train-$job.out
await_line "$log" '^\[vae\] step 50/'
scancel --batch --signal=USR1 "$job"
for _ in $(seq 300); do [ "$(job_field "$job" Restarts)" = 1 ] && break; sleep 0.1; done
# SLURM holds a requeued job back for a while (BeginTime); let it start soon. Not at once: the
# node revokes the credentials of the job's ended run, by the second, and a run launched within
# that second is refused ("Job credential revoked") and fails
for _ in $(seq 600); do [ "$(job_field "$job" JobState)" = PENDING ] && break; sleep 0.1; done
scontrol update JobId="$job" StartTime=now+3
state=$(final_state "$job")
[ "$state" = COMPLETED ] || {
  echo "training job ended $state"
  scontrol show job "$job"
  cat "$log"
  tail -n 30 "$work/slurmctld.log"
  exit 1
}
[ "$(job_field "$job" Restarts)" = 1 ] || { echo "job $job was not requeued"; cat "$log"; exit 1; }
# "[vae] stopped at step 57 by a signal, state saved" (or "[forecaster] ...", should the VAE
# stage have ended before the signal came), then "[vae] resumed at step 57"
stopped=$(sed -n 's/^\[\([a-z]*\)\] stopped at step \([0-9]*\) by a signal, state saved$/\1 \2/p' "$log")
read -r stage step <<<"${stopped:-none 0}"
for line in "run 1:" "SIGUSR1" "job $job requeued, it resumes (exit 75)" "run 2:" \
  "^\[$stage\] resumed at step $step$" "every stage is complete"; do
  grep -q -- "$line" "$log" || { echo "no '$line' in the job's log"; cat "$log"; exit 1; }
done
status=0
wait "$reference" || status=$?
reference=
[ "$status" = 0 ] || { echo "the uninterrupted run failed"; cat "$work/reference.log"; exit 1; }
samples "$work/warned" "$work/warned.npy"
samples "$work/reference" "$work/reference.npy"
cmp "$work/warned.npy" "$work/reference.npy" ||
  { echo "the requeued training's weights differ from an uninterrupted run's"; exit 1; }
echo "slurm train test: warned at step $step of $stage, requeued, resumed; the same weights" \
  "as an uninterrupted run"

# 2. scancel: the trainer saves its state, the job stays cancelled
job=$(sbatch --parsable --export=ALL -o "$work/train-%j.out" "$src/scripts/slurm/train.sbatch" \
  "${train[@]}" --out "$work/cancelled")
log=$work/train-$job.out
await_line "$log" '^\[vae\] step 50/'
scancel "$job"
state=$(final_state "$job")
[ "$state" = CANCELLED ] || { echo "cancelled training job ended $state"; cat "$log"; exit 1; }
await_line "$log" '^\[vae\] stopped at step [0-9]* by a signal, state saved$'
sleep 2  # a requeue by the script would show by now
[ "$(job_field "$job" JobState)" = CANCELLED ] && [ "$(job_field "$job" Restarts)" = 0 ] ||
  { echo "the cancelled job was requeued"; scontrol show job "$job"; cat "$log"; exit 1; }
# the state holds the step it stopped at, not only the last checkpoint's (every 50 steps)
step=$(sed -n 's/^\[vae\] stopped at step \([0-9]*\) by a signal, state saved$/\1/p' "$log")
saved=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["step"])' \
  "$work/cancelled/state/vae/state.json")
[ "$saved" = "$step" ] ||
  { echo "the cancelled job's state is at step $saved, it stopped at $step"; exit 1; }
echo "slurm train test: a cancelled job saved its state at step $step and stayed cancelled"
