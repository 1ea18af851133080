# A real one-node SLURM on this machine, for the tests of scripts/slurm (sourced by them):
# munged (as the munge user, where Debian puts its key and socket), slurmctld and slurmd
# started from a temporary folder $work (a generated slurm.conf; state, spool, logs and pid
# files there). Every daemon it started is stopped by pid when the sourcing script exits, also
# when it fails.
#   . one_node_cluster.sh      (exit 77: skipped, SLURM or root not available)
# Afterwards: $work (removed at exit), SLURM_CONF exported, the node idle; and the helpers
# final_state JOB and job_field JOB FIELD.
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

# field FIELD of `scontrol show job JOB` ("JobState", "Restarts", "ExitCode", ...)
job_field() {
  scontrol show job "$1" | tr ' ' '\n' | sed -n "s/^$2=//p" | head -1
}
# waits until job $1 has left the queue; prints its final state
final_state() {
  for _ in $(seq 600); do
    squeue -h -j "$1" 2>/dev/null | grep -q . || break
    sleep 1
  done
  job_field "$1" JobState
}
