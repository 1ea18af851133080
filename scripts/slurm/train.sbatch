#!/usr/bin/env bash
# Trains the forecaster (train-forecaster) in one job that outlives its time limit: SLURM sends
# the batch shell SIGUSR1 five minutes before the end (--signal=B:USR1@300; also at preemption
# where the cluster sets SlurmctldParameters=preempt_send_user_signal). The script forwards it
# to the trainer as SIGTERM, which finishes its optimiser step, saves the stage's state in
# <out>/state and exits 143; the script then requeues the job, whose next run resumes from
# that state. `scancel --batch --signal=USR1 JOB` asks for the same by hand.
# A SIGTERM of the whole job (scancel, scontrol requeue, a preemption, the time limit itself)
# reaches the trainer directly: it saves its state the same way, and the script neither
# forwards it (a second signal would end the trainer at once) nor requeues (a cancelled job
# stays cancelled; SLURM requeues a requeued or preempted one itself).
#SBATCH --job-name=ft-train
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@300
#SBATCH --cpus-per-task=2
#   FT_BIN   folder of the futuretracks programs;  arguments: train-forecaster flags (--data,
#            --out, --config, --stages, --seed ...; --threads defaults to the job's CPUs)
# Exit status: 0 every stage complete; 75 stopped at the warning, state saved, job requeued;
# otherwise train-forecaster's (2 bad input, 1 internal error, 143 or 130 stopped by a signal
# of the whole job, state saved, not requeued by this script).
set -uo pipefail
if [ -z "${FT_BIN:-}" ] || ! [ -x "$FT_BIN/train-forecaster" ]; then
  echo "train.sbatch: FT_BIN must name the folder of train-forecaster (got '${FT_BIN:-}')" >&2
  exit 2
fi
args=("$@")
case " $* " in
  *" --threads "* | *" --threads="*) ;;
  *) args+=(--threads "${SLURM_CPUS_PER_TASK:-1}") ;;
esac

warned=0 forwarded=0 trapped=0 pid=
forward() {  # the trainer gets one SIGTERM, however often the warning comes
  [ -n "$pid" ] && [ "$forwarded" = 0 ] || return 0
  forwarded=1
  kill -TERM "$pid" 2>/dev/null
}
on_warning() {
  trapped=1
  [ "$warned" = 1 ] && return
  warned=1
  echo "train.sbatch: SIGUSR1 (the time limit or a preemption is near): stopping the trainer"
  forward
}
on_stop() {  # the trainer received the same signal: keep waiting while it saves its state
  trapped=1
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null &&
    echo "train.sbatch: $1 (SLURM signals every process of the job): waiting for the trainer"
}
trap on_warning USR1
trap 'on_stop SIGTERM' TERM
trap 'on_stop SIGINT' INT

echo "train.sbatch: job ${SLURM_JOB_ID:-?}, run $((${SLURM_RESTART_COUNT:-0} + 1)):" \
  "$FT_BIN/train-forecaster ${args[*]}"
"$FT_BIN/train-forecaster" "${args[@]}" &
pid=$!
[ "$warned" = 1 ] && forward  # warned while it was being started
# `wait` returns early when a trapped signal arrives: wait again (bash keeps an exited
# child's status for a later wait) until one returns with no signal in between
while :; do
  trapped=0
  wait "$pid"
  status=$?
  [ "$trapped" = 1 ] || break
done

if [ "$status" = 0 ]; then
  echo "train.sbatch: every stage is complete"
  exit 0
fi
if [ "$warned" = 1 ] && { [ "$status" = 143 ] || [ "$status" = 130 ]; }; then
  trapped=0
  if [ -n "${SLURM_JOB_ID:-}" ] && scontrol requeue "$SLURM_JOB_ID"; then
    echo "train.sbatch: stopped with its state saved; job $SLURM_JOB_ID requeued, it resumes" \
      "(exit 75)"
    # SLURM now ends this run itself (SIGTERM to the job): let the run end by the requeue, not
    # by an exit status reaching SLURM while it requeues
    for _ in $(seq 300); do [ "$trapped" = 1 ] && break; sleep 0.1; done
    exit 75
  fi
  echo "train.sbatch: stopped with its state saved, but the job could not be requeued:" \
    "submit the same job again to resume" >&2
fi
exit "$status"
