#!/bin/bash
# A klopfdog study on a real single-node Slurm started here: munged, slurmctld and
# slurmd with their key, socket, configuration, state and logs in a private folder,
# on free ports, every daemon stopped on the way out however the test ends. The study
# (a few fast subjects: think time cut to 2 s, as study.experiment does) is submitted
# with tools/slurm/submit-study.sh as an array of 2 shards and a merge that waits for
# them; the merged report must be the single run's, byte for byte.
# Usage: slurm_study.sh KLOPFDOG TOOLS_SLURM_DIR
set -eu -o pipefail
klopfdog=$1 tools=$2
started=$(date +%s)
fail() { echo "slurm.study: FAILED: $*" >&2; exit 1; }
export PATH=$PATH:/usr/sbin:/sbin

[ "$(id -u)" -eq 0 ] || fail "must run as root (uid $(id -u) here): slurmd starts each job as the user who submitted it, which only root may; CI runs this test as root"
for program in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol scancel python3; do
  command -v "$program" >/dev/null ||
    fail "$program not found: install Debian's slurm-wlm and munge (tools/install-deps.sh)"
done

work=$(mktemp -d /tmp/klopfdog-slurm.XXXXXX)
chmod 700 "$work"
export SLURM_CONF=$work/slurm.conf
pids=''

# TERM, and KILL if it has not ended 10 s later.
stop() {
  kill "$1" 2>/dev/null || return 0
  for _ in $(seq 20); do
    kill -0 "$1" 2>/dev/null || break
    sleep 0.5
  done
  kill -9 "$1" 2>/dev/null || true
  wait "$1" 2>/dev/null || true
}

# Whatever is left of this cluster: its jobs, then its daemons, last started first
# stopped (the single run, slurmd, slurmctld, munged), then any process that still
# carries this cluster's SLURM_CONF (a job, or a step that outlived slurmd under linuxproc).
stop_cluster() {
  status=$?
  trap - EXIT INT TERM
  if [ "$status" -ne 0 ] && [ -d "$work/log" ]; then
    for log in "$work"/log/*; do echo "--- $log"; tail -n 30 "$log"; done >&2
  fi
  [ -z "$pids" ] || scancel --quiet --full --partition=klopfdog 2>/dev/null || true
  for pid in $pids; do stop "$pid"; done
  for environ in /proc/[0-9]*/environ; do
    if { tr '\0' '\n' <"$environ"; } 2>/dev/null | grep -qxF "SLURM_CONF=$SLURM_CONF"; then
      pid=${environ#/proc/}
      kill -9 "${pid%/environ}" 2>/dev/null || true
    fi
  done
  rm -rf "$work"
  exit "$status"
}
trap stop_cluster EXIT
trap 'exit 130' INT TERM

mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/log" "$work/run"
chmod 700 "$work/munge"
mungekey --create --keyfile="$work/munge/munge.key" 2>/dev/null ||
  fail "mungekey could not create a key"
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$work/munge/socket" \
  --pid-file="$work/run/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" \
  >"$work/log/munged.out" 2>&1 &
pids="$!$pids"

read -r ctld_port node_port < <(python3 -c '
import socket
held = [socket.socket() for _ in range(2)]
for s in held: s.bind(("127.0.0.1", 0))
print(*(s.getsockname()[1] for s in held))')
cpus=$(nproc)
memory_mb=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024 * 3 / 4))
host=$(hostname -s)
cat >"$SLURM_CONF" <<CONF
ClusterName=klopfdog
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
MailProg=/bin/true
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
ReturnToService=2
MinJobAge=600
NodeName=klopfdog-node NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=klopfdog Nodes=klopfdog-node Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -c -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
pids="$! $pids"
slurmd -D -N klopfdog-node -f "$SLURM_CONF" >"$work/log/slurmd.out" 2>&1 &
pids="$! $pids"

# Up when the node is idle; a cluster that never gets there fails with its logs.
for _ in $(seq 120); do
  [ "$(sinfo --noheader --nodes=klopfdog-node --format=%t 2>/dev/null)" = idle ] && break
  sleep 0.5
done
[ "$(sinfo --noheader --nodes=klopfdog-node --format=%t 2>/dev/null)" = idle ] ||
  fail "the node did not come up: $(sinfo 2>&1 | tail -n 2)"
up=$(date +%s)

fast="--param think_mean_s=2 --param think_sd_s=1"
# One CPU a shard, so both shards run at once on a 2-core machine.
# shellcheck disable=SC2086
merge=$("$tools/submit-study.sh" --klopfdog "$klopfdog" --subjects 2 --seed 3 --shards 2 \
  --out "$work/cluster" --sbatch --cpus-per-task=1 -- $fast | tail -n 1)
# In the background, so a TERM (ctest's timeout) stops the test at once, daemons and all.
# shellcheck disable=SC2086
"$klopfdog" experiment --subjects 2 --seed 3 $fast --out "$work/single" >/dev/null &
pids="$! $pids"
wait $! || fail "the single run failed"

state=''
for _ in $(seq 1200); do
  state=$(scontrol --oneliner show job "$merge" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case $state in PENDING|RUNNING|CONFIGURING|COMPLETING|'') sleep 0.5 ;; *) break ;; esac
done
[ "$state" = COMPLETED ] || {
  scontrol --oneliner show job | grep -o 'JobId=[^ ]*\|JobState=[^ ]*\|Reason=[^ ]*\|ExitCode=[^ ]*' |
    paste - - - - >&2 || true
  cat "$work"/cluster/logs/* >&2 || true
  fail "the merge job ended $state"
}
for shard in 1 2; do
  grep -q "shard $shard/2: 1 subjects" "$work/cluster/logs/shard-$shard.out" ||
    fail "array task $shard did not run shard $shard/2: $(cat "$work/cluster/logs/shard-$shard.out")"
done
for file in trials.csv report.md figures.json report.html; do
  cmp "$work/single/$file" "$work/cluster/study/$file" || fail "the cluster's $file differs from the single run's"
done
finished=$(date +%s)
echo "slurm.study: ok: merged report identical to the single run's; $((finished - started)) s in all" \
  "($((up - started)) s to start the cluster, $((finished - up)) s for the study)"
